# A sixth held-out set (session 6), written by the lead after unseen4's changes were merged and
# before any grammar change made for it: 69 utterances of every kind (13 more written then were
# already in the other sets and were taken out), measured once on first contact: 65 of 69
# (94.2 %). The misses: "Now this one, this is a spoon." (a dislocated subject),
# "I'm showing you a glass." (a presentational statement), "The lamp is right next to the book."
# ("right" as a degree), "Would you say this is a glass?" (a statement asked about).
version: 1
utterances:
- say: This thing is a banana.
  act: Teach(banana)
- say: Look, this is a cap.
  act: Teach(cap)
- say: Here is a mug.
  act: Teach(mug)
- say: The cup is to the right of the bottle.
  act: TeachRelation(cup,right_of,bottle)
- say: The banana lies in front of the box.
  act: TeachRelation(banana,in_front_of,box)
- say: The book is close to the mug.
  act: TeachRelation(book,close_to,mug)
- say: The box is green.
  act: AssertProperty(def,[],box,[green])
- say: Is that a banana?
  act: AskIs(banana)
- say: What colour is that?
  act: AskAttribute(colour,dem,[],object)
- say: Is that one yellow?
  act: AskProperty(dem,[],object,[yellow])
- say: Is the mug blue?
  act: AskProperty(def,[],mug,[blue])
- say: Where is the yellow banana?
  act: AskWhere(def,[yellow],banana)
- say: Where is the cap?
  act: AskWhere(def,[],cap)
- say: Is the cap behind the mug?
  act: AskRelation(cap,behind,mug)
- say: Is the cup to the right of the book?
  act: AskRelation(cup,right_of,book)
- say: Is the banana in front of the box?
  act: AskRelation(banana,in_front_of,box)
- say: Is the book bigger than the cap?
  act: AskCompare(big,def,[],book,def,[],cap)
- say: Is the mug taller than the cup?
  act: AskCompare(tall,def,[],mug,def,[],cup)
- say: Which is smaller, the box or the cup?
  act: AskWhich(small,def,[],box,def,[],cup)
- say: How many red cups do you see?
  act: Count(indef,[red],cup)
- say: Is there a banana?
  act: AskExists(indef,[],banana)
- say: Do you see the blue mug?
  act: AskSee(def,[blue],mug)
- say: Which of the objects is red?
  act: AskWhichIs(all,[],object,[red])
- say: What colour is the box on the left?
  act: AskAttribute(colour,def,[left],box)
- say: Pick up the blue mug.
  act: Instruct(pickup,def,[blue],mug)
- say: Please take the cap.
  act: Instruct(take,def,[],cap)
- say: Put the cup next to the box.
  act: Instruct(put,def,[],cup,next_to(def,[],box))
- say: Put the banana in front of the mug.
  act: Instruct(put,def,[],banana,in_front_of(def,[],mug))
- say: Give me the red cup.
  act: Instruct(give,def,[red],cup)
- say: No, this is a cap.
  act: Correct(cap)
- say: That is not a banana.
  act: Deny(banana)
- say: Forget the cap.
  act: Forget(cap)
- say: Yes, that's right.
  act: Confirm
- say: Good morning!
  act: Social(greeting)
- say: Thanks a lot.
  act: Social(thanks)
- say: Great job!
  act: Social(praise)
- say: Which one is closest to you?
  act: AskWhich(near,all,[],object)
- say: Is the red cup near the box?
  act: AskRelation(cup,near,box)
- say: Now this one, this is a spoon.
  act: Teach(spoon)
- say: I'm showing you a glass.
  act: Teach(glass)
- say: This object here is called a lamp.
  act: Teach(lamp)
- say: The spoon is on the left of the glass.
  act: TeachRelation(spoon,left_of,glass)
- say: The lamp is right next to the book.
  act: TeachRelation(lamp,next_to,book)
- say: Can you tell me what this is?
  act: AskWhat
- say: And what is this one?
  act: AskWhat
- say: Would you say this is a glass?
  act: AskIs(glass)
- say: Which colour is this?
  act: AskAttribute(colour,dem,[],object)
- say: Is the glass green or yellow?
  act: AskProperty(def,[],glass,[or(green,yellow)])
- say: Could you tell me where the spoon is?
  act: AskWhere(def,[],spoon)
- say: Where did I put the lamp?
  act: AskWhere(def,[],lamp)
- say: Is the spoon to the left of the lamp?
  act: AskRelation(spoon,left_of,lamp)
- say: Is the lamp behind the glass?
  act: AskRelation(lamp,behind,glass)
- say: Is the glass shorter than the lamp?
  act: AskCompare(short,def,[],glass,def,[],lamp)
- say: Which one is bigger, the spoon or the book?
  act: AskWhich(big,def,[],spoon,def,[],book)
- say: How many things do you see?
  act: Count(indef,[],thing)
- say: How many green objects can you see?
  act: Count(indef,[green],object)
- say: Are there any red spoons?
  act: AskExists(indef,[red],spoon)
- say: Can you see a lamp?
  act: AskSee(indef,[],lamp)
- say: Which object is blue?
  act: AskWhichIs(all,[],object,[blue])
- say: What colour is the small glass?
  act: AskAttribute(colour,def,[small],glass)
- say: Please pick up the spoon.
  act: Instruct(pickup,def,[],spoon)
- say: Put the glass behind the lamp.
  act: Instruct(put,def,[],glass,behind(def,[],lamp))
- say: Can you give me the green glass?
  act: Instruct(give,def,[green],glass)
- say: No, that is a glass.
  act: Correct(glass)
- say: This is not a lamp.
  act: Deny(lamp)
- say: Correct!
  act: Confirm
- say: Hey!
  act: Social(greeting)
- say: Is the tall lamp next to the spoon?
  act: AskRelation(lamp,next_to,spoon)
- say: What is to the left of the glass?
  act: AskWhat(indef,[left_of(def,[],glass)],object)
