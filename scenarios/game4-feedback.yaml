# Game 4: reinforcement from feedback.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: cup-1
  - user: This is a cup.
  - show: book-1
  - user: This is a book.
  - show: cup-2
  - user: This is a cup.
  - expect: OK, I learned a cup.
  - show: cup-3
  - user: What is this?
  - expect: "^This is a cup\\.$"
  - user: That is correct.
  - expect: Thank you
  - user: Is this a cup?
  - expect: "^Yes, this is a cup\\.$"
