# The tutor's English: every word the grammar knows, by lexical category.
# Multi-word forms ("to the left of", "teddy bear") are written with single spaces.
# Nouns the tutor teaches are added under `nouns` when a lexicon is saved.
version: 1

determiners:
  a: {quantifier: existential, number: singular}
  an: {quantifier: existential, number: singular}
  some: {quantifier: existential}
  any: {quantifier: existential}
  the: {quantifier: referential}
  all: {quantifier: universal, number: plural}
  every: {quantifier: universal, number: singular}
  each: {quantifier: universal, number: singular}
  two: {quantifier: existential, number: plural}
  three: {quantifier: existential, number: plural}
  four: {quantifier: existential, number: plural}
  five: {quantifier: existential, number: plural}
  several: {quantifier: existential, number: plural}

demonstratives:
  this: {number: singular}
  that: {number: singular}
  it: {number: singular}
  these: {number: plural}
  those: {number: plural}
  they: {number: plural}
  them: {number: plural}
  here: {number: singular}

possessives: [your, my]

adjectives:
  colour: [red, green, blue, yellow, orange, purple, pink, brown, black, white, grey, gray]
  height: [tall, short]
  size: [big, small, large, little]
  orientation: [horizontal, vertical]

locations:
  left: left
  right: right
  centre: centre
  center: centre
  middle: middle
  top: top
  bottom: bottom

prepositions:
  to the left of: left_of
  left of: left_of
  to the right of: right_of
  right of: right_of
  in front of: in_front_of
  behind: behind
  behind of: behind
  in back of: behind
  at the back of: behind
  on the left of: left_of
  on the left side of: left_of
  to the left side of: left_of
  on the right of: right_of
  on the right side of: right_of
  to the right side of: right_of
  near to: near
  onto: 'on'
  on to: 'on'
  next to: next_to
  beside: next_to
  close to: close_to
  near: near
  on top of: 'on'
  'on': 'on'
  under: under
  below: below
  above: above
  in: in
  at: at
  # "right next to", "right behind": "right" as a degree, not the location
  right next to: next_to
  right beside: next_to
  right behind: behind
  right in front of: in_front_of
  right on top of: 'on'
  right above: above
  right below: below
  right under: under

nouns:
  object: {}
  thing: {}
  item: {}
  anything: {}
  something: {}
  box: {plural: boxes}
  cup: {}
  mug: {}
  book: {}
  shoe: {}
  table: {}
  shelf: {plural: shelves}
  floor: {}
  vase: {}
  can: {}
  ball: {}
  bottle: {}
  teddy bear: {}
  paint can: {}
  shoe-box: {plural: shoe-boxes}

