# Game 5: self-initiative. With two objects it recognises in view, the agent asks about them.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
  - show: shoe-box-1
  - user: This is a box.
  - expect: OK, I learned a box.
  - show: none
  - move: {id: book-1, to: [-0.13, 0.84, 0.17]}
  - move: {id: shoe-box-1, to: [0.14, 0.86, 0.17]}
  - expect: "^One of the objects is a book, the other one is a box\\. Please tell me where things are\\.$"
  - user: The book is to the left of the box.
  - expect: "^OK, this relation is called “to the left of”\\.$"
