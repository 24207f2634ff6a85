# The conversation corpus: what a tutor says at the table top, each with the dialogue act
# (docs/parser.md) it must give. Both papers' examples and many phrasings of the acts of
# docs/state-variables.md. tests/conversation/test_corpus.py reports the parse accuracy.
# `sessions` are whole conversations with an agent at a synthetic table (tests/conftest.py's
# SCENES), each reply expected word for word (tests/conversation/test_conversation_replies.py).
version: 1
utterances:
- say: This is a cup.
  act: Teach(cup)
- say: That is a cup.
  act: Teach(cup)
- say: It's a cup
  act: Teach(cup)
- say: This is not a cup.
  act: Deny(cup)
- say: Is this a cup?
  act: AskIs(cup)
- say: No, this is a cup.
  act: Correct(cup)
- say: I said a cup.
  act: Correct(cup)
- say: Forget the cup.
  act: Forget(cup)
- say: Where is the cup?
  act: AskWhere(def,[],cup)
- say: How many cups do you see?
  act: Count(indef,[],cup)
- say: This is a book.
  act: Teach(book)
- say: That is a book.
  act: Teach(book)
- say: It's a book
  act: Teach(book)
- say: This is not a book.
  act: Deny(book)
- say: Is this a book?
  act: AskIs(book)
- say: No, this is a book.
  act: Correct(book)
- say: I said a book.
  act: Correct(book)
- say: Forget the book.
  act: Forget(book)
- say: Where is the book?
  act: AskWhere(def,[],book)
- say: How many books do you see?
  act: Count(indef,[],book)
- say: This is a box.
  act: Teach(box)
- say: That is a box.
  act: Teach(box)
- say: It's a box
  act: Teach(box)
- say: This is not a box.
  act: Deny(box)
- say: Is this a box?
  act: AskIs(box)
- say: No, this is a box.
  act: Correct(box)
- say: I said the box.
  act: Correct(box)
- say: Forget the box.
  act: Forget(box)
- say: Where is the box?
  act: AskWhere(def,[],box)
- say: How many boxes do you see?
  act: Count(indef,[],box)
- say: This is a mug.
  act: Teach(mug)
- say: That is a mug.
  act: Teach(mug)
- say: It's a mug
  act: Teach(mug)
- say: This is not a mug.
  act: Deny(mug)
- say: Is this a mug?
  act: AskIs(mug)
- say: No, this is a mug.
  act: Correct(mug)
- say: I said the mug.
  act: Correct(mug)
- say: Forget the mug.
  act: Forget(mug)
- say: Where is the mug?
  act: AskWhere(def,[],mug)
- say: How many mugs do you see?
  act: Count(indef,[],mug)
- say: This is a shoe.
  act: Teach(shoe)
- say: That is a shoe.
  act: Teach(shoe)
- say: It's a shoe
  act: Teach(shoe)
- say: This is not a shoe.
  act: Deny(shoe)
- say: Is this a shoe?
  act: AskIs(shoe)
- say: No, this is a shoe.
  act: Correct(shoe)
- say: I said the shoe.
  act: Correct(shoe)
- say: Forget the shoe.
  act: Forget(shoe)
- say: Where is the shoe?
  act: AskWhere(def,[],shoe)
- say: How many shoes do you see?
  act: Count(indef,[],shoe)
- say: This is a ball.
  act: Teach(ball)
- say: That is a ball.
  act: Teach(ball)
- say: It's a ball
  act: Teach(ball)
- say: This is not a ball.
  act: Deny(ball)
- say: Is this a ball?
  act: AskIs(ball)
- say: No, this is a ball.
  act: Correct(ball)
- say: I said a ball.
  act: Correct(ball)
- say: Forget the ball.
  act: Forget(ball)
- say: Where is the ball?
  act: AskWhere(def,[],ball)
- say: How many balls do you see?
  act: Count(indef,[],ball)
