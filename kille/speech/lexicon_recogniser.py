"""A recogniser that follows a parser lexicon: rebuilt when the lexicon gains a noun."""

from __future__ import annotations

from collections.abc import Sequence

from kille.parser.lexicon import Lexicon
from kille.speech.language_model import sentences, vocabulary_of
from kille.speech.pronunciation import Pronouncer
from kille.speech.recogniser import SphinxRecogniser


class LexiconRecogniser:
    """kille's language model of a lexicon's words, or the stock general English one.

    Args:
        stock: Use the wheel's general language model instead of kille's.
        extra: Sentences added to the language model's training text.
    """

    def __init__(self, stock: bool = False, extra: Sequence[str] = ()) -> None:
        self.stock = stock
        self.extra = tuple(extra)
        self.problems: list[str] = []
        self._nouns: tuple[str, ...] | None = None
        self._recogniser: SphinxRecogniser | None = None
        self._pronouncer: Pronouncer | None = None

    def recogniser(self, lexicon: Lexicon) -> SphinxRecogniser:
        """The recogniser for the lexicon as it is now; :attr:`problems` then holds a message
        for each word newly found that cannot be pronounced (the recogniser cannot hear it)."""
        if self.stock:
            self.problems = []
            if self._recogniser is None:
                self._recogniser = SphinxRecogniser.stock()
            return self._recogniser
        if self._recogniser is None or lexicon.nouns != self._nouns:
            self._pronouncer = self._pronouncer or Pronouncer()
            lines = sentences(vocabulary_of(lexicon), self.extra)
            recogniser, problems = SphinxRecogniser.for_sentences(lines, self._pronouncer)
            known = set(self.problems)
            self.problems = [p for p in problems if p not in known]
            self._recogniser, self._nouns = recogniser, lexicon.nouns
        else:
            self.problems = []
        return self._recogniser
