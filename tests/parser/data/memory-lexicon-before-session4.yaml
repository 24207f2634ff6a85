# A memory's lexicon written by kille before session 4 changed the packaged lexicon (its 'please'
# is of the retired category PLEASE); four taught nouns: apple, banana, cap, car.
version: 1
determiners:
  a:
    quantifier: existential
    number: singular
  an:
    quantifier: existential
    number: singular
  some:
    quantifier: existential
  any:
    quantifier: existential
  the:
    quantifier: referential
  all:
    quantifier: universal
    number: plural
  every:
    quantifier: universal
    number: singular
  each:
    quantifier: universal
    number: singular
demonstratives:
  this:
    number: singular
  that:
    number: singular
  it:
    number: singular
  these:
    number: plural
  those:
    number: plural
  they:
    number: plural
  them:
    number: plural
possessives:
- your
- my
adjectives:
  colour:
  - red
  - green
  - blue
  - yellow
  - orange
  - purple
  - pink
  - brown
  - black
  - white
  - grey
  - gray
  height:
  - tall
  - short
  size:
  - big
  - small
  - large
  - little
  orientation:
  - horizontal
  - vertical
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
nouns:
  object: {}
  thing: {}
  item: {}
  anything: {}
  something: {}
  box: {}
  cup: {}
  mug: {}
  book: {}
  shoe: {}
  table: {}
  shelf:
    plural: shelves
  floor: {}
  vase: {}
  can: {}
  ball: {}
  bottle: {}
  teddy bear: {}
  paint can: {}
  shoe-box: {}
  apple: {}
  banana: {}
  cap: {}
  car: {}
function_words:
  COP:
  - is
  - are
  WHAT:
  - what
  WHERE:
  - where
  DO:
  - do
  - can
  - could
  YOU:
  - you
  SEE:
  - see
  THERE:
  - there
  PICK:
    pick up: pickup
    grab: pickup
    lift: pickup
    take: take
    get: take
    give me: give
    hand me: give
    bring me: give
  PUT:
    put: put
    place: put
  FORGET:
  - forget
  I:
  - i
  SAID:
  - said
  - meant
  - mean
  NOT:
  - not
  'YES':
  - 'yes'
  - ok
  - okay
  'NO':
  - 'no'
  POSITIVE:
  - correct
  - right
  NEGATIVE:
  - wrong
  - incorrect
  PLEASE:
  - please
  OR:
  - or
  DIMENSION:
    colour: colour
    color: colour
    size: size
    height: height
    shape: orientation
  WHICH:
  - which
  HOW_MANY:
  - how many
  COMPARATIVE:
    bigger: big
    larger: big
    smaller: small
    taller: tall
    shorter: short
  SUPERLATIVE:
    biggest: big
    largest: big
    smallest: small
    tallest: tall
    shortest: short
  THAN:
  - than
  SOCIAL:
    thank you: thanks
    thanks: thanks
    thank you very much: thanks
    hello: greeting
    hi: greeting
    hey: greeting
    good morning: greeting
    good afternoon: greeting
    good evening: greeting
    goodbye: farewell
    bye: farewell
    see you: farewell
    good night: farewell
    sorry: apology
    great: praise
    well done: praise
    good job: praise
    good: praise
  ABILITY:
  - know
  - learn
  - understand
  ONE:
  - one
