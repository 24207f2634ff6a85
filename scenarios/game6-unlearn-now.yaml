# Game 6: unlearning immediately, after a mishearing.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
    heard: This is a box.          # the recogniser got it wrong
  - expect: OK, I learned a box.
  - user: That is not what I said.
  - expect: "^OK, sorry\\. I will ignore it\\.$"
  - user: What is this?
  - expect: I do not know any objects yet
