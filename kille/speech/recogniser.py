"""Recognition with PocketSphinx: audio in, word edits while it is heard, an n-best list at the end.

:class:`SphinxRecogniser` decodes 16 kHz mono audio with the US English acoustic model of the
``pocketsphinx`` wheel, either with kille's own language model
(:meth:`SphinxRecogniser.for_sentences`: a trigram model of what a tutor says and a dictionary
of just its words) or with the wheel's general English model (:meth:`SphinxRecogniser.stock`).
"""

from __future__ import annotations

import itertools
import math
import re
import tempfile
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from kille.errors import SpeechError
from kille.speech.audio import RATE, chunks
from kille.speech.increments import STABLE_AFTER, Stabiliser, WordEdit
from kille.speech.language_model import LanguageModel, arpa_model, is_tag, tag, weighted
from kille.speech.pronunciation import Pronouncer

NBEST = 10
"""Hypotheses read from the lattice (duplicates merged, so usually fewer are returned)."""
SCORE_SCALE = 0.01
"""Hypothesis probabilities are a softmax of PocketSphinx's path scores (integer logs to base
1.0001 of scaled likelihoods) times this factor, the role an acoustic scale plays: with it a
hypothesis 300 units below the best gets about 5 % of the best's weight."""
WARM_SAMPLES = RATE // 2
"""An utterance at least this long (0.5 s) gives the cepstral mean the next ones start from."""
MIN_PROBABILITY = 0.01
"""Hypotheses less probable than this are left out of the n-best list."""
DECODER_OPTIONS: dict[str, Any] = {"bestpath": False}
"""PocketSphinx settings for kille's language model."""
VARIANTS = 4
"""Pronunciations kept for a class member of several words (the product of its words')."""
NOT_UNDERSTOOD = 0.01
"""With a judge (the parser), a hypothesis it does not understand keeps this share of its
probability: the most probable hypothesis the parser understands comes first, unless one it
does not is a hundred times more probable."""
_FILLER = re.compile(r"^(<.*>|\[.*\]|\+\+.*\+\+)$")


@dataclass(frozen=True)
class Recognition:
    """What the recogniser made of one utterance.

    Attributes:
        nbest: Hypotheses (lower-case words, space-separated) with probabilities adding up to 1
            at most, the most probable first; empty when nothing was heard.
        edits: Every word edit, in order, the final ones included.
        seconds: The audio's duration.
        cpu: The CPU time decoding took.
        closing: The edits the end of the utterance made (the last of ``edits``).
    """

    nbest: tuple[tuple[str, float], ...]
    edits: tuple[WordEdit, ...]
    seconds: float
    cpu: float
    closing: tuple[WordEdit, ...] = ()

    @property
    def text(self) -> str:
        """The best hypothesis ("" when nothing was heard)."""
        return self.nbest[0][0] if self.nbest else ""

    @property
    def revokes(self) -> int:
        """How many words were taken back while the utterance was heard."""
        return sum(edit.kind == "revoke" for edit in self.edits)


class Recogniser(Protocol):
    """A streaming recogniser: start, feed audio, finish."""

    def start(self) -> None:
        """Begin an utterance."""

    def feed(self, samples: np.ndarray) -> list[WordEdit]:
        """More audio (16 kHz mono int16); the word edits it causes."""

    def finish(self) -> Recognition:
        """End the utterance: the final edits and the n-best list."""


@dataclass
class _Utterance:
    stabiliser: Stabiliser
    edits: list[WordEdit] = field(default_factory=list)
    audio: list[bytes] = field(default_factory=list)
    samples: int = 0
    cpu: float = 0.0


