"""The lexicon: packaged entries, multi-word forms, growth, YAML round trip and bad files."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from kille.errors import ParseError
from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon, plural_of, singular_guess


def test_categories_of_the_packaged_lexicon() -> None:
    lexicon = Lexicon.default()
    (the,) = lexicon.lookup("the")
    assert (the.category, the.kind) == ("DET", "referential")
    (red,) = lexicon.lookup("red")
    assert (red.category, red.kind) == ("ADJ", "colour")
    (tall,) = lexicon.lookup("tall")
    assert tall.kind == "height"
    (center,) = lexicon.lookup("center")
    assert (center.category, center.lemma) == ("LOC", "centre")
    (left_of,) = lexicon.lookup("to the left of")
    assert (left_of.category, left_of.lemma) == ("PREP", "left_of")
    assert {e.category for e in lexicon.lookup("can")} == {"DO", "NOUN"}


def test_multi_word_prefixes() -> None:
    lexicon = Lexicon.default()
    for prefix in ["to", "to the", "in", "in front", "next", "close", "teddy", "pick"]:
        assert lexicon.is_prefix(prefix), prefix
    assert not lexicon.is_prefix("the")
    assert not lexicon.is_prefix("to the left of")


def test_plurals() -> None:
    assert [plural_of(n) for n in ["cup", "box", "berry", "toy", "teddy bear"]] == [
        "cups",
        "boxes",
        "berries",
        "toys",
        "teddy bears",
    ]
    assert [singular_guess(w) for w in ["zorps", "boxes", "berries", "glass"]] == [
        "zorp",
        "box",
        "berry",
        "glass",
    ]
    (shelves,) = Lexicon.default().lookup("shelves")
    assert (shelves.lemma, shelves.number) == ("shelf", "plural")


def test_add_noun_reports_novelty() -> None:
    lexicon = Lexicon.default()
    assert lexicon.add_noun("Rubber  Duck")
    assert not lexicon.add_noun("rubber duck")
    assert lexicon.is_prefix("rubber")
    (ducks,) = lexicon.lookup("rubber ducks")
    assert ducks.lemma == "rubber duck"


def test_learned_nouns_survive_save_and_load(tmp_path: Path) -> None:
    parser = IncrementalParser(Lexicon.default())
    parser.parse("This is a teapot.")
    parser.lexicon.add_noun("mouse", plural="mice")
    path = tmp_path / "lexicon.yaml"
    parser.lexicon.save(path)
    loaded = Lexicon.load(path)
    assert loaded.knows_noun("teapot") and loaded.knows_noun("box")
    (mice,) = loaded.lookup("mice")
    assert mice.lemma == "mouse"
    assert loaded.lookup("to the left of") == Lexicon.default().lookup("to the left of")
    assert list(tmp_path.iterdir()) == [path]


def test_a_taught_lexicon_is_saved_as_its_nouns_and_read_over_the_packaged_one(
    tmp_path: Path,
) -> None:
    lexicon = Lexicon.default()
    lexicon.add_noun("mouse", plural="mice")
    path = tmp_path / "lexicon.yaml"
    lexicon.save(path)
    assert yaml.safe_load(path.read_text()) == {
        "version": 1, "extends": "packaged", "nouns": {"mouse": {"plural": "mice"}},
    }  # fmt: skip
    loaded = Lexicon.load(path)
    assert loaded.extends_packaged and loaded.nouns == lexicon.nouns
    assert sorted(map(repr, loaded.entries())) == sorted(map(repr, lexicon.entries()))


def test_a_lexicon_extends_the_packaged_one_with_nouns_only(tmp_path: Path) -> None:
    path = tmp_path / "lexicon.yaml"
    path.write_text("version: 1\nextends: packaged\nlocations: {up: top}\n")
    with pytest.raises(ParseError, match=r"lexicon.yaml:2: .*'extends: packaged' with nouns only"):
        Lexicon.load(path)
    path.write_text("version: 1\nextends: mine.yaml\n")
    with pytest.raises(ParseError, match="extends: packaged"):
        Lexicon.load(path)


def test_a_memory_lexicon_from_an_earlier_kille_loads() -> None:
    """Before session 4 the packaged lexicon had a category PLEASE, since merged into FILLER."""
    lexicon = Lexicon.load(Path(__file__).parent / "data" / "memory-lexicon-before-session4.yaml")
    assert {"apple", "banana", "cap", "car"} <= set(lexicon.nouns)
    assert [e.category for e in lexicon.lookup("please")] == ["FILLER"]
    trace = IncrementalParser(lexicon).parse("Please pick up the banana.")
    assert str(trace[-1][1][-1].act) == "Instruct(pickup,def,[],banana)"


def test_unknown_version_is_refused_naming_the_file(tmp_path: Path) -> None:
    path = tmp_path / "old.yaml"
    path.write_text("version: 7\nnouns: {cup: {}}\n")
    with pytest.raises(ParseError, match=r"old\.yaml.*unknown lexicon version 7"):
        Lexicon.load(path)


def test_malformed_yaml_names_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("version: 1\nnouns:\n  cup: {\n")
    with pytest.raises(ParseError) as caught:
        Lexicon.load(path)
    assert caught.value.path == str(path) and caught.value.line is not None


def test_malformed_section_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("version: 1\ndeterminers:\n  the: {quantifier: several}\n")
    with pytest.raises(ParseError, match="unknown quantifier"):
        Lexicon.load(path)


def test_unknown_category_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("version: 1\nfunction_words:\n  VERB: [run]\n")
    with pytest.raises(ParseError, match="unknown category VERB"):
        Lexicon.load(path)


def test_missing_file_is_a_parse_error(tmp_path: Path) -> None:
    with pytest.raises(ParseError, match="cannot read lexicon"):
        Lexicon.load(tmp_path / "absent.yaml")
