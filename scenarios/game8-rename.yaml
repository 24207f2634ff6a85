# Game 8: renaming an object.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
    heard: This is a box.          # the recogniser got it wrong
  - expect: OK, I learned a box.
  - user: I said a book.
  - expect: "^OK, sorry\\. This is a book\\.$"
  - show: cup-1
  - user: This is a cup.
  - show: book-1
  - user: What is this?
  - expect: book