class SphinxRecogniser:
    """PocketSphinx behind :class:`Recogniser`.

    The partial hypotheses come from a decoder that normalises the cepstra with a running mean
    (all it can know mid-utterance), which starts from a generic mean. So the first utterance
    (of at least 0.5 s) takes a second pass, as PocketSphinx's batch mode: a decoder reads the
    whole utterance with its own mean, its lattice gives the n-best list, and its mean starts the
    running one from then on; later utterances' final hypotheses and n-best lists come from the
    first decoder's lattice (no second pass: the reply is not delayed).

    Args:
        decoder: A configured ``pocketsphinx.Decoder`` (live normalisation) for partials.
        final: One with batch normalisation for the final hypotheses.
        stable_after: Partial hypotheses that must agree before a word is added.
        words: The vocabulary, when the decoders were built with kille's language model.
        judge: Whether the parser understands a hypothesis (see :data:`NOT_UNDERSTOOD`).
    """

    def __init__(
        self,
        decoder: Any,
        final: Any,
        stable_after: int = STABLE_AFTER,
        words: frozenset[str] | None = None,
        judge: Callable[[str], bool] | None = None,
    ) -> None:
        self.decoder = decoder
        self.final = final
        self.stable_after = stable_after
        self.words = words
        self.judge = judge
        self._warm = False
        self._utterance: _Utterance | None = None

    @classmethod
    def stock(cls) -> SphinxRecogniser:
        """The wheel's general US English language model and full dictionary."""
        return cls(_decoder(cmn="live"), _decoder(cmn="batch"))

    @classmethod
    def for_sentences(
        cls, sentences: Sequence[str], pronouncer: Pronouncer | None = None
    ) -> tuple[SphinxRecogniser, list[str]]:
        """A recogniser biased to these sentences: a trigram model of them and a dictionary of
        just their words (see :meth:`for_model`)."""
        return cls.for_model(LanguageModel(tuple(sentences)), pronouncer)

    @classmethod
    def for_model(
        cls,
        model: LanguageModel,
        pronouncer: Pronouncer | None = None,
        judge: Callable[[str], bool] | None = None,
    ) -> tuple[SphinxRecogniser, list[str]]:
        """A recogniser of a class-based model: its n-grams, a class definition per class
        (members equally likely) and a dictionary of just its words.

        Args:
            model: The sentences and classes.
            pronouncer: Pronunciations (default: the CMU dictionary, then espeak-ng).
            judge: Whether a hypothesis is understood (the parser); see :data:`NOT_UNDERSTOOD`.

        Returns:
            The recogniser, and one message per word it cannot pronounce (sentences with such a
            word, and class members, are left out of the model).
        """
        pronouncer = pronouncer or Pronouncer()
        words = {w for line in model.lines for w in line.split() if not is_tag(w)}
        entries, problems = _pronunciations(words, pronouncer)
        members: dict[str, dict[str, tuple[str, ...]]] = {}
        for name, forms in model.classes.items():
            members[name], missing = _member_pronunciations(name, forms, pronouncer)
            problems += missing
        shares = {
            name: {_member_token(form, name): w for form, w in found.items()}
            for name, found in model.shares.items()
        }
        lines = [
            line
            for line in model.lines
            if all(w in entries or (is_tag(w) and members.get(w[1:-1])) for w in line.split())
        ]
        with tempfile.TemporaryDirectory(prefix="kille-speech-") as folder:
            files = _model_files(Path(folder), lines, members, entries, model.weights, shares)
            live, final = _decoder(cmn="live", **files), _decoder(cmn="batch", **files)
        heard = set(entries) | {_word_of(t) for found in members.values() for t in found}
        return cls(live, final, words=frozenset(heard), judge=judge), problems

    def start(self) -> None:
        """Begin an utterance."""
        self.decoder.start_utt()
        self._utterance = _Utterance(Stabiliser(self.stable_after))

    def feed(self, samples: np.ndarray) -> list[WordEdit]:
        """Decode more audio; the word edits its partial hypothesis causes."""
        utterance = self._require()
        began = time.process_time()
        data = np.asarray(samples, np.int16).tobytes()
        self.decoder.process_raw(data, False, False)
        utterance.audio.append(data)
        hypothesis = self.decoder.hyp()
        edits = utterance.stabiliser.update(_words(hypothesis.hypstr if hypothesis else ""))
        utterance.cpu += time.process_time() - began
        utterance.samples += len(samples)
        utterance.edits += edits
        return edits

    def finish(self) -> Recognition:
        """End the utterance: the n-best list, and the edits that bring the words to its best."""
        utterance = self._require()
        began = time.process_time()
        self.decoder.end_utt()
        decoder = self.decoder
        if not self._warm and utterance.samples >= WARM_SAMPLES:
            decoder = self.final
            decoder.start_utt()
            decoder.process_raw(b"".join(utterance.audio), False, True)
            decoder.end_utt()
            self.decoder.set_cmn(decoder.get_cmn(False))
            self._warm = True
        nbest = self._nbest(decoder)
        closing = tuple(utterance.stabiliser.finish(nbest[0][0].split() if nbest else []))
        utterance.cpu += time.process_time() - began
        self._utterance = None
        edits = (*utterance.edits, *closing)
        return Recognition(tuple(nbest), edits, utterance.samples / RATE, utterance.cpu, closing)

    def recognise(self, samples: np.ndarray, chunk: int = 1600) -> Recognition:
        """A whole utterance, fed in chunks as a stream delivers it."""
        self.start()
        for piece in chunks(samples, chunk):
            self.feed(piece)
        return self.finish()

    def recognise_whole(self, samples: np.ndarray) -> Recognition:
        """A whole recording in the final pass only (no partial words): evaluation offline."""
        began = time.process_time()
        self.final.start_utt()
        self.final.process_raw(np.asarray(samples, np.int16).tobytes(), False, True)
        self.final.end_utt()
        nbest = self._nbest(self.final)
        return Recognition(tuple(nbest), (), len(samples) / RATE, time.process_time() - began)

    def _require(self) -> _Utterance:
        if self._utterance is None:
            raise SpeechError("the recogniser was not started: call start() first")
        return self._utterance

    def _nbest(self, decoder: Any) -> list[tuple[str, float]]:
        """The lattice's hypotheses with probabilities (the decoder's best one always first)."""
        logmath = decoder.get_logmath()
        best = decoder.hyp()
        scores: dict[str, float] = {}
        if best is not None and _words(best.hypstr):
            scores[" ".join(_words(best.hypstr))] = -math.inf
        for hypothesis in _first(decoder.nbest(), NBEST):
            if hypothesis is None:
                continue
            text = " ".join(_words(hypothesis.hypstr))
            if text and hypothesis.score > 0:
                score = float(logmath.log(hypothesis.score))
                scores[text] = max(scores.get(text, -math.inf), score)
        nbest = _probabilities(scores)
        return nbest if self.judge is None else rescore(nbest, self.judge)