- say: This is a bottle.
  act: Teach(bottle)
- say: That is a bottle.
  act: Teach(bottle)
- say: It's a bottle
  act: Teach(bottle)
- say: This is not a bottle.
  act: Deny(bottle)
- say: Is this a bottle?
  act: AskIs(bottle)
- say: No, this is a bottle.
  act: Correct(bottle)
- say: I said the bottle.
  act: Correct(bottle)
- say: Forget the bottle.
  act: Forget(bottle)
- say: Where is the bottle?
  act: AskWhere(def,[],bottle)
- say: How many bottles do you see?
  act: Count(indef,[],bottle)
- say: This is a vase.
  act: Teach(vase)
- say: That is a vase.
  act: Teach(vase)
- say: It's a vase
  act: Teach(vase)
- say: This is not a vase.
  act: Deny(vase)
- say: Is this a vase?
  act: AskIs(vase)
- say: No, this is a vase.
  act: Correct(vase)
- say: I said the vase.
  act: Correct(vase)
- say: Forget the vase.
  act: Forget(vase)
- say: Where is the vase?
  act: AskWhere(def,[],vase)
- say: How many vases do you see?
  act: Count(indef,[],vase)
- say: What is this?
  act: AskWhat
- say: What is that?
  act: AskWhat
- say: What is it?
  act: AskWhat
- say: Do you see a yellow bottle?
  act: AskSee(indef,[yellow],bottle)
- say: Can you see the yellow book?
  act: AskSee(def,[yellow],book)
- say: Is there a green mug?
  act: AskExists(indef,[green],mug)
- say: How many green balls are there?
  act: Count(indef,[green],ball)
- say: How many green objects are there?
  act: Count(indef,[green],object)
- say: Where is the green box?
  act: AskWhere(def,[green],box)
- say: What color is the box?
  act: AskAttribute(colour,def,[],box)
- say: Is the cup blue?
  act: AskProperty(def,[],cup,[blue])
- say: The book is on the cup.
  act: TeachRelation(book,on,cup)
- say: Is the ball next to the cup?
  act: AskRelation(ball,next_to,cup)
- say: Which shoe is bigger?
  act: AskWhich(big,all,[],shoe)
- say: Is the bottle larger than the mug?
  act: AskCompare(big,def,[],bottle,def,[],mug)
- say: Which is shorter, the vase or the shoe?
  act: AskWhich(short,def,[],vase,def,[],shoe)
- say: The book is bigger than the shoe.
  act: AssertCompare(big,def,[],book,def,[],shoe)
- say: Which object is the shortest?
  act: AskWhich(short,all,[],object)
- say: What is the smallest box?
  act: AskWhat(def,[smallest],box)
- say: Where is the biggest vase?
  act: AskWhere(def,[biggest],vase)
- say: Pick up the white mug.
  act: Instruct(pickup,def,[white],mug)
- say: Please put the green vase on the shoe.
  act: Instruct(put,def,[green],vase,on(def,[],shoe))
- say: Do you see a white shoe?
  act: AskSee(indef,[white],shoe)
- say: Can you see the red book?
  act: AskSee(def,[red],book)
- say: Is there a red shoe?
  act: AskExists(indef,[red],shoe)
- say: How many green books are there?
  act: Count(indef,[green],book)
- say: How many red objects are there?
  act: Count(indef,[red],object)
- say: Where is the blue bottle?
  act: AskWhere(def,[blue],bottle)
- say: What colour is the book?
  act: AskAttribute(colour,def,[],book)
- say: Is the vase yellow?
  act: AskProperty(def,[],vase,[yellow])
- say: The box is on the shoe.
  act: TeachRelation(box,on,shoe)
- say: Is the vase behind the box?
  act: AskRelation(vase,behind,box)
- say: Which vase is taller?
  act: AskWhich(tall,all,[],vase)
