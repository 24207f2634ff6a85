"""The KILLE agent: the wiring the paper's ROSDial and Kille Core do.

One turn: the tutor's words go one by one to the incremental parser, whose events start and narrow
visual searches at once (:class:`~kille.agent.grounding.Grounder`); when the utterance ends, what
the searches found and the dialogue act (``a_u``) enter the information state; the dialogue rules
fire, the planner chooses an action (``a_m``), :class:`~kille.agent.actions.PerceptionActions`
carries it out on perception and writes the results back as facts; more rules fire, and the reply
is the system utterance variable (``u_m``). Every word of a reply is written in the YAML rules.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path

from kille.agent.actions import USER_ACT, USER_UTTERANCE, PerceptionActions, write_facts
from kille.agent.grounding import Grounder, GroundingResult, listed_count, phrase_of, said_part
from kille.agent.instructions import Carrier, InstructionActions, scene_carrier
from kille.backends.base import SCENE_CONTROL, Backend
from kille.engine import DialogueSystem, Module, load_domain
from kille.engine.recorder import ReplyRecorder
from kille.engine.values import parse_value
from kille.errors import KilleError, ModelFileError, ParseError, PerceptionError
from kille.frame import RGBDFrame
from kille.memory_folder import MANIFEST_FILE, MemoryFolder
from kille.parser.events import (
    EntityOpened,
    Event,
    HeadNoun,
    ModifierAttached,
    UtteranceComplete,
)
from kille.parser.incremental import IncrementalParser, words_of
from kille.parser.lexicon import Lexicon
from kille.parser.logical_form import Constraint, Description, DialogueAct, not_understood
from kille.perception.learned_nouns import LearnedNouns, NounRecogniser
from kille.perception.model_files import MEMORY_FILE
from kille.perception.perceiver import Perception
from kille.perception.visual_search import AMBIGUOUS, SearchManager

RULES = Path(str(resources.files("kille.dialogue_rules").joinpath("kille.yaml")))
"""The dialogue rules of the paper's games."""


LEXICON_FILE = "lexicon.yaml"
"""The lexicon (with the nouns taught) in a memory folder."""

DEFAULT_SCANS = 5
"""Consecutive scans per observation. The paper averages over 10; on the synthetic scene a scan
costs about 40 ms (rendering, segmentation, SIFT), and 5 keep the median reply within 250 ms."""

RECENT_FRAMES = 10
"""Frames of an unchanged scripted scene the agent keeps (the paper's 10 scans)."""

MAX_WORDS = 60
"""Longer utterances are not parsed: nobody teaches a robot in 60 words, and a flood of text
must not stall the session."""

_SAFE_ACT = re.compile(r"^[\w\s,()\[\]'\-]*$")

RETARGETED = frozenset({"AskWhere", "AskSee", "AskExists", "Count", "AskAttribute", "AskWhat",
                        "AskProperty"})  # fmt: skip
"""Questions "And the box?" (``AskAgain``) asks again about another object."""


@dataclass(frozen=True)
class Turn:
    """One exchange.

    Attributes:
        user: What the tutor said (None for a turn the agent takes on its own).
        act: The dialogue act the utterance became (None for the agent's own turns).
        replies: What the agent said, in order (usually one).
    """

    user: str | None
    act: str | None
    replies: tuple[str, ...]

    @property
    def reply(self) -> str | None:
        """The last thing said this turn, or None."""
        return self.replies[-1] if self.replies else None


