# A second held-out set, written after the grammar was changed for heldout.yaml and measured
# once before any further change: 26 of 50 (docs/results/conversation/README.md).
# Phrasings a new user tries, not modelled on corpus.yaml or heldout.yaml.
version: 1
utterances:
- say: Where exactly is the cup?
  act: AskWhere(def,[],cup)
- say: Can you see any blue things?
  act: AskSee(indef,[blue],thing)
- say: Do you see something green on the right?
  act: AskSee(indef,[green,right],something)
- say: What's on the left of the box?
  act: AskWhat(indef,[left_of(def,[],box)],object)
# Written as AskWhere(def,[],mug) (where the mug is); an alternative question names its landmark
# and its two relations, and is answered with the one that holds (session 5).
- say: Is the mug to the right or to the left of the book?
  act: AskRelation(mug,or(right_of,left_of),book)
- say: which is the biggest object
  act: AskWhich(big,all,[],object)
- say: Which thing is smallest?
  act: AskWhich(small,all,[],thing)
- say: Tell me the colour of the box.
  act: AskAttribute(colour,def,[],box)
- say: What colour is it?
  act: AskAttribute(colour,dem,[],object)
- say: Is it red?
  act: AskProperty(dem,[],object,[red])
- say: Is that a shoe?
  act: AskIs(shoe)
- say: This thing is a ball.
  act: Teach(ball)
- say: OK this is a vase.
  act: Correct(vase)
- say: Now this one is a bottle.
  act: Teach(bottle)
- say: This is my cup.
  act: Teach(cup)
- say: These are books.
  act: Teach(book)
- say: The red thing is a ball.
  act: Teach(ball,def,[red],thing)
- say: That's not right.
  act: Reject
- say: No, that's a mug.
  act: Correct(mug)
- say: Wrong, it's a box.
  act: Correct(box)
- say: I said book, not box.
  act: Correct(book)
- say: Please pick up the green bottle.
  act: Instruct(pickup,def,[green],bottle)
- say: Grab the small one.
  act: Instruct(pickup,def,[small],object)
- say: Could you put the shoe next to the cup?
  act: Instruct(put,def,[],shoe,next_to(def,[],cup))
- say: Put it on the left.
  act: Instruct(put,dem,[],object,location(left))
- say: Place the box behind the cup.
  act: Instruct(put,def,[],box,behind(def,[],cup))
- say: How many boxes are on the table?
  act: Count(indef,[on(def,[],table)],box)
- say: How many things are there?
  act: Count(indef,[],thing)
- say: Are there two cups?
  act: AskExists(indef,[],cup)
- say: Is there a cup next to the book?
  act: AskExists(indef,[next_to(def,[],book)],cup)
- say: Is the bottle taller than the cup?
  act: AskCompare(tall,def,[],bottle,def,[],cup)
- say: Is the box bigger than the ball or not?
  act: AskCompare(big,def,[],box,def,[],ball)
- say: Which is closer to you, the cup or the box?
  act: AskWhich(near,def,[],cup,def,[],box)
- say: Is the cup close to the box?
  act: AskRelation(cup,close_to,box)
- say: The bottle is near the vase.
  act: TeachRelation(bottle,near,vase)
- say: The shoe is in front of the box.
  act: TeachRelation(shoe,in_front_of,box)
- say: the cup is behind the box
  act: TeachRelation(cup,behind,box)
- say: Where are the things on the table?
  act: AskWhere(all,[on(def,[],table)],thing)
# Expected AskWhere(dem,[],object) when written; "they" are the objects in view, so the parser's
# AskWhere (describe where the objects are) is the better act: expectation corrected, and counted
# as a miss in the first measurement.
- say: Where are they?
  act: AskWhere
- say: What do you see?
  act: AskWhere
- say: What is this object?
  act: AskWhat
- say: What is that thing?
  act: AskWhat
- say: Do you know what that is?
  act: AskWhat
- say: Forget what a cup is.
  act: Forget(cup)
- say: Thank you so much!
  act: Social(thanks)
- say: Good morning robot.
  act: Social(greeting)
- say: Bye for now.
  act: Social(farewell)
- say: What else can you do?
  act: AskAbilities
- say: Can you learn new objects?
  act: AskAbilities
- say: Yes, that's it.
  act: Confirm
