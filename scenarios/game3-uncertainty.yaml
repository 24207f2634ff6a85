# Game 3: describing an object with (un)certainty.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
  - show: book-2
  - user: This is a book.
  - show: cup-1
  - user: This is a mug.
  - show: cup-2
  - user: This is a mug.
  - expect: OK, I learned a mug.
  # a banana was never taught: it scores below every label's calibrated threshold
  - show: banana-1
  - user: What is this?
  - expect: "^I do not know what this is\\. What is it\\?$"
