# Game 1: direct instruction of objects.
backend: synthetic:tabletop
memory: fresh
scans: 3
steps:
  - show: cup-1
  - user: This is a cup.
  - expect: "^OK, I learned a cup\\.$"