- say: Is the bottle taller than the shoe?
  act: AskCompare(tall,def,[],bottle,def,[],shoe)
- say: Which is bigger, the shoe or the mug?
  act: AskWhich(big,def,[],shoe,def,[],mug)
- say: The mug is taller than the vase.
  act: AssertCompare(tall,def,[],mug,def,[],vase)
- say: What is the tallest book?
  act: AskWhat(def,[tallest],book)
- say: Where is the shortest box?
  act: AskWhere(def,[shortest],box)
- say: Pick up the yellow shoe.
  act: Instruct(pickup,def,[yellow],shoe)
- say: Please put the white vase on the cup.
  act: Instruct(put,def,[white],vase,on(def,[],cup))
- say: Do you see a red ball?
  act: AskSee(indef,[red],ball)
- say: Can you see the black ball?
  act: AskSee(def,[black],ball)
- say: Is there a yellow shoe?
  act: AskExists(indef,[yellow],shoe)
- say: How many green shoes are there?
  act: Count(indef,[green],shoe)
- say: How many white objects are there?
  act: Count(indef,[white],object)
- say: Where is the blue cup?
  act: AskWhere(def,[blue],cup)
- say: What color is the vase?
  act: AskAttribute(colour,def,[],vase)
- say: Is the bottle red?
  act: AskProperty(def,[],bottle,[red])
- say: The cup is to the left of the book.
  act: TeachRelation(cup,left_of,book)
- say: Is the cup in front of the vase?
  act: AskRelation(cup,in_front_of,vase)
- say: Which object is shorter?
  act: AskWhich(short,all,[],object)
- say: Is the ball smaller than the box?
  act: AskCompare(small,def,[],ball,def,[],box)
- say: Which is bigger, the cup or the book?
  act: AskWhich(big,def,[],cup,def,[],book)
- say: The cup is larger than the book.
  act: AssertCompare(big,def,[],cup,def,[],book)
- say: Which object is the smallest?
  act: AskWhich(small,all,[],object)
- say: What is the shortest shoe?
  act: AskWhat(def,[shortest],shoe)
- say: Where is the largest mug?
  act: AskWhere(def,[largest],mug)
- say: Pick up the blue ball.
  act: Instruct(pickup,def,[blue],ball)
- say: Please put the green ball on the cup.
  act: Instruct(put,def,[green],ball,on(def,[],cup))
- say: Do you see a green vase?
  act: AskSee(indef,[green],vase)
- say: Can you see the yellow mug?
  act: AskSee(def,[yellow],mug)
- say: Is there a yellow ball?
  act: AskExists(indef,[yellow],ball)
- say: How many yellow cups are there?
  act: Count(indef,[yellow],cup)
- say: How many blue objects are there?
  act: Count(indef,[blue],object)
- say: Where is the black bottle?
  act: AskWhere(def,[black],bottle)
- say: Is the shoe red?
  act: AskProperty(def,[],shoe,[red])
- say: The book is under the vase.
  act: TeachRelation(book,under,vase)
- say: Is the cup to the right of the ball?
  act: AskRelation(cup,right_of,ball)
- say: Which mug is larger?
  act: AskWhich(big,all,[],mug)
- say: Is the vase smaller than the mug?
  act: AskCompare(small,def,[],vase,def,[],mug)
- say: Which is larger, the bottle or the cup?
  act: AskWhich(big,def,[],bottle,def,[],cup)
- say: The shoe is bigger than the ball.
  act: AssertCompare(big,def,[],shoe,def,[],ball)
- say: What is the shortest bottle?
  act: AskWhat(def,[shortest],bottle)
- say: Where is the tallest box?
  act: AskWhere(def,[tallest],box)
- say: Pick up the yellow mug.
  act: Instruct(pickup,def,[yellow],mug)
- say: Please put the red box on the bottle.
  act: Instruct(put,def,[red],box,on(def,[],bottle))
