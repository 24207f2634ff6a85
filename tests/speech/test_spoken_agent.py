"""Spoken turns into the agent: words added and revoked reach the parser and the searches, the
n-best list becomes a_u; the console hears recordings."""

from __future__ import annotations

import io
import shutil
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from kille.agent.agent import RULES, Agent
from kille.agent.console import AgentConsole
from kille.agent.speech import SpokenSession
from kille.backends.registry import open_backend
from kille.cli import main
from kille.parser.events import EntityOpened
from kille.speech.audio import write_wav
from kille.speech.increments import WordEdit
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.recogniser import Recognition
from kille.speech.synthesis import cached_speech


class Scripted:
    """A recogniser whose edits and n-best list are given (the Recogniser protocol)."""

    def __init__(self, edits: list[WordEdit], closing: list[WordEdit], nbest: dict[str, float]):
        self.edits, self.closing, self.nbest = edits, closing, nbest
        self.fed = 0

    def start(self) -> None:
        self.fed = 0

    def feed(self, samples: np.ndarray) -> list[WordEdit]:
        self.fed += 1
        return [self.edits[self.fed - 1]] if self.fed <= len(self.edits) else []

    def finish(self) -> Recognition:
        every = (*self.edits, *self.closing)
        return Recognition(tuple(self.nbest.items()), every, 1.0, 0.1, tuple(self.closing))


class Fixed(LexiconRecogniser):
    def __init__(self, recogniser: Scripted) -> None:
        super().__init__()
        self.fixed = recogniser

    def recogniser(self, lexicon):  # type: ignore[no-untyped-def]
        return self.fixed


@pytest.fixture
def agent() -> Iterator[Agent]:
    with open_backend("synthetic:tabletop") as camera:
        agent = Agent(camera, scans=2, told_of_changes=True).setup()
        yield agent


def add(word: str, position: int) -> WordEdit:
    return WordEdit("add", word, position)


def test_revoked_words_leave_the_parser(agent: Agent) -> None:
    agent.backend.show("cup-1")  # type: ignore[attr-defined]
    agent.notice_scene_change()
    edits = [add("this", 0), add("is", 1), add("a", 2), add("box", 3), WordEdit("revoke", "box", 3)]
    scripted = Scripted(edits, [add("cup", 3)], {"this is a cup": 0.7, "this is a box": 0.2})
    spoken = SpokenSession(agent, Fixed(scripted)).hear(np.zeros(16000 * 1, np.int16))
    assert spoken.turn.act == "Teach(cup)"
    assert spoken.turn.reply == "OK, I learned a cup."


def test_revoke_takes_back_searches(agent: Agent) -> None:
    for word in ("do", "you", "see", "a"):
        agent.hear(word)
    assert any(isinstance(e, EntityOpened) for e in agent.parser.events)
    agent.revoke()
    assert not any(isinstance(e, EntityOpened) for e in agent.parser.events)
    for word in ("the", "red", "object"):
        agent.hear(word)
    assert agent.end_utterance().act == "AskSee(def,[red],object)"
    agent.revoke()  # nothing heard: nothing to take back
    assert agent.say("What is this?").act == "AskWhat"


def test_nbest_becomes_the_user_act_distribution(agent: Agent) -> None:
    agent.backend.show("cup-1")  # type: ignore[attr-defined]
    agent.notice_scene_change()
    edits = [add("this", 0), add("is", 1), add("a", 2), add("cup", 3)]
    scripted = Scripted(edits, [], {"this is a cup": 0.6, "this is a cop": 0.3})
    SpokenSession(agent, Fixed(scripted)).hear(np.zeros(16000, np.int16))
    a_u = agent.system.query("a_u")
    assert a_u.prob("Teach(cup)") == pytest.approx(0.6, abs=0.01)
    assert a_u.prob("Teach(cop)") == pytest.approx(0.3, abs=0.01)


def test_the_nbest_utterances_are_u_u_beside_the_acts(agent: Agent) -> None:
    edits = [add("what", 0), add("is", 1), add("this", 2)]
    scripted = Scripted(edits, [], {"what is this": 0.7, "what is that": 0.2})
    SpokenSession(agent, Fixed(scripted)).hear(np.zeros(16000, np.int16))
    u_u, a_u = agent.system.query("u_u"), agent.system.query("a_u")
    assert u_u.prob("what is this") == pytest.approx(0.7, abs=0.01)
    assert u_u.prob("what is that") == pytest.approx(0.2, abs=0.01)
    assert a_u.prob("AskWhat") == pytest.approx(0.9, abs=0.01)


