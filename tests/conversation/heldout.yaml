# Held-out tutor utterances: written BEFORE the grammar was changed for them, in phrasings unlike
# corpus.yaml's templates (indirect questions, contractions, "one"-anaphora, politeness wrappers,
# "show me", ellipsis, the typos and disfluencies people make, trailing "please", compound
# answers). Each has the act it must give (docs/parser.md). tests/conversation/test_corpus.py
# reports the accuracy; docs/results/conversation/README.md the figures before and after.
version: 1
utterances:
# indirect questions
- say: Could you tell me where the cup is?
  act: AskWhere(def,[],cup)
- say: Can you tell me what colour the box is?
  act: AskAttribute(colour,def,[],box)
- say: Do you know where the book is?
  act: AskWhere(def,[],book)
- say: Tell me where the shoe is.
  act: AskWhere(def,[],shoe)
- say: Can you tell me how many red objects there are?
  act: Count(indef,[red],object)
- say: Do you know what this is?
  act: AskWhat
- say: Tell me what this is, please.
  act: AskWhat
- say: I'd like to know where the mug is.
  act: AskWhere(def,[],mug)
- say: Could you tell me if there is a green ball?
  act: AskExists(indef,[green],ball)
- say: Can you tell me which object is bigger?
  act: AskWhich(big,all,[],object)
# contractions and missing apostrophes
- say: What's this?
  act: AskWhat
- say: whats that
  act: AskWhat
- say: Where's the cup?
  act: AskWhere(def,[],cup)
- say: wheres the red box
  act: AskWhere(def,[red],box)
- say: What's the colour of the cup?
  act: AskAttribute(colour,def,[],cup)
- say: its a bottle
  act: Teach(bottle)
- say: thats a vase
  act: Teach(vase)
- say: That isn't a cup.
  act: Deny(cup)
- say: It's not a book.
  act: Deny(book)
- say: There's a blue ball.
  act: AssertExists(indef,[blue],ball)
- say: The cup's to the left of the box.
  act: TeachRelation(cup,left_of,box)
- say: Isn't this a mug?
  act: AskIs(mug)
- say: Don't you see the red cup?
  act: AskSee(def,[red],cup)
# "one"-anaphora
- say: Which one is red?
  act: AskWhichIs(all,[],object,[red])
- say: Which object is green?
  act: AskWhichIs(all,[],object,[green])
- say: Which one is on the left?
  act: AskWhichIs(all,[],object,[left])
- say: Pick up the blue one.
  act: Instruct(pickup,def,[blue],object)
- say: Where is the tall one?
  act: AskWhere(def,[tall],object)
- say: Do you see a green one?
  act: AskSee(indef,[green],object)
- say: Is the red one bigger than the green one?
  act: AskCompare(big,def,[red],object,def,[green],object)
- say: How many red ones are there?
  act: Count(indef,[red],object)
- say: This one is a cup.
  act: Teach(cup)
- say: What colour is the big one?
  act: AskAttribute(colour,def,[big],object)
- say: Is the small one on the right?
  act: AskProperty(def,[small],object,[right])
# politeness wrappers and trailing "please"
- say: Could you please pick up the cup?
  act: Instruct(pickup,def,[],cup)
- say: Would you please put the cup on the box?
  act: Instruct(put,def,[],cup,on(def,[],box))
- say: Please, where is the cup?
  act: AskWhere(def,[],cup)
- say: Where is the cup, please?
  act: AskWhere(def,[],cup)
- say: What colour is the box please?
  act: AskAttribute(colour,def,[],box)
- say: How many cups are there, please?
  act: Count(indef,[],cup)
- say: Is this a cup, please?
  act: AskIs(cup)
- say: Can you please tell me what this is?
  act: AskWhat
- say: Do you see a red cup please?
  act: AskSee(indef,[red],cup)
- say: Please forget the cup.
  act: Forget(cup)
# show me, find, point
- say: Show me the red cup.
  act: AskWhere(def,[red],cup)
- say: Show me the biggest object, please.
  act: AskWhere(def,[biggest],object)
- say: Point at the box.
  act: AskWhere(def,[],box)
- say: Point to the green one.
  act: AskWhere(def,[green],object)
- say: Find the blue ball.
  act: AskWhere(def,[blue],ball)
