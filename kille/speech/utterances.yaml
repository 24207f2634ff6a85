# What a tutor says to kille, the training text of the recogniser's language model
# (kille/speech/language_model.py, docs/speech.md).
# templates: the games' utterances (docs/agent.md) and the parser's acts (docs/parser.md) with
# slots: {noun} a singular noun, {nouns} a plural, {a_noun} a noun with its article, {colour},
# {height}, {size}, {orientation}, {adjective} (any of those), {location}, {relation} (a
# preposition). Each slot is a word class of the model (relations are spelt out).
# sentences: utterances of scenarios/*.yaml and tests/conversation/corpus.yaml, one per pattern
# (the sentence with its nouns and adjectives as classes), the patterns of the training part
# only: a third of the patterns (language_model.held_out) is kept out, for
# benchmarks/speech.py to measure on.
version: 1
templates:
  # game 1: teaching; game 3: what is this; game 4: feedback; games 6-8: unlearning, renaming
  - this is {a_noun}
  - that is {a_noun}
  - it is {a_noun}
  - this is not {a_noun}
  - these are {nouns}
  - the {adjective} object is {a_noun}
  - the {colour} {noun} is {a_noun}
  - the {adjective} object is not {a_noun}
  - what is this
  - what is that
  - what is it
  - is this {a_noun}
  - is that {a_noun}
  - that is correct
  - that is right
  - yes that is correct
  - that is wrong
  - that is not correct
  - that is not what i said
  - "no"
  - "yes"
  - i said {a_noun}
  - no this is {a_noun}
  - no it is {a_noun}
  - forget {a_noun}
  - forget the {noun}
  - forget all the {nouns}
  # game 2 and 5: relations
  - the {noun} is {relation} the {noun}
  - the {noun} is {relation} {a_noun}
  - is the {noun} {relation} the {noun}
  - is the {noun} {relation} {a_noun}
  - where are the objects
  - where are the {nouns}
  - where is the {noun}
  - where is the {adjective} {noun}
  - where is the {adjective} object
  # questions and instructions about the table
  - is there {a_noun}
  - is there a {adjective} object
  - is there a {adjective} {noun}
  - is there an {adjective} {noun}
  - are there any {nouns}
  - are there any {adjective} objects
  - there is a {adjective} object
  - there is {a_noun}
  - do you see {a_noun}
  - do you see a {adjective} object
  - do you see a {adjective} {noun}
  - do you see the {adjective} object
  - do you see the {adjective} object on the {location}
  - do you see a {height} {colour} object on the {location}
  - can you see {a_noun}
  - do you see any {nouns}
  - what colour is the {adjective} object
  - what colour is the {noun}
  - what colour is the {height} object on the {location}
  - what is the {adjective} object
  - what is the object on the {location}
  - is the {noun} {colour}
  - is the {adjective} object {colour}
  - the {noun} is {colour}
  - pick up the {adjective} object
  - pick up the {noun}
  - pick up the {colour} or {colour} object
  - pick up the {adjective} {noun} on the {location}
  - grab the {noun}
  - take the {adjective} {noun}
  - give me the {noun}
  - hand me the {adjective} object
  - please pick up the {noun}
  - can you pick up the {adjective} object
  - put the {noun} {relation} the {noun}
  - put the {adjective} {noun} on the {noun}
  - place the {noun} at the {location}
  - put the {noun} on the {location}
  # Kinds the parser learnt after the split (session 5): showing, counting, comparing, asking
  # about places and corrections; none reads as a held-out pattern of the corpus (two that did
  # were left out), so the benchmark's held-out figure is not raised by them.
  - show me the {noun}
  - show me the {adjective} object
  - can you show me the {adjective} {noun}
  - point to the {noun}
  - point at the {adjective} object
  - find the {adjective} {noun}
  - where did you put the {noun}
  - how many {nouns} are there
  - how many {adjective} objects are there
  - how many objects do you see
  - how many {adjective} {nouns} do you see
  - which {noun} is {comparative}
  - which object is {comparative}
  - which object is the {superlative}
  - which is the {superlative} {noun}
  - the {noun} is {comparative} than the {noun}
  - which is {comparative} the {noun} or the {noun}
  - is there anything {relation} the {noun}
  - is there {a_noun} {relation} the {noun}
  - what is {relation} the {noun}
  - is it {colour}
  - is the {noun} {colour} or {colour}
  - where is the {size} {colour} {noun}
  - move the {noun} to the {location}
  - no the {noun}
  - no the {adjective} one
  - not the {noun} the {noun}
sentences:
  - This is a cup.
  - What is this?
  - The book is to the right of the mug.
  - That is correct.
  - Is this a cup?
  - The book is to the left of the box.
  - That is not what I said.
  - Forget a book.
  - I said a book.
  - Do you see the red object?
  - Pick up the purple object.
  - Is there a brown object?
  - Is there a cup?
  - This is an apple.
  - Is the cup to the right of an apple?
  - That is a cup.
  - It's a cup
  - This is not a cup.
  - Forget the cup.
  - How many cups do you see?
  - What is it?
  - Can you see the yellow book?
  - How many green balls are there?
  - Where is the green box?
  - What color is the box?
  - Is the cup blue?
  - Is the ball next to the cup?
  - Which shoe is bigger?
  - Which is shorter, the vase or the shoe?
  - The book is bigger than the shoe.
  - Which object is the shortest?
  - What is the smallest box?
  - Where is the biggest vase?
  - Please put the green vase on the shoe.
  - What colour is the book?
  - Is the vase behind the box?
  - Is the cup to the right of the ball?
  - The shoe is next to the book.
  - Is the cup under the box?
  - Thank you.
  - What do you know?
  - What could you do?
  - Correct.
  - That's right.
  - No.
  - Wrong.
  - That is wrong.
  - No, that is not what I meant.
  - The one on the left.
  - the one on the right
  - The left one.
  - the right one
  - On the left.
  - The one in the middle.
  - Do you see the red or blue object?
  - What is the tall object?
  - Pick up the short blue object.