# Words that only the grammar uses, by grammar terminal.
function_words:
  # Dropped before the grammar: hesitations, politeness and discourse markers.
  FILLER: [um, uh, erm, er, hmm, please, kindly, look, well, so, now, just, actually, exactly,
           else, or not, robot, kille, for me, to me, actually,
           # "this here", "anywhere": nothing to add to what is looked for
           here, anywhere, somewhere, over there,
           # "And this one is a box.": "and" before a statement (before a noun phrase it asks again)
           and,
           # "is sitting on", "is placed in front of", "where is the cup located"
           standing, sitting, lying, placed, located, positioned, situated,
           # degrees: "much taller", "very big", "not quite"
           much, slightly, somewhat, very, really, quite, bit, little bit, lot,
           # "directly behind", "immediately to the left of"
           directly, immediately]
  # "actually" before a statement marks a correction; elsewhere it is a filler.
  ACTUALLY: [actually]
  KIND: [kind of, kinds of, sort of, sorts of, type of, types of]
  COP: [is, are, stands, sits, lies]
  WHAT: [what]
  WHERE: [where]
  DO: [do, does, did, can, could, would, will]
  YOU: [you]
  SEE: [see, find, spot]
  THERE: [there]
  PICK: {pick up: pickup, pick: pickup, grab: pickup, lift: pickup, take: take, get: take,
         give me: give, hand me: give, bring me: give, pass me: give,
         give: give, hand: give, bring: give, pass: give}
  PUT: {put: put, place: put, move: put, set: put}
  FORGET: {forget: forget, forget about: forget, unlearn: forget, forget the word: forget,
           forget the name: forget}
  I: [i]
  SAID: [said, meant, mean, say]
  NOT: [not]
  'YES': ['yes', ok, okay, yeah, yep, yup, sure, indeed, exactly]
  'NO': ['no', nope, nah]
  POSITIVE: [correct, right]
  NEGATIVE: [wrong, incorrect]
  OR: [or]
  DIMENSION: {colour: colour, color: colour, size: size, height: height, shape: orientation}
  WHICH: [which]
  HOW_MANY: [how many]
  HOW: [how]
  # A comparison's lemma is the word of the perceptual dimension compared, in the direction meant.
  COMPARATIVE: {bigger: big, larger: big, smaller: small, taller: tall, shorter: short,
                nearer: near, closer: near, farther: far, further: far, nearer to you: near,
                closer to you: near, nearer to me: near, closer to me: near, farther away: far,
                further away: far, farther from you: far, further from you: far}
  SUPERLATIVE: {biggest: big, largest: big, smallest: small, tallest: tall, shortest: short,
                nearest: near, closest: near, farthest: far, furthest: far, nearest to you: near,
                closest to you: near, farthest away: far, furthest away: far}
  THAN: [than]
  SOCIAL: {thank you: thanks, thanks: thanks, thank you very much: thanks, thanks a lot: thanks, thank you so much: thanks,
           thanks so much: thanks,
           many thanks: thanks, cheers: thanks, hello: greeting, hello there: greeting,
           how are you: greeting, how are you doing: greeting, nice to meet you: greeting,
           hi: greeting, hi there: greeting, hey: greeting, hey there: greeting,
           good morning: greeting, good afternoon: greeting, good evening: greeting,
           goodbye: farewell, bye: farewell, bye bye: farewell, see you: farewell,
           see you later: farewell, bye for now: farewell, good night: farewell, sorry: apology,
           sorry about that: apology, sorry about it: apology, i am sorry: apology, my bad: apology,
           oops: apology, great: praise,
           well done: praise, good job: praise, good: praise, nice: praise,
           nice work: praise, good work: praise, great job: praise, great work: praise,
           nice job: praise, excellent work: praise, brilliant: praise, fantastic: praise,
           amazing: praise, wonderful: praise, excellent: praise, perfect: praise, awesome: praise}
  ABILITY: [know, learn, understand]
  ABLE: [able to, good at]
  HELP: [help, help me, i need help, i need some help, i need your help]
  ONE: [one, ones]
  # "one red ball": the numeral, read when "one" as the head does not fit
  NUMERAL: [one]
  # "Could you tell me where the cup is?": a wrapper around an indirect question.
  TELL: [tell me, can you tell me, could you tell me, would you tell me, do you know,
         i would like to know, i want to know, i wonder]
  IF: [if, whether]
  # "Do you think this is a cup?": a statement asked about
  THINK: [do you think, would you say, do you believe, is it true that, would you agree that,
          do you agree that, am i right that, am i right in thinking that]
  # "Show me the red cup.": where it is (the robot cannot point)
  SHOW: [show me, show, find, point at, point to, point out, look for, look at, locate]
  # "And the box?" "What about the red one?"
  AGAIN: [and, what about, how about, and what about, and how about]
  OF: [of]
  HAVE: [have]
  COUNT: [count]
  CALLED: [called, named]
  # "We call this a cup." "What do you call this?"
  CALL: [call, we call, i call, people call]
  # "the object I am holding", "What am I holding?": the object in focus
  HOLDING: [i am holding, i hold, i am showing you, i am showing, in my hand, i have in my hand,
            am i holding, am i showing you, do i have in my hand, do i hold]
  UP: [up]