- say: Do you see a red mug?
  act: AskSee(indef,[red],mug)
- say: Is there a white cup?
  act: AskExists(indef,[white],cup)
- say: How many white bottles are there?
  act: Count(indef,[white],bottle)
- say: How many yellow objects are there?
  act: Count(indef,[yellow],object)
- say: Where is the green vase?
  act: AskWhere(def,[green],vase)
- say: What colour is the ball?
  act: AskAttribute(colour,def,[],ball)
- say: Is the cup green?
  act: AskProperty(def,[],cup,[green])
- say: The book is on the bottle.
  act: TeachRelation(book,on,bottle)
- say: Is the bottle to the left of the vase?
  act: AskRelation(bottle,left_of,vase)
- say: Which cup is bigger?
  act: AskWhich(big,all,[],cup)
- say: Is the book larger than the cup?
  act: AskCompare(big,def,[],book,def,[],cup)
- say: Which is smaller, the cup or the book?
  act: AskWhich(small,def,[],cup,def,[],book)
- say: The box is taller than the cup.
  act: AssertCompare(tall,def,[],box,def,[],cup)
- say: Which object is the tallest?
  act: AskWhich(tall,all,[],object)
- say: What is the tallest vase?
  act: AskWhat(def,[tallest],vase)
- say: Where is the shortest cup?
  act: AskWhere(def,[shortest],cup)
- say: Pick up the green book.
  act: Instruct(pickup,def,[green],book)
- say: Please put the green mug on the box.
  act: Instruct(put,def,[green],mug,on(def,[],box))
- say: Do you see a black cup?
  act: AskSee(indef,[black],cup)
- say: Can you see the green book?
  act: AskSee(def,[green],book)
- say: Is there a red bottle?
  act: AskExists(indef,[red],bottle)
- say: How many yellow vases are there?
  act: Count(indef,[yellow],vase)
- say: Where is the green ball?
  act: AskWhere(def,[green],ball)
- say: What color is the cup?
  act: AskAttribute(colour,def,[],cup)
- say: Is the shoe blue?
  act: AskProperty(def,[],shoe,[blue])
- say: The shoe is next to the book.
  act: TeachRelation(shoe,next_to,book)
- say: Is the vase next to the cup?
  act: AskRelation(vase,next_to,cup)
- say: Which vase is bigger?
  act: AskWhich(big,all,[],vase)
- say: Is the bottle smaller than the vase?
  act: AskCompare(small,def,[],bottle,def,[],vase)
- say: Which is shorter, the bottle or the box?
  act: AskWhich(short,def,[],bottle,def,[],box)
- say: The mug is taller than the bottle.
  act: AssertCompare(tall,def,[],mug,def,[],bottle)
- say: Which object is the biggest?
  act: AskWhich(big,all,[],object)
- say: Where is the largest bottle?
  act: AskWhere(def,[largest],bottle)
- say: Pick up the white book.
  act: Instruct(pickup,def,[white],book)
- say: Please put the blue mug on the book.
  act: Instruct(put,def,[blue],mug,on(def,[],book))
- say: Do you see a red vase?
  act: AskSee(indef,[red],vase)
- say: Can you see the black cup?
  act: AskSee(def,[black],cup)
- say: Is there a red mug?
  act: AskExists(indef,[red],mug)
- say: How many black shoes are there?
  act: Count(indef,[black],shoe)
- say: Where is the yellow mug?
  act: AskWhere(def,[yellow],mug)
- say: Is the box black?
  act: AskProperty(def,[],box,[black])
- say: The ball is on the mug.
  act: TeachRelation(ball,on,mug)
- say: Is the mug on the vase?
  act: AskRelation(mug,on,vase)
- say: Which one is bigger?
  act: AskWhich(big,all,[],object)
- say: Is the vase smaller than the book?
  act: AskCompare(small,def,[],vase,def,[],book)