def test_a_domain_rule_reads_recognition_uncertainty_from_u_u(tmp_path: Path) -> None:
    rules = tmp_path / "rules"
    shutil.copytree(RULES.parent, rules)
    (rules / "doubt.yaml").write_text(
        """name: doubt
models:
  - id: doubt
    trigger: u_u
    rules:
      - id: check
        cases:
          - if: {var: u_u, equals: "this is a box"}
            then: {set: {doubt: box}}
""",
        encoding="utf-8",
    )
    kille = rules / "kille.yaml"
    kille.write_text(kille.read_text("utf-8").replace("imports:\n", "imports:\n  - doubt.yaml\n"))
    with open_backend("synthetic:tabletop") as camera:
        agent = Agent(camera, rules=kille, scans=2, told_of_changes=True).setup()
        camera.show("cup-1")  # type: ignore[attr-defined]
        agent.notice_scene_change()
        turn = agent.say_nbest({"this is a cup": 0.5, "this is a box": 0.4})
        assert turn.reply == "OK, I learned a cup."
        assert agent.system.query("doubt").prob("box") == pytest.approx(0.4, abs=0.01)
        agent.say("What is this?")
        assert agent.system.query("u_u").prob("what is this") == pytest.approx(1.0)


def test_real_speech_teaches_and_replies_are_spoken(agent: Agent) -> None:
    agent.backend.show("cup-1")  # type: ignore[attr-defined]
    agent.notice_scene_change()
    said: list[str] = []
    session = SpokenSession(agent, speak=said.append)
    spoken = session.hear(cached_speech("festival:kal_diphone", "This is a cup."))
    assert spoken.recognition.text == "this is a cup"
    assert said == ["OK, I learned a cup."]


def test_console_hears_recordings(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write_wav(tmp_path / "what.wav", cached_speech("festival:kal_diphone", "What is this?"))
    replies = tmp_path / "replies"
    import sys

    stdin = sys.stdin
    sys.stdin = io.StringIO(f":show cup-1\n:hear {tmp_path / 'what.wav'}\n:hear nope.wav\n")
    try:
        code = main(["console", "--speech", str(tmp_path / "what.wav"), "--say-to", str(replies)])
    finally:
        sys.stdin = stdin
    out = capsys.readouterr().out
    assert code == 0
    assert out.count("heard: what is this") == 2
    assert "kille: I do not know any objects yet" in out
    assert "error: nope.wav: cannot read the audio" in out
    assert sorted(p.name for p in replies.iterdir())[:2] == ["reply-001.wav", "reply-002.wav"]


def test_no_microphone_is_said_clearly() -> None:
    from kille.errors import SpeechError
    from kille.speech.devices import Microphone

    try:
        blocks = Microphone()
    except SpeechError as error:
        assert "sound input device" in str(error) or "PortAudio" in str(error)
    else:  # a machine with a microphone: blocks of 100 ms arrive
        assert len(next(iter(blocks))) == 1600


def test_console_with_a_scripted_stream(agent: Agent) -> None:
    out = io.StringIO()
    console = AgentConsole(agent, out, lambda spec: agent.backend)
    console.session = SpokenSession(agent, note=console.note)
    silence = np.zeros(8000, np.int16)
    speech = cached_speech("festival:kal_diphone", "Where are the objects?")
    console.listen(iter([silence, speech, silence, silence, silence, silence]))
    assert "heard: where are the objects" in out.getvalue()


def test_a_new_noun_is_taught_by_voice_and_heard_from_then_on(agent: Agent) -> None:
    agent.backend.show("cup-1")  # type: ignore[attr-defined]
    agent.notice_scene_change()
    notes: list[str] = []
    session = SpokenSession(agent, LexiconRecogniser(open_nouns=True), note=notes.append)
    assert "stapler" not in agent.parser.lexicon.nouns
    spoken = session.hear(cached_speech("festival:kal_diphone", "This is a stapler."))
    assert spoken.turn.act == "Teach(stapler)"
    assert spoken.turn.reply == "OK, I learned a stapler."
    assert "stapler" in agent.parser.lexicon.nouns
    asked = session.hear(cached_speech("festival:kal_diphone", "Is this a stapler?"))
    assert asked.recognition.text == "is this a stapler"
    assert notes == []


def test_early_feedback_is_said_while_the_utterance_is_heard(agent: Agent) -> None:
    words = ["do", "you", "see", "the", "purple", "object"]
    edits = [add(word, index) for index, word in enumerate(words)]
    scripted = Scripted(edits, [], {"do you see the purple object": 0.9})
    said: list[tuple[str, int]] = []
    session = SpokenSession(agent, Fixed(scripted), early=lambda r: said.append((r, scripted.fed)))
    spoken = session.hear(np.zeros(16000, np.int16))
    assert said == [("I do not see any purple object.", 5)]  # at "purple", not at the end
    assert spoken.early == ("I do not see any purple object.",)
    assert spoken.turn.reply is not None
