"""Nouns a tutor may teach that the lexicon lacks: WordNet's concrete nouns the pronouncing
dictionary holds (Debian's ``wordnet-base``), the open class of kille's language model.

A noun here is a lemma of one of WordNet's lexicographer files for things on a table
(``noun.animal``, ``noun.artifact``, ``noun.food``, ``noun.object``, ``noun.plant``): about
7,000 single words with a CMU pronunciation ("zebra", "stapler", "banana"), weighted by how
common they are.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Collection
from pathlib import Path

WORDNET = Path("/usr/share/wordnet")
"""WordNet's database (Debian: apt-get install wordnet-base)."""
CONCRETE = frozenset({"05", "06", "13", "17", "20"})
"""Lexicographer file numbers: noun.animal, noun.artifact, noun.food, noun.object, noun.plant."""
_WORD = re.compile(r"[a-z]+")


@functools.cache
def wordnet_nouns(folder: Path = WORDNET) -> dict[str, int]:
    """The single-word lemmas of WordNet's concrete noun synsets with how often their senses
    were tagged in WordNet's corpus (``index.noun``'s tagsense_cnt; 0 for rare words); none
    when WordNet is not installed."""
    data, index = folder / "data.noun", folder / "index.noun"
    if not data.is_file() or not index.is_file():
        return {}
    concrete: set[str] = set()
    with data.open(encoding="utf-8", errors="replace") as stream:
        for line in stream:
            fields = line.split()
            if not line.startswith(" ") and len(fields) > 4 and fields[1] in CONCRETE:
                concrete.update(fields[4 + 2 * i] for i in range(int(fields[3], 16)))
    counts: dict[str, int] = {}
    with index.open(encoding="utf-8", errors="replace") as stream:
        for line in stream:
            fields = line.split()
            if line.startswith(" ") or len(fields) < 6 or not _WORD.fullmatch(fields[0]):
                continue
            if fields[0] in concrete:
                counts[fields[0]] = int(fields[5 + int(fields[3])])
    return counts


def dictionary_nouns(pronounceable: Collection[str], folder: Path = WORDNET) -> dict[str, float]:
    """WordNet's concrete nouns that are in a pronouncing dictionary's words, each with a
    weight: one more than its tagged count (a common noun is likelier than "fipple")."""
    return {noun: 1.0 + n for noun, n in wordnet_nouns(folder).items() if noun in pronounceable}