- say: Which is smaller, the ball or the mug?
  act: AskWhich(small,def,[],ball,def,[],mug)
- say: The shoe is shorter than the cup.
  act: AssertCompare(short,def,[],shoe,def,[],cup)
- say: Which object is the largest?
  act: AskWhich(big,all,[],object)
- say: What is the shortest vase?
  act: AskWhat(def,[shortest],vase)
- say: Where is the largest shoe?
  act: AskWhere(def,[largest],shoe)
- say: Please put the white cup on the book.
  act: Instruct(put,def,[white],cup,on(def,[],book))
- say: Do you see a yellow ball?
  act: AskSee(indef,[yellow],ball)
- say: Can you see the black shoe?
  act: AskSee(def,[black],shoe)
- say: Is there a green box?
  act: AskExists(indef,[green],box)
- say: How many blue cups are there?
  act: Count(indef,[blue],cup)
- say: Where is the white book?
  act: AskWhere(def,[white],book)
- say: What colour is the box?
  act: AskAttribute(colour,def,[],box)
- say: Is the bottle green?
  act: AskProperty(def,[],bottle,[green])
- say: The vase is next to the bottle.
  act: TeachRelation(vase,next_to,bottle)
- say: Is the ball next to the book?
  act: AskRelation(ball,next_to,book)
- say: Which mug is smaller?
  act: AskWhich(small,all,[],mug)
- say: Is the ball shorter than the box?
  act: AskCompare(short,def,[],ball,def,[],box)
- say: Which is shorter, the bottle or the cup?
  act: AskWhich(short,def,[],bottle,def,[],cup)
- say: The cup is bigger than the box.
  act: AssertCompare(big,def,[],cup,def,[],box)
- say: What is the largest shoe?
  act: AskWhat(def,[largest],shoe)
- say: Pick up the red mug.
  act: Instruct(pickup,def,[red],mug)
- say: Please put the yellow shoe on the vase.
  act: Instruct(put,def,[yellow],shoe,on(def,[],vase))
- say: Can you see the white book?
  act: AskSee(def,[white],book)
- say: Is there a black mug?
  act: AskExists(indef,[black],mug)
- say: How many red mugs are there?
  act: Count(indef,[red],mug)
- say: Where is the white bottle?
  act: AskWhere(def,[white],bottle)
- say: What colour is the mug?
  act: AskAttribute(colour,def,[],mug)
- say: Is the ball blue?
  act: AskProperty(def,[],ball,[blue])
- say: The vase is under the bottle.
  act: TeachRelation(vase,under,bottle)
- say: Is the book to the left of the bottle?
  act: AskRelation(book,left_of,bottle)
- say: Which object is bigger?
  act: AskWhich(big,all,[],object)
- say: Is the mug shorter than the book?
  act: AskCompare(short,def,[],mug,def,[],book)
- say: Which is bigger, the box or the mug?
  act: AskWhich(big,def,[],box,def,[],mug)
- say: The vase is shorter than the box.
  act: AssertCompare(short,def,[],vase,def,[],box)
- say: What is the shortest book?
  act: AskWhat(def,[shortest],book)
- say: Where is the smallest book?
  act: AskWhere(def,[smallest],book)
- say: Pick up the white ball.
  act: Instruct(pickup,def,[white],ball)
- say: Please put the green box on the mug.
  act: Instruct(put,def,[green],box,on(def,[],mug))
- say: Can you see the green cup?
  act: AskSee(def,[green],cup)
- say: How many blue mugs are there?
  act: Count(indef,[blue],mug)
- say: Where is the red ball?
  act: AskWhere(def,[red],ball)
- say: Is the cup yellow?
  act: AskProperty(def,[],cup,[yellow])
- say: The book is to the right of the mug.
  act: TeachRelation(book,right_of,mug)
- say: Is the ball on the mug?
  act: AskRelation(ball,on,mug)