- say: Can you find a red cup?
  act: AskSee(indef,[red],cup)
# ellipsis: the last question about another object
- say: And the box?
  act: AskAgain(def,[],box)
- say: What about the red one?
  act: AskAgain(def,[red],object)
- say: How about the book?
  act: AskAgain(def,[],book)
# typos and disfluencies people make
- say: Is the cup behind of the box?
  act: AskRelation(cup,behind,box)
- say: The book is behind of the car.
  act: TeachRelation(book,behind,car)
- say: Is the ball infront of the box?
  act: AskRelation(ball,in_front_of,box)
- say: Where is teh cup?
  act: AskWhere(def,[],cup)
- say: Where is is the cup?
  act: AskWhere(def,[],cup)
- say: Do you see the the red box?
  act: AskSee(def,[red],box)
- say: Is the cup next too the box?
  act: AskRelation(cup,next_to,box)
- say: What colur is the cup?
  act: AskAttribute(colour,def,[],cup)
- say: Um, what is this?
  act: AskWhat
- say: This is uh a cup.
  act: Teach(cup)
# other natural phrasings of the acts
- say: Which object is nearer?
  act: AskWhich(near,all,[],object)
- say: Which one is the nearest?
  act: AskWhich(near,all,[],object)
- say: Is the cup nearer than the box?
  act: AskCompare(near,def,[],cup,def,[],box)
- say: Which object is closer?
  act: AskWhich(near,all,[],object)
- say: Which is farther, the cup or the box?
  act: AskWhich(far,def,[],cup,def,[],box)
- say: Pick up the nearest cup.
  act: Instruct(pickup,def,[nearest],cup)
- say: Which of them is taller?
  act: AskWhich(tall,all,[],object)
- say: Which of the boxes is bigger?
  act: AskWhich(big,all,[],box)
- say: What is the colour of the ball?
  act: AskAttribute(colour,def,[],ball)
- say: Which colour is the mug?
  act: AskAttribute(colour,def,[],mug)
- say: What colour does the cup have?
  act: AskAttribute(colour,def,[],cup)
- say: How big is the box?
  act: AskAttribute(size,def,[],box)
- say: How tall is the bottle?
  act: AskAttribute(height,def,[],bottle)
- say: Are there any cups?
  act: AskExists(indef,[],cup)
- say: Is there anything red?
  act: AskExists(indef,[red],anything)
- say: How many objects can you see?
  act: Count(indef,[],object)
- say: Count the red objects.
  act: Count(indef,[red],object)
- say: The cup is on the left of the box.
  act: TeachRelation(cup,left_of,box)
- say: Is the box on the right side of the cup?
  act: AskRelation(box,right_of,cup)
- say: Put the cup onto the box.
  act: Instruct(put,def,[],cup,on(def,[],box))
- say: Move the cup next to the box.
  act: Instruct(put,def,[],cup,next_to(def,[],box))
- say: Pick the cup up.
  act: Instruct(pickup,def,[],cup)
- say: Give me the red one.
  act: Instruct(give,def,[red],object)
- say: This is called a cup.
  act: Teach(cup)
- say: Here is a book.
  act: Teach(book)
- say: Look, this is a shoe.
  act: Teach(shoe)
- say: Forget about the box.
  act: Forget(box)
- say: Is the cup near to the box?
  act: AskRelation(cup,near,box)
# feedback, compound answers, social turns
- say: Yeah.
  act: Confirm
- say: Yep, that's right.
  act: Confirm
- say: Nope.
  act: Reject
- say: No, it isn't.
  act: Reject
- say: Yes, it is.
  act: Confirm
- say: Yes, this is a cup.
  act: Correct(cup)
- say: No, that's wrong.
  act: Reject
- say: No, the left one.
  act: Select(def,[left],object)
- say: Yes, the one on the right.
  act: Select(def,[right],object)
- say: The left one, please.
  act: Select(def,[left],object)
- say: I mean the one on the left.
  act: Select(def,[left],object)
- say: No, I meant a book.
  act: Correct(book)
- say: Thanks a lot!
  act: Social(thanks)
- say: Hi there!
  act: Social(greeting)
- say: Nice work.
  act: Social(praise)
- say: What are you able to do?
  act: AskAbilities
- say: Help!
  act: AskAbilities