class Agent:
    """A tutor's conversation partner: a backend, perception, the parser and the engine.

    Building an agent only configures it; :meth:`setup` loads what was learned and the rules and
    starts the dialogue system (``Agent(camera).setup()``). The parts are passed in, with the
    in-process ones as defaults; the distributed dialogue node passes remote ones.

    Args:
        backend: An open backend (the agent does not close it; see :meth:`switch_backend`).
        rules: The dialogue domain (YAML or OpenDial XML).
        memory: A folder learned models are loaded from and saved to after every learning event,
            or None to keep them in memory only.
        scans: Consecutive scans per observation.
        told_of_changes: The caller calls :meth:`notice_scene_change` after every change to a
            scene under its control (the scenario runner and the console do), so the frames
            read since the last change still show the scene and are used again.
        perception: The perception the actions run on (default: a fresh :class:`Perception`,
            loaded from ``memory`` by :meth:`setup`).
        lexicon: The parser's lexicon (default: the one in ``memory``, else the bundled one).
        actions: The engine module that carries out the planner's perception actions (default:
            :class:`PerceptionActions` on ``perception``).
        nouns: What checks taught nouns in visual searches (default: :class:`LearnedNouns` of
            ``perception``).
    """

    def __init__(
        self,
        backend: Backend,
        rules: str | Path = RULES,
        memory: str | Path | None = None,
        scans: int = DEFAULT_SCANS,
        told_of_changes: bool = False,
        *,
        perception: Perception | None = None,
        lexicon: Lexicon | None = None,
        actions: Module | None = None,
        nouns: NounRecogniser | None = None,
        carrier: Carrier | None = None,
        salvage: bool = False,
    ) -> None:
        self.backend = backend
        self.salvage = salvage
        self.skipped: list[Path] = []
        """Damaged memory files the last load skipped (with ``salvage``)."""
        self.rules = Path(rules)
        self.told_of_changes = told_of_changes
        self.memory = Path(memory) if memory is not None else None
        self.perception = perception if perception is not None else Perception()
        self.lexicon = lexicon
        self.searches = SearchManager(
            learned=nouns if nouns is not None else LearnedNouns(self.perception)
        )
        self.actions = actions or PerceptionActions(self.perception, self.frames, self.save, scans)
        self.instructions = InstructionActions(
            carrier or scene_carrier(lambda: self.backend, self._frames_stale)
        )
        self.recorder = ReplyRecorder()
        self._outcomes = _PerceptWatch()
        self.parser: IncrementalParser
        self.grounder: Grounder
        self.system: DialogueSystem
        self._recent: list[RGBDFrame] = []
        self._scene_changed = False
        self._heard = 0
        self._words: list[str] = []
        self._unresolved: DialogueAct | None = None
        self._last_question: DialogueAct | None = None
        self._early: set[str] = set()

    def setup(self) -> Agent:
        """Load what was learned from the memory folder and the rules, and start the dialogue
        system (its first reply, if any, is dropped); returns self.

        Raises:
            KilleError: A corrupt memory folder or lexicon, or a bad rules file.
        """
        lexicon = self.lexicon
        if self.memory is not None:
            folder = MemoryFolder(self.memory, self.salvage)
            remembered = read_lexicon(folder)
            self.perception.load(folder)
            self.skipped = list(folder.skipped)
            lexicon = lexicon if lexicon is not None else remembered
        self.parser = IncrementalParser(lexicon if lexicon is not None else Lexicon.default())
        self.grounder = Grounder(self.searches, self.parser, self.perception.in_focus)
        self.system = DialogueSystem(load_domain(self.rules))
        self.system.attach(self.actions)
        self.system.attach(self.instructions)
        self.system.attach(self.recorder)
        self.system.attach(self._outcomes)
        self.system.start()
        self.recorder.take(self.system)
        return self

    # ------------------------------------------------------------------ senses

    def frames(self, count: int) -> list[RGBDFrame]:
        """The latest ``count`` frames.

        Frames are read anew, except from a scene under the caller's control when the agent is
        told of its changes: then only the frames not yet read since the last change are read
        (as from a camera that keeps delivering frames, the agent has them when the tutor stops
        speaking).
        """
        count = max(count, 1)
        if not self._unchanged():
            self._recent = []
        missing = count - len(self._recent)
        self._recent += [self.backend.read() for _ in range(max(missing, 0))]
        self._recent = self._recent[-max(count, RECENT_FRAMES) :]
        self._scene_changed = False
        return self._recent[-count:]

    def frame(self) -> RGBDFrame:
        """The newest frame read, reading one when there is none yet."""
        return self._recent[-1] if self._recent else self.frames(1)[0]

    def current_frame(self) -> RGBDFrame | None:
        """The newest frame read while it still shows the scene (of a scene under the caller's
        control, unchanged since: the frame the next turn grounds on), else None."""
        return self._recent[-1] if self._recent and self._unchanged() else None

    def _unchanged(self) -> bool:
        """Whether the frames read so far still show the scene."""
        scripted = self.told_of_changes and SCENE_CONTROL in self.backend.capabilities
        return scripted and not self._scene_changed

    def _frames_stale(self) -> None:
        """The agent moved something: the frames read so far no longer show the scene."""
        self._scene_changed = True

    def switch_backend(self, backend: Backend) -> None:
        """Take frames from another open backend from now on."""
        self.backend = backend
        self._recent = []

    # ------------------------------------------------------------------ turns

    def say(self, text: str) -> Turn:
        """The tutor says ``text``; the agent answers (always: unreadable input gets a polite
        reply from the rules)."""
        for word in words_of(text):
            self._hear(word)
        return self.end_utterance(text)

    def say_nbest(self, hypotheses: Mapping[str, float]) -> Turn:
        """A recogniser's n-best list: the best hypothesis is heard word by word and grounded,
        the others are parsed, and ``a_u`` takes each act with its hypothesis' probability (the
        planner then weighs the actions by them).

        Raises:
            KilleError: The probabilities are negative or add up to more than 1.
        """
        if not hypotheses:
            return self.say("")
        if any(p < 0 for p in hypotheses.values()) or sum(hypotheses.values()) > 1 + 1e-6:
            raise KilleError("n-best probabilities must be at least 0 and add up to at most 1")
        best = max(hypotheses, key=lambda text: hypotheses[text])
        alternatives = {text: p for text, p in hypotheses.items() if text != best}
        for word in words_of(best):
            self._hear(word)
        return self.end_utterance(best, alternatives, hypotheses[best])

    def hear(self, word: str) -> tuple[str, ...]:
        """The next word of the tutor's utterance: parsed at once, its searches started and run
        on the newest frame. Returns what the agent says before the utterance ends (usually
        nothing): when a word leaves nothing to find ("the purple ..." with nothing purple in
        view), it says so at once, as the grounding paper's robot does."""
        events = self._hear(word)
        if not any(isinstance(e, ModifierAttached | HeadNoun) for e in events):
            return ()
        return self._early_feedback()

    def follow(self, words: Sequence[str], early: bool = True) -> tuple[str, ...]:
        """The utterance so far is ``words`` (a typist's or recogniser's latest hypothesis): the
        words heard that differ from it are taken back (:meth:`revoke`) and the rest heard, each
        as by :meth:`hear`. Returns the early feedback said meanwhile (none without ``early``:
        the utterance is about to end)."""
        kept = 0
        for heard, word in zip(self._words, words, strict=False):
            if heard != word:
                break
            kept += 1
        self.revoke(self._heard - kept)
        replies: list[str] = []
        for word in words[kept:]:
            if early:
                replies += self.hear(word)
            else:
                self._hear(word)
        return tuple(replies)

    def _hear(self, word: str) -> tuple[Event, ...]:
        self._heard += 1
        if self._heard > MAX_WORDS:
            return ()
        self._words.append(word)
        return self.grounder.add(word)

    def revoke(self, count: int = 1) -> int:
        """Take back the last ``count`` words heard (a recogniser revised its hypothesis; the
        console's ``:revoke``); returns how many were taken back. The searches are rebuilt."""
        taken = 0
        for _ in range(count):
            if self._heard > MAX_WORDS:
                self._heard -= 1
            elif self._words:
                self._heard -= 1
                self._words.pop()
                self.grounder.revoke()
            else:
                break
            taken += 1
        standing = {e.entity for e in self.parser.events if isinstance(e, EntityOpened)}
        self._early &= standing  # a description taken back may be said again
        return taken

    @property
    def words(self) -> tuple[str, ...]:
        """The words of the utterance heard so far (not yet ended)."""
        return tuple(self._words)

    def _early_feedback(self) -> tuple[str, ...]:
        """Run the searches on the newest frame; say so for each description that already
        finds nothing (once per utterance and description)."""
        try:
            missing = self.grounder.misses(self.frame())
        except PerceptionError:
            return ()
        replies: list[str] = []
        for description in missing:
            if description.entity in self._early:
                continue
            self._early.add(description.entity)
            write_facts(self.system, {"early_phrase": phrase_of(description)})
            self.system.add_content("early", "NothingFound")
            replies += self.recorder.take(self.system)
        return tuple(replies)

    def end_utterance(
        self,
        text: str | None = None,
        alternatives: Mapping[str, float] | None = None,
        confidence: float = 1.0,
    ) -> Turn:
        """The utterance is over: ground it, let the rules answer, return the reply.

        Args:
            text: The utterance as typed, for the turn's record.
            alternatives: Other hypotheses of the recogniser with their probabilities.
            confidence: The probability of the words heard.
        """
        words, self._words = self._words, []
        self._early = set()
        self._outcomes.seen = False
        grounding = self._asked_again(self._clarified(self._ground(words)))
        self._unresolved = grounding.act if grounding.outcome == AMBIGUOUS else None
        if grounding.act.kind in RETARGETED and grounding.act.arguments:
            self._last_question = grounding.act
        act = _safe(grounding.act) if self._heard <= MAX_WORDS else not_understood()
        self._heard = 0
        write_facts(self.system, self.grounder.facts(grounding) if act is grounding.act else {})
        acts = {str(act): confidence}
        heard = {" ".join(words): confidence}
        for alternative, probability in (alternatives or {}).items():
            other = str(_safe(self._parse(words_of(alternative)[:MAX_WORDS])))
            acts[other] = acts.get(other, 0.0) + probability
            said = " ".join(words_of(alternative))
            heard[said] = heard.get(said, 0.0) + probability
        self.system.add_contents({USER_UTTERANCE: _utterances(heard), USER_ACT: acts})
        replies = self.recorder.take(self.system)
        if not replies:
            self.system.add_content("unanswered", str(act))
            replies = self.recorder.take(self.system)
        self._outcome_kept()
        return Turn(text, str(act), replies)

    def _outcome_kept(self) -> None:
        """A perception outcome (``percept``) stands for the turn after it only: feedback
        ("yes", "no", "I said a book") answers what the agent just did, never an older turn."""
        if not self._outcomes.seen:
            self.system.add_content("percept", None)
            self.recorder.take(self.system)
        self._outcomes.seen = False

    def notice_scene_change(self) -> Turn:
        """Something changed in view: let the rules decide whether to look and speak.

        Call it after changing a synthetic scene: until then the agent may answer questions
        from the last frame it read.
        """
        self._scene_changed = True
        self.system.add_content("scene", "Changed")
        return Turn(None, None, self.recorder.take(self.system))

    def _ground(self, words: list[str]) -> GroundingResult:
        """Commit the utterance and run its searches; a frame vision cannot read (no table in
        view) gives the outcome ``no-view`` and the act parsed anew from the words."""
        try:
            return self.grounder.commit(self._grounding_frame())
        except PerceptionError:
            return GroundingResult(self._parse(words), (), None, "no-view")

    def _clarified(self, grounding: GroundingResult) -> GroundingResult:
        """An answer to the clarification question ("the one on the left") narrows the
        question that was ambiguous, which is grounded again."""
        selection = grounding.act
        if selection.kind != "Select" or self._unresolved is None:
            return grounding
        question = narrowed(self._unresolved, selection.referents[0])
        try:
            return self.grounder.ground_act(question, self.frame())
        except PerceptionError:
            return GroundingResult(question, (), None, "no-view")

    def _asked_again(self, grounding: GroundingResult) -> GroundingResult:
        """ "And the box?" asks the last question again, about the box."""
        again = grounding.act
        if again.kind != "AskAgain" or self._last_question is None:
            return grounding
        question = retargeted(self._last_question, again.referents[0])
        try:
            return self.grounder.ground_act(question, self.frame())
        except PerceptionError:
            return GroundingResult(question, (), None, "no-view")

    def _parse(self, words: list[str]) -> DialogueAct:
        """The act of an utterance, parsed apart from the incremental one (and its searches)."""
        trace = IncrementalParser(self.parser.lexicon).parse(" ".join(words))
        return next(e.act for e in trace[-1][1] if isinstance(e, UtteranceComplete))

    def _grounding_frame(self) -> RGBDFrame:
        """The newest frame (see :meth:`frames`) when the utterance refers to things, else the
        last one read (text without referents needs none)."""
        if any(isinstance(event, EntityOpened) for event in self.parser.events):
            return self.frames(1)[-1]
        return self.frame()

    # ------------------------------------------------------------------ memory

    def save(self) -> None:
        """Write what was learned (models and taught nouns) into the memory folder, if any."""
        if self.memory is not None:
            self.save_to(self.memory)

    def save_to(self, directory: str | Path) -> None:
        """Write what was learned into ``directory``, models and nouns in one step."""
        lexicon = self.parser.lexicon.dump().encode("utf-8")
        self.perception.save(MemoryFolder(directory), {LEXICON_FILE: lexicon})

    def load_from(self, directory: str | Path, salvage: bool = False) -> list[Path]:
        """Replace what was learned by the memory ``directory`` holds, once all of it was read;
        returns the damaged files skipped (only when ``salvage``).

        Raises:
            ModelFileError: The folder is missing, holds no memory, or a file of it is damaged
                or invalid; nothing was changed.
        """
        folder = MemoryFolder(directory, salvage)
        if not folder.directory.is_dir():
            raise ModelFileError("no such folder", path=folder.directory)
        if not folder.holds_memory():
            raise ModelFileError(
                f"holds no memory (no {MANIFEST_FILE}, {MEMORY_FILE} or {LEXICON_FILE})",
                path=folder.directory,
            )
        lexicon = read_lexicon(folder)  # read first: a failure below changes nothing
        self.perception.load(folder)  # replaces the models only once read whole
        self.parser.lexicon = lexicon if lexicon is not None else Lexicon.default()
        self.skipped = list(folder.skipped)
        return self.skipped


