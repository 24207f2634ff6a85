# Active learning: a category that is not recognised reliably makes the agent ask for another
# example of it.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: cup-1
  - user: This is a cup.
  - show: book-1
  - user: This is a book.
  - show: book-2
  - user: What is this?
  - expect: "I think this is a book, but I cannot recognise a book reliably yet\\. Please show me another book\\."
  - user: This is a book.
  - expect: "^OK, I learned a book\\.$"
  - show: book-3
  - user: What is this?
  - expect: "^This is a book\\.$"