- say: Which object is larger?
  act: AskWhich(big,all,[],object)
- say: Is the box taller than the bottle?
  act: AskCompare(tall,def,[],box,def,[],bottle)
- say: The shoe is larger than the book.
  act: AssertCompare(big,def,[],shoe,def,[],book)
- say: What is the biggest shoe?
  act: AskWhat(def,[biggest],shoe)
- say: Where is the largest cup?
  act: AskWhere(def,[largest],cup)
- say: Pick up the blue box.
  act: Instruct(pickup,def,[blue],box)
- say: Please put the blue bottle on the box.
  act: Instruct(put,def,[blue],bottle,on(def,[],box))
- say: How many white mugs are there?
  act: Count(indef,[white],mug)
- say: Is the box green?
  act: AskProperty(def,[],box,[green])
- say: The bottle is to the left of the ball.
  act: TeachRelation(bottle,left_of,ball)
- say: Is the shoe next to the mug?
  act: AskRelation(shoe,next_to,mug)
- say: Which mug is taller?
  act: AskWhich(tall,all,[],mug)
- say: Is the vase bigger than the book?
  act: AskCompare(big,def,[],vase,def,[],book)
- say: Which is taller, the mug or the ball?
  act: AskWhich(tall,def,[],mug,def,[],ball)
- say: The mug is smaller than the shoe.
  act: AssertCompare(small,def,[],mug,def,[],shoe)
- say: What is the smallest book?
  act: AskWhat(def,[smallest],book)
- say: Where is the tallest bottle?
  act: AskWhere(def,[tallest],bottle)
- say: Pick up the red vase.
  act: Instruct(pickup,def,[red],vase)
- say: Please put the white ball on the mug.
  act: Instruct(put,def,[white],ball,on(def,[],mug))
- say: Do you see a white book?
  act: AskSee(indef,[white],book)
- say: Is there a green book?
  act: AskExists(indef,[green],book)
- say: How many blue boxes are there?
  act: Count(indef,[blue],box)
- say: Where is the yellow shoe?
  act: AskWhere(def,[yellow],shoe)
- say: Is the bottle black?
  act: AskProperty(def,[],bottle,[black])
- say: The bottle is under the cup.
  act: TeachRelation(bottle,under,cup)
- say: Is the mug behind the bottle?
  act: AskRelation(mug,behind,bottle)
- say: Is the mug bigger than the bottle?
  act: AskCompare(big,def,[],mug,def,[],bottle)
- say: Which is shorter, the vase or the bottle?
  act: AskWhich(short,def,[],vase,def,[],bottle)
- say: The vase is taller than the box.
  act: AssertCompare(tall,def,[],vase,def,[],box)
- say: Where is the smallest bottle?
  act: AskWhere(def,[smallest],bottle)
- say: Pick up the green ball.
  act: Instruct(pickup,def,[green],ball)
- say: Please put the blue cup on the book.
  act: Instruct(put,def,[blue],cup,on(def,[],book))
- say: Do you see a yellow vase?
  act: AskSee(indef,[yellow],vase)
- say: Is there a blue vase?
  act: AskExists(indef,[blue],vase)
- say: How many red cups are there?
  act: Count(indef,[red],cup)
- say: Where is the yellow box?
  act: AskWhere(def,[yellow],box)
- say: The shoe is to the right of the book.
  act: TeachRelation(shoe,right_of,book)
- say: Is the cup under the box?
  act: AskRelation(cup,under,box)
- say: Which book is smaller?
  act: AskWhich(small,all,[],book)
- say: Is the mug shorter than the bottle?
  act: AskCompare(short,def,[],mug,def,[],bottle)
- say: Which is bigger, the book or the ball?
  act: AskWhich(big,def,[],book,def,[],ball)
- say: The cup is bigger than the bottle.
  act: AssertCompare(big,def,[],cup,def,[],bottle)
