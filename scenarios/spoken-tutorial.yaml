# The tutorial spoken: every turn of the tutor is synthesised at run time by festival's US English
# diphone voice (kal), white noise is added at 30 dB SNR, and PocketSphinx recognises it word by
# word with kille's own language model (docs/speech.md). The recogniser's words go to the parser
# as they stabilise; its n-best list becomes the user act a_u. (With festival's HTS voice,
# voice: festival:cmu_us_slt_arctic_hts, "The book is to the left of the cup." is heard as "the
# mug is ...": the acoustic model's confusion, counted in benchmarks/speech.py.)
#   kille run scenarios/spoken-tutorial.yaml          (needs kille[speech] and Debian's festival)
backend: synthetic:tabletop
memory: fresh
voice: festival:kal_diphone
noise: 30
steps:
  - show: cup-1                  # hold the cup up in front of the camera
  - user: This is a cup.
  - expect: OK, I learned a cup.
  - show: book-1
  - user: This is a book.
  - expect: OK, I learned a book.
  - show: cup-2
  - user: What is this?
  - expect: I think this is a cup
  - user: That is correct.
  - expect: Thank you
  - show: none
  - move: {id: book-1, to: [-0.13, 0.84, 0.17]}
  - move: {id: cup-1, to: [0.13, 0.84, 0.17]}
  - expect: One of the objects is a book, the other one is a cup. Please tell me where things are.
  - user: The book is to the left of the cup.
  - expect: this relation is called “to the left of”
  - user: Where are the objects?
  - expect: The book is to the left of the cup.
  - user: Do you see a blue object?
  - expect: "Yes."
