# Spatial descriptions learned from examples (section 5.2): taught with the book on either side
# of the mug at two distances, the agent describes new arrangements with the description that
# fits them (either object may come first: "the mug is to the left of the book" says the same).
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
  - show: cup-1
  - user: This is a mug.
  - show: none
  - move: {id: book-1, to: [0.13, 0.84, 0.17]}
  - move: {id: cup-1, to: [-0.13, 0.84, 0.17]}
  - user: The book is to the right of the mug.
  - expect: this relation is called “to the right of”
  - move: {id: book-1, to: [-0.13, 0.84, 0.17]}
  - move: {id: cup-1, to: [0.13, 0.84, 0.17]}
  - user: The book is to the left of the mug.
  - expect: this relation is called “to the left of”
  - move: {id: book-1, to: [0.17, 0.84, 0.17]}
  - move: {id: cup-1, to: [-0.16, 0.84, 0.17]}
  - user: The book is to the right of the mug.
  - move: {id: book-1, to: [-0.17, 0.84, 0.17]}
  - move: {id: cup-1, to: [0.16, 0.84, 0.17]}
  - user: The book is to the left of the mug.
  # new arrangements
  - move: {id: book-1, to: [0.12, 0.84, 0.17]}
  - move: {id: cup-1, to: [-0.18, 0.84, 0.17]}
  - user: Where are the objects?
  - expect: "^(The book is to the right of the mug|The mug is to the left of the book)\\.$"
  - user: Where is the mug?
  - expect: "^(The book is to the right of the mug|The mug is to the left of the book)\\.$"
