# Game 2: direct instruction of spatial relations, then a question about them.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
  - expect: OK, I learned a book.
  - show: cup-1
  - user: This is a mug.
  - expect: OK, I learned a mug.
  - show: none
  # both objects side by side in the presentation area, the book on the right
  - move: {id: book-1, to: [0.13, 0.84, 0.17]}
  - move: {id: cup-1, to: [-0.13, 0.84, 0.17]}
  - user: The book is to the right of the mug.
  - expect: "OK[.,] this relation is called “to the right of”\\."
  - user: Where are the objects?
  - expect: "^The book is to the right of the mug\\.$"
  - user: Where is the mug?
  - expect: "^The mug is to the left of the book\\.$"
