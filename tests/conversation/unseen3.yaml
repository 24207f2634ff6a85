# A fourth held-out set (session 5), written after the grammar changes for unseen2.yaml, to see
# whether those changes (by kind) generalise; measured once before any further change
# (docs/results/conversation/README.md).
version: 1
utterances:
- say: How many of the boxes are green?
  act: Count(indef,[green],box)
- say: Do you see one blue cup?
  act: AskSee(indef,[blue],cup)
- say: Is there one green box on the table?
  act: AskExists(indef,[green,on(def,[],table)],box)
- say: Put one red box on the book.
  act: Instruct(put,indef,[red],box,on(def,[],book))
- say: Is the ball to the right or to the left of the cup?
  act: AskRelation(ball,or(right_of,left_of),cup)
- say: Is the box behind or in front of the shoe?
  act: AskRelation(box,or(behind,in_front_of),shoe)
- say: Is the mug blue or green?
  act: AskProperty(def,[],mug,[or(blue,green)])
- say: Is that one tall?
  act: AskProperty(dem,[],object,[tall])
- say: Is this object a book?
  act: AskIs(book)
- say: Where did you put the cup?
  act: AskWhere(def,[],cup)
- say: Which size does the box have?
  act: AskAttribute(size,def,[],box)
- say: What sort of things do you know?
  act: AskAbilities
- say: How could you help me?
  act: AskAbilities
- say: Actually, it is a ball.
  act: Correct(ball)
- say: Actually, where is the cup?
  act: AskWhere(def,[],cup)
- say: Yes, right.
  act: Confirm
- say: No, incorrect.
  act: Reject
- say: Nice job!
  act: Social(praise)
- say: Good work, thanks.
  act: Social(praise)
- say: Show the red box to me.
  act: AskWhere(def,[red],box)
- say: Forget the name cup.
  act: Forget(cup)
- say: Count the green balls for me, please.
  act: Count(indef,[green],ball)
