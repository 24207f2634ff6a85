# A first session with KILLE on the bundled synthetic table-top scene: teach two objects, ask
# about them, correct a mistake, teach where they stand and ask where things are.
#   kille run scenarios/tutorial.yaml
backend: synthetic:tabletop
memory: fresh
steps:
  - show: cup-1                  # hold the cup up in front of the camera
  - user: This is a cup.
  - expect: OK, I learned a cup.
  - show: book-1
  - user: This is a book.
    heard: This is a box.        # a mishearing
  - expect: OK, I learned a box.
  - user: I said a book.
  - expect: OK, sorry. This is a book.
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