def read_lexicon(folder: MemoryFolder) -> Lexicon | None:
    """The memory's lexicon, checked; None when it has none (or salvaging skipped it).

    Raises:
        ModelFileError: The file is damaged or not a valid lexicon.
    """
    path = folder.directory / LEXICON_FILE
    data = folder.read(LEXICON_FILE)
    if data is None:
        return None
    try:
        return Lexicon.parse(data.decode("utf-8"), str(path))
    except UnicodeDecodeError as error:
        raise ModelFileError(f"cannot read: {error}", path=path) from error
    except ParseError as error:
        raise ModelFileError(
            error.message, path=error.path, line=error.line, column=error.column
        ) from error


def narrowed(question: DialogueAct, selection: Description) -> DialogueAct:
    """The question with its main referent narrowed by the selection's constraints."""
    main = question.referents[0]
    said = said_part(question)
    kept = len(said.modifiers)  # what is asked of it ("is this red?") stays last
    narrow = replace(
        main,
        modifiers=main.modifiers[:kept] + selection.modifiers + main.modifiers[kept:],
        relations=main.relations + selection.relations,
    )
    narrow_said = replace(
        said,
        modifiers=said.modifiers + selection.modifiers,
        relations=said.relations + selection.relations,
    )
    old, new = said.canonical(), narrow_said.canonical()
    arguments = tuple(argument.replace(old, new, 1) for argument in question.arguments)
    return DialogueAct(question.kind, arguments, (narrow, *question.referents[1:]))


