# What a speech recogniser delivers: several hypotheses with probabilities. a_u takes each act
# with its probability and the planner chooses the action of highest expected utility.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: book-1
  - user: This is a book.
    heard: {This is a box.: 0.35, This is a book.: 0.45, This is a brook.: 0.1}
  - expect: "^OK, I learned a book\\.$"
  - show: shoe-box-1
  - user: This is a box.
    heard: {This is a box.: 0.5, This is a books.: 0.2}
  - expect: "^OK, I learned a box\\.$"