- say: Please put the white bottle on the shoe.
  act: Instruct(put,def,[white],bottle,on(def,[],shoe))
- say: Do you see a red cup?
  act: AskSee(indef,[red],cup)
- say: Is there a black bottle?
  act: AskExists(indef,[black],bottle)
- say: How many black objects are there?
  act: Count(indef,[black],object)
- say: Where is the blue book?
  act: AskWhere(def,[blue],book)
- say: What color is the shoe?
  act: AskAttribute(colour,def,[],shoe)
- say: Is the cup red?
  act: AskProperty(def,[],cup,[red])
- say: The mug is next to the bottle.
  act: TeachRelation(mug,next_to,bottle)
- say: Is the ball behind the book?
  act: AskRelation(ball,behind,book)
- say: Which shoe is larger?
  act: AskWhich(big,all,[],shoe)
- say: Which is larger, the vase or the ball?
  act: AskWhich(big,def,[],vase,def,[],ball)
- say: The box is larger than the bottle.
  act: AssertCompare(big,def,[],box,def,[],bottle)
- say: What is the tallest mug?
  act: AskWhat(def,[tallest],mug)
- say: Where is the smallest vase?
  act: AskWhere(def,[smallest],vase)
- say: Pick up the blue cup.
  act: Instruct(pickup,def,[blue],cup)
- say: Please put the red bottle on the box.
  act: Instruct(put,def,[red],bottle,on(def,[],box))
- say: Thank you.
  act: Social(thanks)
- say: Thanks!
  act: Social(thanks)
- say: Thank you very much.
  act: Social(thanks)
- say: Hello.
  act: Social(greeting)
- say: Hi!
  act: Social(greeting)
- say: Hey
  act: Social(greeting)
- say: Good morning.
  act: Social(greeting)
- say: Good afternoon!
  act: Social(greeting)
- say: Good evening.
  act: Social(greeting)
- say: Goodbye.
  act: Social(farewell)
- say: Bye!
  act: Social(farewell)
- say: Good night.
  act: Social(farewell)
- say: Sorry.
  act: Social(apology)
- say: Great!
  act: Social(praise)
- say: Well done.
  act: Social(praise)
- say: Good job!
  act: Social(praise)
- say: Good.
  act: Social(praise)
- say: What can you do?
  act: AskAbilities
- say: What do you know?
  act: AskAbilities
- say: What can you learn?
  act: AskAbilities
- say: What do you understand?
  act: AskAbilities
- say: What could you do?
  act: AskAbilities
- say: Yes.
  act: Confirm
- say: 'Yes'
  act: Confirm
- say: OK.
  act: Confirm
- say: Okay
  act: Confirm
- say: Correct.
  act: Confirm
- say: That is correct.
  act: Confirm
- say: That's right.
  act: Confirm
- say: No.
  act: Reject
- say: Wrong.
  act: Reject
- say: That is wrong.
  act: Reject
- say: That's incorrect.
  act: Reject
- say: That is not what I said.
  act: Reject
- say: That is not what I meant.
  act: Reject
- say: No, that is not what I meant.
  act: Reject
- say: The one on the left.
  act: Select(def,[left],object)
- say: the one on the right
  act: Select(def,[right],object)
- say: The left one.
  act: Select(def,[left],object)
- say: the right one
  act: Select(def,[right],object)
- say: On the left.
  act: Select(def,[left],object)
- say: The one in the middle.
  act: Select(def,[middle],object)
- say: Where are the objects?
  act: AskWhere
- say: Where are the things?
  act: AskWhere
- say: Do you see the red object?
  act: AskSee(def,[red],object)
- say: Do you see a tall green object in the centre?
  act: AskSee(indef,[tall,green,centre],object)
- say: Is the red object on the left?
  act: AskProperty(def,[red],object,[left])
- say: Do you see the red or blue object?
  act: AskSee(def,[or(red,blue)],object)
