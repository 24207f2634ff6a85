"""Helpers shared by the parser tests."""

from __future__ import annotations

from kille.parser.events import Event, UtteranceComplete
from kille.parser.incremental import IncrementalParser


def completion(events: tuple[Event, ...]) -> UtteranceComplete:
    """The UtteranceComplete among a commit's events."""
    return next(event for event in events if isinstance(event, UtteranceComplete))


def act_of(parser: IncrementalParser, text: str) -> str:
    """The canonical string of the preferred reading of ``text``."""
    return str(completion(parser.parse(text)[-1][1]).act)


def word_events(parser: IncrementalParser, text: str) -> list[tuple[str, list[str]]]:
    """Each word (and the end, as "") with the descriptions of the events it caused."""
    return [(word, [e.describe() for e in events]) for word, events in parser.parse(text)]
