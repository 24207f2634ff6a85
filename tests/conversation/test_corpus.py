"""The conversation corpus: every utterance parsed to its dialogue act; accuracy at least 95 %."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from kille.parser.events import UtteranceComplete
from kille.parser.incremental import IncrementalParser

CORPUS = Path(__file__).with_name("corpus.yaml")
TARGET = 0.95


def utterances() -> list[dict[str, str]]:
    data = yaml.safe_load(CORPUS.read_text("utf-8"))
    return list(data["utterances"])


def act_of(parser: IncrementalParser, text: str) -> str:
    trace = parser.parse(text)
    return str(next(e.act for e in trace[-1][1] if isinstance(e, UtteranceComplete)))


def parse_accuracy() -> tuple[float, list[tuple[str, str, str]]]:
    """The share of the corpus parsed to the expected act, and the misses (said, expected, got)."""
    parser = IncrementalParser()
    misses = []
    corpus = utterances()
    for item in corpus:
        got = act_of(parser, item["say"])
        if got != item["act"]:
            misses.append((item["say"], item["act"], got))
    return 1 - len(misses) / len(corpus), misses


def test_the_corpus_holds_at_least_300_utterances_of_many_acts() -> None:
    corpus = utterances()
    assert len(corpus) >= 300
    kinds = {item["act"].split("(")[0] for item in corpus}
    assert len(kinds) >= 20


def test_parse_accuracy_reaches_the_target() -> None:
    accuracy, misses = parse_accuracy()
    print(f"parse accuracy {accuracy:.1%} of {len(utterances())}; misses: {misses}")
    assert accuracy >= TARGET, misses


@pytest.mark.parametrize(
    "item", [u for u in utterances() if u["act"].split("(")[0] in ("Social", "AskAbilities")]
)
def test_social_turns_are_never_read_as_teaching(item: dict[str, str]) -> None:
    assert act_of(IncrementalParser(), item["say"]) == item["act"]