def _probabilities(scores: dict[str, float]) -> list[tuple[str, float]]:
    """Softmax of the scaled scores; a best hypothesis missing from the lattice's list gets
    the top score."""
    if not scores:
        return []
    top = max(scores.values())
    if top == -math.inf:
        return [(next(iter(scores)), 1.0)]
    first = next(iter(scores))
    scores[first] = max(scores[first], top)
    weights = {text: math.exp((s - top) * SCORE_SCALE) for text, s in scores.items()}
    total = sum(weights.values())
    ranked = sorted(((t, w / total) for t, w in weights.items()), key=lambda item: -item[1])
    if ranked[0][0] != first:
        ranked.sort(key=lambda item: item[0] != first)
    floored = ((text, math.floor(p * 1e4) / 1e4) for text, p in ranked)
    return [(text, p) for text, p in floored if p >= MIN_PROBABILITY]


def rescore(
    nbest: Sequence[tuple[str, float]], judge: Callable[[str], bool]
) -> list[tuple[str, float]]:
    """An n-best list reweighted by a judge: hypotheses it does not understand keep
    :data:`NOT_UNDERSTOOD` of their probability; renormalised to the same total, the most
    probable first, those below :data:`MIN_PROBABILITY` then left out."""
    weights = [(text, p * (1.0 if judge(text) else NOT_UNDERSTOOD)) for text, p in nbest]
    total = sum(p for _, p in weights) or 1.0
    mass = sum(p for _, p in nbest)
    ranked = sorted(((t, p / total * mass) for t, p in weights), key=lambda item: -item[1])
    kept = [(text, math.floor(p * 1e4) / 1e4) for text, p in ranked]
    return [(text, p) for text, p in kept if p >= MIN_PROBABILITY]


def _first(items: Iterable[Any], count: int) -> list[Any]:
    out: list[Any] = []
    for item in items:
        if len(out) == count:
            break
        out.append(item)
    return out


def _words(hypothesis: str) -> list[str]:
    """The words of a hypothesis: fillers and alternative-pronunciation marks removed, class
    members (``teddy_bear:noun``) as their words."""
    tokens = (re.sub(r"\(\d+\)$", "", token) for token in hypothesis.split())
    return [w for token in tokens if not _FILLER.match(token) for w in _word_of(token).split()]


def _word_of(token: str) -> str:
    """A dictionary token's words: ``teddy_bear:noun`` → ``teddy bear``."""
    return token.split(":", 1)[0].replace("_", " ")


