# A fifth held-out set (session 6), written before any grammar change of the session, with
# phrasings not in the other sets: statements, questions, instructions, corrections and social
# turns from both papers' kinds, many about the object in focus ("this", "it", "the object I am
# holding"). Measured once before any change (docs/results/conversation/README.md).
version: 1
utterances:
# teaching and statements
- say: This here is a bottle.
  act: Teach(bottle)
- say: That object is a shoe.
  act: Teach(shoe)
- say: It is called a mug.
  act: Teach(mug)
- say: We call this a cup.
  act: Teach(cup)
- say: And this one here is a box.
  act: Teach(box)
- say: The thing I am holding is a vase.
  act: Teach(vase)
- say: The ball is next to the shoe.
  act: TeachRelation(ball,next_to,shoe)
- say: The vase stands behind the book.
  act: TeachRelation(vase,behind,book)
- say: The mug is sitting on the box.
  act: TeachRelation(mug,on,box)
- say: The cup is placed in front of the bottle.
  act: TeachRelation(cup,in_front_of,bottle)
- say: The shoe is left of the ball.
  act: TeachRelation(shoe,left_of,ball)
- say: The box is behind of the vase.
  act: TeachRelation(box,behind,vase)
- say: The box is a bit smaller than the book.
  act: AssertCompare(small,def,[],box,def,[],book)
- say: The bottle is much taller than the mug.
  act: AssertCompare(tall,def,[],bottle,def,[],mug)
- say: The cup is red.
  act: AssertProperty(def,[],cup,[red])
- say: This one is blue.
  act: AssertProperty(dem,[],object,[blue])
# questions about the object in focus
- say: What colour is this?
  act: AskAttribute(colour,dem,[],object)
- say: What's the colour of this one?
  act: AskAttribute(colour,dem,[],object)
- say: What colour is the object I am holding?
  act: AskAttribute(colour,dem,[],object)
- say: Is this white?
  act: AskProperty(dem,[],object,[white])
- say: Is this one blue or green?
  act: AskProperty(dem,[],object,[or(blue,green)])
- say: Is it big?
  act: AskProperty(dem,[],object,[big])
- say: How big is this?
  act: AskAttribute(size,dem,[],object)
- say: Where is it?
  act: AskWhere(dem,[],object)
- say: Is it to the left of the box?
  act: AskRelation(this,left_of,box)
- say: Is this behind the cup?
  act: AskRelation(this,behind,cup)
- say: Is this bigger than the book?
  act: AskCompare(big,dem,[],object,def,[],book)
- say: Is it a bottle?
  act: AskIs(bottle)
- say: What's this here?
  act: AskWhat
- say: What do you call this?
  act: AskWhat
- say: What am I holding?
  act: AskWhat
# questions about the table
- say: How many yellow balls are there?
  act: Count(indef,[yellow],ball)
- say: How many mugs can you spot?
  act: Count(indef,[],mug)
- say: Can you count the shoes?
  act: Count(indef,[],shoe)
- say: Could you tell me how many books there are?
  act: Count(indef,[],book)
- say: Which one is the smallest?
  act: AskWhich(small,all,[],object)
- say: Which book is the biggest?
  act: AskWhich(big,all,[],book)
- say: Which is taller, the mug or the vase?
  act: AskWhich(tall,def,[],mug,def,[],vase)
- say: Which of them is nearest to you?
  act: AskWhich(near,all,[],object)
- say: What is the biggest object?
  act: AskWhat(def,[biggest],object)
- say: What is the thing next to the cup?
  act: AskWhat(def,[next_to(def,[],cup)],thing)
- say: What is behind the box?
  act: AskWhat(indef,[behind(def,[],box)],object)
- say: Where can I find the bottle?
  act: AskWhere(def,[],bottle)
- say: Where's the small box?
  act: AskWhere(def,[small],box)
- say: Tell me where the mug is.
  act: AskWhere(def,[],mug)
- say: What colour is the bottle on the right?
  act: AskAttribute(colour,def,[right],bottle)
- say: What color does the ball have?
  act: AskAttribute(colour,def,[],ball)
- say: How tall is this one?
  act: AskAttribute(height,dem,[],object)
- say: Is the cup next to the vase?
  act: AskRelation(cup,next_to,vase)
- say: Is the book on top of the box?
  act: AskRelation(book,on,box)
- say: Is the ball near the shoe?
  act: AskRelation(ball,near,shoe)
- say: Is the box behind of the cup?
  act: AskRelation(box,behind,cup)
- say: Is the mug smaller than the bottle?
  act: AskCompare(small,def,[],mug,def,[],bottle)
- say: Is there a white mug?
  act: AskExists(indef,[white],mug)
- say: Are there any blue boxes on the table?
  act: AskExists(indef,[blue,on(def,[],table)],box)
- say: Do you see a green shoe anywhere?
  act: AskSee(indef,[green],shoe)
- say: Can you spot the white ball?
  act: AskSee(def,[white],ball)
- say: Which of the cups is blue?
  act: AskWhichIs(all,[],cup,[blue])
- say: Which thing is green?
  act: AskWhichIs(all,[],thing,[green])
- say: What about the vase?
  act: AskAgain(def,[],vase)
# instructions
- say: Pick it up.
  act: Instruct(pickup,dem,[],object)
- say: Pick this one up, please.
  act: Instruct(pickup,dem,[],object)
- say: Lift the red ball.
  act: Instruct(pickup,def,[red],ball)
- say: Take the green cup.
  act: Instruct(take,def,[green],cup)
- say: Place the cup on the book.
  act: Instruct(put,def,[],cup,on(def,[],book))
- say: Put the ball behind the box.
  act: Instruct(put,def,[],ball,behind(def,[],box))
- say: Move the mug next to the vase.
  act: Instruct(put,def,[],mug,next_to(def,[],vase))
- say: Put it on the box.
  act: Instruct(put,dem,[],object,on(def,[],box))
- say: Hand me the blue bottle.
  act: Instruct(give,def,[blue],bottle)
- say: Could you bring me the yellow shoe?
  act: Instruct(give,def,[yellow],shoe)
# corrections and feedback
- say: No, it is a vase.
  act: Correct(vase)
- say: No no, this is a bottle.
  act: Correct(bottle)
- say: Wrong, that one is a cup.
  act: Correct(cup)
- say: That's not the one I meant.
  act: Reject
- say: No, I meant the red one.
  act: Select(def,[red],object)
- say: No, the one in the middle.
  act: Select(def,[middle],object)
- say: The right one, please.
  act: Select(def,[right],object)
- say: This isn't a book.
  act: Deny(book)
- say: It is not a mug.
  act: Deny(mug)
- say: Please forget what a vase is.
  act: Forget(vase)
- say: Yes, exactly right.
  act: Confirm
- say: Yes, that is the one.
  act: Confirm
- say: No, not quite.
  act: Reject
- say: No, that is incorrect.
  act: Reject
# social turns
- say: Hi there, robot!
  act: Social(greeting)
- say: Hello, how are you?
  act: Social(greeting)
- say: Cheers, robot.
  act: Social(thanks)
- say: Well done!
  act: Social(praise)
- say: Goodbye, robot.
  act: Social(farewell)
- say: Sorry about that.
  act: Social(apology)
- say: What are you good at?
  act: AskAbilities
- say: What things do you understand?
  act: AskAbilities
