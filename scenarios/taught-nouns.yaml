# Nouns the tutor taught become words of the visual search: "Is there a cup?" looks among the
# objects on the table for one the robot would call a cup (docs/visual-search.md). The paint can is
# taught too: an untaught one, a grey cylinder of the cup's form and about its size, is a cup to a
# memory that knows only one cup and an apple (as a new cup of another print must be).
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - user: Is there a cup?
  - expect: "^I do not know what a cup looks like\\.$"
  - show: cup-1
  - user: This is a cup.
  - expect: "^OK, I learned a cup\\.$"
  - show: apple-1
  - user: This is an apple.
  - expect: "^OK, I learned an apple\\.$"
  - show: paint-can-1
  - user: This is a paint can.
  - expect: "^OK, I learned a paint can\\.$"
  - show: none
  - user: Is there a cup?
  - expect: "^Yes: "
  - user: Is there a red apple?
  - expect: "^Yes"
  - user: Is there a blue apple?
  - expect: "^I could not find any blue apple\\.$"
  - user: Is the cup to the right of an apple?
  - expect: "^Yes: "
  - user: Is there a teddy bear?
  - expect: "^I do not know what a teddy bear looks like\\.$"