def _member_token(form: str, name: str) -> str:
    """A class member's dictionary token (in-class words must differ from the others)."""
    return f"{form.replace(' ', '_')}:{name}"


def _member_pronunciations(
    name: str, forms: Sequence[str], pronouncer: Pronouncer
) -> tuple[dict[str, tuple[str, ...]], list[str]]:
    """A class's members' tokens with their pronunciations, and a message per member without."""
    found: dict[str, tuple[str, ...]] = {}
    problems: list[str] = []
    for form in forms:
        try:
            parts = [pronounce(pronouncer, word) for word in form.split()]
        except SpeechError as error:
            problems.append(error.message)
            continue
        joined = (" ".join(p) for p in itertools.product(*parts))
        found[_member_token(form, name)] = tuple(itertools.islice(joined, VARIANTS))
    return found, problems


def _model_files(
    folder: Path,
    lines: Sequence[str],
    members: dict[str, dict[str, tuple[str, ...]]],
    entries: dict[str, tuple[str, ...]],
    weights: Mapping[str, float],
    shares: Mapping[str, Mapping[str, float]],
) -> dict[str, Any]:
    """The model's files in a folder (ARPA n-grams, class definitions, their control file, the
    dictionary) as PocketSphinx options."""
    model, dictionary = folder / "kille.arpa", folder / "kille.dict"
    model.write_text(weighted(arpa_model(lines), {tag(n): w for n, w in weights.items()}), "utf-8")
    every = dict(entries)
    for found in members.values():
        every |= found
    dictionary.write_text(_dictionary_text(every), "utf-8")
    if not any(members.values()):
        return {"lm": str(model), "dict": str(dictionary), **DECODER_OPTIONS}
    definitions, tags = [], []
    for name, found in members.items():
        if found:
            path = folder / f"{name}.classdef"
            path.write_text(_class_text(name, list(found), shares.get(name, {})), "utf-8")
            definitions.append(str(path))
            tags.append(tag(name))
    control = folder / "kille.lmctl"
    control.write_text(
        f"{{ {' '.join(definitions)} }}\n{model} kille {{ {' '.join(sorted(tags))} }}\n", "utf-8"
    )
    return {"lmctl": str(control), "lmname": "kille", "dict": str(dictionary), **DECODER_OPTIONS}


def _class_text(name: str, tokens: Sequence[str], shares: Mapping[str, float]) -> str:
    """A class definition: members as likely as their shares say (alike when not given)."""
    total = sum(shares.get(token, 1.0) for token in tokens)
    body = "".join(f"{token} {shares.get(token, 1.0) / total:.8g}\n" for token in tokens)
    return f"LMCLASS {tag(name)}\n{body}END {tag(name)}\n"


def _pronunciations(
    words: Iterable[str], pronouncer: Pronouncer
) -> tuple[dict[str, tuple[str, ...]], list[str]]:
    """Pronunciations of the words, and a message per word without one."""
    entries: dict[str, tuple[str, ...]] = {}
    problems: list[str] = []
    for word in sorted(set(words)):
        try:
            entries[word] = pronounce(pronouncer, word)
        except SpeechError as error:
            problems.append(error.message)
    return entries, problems


def pronounce(pronouncer: Pronouncer, word: str) -> tuple[str, ...]:
    """A word's pronunciations; a hyphenated word ("shoe-box") is its parts' first ones joined."""
    if "-" in word and not pronouncer.known(word):
        return (" ".join(pronouncer.pronounce(part)[0] for part in word.split("-") if part),)
    return pronouncer.pronounce(word)


def _dictionary_text(entries: dict[str, tuple[str, ...]]) -> str:
    lines = []
    for word, prons in entries.items():
        lines += [f"{word}{'' if i == 0 else f'({i + 1})'} {p}" for i, p in enumerate(prons)]
    return "\n".join(lines) + "\n"


def _decoder(**config: Any) -> Any:
    """A PocketSphinx decoder (the wheel's acoustic model), quiet unless something fails."""
    try:
        from pocketsphinx import Decoder
    except ImportError:
        raise SpeechError("speech needs PocketSphinx: pip install 'kille[speech]'") from None
    try:
        return Decoder(loglevel="ERROR", **config)
    except (RuntimeError, ValueError) as error:
        raise SpeechError(f"PocketSphinx could not start: {error}") from None