def retargeted(question: DialogueAct, other: Description) -> DialogueAct:
    """The question asked about ``other`` instead of its main referent ("Where is the cup?" →
    "And the box?" → "Where is the box?"); properties asked about stay."""
    main = question.referents[0]
    if question.kind == "Count":
        other = replace(other, quantifier="existential", number="plural")
    asked: tuple[Constraint, ...] = ()
    if question.kind == "AskProperty":
        count = listed_count(question.arguments[1])
        asked = main.modifiers[len(main.modifiers) - count :]
        main = replace(main, modifiers=main.modifiers[: len(main.modifiers) - count])
    old, new = main.canonical(), other.canonical()
    arguments = tuple(argument.replace(old, new, 1) for argument in question.arguments)
    subject = replace(other, modifiers=other.modifiers + asked)
    return DialogueAct(question.kind, arguments, (subject, *question.referents[1:]))


class _PerceptWatch:
    """A module noting whether a turn gave a perception outcome (``percept`` updated)."""

    def __init__(self) -> None:
        self.seen = False

    def start(self, system: DialogueSystem) -> None:
        """Nothing seen yet."""
        self.seen = False

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Note an outcome."""
        if "percept" in updated:
            self.seen = True


def _utterances(heard: Mapping[str, float]) -> dict[str, float]:
    """The utterances heard as values of ``u_u``: those a domain file would read as another
    value (a number, a set, ``None``) left out, their probability going to None."""
    return {text: p for text, p in heard.items() if text and parse_value(text) == text}


def _safe(act: DialogueAct) -> DialogueAct:
    """The act, or NotUnderstood when its text holds characters a rule template would read as
    syntax (slots, wildcards, arithmetic)."""
    text = str(act)
    if _SAFE_ACT.match(text) and "*" not in text:
        return act
    return not_understood()
