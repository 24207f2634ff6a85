# What a tutor says to kille: the games' utterances (docs/agent.md) and the parser's acts
# (docs/parser.md) as templates. Slots are filled from the lexicon: {noun} a singular noun,
# {nouns} a plural, {a_noun} a noun with its article, {colour}, {height}, {size},
# {orientation}, {adjective} (any of those), {location}, {relation} (a preposition).
# The recogniser's language model is estimated from them (kille/speech/language_model.py).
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
