"""A recogniser that follows a parser lexicon: rebuilt when the lexicon gains a noun."""

from __future__ import annotations

from collections.abc import Sequence

from kille.parser.events import UtteranceComplete
from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon
from kille.speech.dictionary_nouns import WORDNET, dictionary_nouns
from kille.speech.language_model import build, vocabulary_of
from kille.speech.pronunciation import Pronouncer
from kille.speech.recogniser import SphinxRecogniser

NO_WORDNET = (
    f"new nouns cannot be taught by voice: WordNet's nouns ({WORDNET}) are missing"
    " (Debian: apt-get install wordnet-base); type them, and from then on they are heard"
)


class LexiconRecogniser:
    """kille's language model of a lexicon's words, or the stock general English one.

    kille's model has the lexicon's nouns in its noun class, with ``open_nouns`` WordNet's
    concrete nouns in the open class of teaching sentences, and the parser as its judge: the
    most probable hypothesis the parser understands comes first.

    Args:
        stock: Use the wheel's general language model instead of kille's.
        extra: Sentences added to the language model's training text.
        open_nouns: Let a teaching sentence name a noun the lexicon lacks (off by default: a
            known noun said unclearly may then be heard as a new one).
    """

    def __init__(
        self, stock: bool = False, extra: Sequence[str] = (), open_nouns: bool = False
    ) -> None:
        self.stock = stock
        self.extra = tuple(extra)
        self.open_nouns = open_nouns
        self.problems: list[str] = []
        self._nouns: tuple[str, ...] | None = None
        self._recogniser: SphinxRecogniser | None = None
        self._pronouncer: Pronouncer | None = None
        self._reported: set[str] = set()

    def recogniser(self, lexicon: Lexicon) -> SphinxRecogniser:
        """The recogniser for the lexicon as it is now; :attr:`problems` then holds a message
        for each word newly found that cannot be pronounced (the recogniser cannot hear it)."""
        self.problems = []
        if self.stock:
            if self._recogniser is None:
                self._recogniser = SphinxRecogniser.stock()
            return self._recogniser
        if self._recogniser is None or lexicon.nouns != self._nouns:
            self._pronouncer = self._pronouncer or Pronouncer()
            new = dictionary_nouns(self._pronouncer.entries) if self.open_nouns else {}
            problems = [NO_WORDNET] if self.open_nouns and not new else []
            model = build(vocabulary_of(lexicon), self.extra, new)
            judge = _Judge(lexicon)
            recogniser, missing = SphinxRecogniser.for_model(model, self._pronouncer, judge)
            self.problems = [p for p in [*problems, *missing] if p not in self._reported]
            self._reported |= set(self.problems)
            self._recogniser, self._nouns = recogniser, lexicon.nouns
        return self._recogniser


class _Judge:
    """Whether the parser understands a hypothesis (gives it an act other than NotUnderstood),
    parsing with a copy of the lexicon (a hypothesis that teaches a noun leaves the lexicon as
    it was)."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self._copy: Lexicon | None = None

    def __call__(self, text: str) -> bool:
        if not text:
            return False
        if self._copy is None or self._copy.nouns != self.lexicon.nouns:
            self._copy = Lexicon.parse(self.lexicon.dump(), self.lexicon.source)
        trace = IncrementalParser(self._copy).parse(text)
        acts = [e.act for _, events in trace for e in events if isinstance(e, UtteranceComplete)]
        return bool(acts) and acts[-1].understood
