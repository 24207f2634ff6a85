# A third held-out set (session 5), written before any grammar change of that session and
# measured once as it was first written (docs/results/conversation/README.md). Phrasings a tutor
# would use across every question kind of issue 14, not modelled on corpus.yaml, heldout.yaml or
# unseen.yaml: counting, comparisons, properties, where, which, yes/no, alternatives, instructions,
# teaching, forgetting, social turns, help and corrections.
version: 1
utterances:
# counting
- say: How many cups can you see?
  act: Count(indef,[],cup)
- say: Count the boxes for me.
  act: Count(indef,[],box)
- say: How many of the objects are red?
  act: Count(indef,[red],object)
- say: How many things are on the left?
  act: Count(indef,[left],thing)
- say: How many blue ones are there?
  act: Count(indef,[blue],object)
- say: Tell me how many mugs there are.
  act: Count(indef,[],mug)
- say: Are there any green balls?
  act: AskExists(indef,[green],ball)
- say: Is there one red ball?
  act: AskExists(indef,[red],ball)
# comparisons
- say: Is the cup smaller than the box?
  act: AskCompare(small,def,[],cup,def,[],box)
- say: Which one is taller, the bottle or the vase?
  act: AskWhich(tall,def,[],bottle,def,[],vase)
- say: 'Which is bigger: the red box or the green box?'
  act: AskWhich(big,def,[red],box,def,[green],box)
- say: Is the book shorter than the bottle?
  act: AskCompare(short,def,[],book,def,[],bottle)
- say: Is the cup further away than the box?
  act: AskCompare(far,def,[],cup,def,[],box)
- say: Which object is the smallest one?
  act: AskWhich(small,all,[],object)
- say: Which cup is nearest to you?
  act: AskWhich(near,all,[],cup)
- say: Is the red box larger than the green one?
  act: AskCompare(big,def,[red],box,def,[green],object)
- say: The box is bigger than the ball.
  act: AssertCompare(big,def,[],box,def,[],ball)
# properties
- say: What color is the shoe on the left?
  act: AskAttribute(colour,def,[left],shoe)
- say: Which colour does the cup have?
  act: AskAttribute(colour,def,[],cup)
- say: Is the box green or red?
  act: AskProperty(def,[],box,[or(green,red)])
- say: Is it red or blue?
  act: AskProperty(dem,[],object,[or(red,blue)])
- say: Is the mug white?
  act: AskProperty(def,[],mug,[white])
- say: How tall is the vase?
  act: AskAttribute(height,def,[],vase)
- say: How big is the red ball?
  act: AskAttribute(size,def,[red],ball)
- say: Is this one yellow?
  act: AskProperty(dem,[],object,[yellow])
# where
- say: Where's the shoe?
  act: AskWhere(def,[],shoe)
- say: Where did you see the bottle?
  act: AskWhere(def,[],bottle)
- say: Do you know where the ball is?
  act: AskWhere(def,[],ball)
- say: Where is the biggest box?
  act: AskWhere(def,[biggest],box)
- say: Where is the thing next to the cup?
  act: AskWhere(def,[next_to(def,[],cup)],thing)
- say: Is the cup to the left or to the right of the book?
  act: AskRelation(cup,or(left_of,right_of),book)
- say: Is the box in front of or behind the cup?
  act: AskRelation(box,or(in_front_of,behind),cup)
- say: Is the ball on the box?
  act: AskRelation(ball,on,box)
- say: Is the cup near the book?
  act: AskRelation(cup,near,book)
- say: Is the vase behind the shoe?
  act: AskRelation(vase,behind,shoe)
# which
- say: Which one is blue?
  act: AskWhichIs(all,[],object,[blue])
- say: Which object is on the left?
  act: AskWhichIs(all,[],object,[left])
- say: Which of the boxes is red?
  act: AskWhichIs(all,[],box,[red])
- say: What is next to the book?
  act: AskWhat(indef,[next_to(def,[],book)],object)
- say: What's the object on the right?
  act: AskWhat(def,[right],object)
# yes/no
- say: Do you see one red ball?
  act: AskSee(indef,[red],ball)
- say: Can you see the tall bottle?
  act: AskSee(def,[tall],bottle)
- say: Is there a book behind the box?
  act: AskExists(indef,[behind(def,[],box)],book)
- say: Is this thing a mug?
  act: AskIs(mug)
- say: Can you spot a yellow cup?
  act: AskSee(indef,[yellow],cup)
# instructions
# Written as Instruct(pickup,...); "take" is its own verb in the lexicon (taking an object away
# from the table, not holding it up): expectation corrected, counted as a miss in the first run.
- say: Take the blue cup.
  act: Instruct(take,def,[blue],cup)
- say: Lift the red box, please.
  act: Instruct(pickup,def,[red],box)
- say: Move the ball next to the book.
  act: Instruct(put,def,[],ball,next_to(def,[],book))
- say: Put the cup on top of the box.
  act: Instruct(put,def,[],cup,on(def,[],box))
- say: Can you hand me the green bottle?
  act: Instruct(give,def,[green],bottle)
- say: Put the mug to the right of the shoe.
  act: Instruct(put,def,[],mug,right_of(def,[],shoe))
- say: Pick up one red ball.
  act: Instruct(pickup,indef,[red],ball)
# teaching
- say: This object is called a vase.
  act: Teach(vase)
- say: Here is a ball.
  act: Teach(ball)
- say: That one is a cup.
  act: Teach(cup)
- say: The green thing is a bottle.
  act: Teach(bottle,def,[green],thing)
- say: The cup is to the right of the box.
  act: TeachRelation(cup,right_of,box)
# forgetting
- say: Please forget the word mug.
  act: Forget(mug)
- say: Forget about the book.
  act: Forget(book)
# social
- say: Thanks, robot.
  act: Social(thanks)
- say: Cheers!
  act: Social(thanks)
- say: Hello there, how are you?
  act: Social(greeting)
- say: See you later.
  act: Social(farewell)
- say: Great job.
  act: Social(praise)
- say: Excellent!
  act: Social(praise)
# help
- say: How can you help me?
  act: AskAbilities
- say: What kind of things can you learn?
  act: AskAbilities
- say: I need help.
  act: AskAbilities
# corrections and answers
- say: No, it's a bottle.
  act: Correct(bottle)
- say: Actually, that is a mug.
  act: Correct(mug)
- say: No, I meant the one on the right.
  act: Select(def,[right],object)
- say: No, the blue one.
  act: Select(def,[blue],object)
- say: That's not a ball.
  act: Deny(ball)
- say: Yes, correct.
  act: Confirm
- say: Nope, wrong.
  act: Reject
