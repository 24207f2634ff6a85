# Game 7: unlearning later.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
  - show: cup-1
  - user: This is a cup.
  - user: Forget a book.
  - expect: "^OK\\. I forgot what a book is\\.$"
  - show: book-1
  - user: What is this?
  - expect: I do not know what this is
  - user: Forget a book.
  - expect: I do not know what a book is
