"""PP-attachment ambiguity resolved by what vision finds.

"Put the book on the table on the shelf" has two readings: the book that is on the table goes on
the shelf, or the book goes on the table that is on the shelf. The reading whose referents all
exist wins; vision answers through an existence oracle.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from kille.parser.logical_form import Description, DialogueAct

#: Answers whether something matching the description (relations included) is seen.
ExistenceOracle = Callable[[Description], bool]


def resolve_attachment(readings: Sequence[DialogueAct], exists: ExistenceOracle) -> DialogueAct:
    """The first reading every referent of which exists; the first reading if none qualifies.

    Args:
        readings: The readings of one utterance, preferred first (``UtteranceComplete.readings``).
        exists: The oracle, asked about each referent of a reading (landmarks are part of a
            referent's description, so the oracle decides about them too).

    Raises:
        ValueError: ``readings`` is empty.
    """
    if not readings:
        raise ValueError("no readings to choose from")
    for reading in readings:
        if all(exists(referent) for referent in reading.referents):
            return reading
    return readings[0]
