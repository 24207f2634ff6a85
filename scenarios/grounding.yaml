# Questions and instructions about the objects on the table, answered as their determiners need.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - user: Do you see a blue object?
  - expect: "^Yes"
  - user: Do you see the red object?
  - expect: "^Which .*: the one on the left or the one on the right\\?$"
  - user: Do you see the red object on the right?
  - expect: "^Yes"
  - user: Pick up the purple object.
  - expect: "^I could not find any purple object\\.$"
  - user: Is there a brown object?
  - expect: "^Yes"
  - user: What colour is the tall object on the right?
  - expect: "^The tall object on the right is [a-z]+\\.$"
