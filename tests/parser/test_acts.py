"""The dialogue act (canonical string) of each sentence of the papers, and generalisations."""

from __future__ import annotations

import pytest
from parser_helpers import act_of, completion

from kille.parser.incremental import IncrementalParser

PAPER_SENTENCES = [
    ("This is a cup.", "Teach(cup)"),
    ("The book is to the right of the mug.", "TeachRelation(book,right_of,mug)"),
    ("The book is to the left of the box.", "TeachRelation(book,left_of,box)"),
    ("What is this?", "AskWhat"),
    ("Where are the objects?", "AskWhere"),
    ("Do you see the red object?", "AskSee(def,[red],object)"),
    ("Do you see a tall green object on the right?", "AskSee(indef,[tall,green,right],object)"),
    ("Is there a blue box?", "AskExists(indef,[blue],box)"),
    ("Pick up the blue object.", "Instruct(pickup,def,[blue],object)"),
    ("Put the red shoe on the box.", "Instruct(put,def,[red],shoe,on(def,[],box))"),
    ("Take the shoe on your left.", "Instruct(take,def,[left],shoe)"),
    ("That is correct.", "Confirm"),
    ("That is not what I said.", "Reject"),
    ("I said a book.", "Correct(book)"),
    ("Forget a book.", "Forget(book)"),
    ("There is a blue object.", "AssertExists(indef,[blue],object)"),
]

GENERALISATIONS = [
    ("the red cup to the left of the box", "Mention(def,[red,left_of(def,[],box)],cup)"),
    ("a tall object", "Mention(indef,[tall],object)"),
    ("THIS IS A CUP", "Teach(cup)"),
    ("this is a cup!", "Teach(cup)"),
    ("That is an apple.", "Teach(apple)"),
    ("This is a teddy bear.", "Teach(teddy_bear)"),
    ("This is a paint can.", "Teach(paint_can)"),
    ("This is a shoe-box.", "Teach(shoe-box)"),
    ("Do you see a small shiny thing?", "AskSee(indef,[small],shiny_thing)"),
    ("Do you see all the red objects?", "AskSee(all,[red],object)"),
    ("Do you see every blue cup?", "AskSee(all,[blue],cup)"),
    ("Do you see the red objects?", "AskSee(all,[red],object)"),
    ("Do you see red objects?", "AskSee(indef,[red],object)"),
    ("Can you see any big yellow balls?", "AskSee(indef,[big,yellow],ball)"),
    ("Do you see the book next to the cup?", "AskSee(def,[next_to(def,[],cup)],book)"),
    ("Is there a mug close to the vase?", "AskExists(indef,[close_to(def,[],vase)],mug)"),
    ("Is there a cup in front of the box?", "AskExists(indef,[in_front_of(def,[],box)],cup)"),
    ("Where is the red book?", "AskWhere(def,[red],book)"),
    ("What is the tall object?", "AskWhat(def,[tall],object)"),
    ("Is this a cup?", "AskIs(cup)"),
    ("These are cups.", "Teach(cup)"),
    ("The cup is red.", "AssertProperty(def,[],cup,[red])"),
    ("The cup is on the left.", "AssertProperty(def,[],cup,[left])"),
    ("The red object is a cup.", "Teach(cup,def,[red],object)"),
    ("This is to the left of the box.", "TeachRelation(this,left_of,box)"),
    ("Please pick up the cup.", "Instruct(pickup,def,[],cup)"),
    ("Can you pick up the cup please?", "Instruct(pickup,def,[],cup)"),
    ("Grab the flat object in the middle.", "Instruct(pickup,def,[middle],flat_object)"),
    ("Grab the vertical box at the bottom.", "Instruct(pickup,def,[vertical,bottom],box)"),
    ("Place the mug at the top.", "Instruct(put,def,[],mug,location(top))"),
    ("That is right.", "Confirm"),
    ("Yes.", "Confirm"),
    ("That is wrong.", "Reject"),
    ("No.", "Reject"),
    ("No, I said a teddy bear.", "Correct(teddy_bear)"),
    ("Forget the book.", "Forget(book)"),
    ("There are some green cups.", "AssertExists(indef,[green],cup)"),
    ("Pick up the red or blue object.", "Instruct(pickup,def,[or(red,blue)],object)"),
    ("Where is it?", "AskWhere(dem,[],object)"),
    ("What colour is the big box?", "AskAttribute(colour,def,[big],box)"),
    ("Do you see them?", "AskSee(dem,[],object)"),
    ("This is not a cup.", "Deny(cup)"),
    ("The red object is not a cup.", "Deny(cup,def,[red],object)"),
    ("No, this is a book.", "Correct(book)"),
    ("Is the cup red?", "AskProperty(def,[],cup,[red])"),
    ("Is this red?", "AskProperty(dem,[],object,[red])"),
    ("Is the teddy bear on the left?", "AskProperty(def,[],teddy_bear,[left])"),
    ("Is the book to the left of the mug?", "AskRelation(book,left_of,mug)"),
    ("Put it on the table.", "Instruct(put,dem,[],object,on(def,[],table))"),
    ("Take it.", "Instruct(take,dem,[],object)"),
    ("Give me the cup.", "Instruct(give,def,[],cup)"),
    ("That's correct.", "Confirm"),
    ("What's this?", "AskWhat"),
    ("There's a blue box.", "AssertExists(indef,[blue],box)"),
    ("Is there anything on the table?", "AskExists(indef,[on(def,[],table)],anything)"),
    (
        "Is there a tall red or green or yellow can?",
        "AskExists(indef,[tall,or(red,green,yellow)],can)",
    ),
]


@pytest.mark.parametrize(("text", "act"), PAPER_SENTENCES)
def test_paper_sentence_meaning(parser: IncrementalParser, text: str, act: str) -> None:
    assert act_of(parser, text) == act


@pytest.mark.parametrize(("text", "act"), GENERALISATIONS)
def test_generalised_sentence_meaning(parser: IncrementalParser, text: str, act: str) -> None:
    assert act_of(parser, text) == act


def test_question_and_statement_differ(parser: IncrementalParser) -> None:
    question = act_of(parser, "Is there a blue box?")
    statement = act_of(parser, "There is a blue box.")
    assert question == "AskExists(indef,[blue],box)"
    assert statement == "AssertExists(indef,[blue],box)"


def test_referents_carry_the_descriptions(parser: IncrementalParser) -> None:
    act = completion(parser.parse("Put the red shoe on the box.")[-1][1]).act
    shoe, box = act.referents
    assert (shoe.entity, shoe.quantifier, shoe.noun) == ("e1", "referential", "shoe")
    assert [c.value for c in shoe.modifiers] == ["red"]
    assert (box.entity, box.noun) == ("e2", "box")


def test_determiner_semantics_reach_the_description(parser: IncrementalParser) -> None:
    expected = {
        "a": "existential",
        "some": "existential",
        "any": "existential",
        "the": "referential",
        "every": "universal",
        "each": "universal",
    }
    for word, quantifier in expected.items():
        act = completion(parser.parse(f"Do you see {word} cup?")[-1][1]).act
        assert act.referents[0].quantifier == quantifier, word


def test_incomplete_utterance_is_not_understood(parser: IncrementalParser) -> None:
    assert act_of(parser, "Do you see the red") == "NotUnderstood"


def test_empty_utterance_is_not_understood(parser: IncrementalParser) -> None:
    assert act_of(parser, "?") == "NotUnderstood"