- say: What is the tall object?
  act: AskWhat(def,[tall],object)
- say: Where is the red object?
  act: AskWhere(def,[red],object)
- say: How many objects are on the table?
  act: Count(indef,[on(def,[],table)],object)
- say: Is the book bigger than the cup?
  act: AskCompare(big,def,[],book,def,[],cup)
- say: This is a teddy bear.
  act: Teach(teddy_bear)
- say: This is an apple.
  act: Teach(apple)
- say: The book is to the left of the box.
  act: TeachRelation(book,left_of,box)
- say: Pick up the short blue object.
  act: Instruct(pickup,def,[short,blue],object)
- say: Put the red shoe on the box.
  act: Instruct(put,def,[red],shoe,on(def,[],box))
- say: What colour is the cup?
  act: AskAttribute(colour,def,[],cup)
# statements asked about, presentational teaching, degrees before a preposition, bare "give"
- say: Do you think this is a glass?
  act: AskIs(glass)
- say: Would you say the cup is red?
  act: AskProperty(def,[],cup,[red])
- say: Tell me if this is a cup.
  act: AskIs(cup)
- say: Is it true that the book is bigger than the cup?
  act: AskCompare(big,def,[],book,def,[],cup)
- say: I hold a cup.
  act: Teach(cup)
- say: No, I am showing you a mug.
  act: Correct(mug)
- say: The lamp is directly behind the book.
  act: TeachRelation(lamp,behind,book)
- say: The box is right in front of the cup.
  act: TeachRelation(box,in_front_of,cup)
- say: Give it to me.
  act: Instruct(give,dem,[],object)
- say: Hand the cup to me.
  act: Instruct(give,def,[],cup)
sessions:
- name: questions at a table with two red boxes
  table: two-red
  turns:
  - say: Hello!
    reply: 'Hello! Show me an object and tell me what it is, for example: This is a cup.'
  - say: Yes.
    reply: 'There is nothing for me to confirm yet. Show me an object and ask me: What is this?'
  - say: How many red objects are there?
    reply: There are 2 red objects.
  - say: Do you see the red object?
    reply: 'Which red object: the one on the left or the one on the right?'
  - say: The one on the right.
    reply: Yes, I see the red object on the right.
  - say: Which one is green?
    reply: The one in the middle is green.
  - say: What colour is the tall one?
    reply: The tall object is green.
  - say: And the biggest one?
    reply: The biggest object is green.
  - say: Which red object is bigger?
    reply: The one on the right is bigger.
  - say: Could you tell me where the green object is?
    reply: The green object is in the middle.
  - say: Pick up the green object.
    reply: I am picking up the green object.
  - say: Thank you.
    reply: You are welcome.
  - say: Goodbye.
    reply: Goodbye! I will remember what you taught me.
- name: instructions at a table with three boxes
  table: three-boxes
  turns:
  - say: Hi there!
    reply: 'Hello! Show me an object and tell me what it is, for example: This is a cup.'
  - say: Put the red object to the right of the blue object.
    reply: I am putting the red object to the right of the blue object.
  - say: Is the red object to the right of the blue object?
    reply: 'Yes: the red object to the right of the blue object is the one on the right.'
  - say: Is the blue object to the right of the red object?
    reply: I could not find any blue object to the right of the red object.
  - say: Give me the green one, please.
    reply: I am handing you the green object.
  - say: How many objects are there?
    reply: There are 2 objects.
  - say: Is there anything green?
    reply: I could not find any green object.
  - say: No.
    reply: I have not said anything you could say no to. What do you mean?
  - say: Could you pick up the short blue object?
    reply: I am picking up the short blue object.
  - say: Put the purple object on the table.
    reply: I could not find any purple object.
  - say: Go forward ten meters.
    reply: Sorry, I do not know the word 'go'.
  - say: Thanks a lot!
    reply: You are welcome.
