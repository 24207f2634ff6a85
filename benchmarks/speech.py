"""Speech: word error rate and dialogue-act accuracy of recognition on speech synthesised by
festival (HTS and diphone US English voices) and espeak-ng (two voices), white noise at 30 dB,
with kille's language model and with PocketSphinx's stock one beside it; real-time factor on one
core (CPU time of the decoding thread over the audio's duration); revokes per utterance; end of
speech to the first sample of the reply; Debian's human recordings (pocketsphinx-testdata).

    python benchmarks/speech.py [--voices SPEC ...] [--stock-voices SPEC ...] [--snr DB]
                                [--corpus FILE ...] [--models kille stock] [--no-latency]
                                [--seen-voices SPEC ...] [--audio-cache DIR]

The corpus is every tutor utterance of scenarios/*.yaml (the games) and of the conversation
corpus (tests/conversation/corpus.yaml), plus any --corpus files (scenarios, or text files with
one utterance a line). Its held-out part (the utterances whose pattern, nouns and adjectives
read as classes, language_model.held_out keeps out of the model's training sentences) gives
the figures; the seen part is measured beside it for the --seen-voices. Targets, kille's model
on the festival voices: WER <= 10 %, right act >= 90 %; real-time factor <= 0.3; median latency
<= 300 ms.
"""

from __future__ import annotations

import argparse
import hashlib
import re
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from kille.agent.agent import Agent
from kille.agent.speech import SpokenSession
from kille.backends.registry import open_backend
from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon
from kille.speech.audio import add_noise, chunks, read_wav
from kille.speech.language_model import abstract, held_out, normalise, vocabulary_of
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.recogniser import SphinxRecogniser
from kille.speech.scoring import word_error_rate
from kille.speech.synthesis import Espeak, cached_speech

ROOT = Path(__file__).resolve().parent.parent
VOICES = (
    "festival:cmu_us_slt_arctic_hts",
    "festival:kal_diphone",
    "espeak:en-us",
    "espeak:en-us+f3@140",
)
TESTDATA = Path("/usr/share/pocketsphinx/test/data")
CONVERSATION = ROOT / "tests" / "conversation" / "corpus.yaml"


def corpus(extra: list[Path]) -> list[str]:
    """The tutor's utterances of the scenarios, the conversation corpus and extra files, each
    once."""
    texts: list[str] = []
    for path in [*sorted((ROOT / "scenarios").glob("*.yaml")), CONVERSATION, *extra]:
        if path.suffix in (".yaml", ".yml"):
            data = yaml.safe_load(path.read_text("utf-8")) or {}
            texts += [str(s["user"]) for s in data.get("steps", []) if "user" in s]
            texts += [str(u["say"]) for u in data.get("utterances", []) if "say" in u]
        else:
            texts += [line.strip() for line in path.read_text("utf-8").splitlines() if line.strip()]
    return list(dict.fromkeys(texts))


def split(texts: list[str]) -> tuple[list[str], list[str]]:
    """The held-out and the seen utterances (by their pattern over the packaged lexicon)."""
    vocabulary = vocabulary_of(Lexicon.default())
    held = [t for t in texts if held_out(abstract(normalise(t), vocabulary))]
    return held, [t for t in texts if t not in held]


def taught_lexicon(texts: list[str]) -> Lexicon:
    """The packaged lexicon with the nouns the corpus teaches ("This is an apple." in
    taught-nouns.yaml), as the lexicon stands once those games have been played."""
    lexicon = Lexicon.default()
    for text in texts:
        IncrementalParser(lexicon).parse(text)
    return lexicon


def act_of(text: str, lexicon: Path) -> str:
    """The canonical dialogue act the parser gives a text, with a fresh copy of a lexicon."""
    return str(IncrementalParser(Lexicon.load(lexicon)).parse(text)[-1][1][-1].act)


AUDIO_CACHE: Path | None = None
"""A folder keeping synthesised utterances between runs (--audio-cache), or None."""


def spoken(voice: str, text: str) -> np.ndarray:
    """The text said by the voice, from the audio cache when it holds it."""
    if AUDIO_CACHE is None:
        return cached_speech(voice, text)
    path = AUDIO_CACHE / f"{hashlib.md5(f'{voice}|{text}'.encode()).hexdigest()}.npy"
    if not path.exists():
        AUDIO_CACHE.mkdir(parents=True, exist_ok=True)
        np.save(path, cached_speech(voice, text))
    return np.load(path)


def evaluate(
    recogniser: SphinxRecogniser, voice: str, texts: list[str], snr: float, lexicon: Path
) -> dict:
    """WER, act accuracy, real-time factor and revokes of one model on one voice."""
    pairs, right, cpu, seconds, revokes = [], 0, 0.0, 0.0, 0
    for index, text in enumerate(texts):
        samples = add_noise(spoken(voice, text), snr, seed=index)
        recognition = recogniser.recognise(samples)
        pairs.append((normalise(text), recognition.text))
        right += act_of(text, lexicon) == act_of(recognition.text, lexicon)
        cpu, seconds = cpu + recognition.cpu, seconds + recognition.seconds
        revokes += recognition.revokes
    return {
        "wer": word_error_rate(pairs),
        "acts": right / len(texts),
        "rtf": cpu / seconds,
        "revokes": revokes / len(texts),
    }


def latencies(voice: str, snr: float) -> list[tuple[float, float]]:
    """End of speech to the first sample of the reply, for each turn of the spoken tutorial:
    the recogniser's last block and final pass, the agent's turn (grounding, rules, perception)
    and espeak-ng until its first audio sample; wall time, and this process's CPU time plus
    espeak-ng's wall time (what the figure is on an idle core)."""
    steps = yaml.safe_load((ROOT / "scenarios" / "spoken-tutorial.yaml").read_text("utf-8"))
    speaker, out = Espeak(), []
    with open_backend("synthetic:tabletop") as camera:
        agent = Agent(camera, scans=5, told_of_changes=True).setup()
        session = SpokenSession(agent)
        recogniser = session.models.recogniser(agent.parser.lexicon)
        for step in steps["steps"]:
            if "show" in step:
                camera.show(None if step["show"] in (None, "none") else step["show"])  # type: ignore[attr-defined]
                agent.notice_scene_change()
            if "move" in step:
                pose = camera.pose(step["move"]["id"])  # type: ignore[attr-defined]
                delta = [t - p for t, p in zip(step["move"]["to"], pose.position, strict=True)]
                camera.move(step["move"]["id"], *delta)  # type: ignore[attr-defined]
                agent.notice_scene_change()
            if "user" not in step:
                continue
            pieces = chunks(add_noise(spoken(voice, step["user"]), snr, seed=1))
            recogniser.start()
            for piece in pieces[:-1]:
                session_sink(agent, recogniser.feed(piece))
            began, cpu = time.perf_counter(), time.process_time()
            session_sink(agent, recogniser.feed(pieces[-1]))
            recognition = recogniser.finish()
            session_sink(agent, recognition.closing)
            nbest = dict(recognition.nbest)
            others = {t: p for t, p in nbest.items() if t != recognition.text}
            turn = agent.end_utterance(recognition.text, others, nbest.get(recognition.text, 1))
            cpu = time.process_time() - cpu
            first = speaker.first_sample(turn.reply or "Sorry.")
            out.append((time.perf_counter() - began, cpu + first))
    return out


def session_sink(agent: Agent, edits) -> None:  # type: ignore[no-untyped-def]
    """Word edits to the agent, as SpokenSession passes them."""
    for edit in edits:
        agent.hear(edit.word) if edit.kind == "add" else agent.revoke()


def human_recordings(recogniser: SphinxRecogniser) -> tuple[float, int]:
    """WER on pocketsphinx-testdata's human recordings (cards, librivox, go forward)."""
    pairs = []
    for listing in (
        TESTDATA / "cards" / "cards.transcription",
        TESTDATA / "librivox" / "transcription",
    ):
        for line in listing.read_text().splitlines():
            found = re.match(r"<s>(.*)</s>\s*\((.*)\)", line)
            if found:
                audio = read_wav(listing.parent / f"{found.group(2)}.wav")
                pairs.append((found.group(1).strip(), recogniser.recognise(audio).text))
    raw = np.frombuffer((TESTDATA / "goforward.raw").read_bytes(), np.int16)
    pairs.append(("go forward ten meters", recogniser.recognise(raw).text))
    return word_error_rate(pairs), len(pairs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--voices", nargs="*", default=list(VOICES))
    parser.add_argument("--snr", type=float, default=30.0, help="noise, dB SNR (30)")
    parser.add_argument("--corpus", nargs="+", type=Path, default=[])
    parser.add_argument(
        "--stock-voices", nargs="*", default=list(VOICES[:2]), help="voices for the stock model"
    )
    parser.add_argument("--models", nargs="+", default=["kille", "stock"])
    parser.add_argument("--no-latency", action="store_true", help="skip the latency figure")
    parser.add_argument(
        "--seen-voices", nargs="*", default=list(VOICES[:2]), help="voices for the seen part"
    )
    parser.add_argument("--audio-cache", type=Path, help="keep synthesised audio in this folder")
    args = parser.parse_args()
    global AUDIO_CACHE
    AUDIO_CACHE = args.audio_cache
    texts = corpus(args.corpus)
    held, seen = split(texts)
    print(
        f"corpus: {len(texts)} utterances, {len(held)} held out, {len(seen)} of patterns in the"
        f" model's training text; noise {args.snr:g} dB SNR"
    )
    lexicon = taught_lexicon(texts)
    saved = Path(tempfile.mkdtemp(prefix="kille-bench-")) / "lexicon.yaml"
    lexicon.save(saved)
    taught = sorted(set(lexicon.nouns) - set(Lexicon.default().nouns))
    print(f"lexicon: the packaged one and the nouns the corpus teaches ({', '.join(taught)})")
    models = {
        name: LexiconRecogniser(stock=name == "stock").recogniser(lexicon) for name in args.models
    }
    print(
        f"{'voice':34} {'model':6} {'part':5} {'WER':>6} {'right act':>9} {'RTF':>5}"
        f" {'revokes/utt':>11}"
    )
    for voice in args.voices:
        for name, recogniser in models.items():
            if name == "stock" and voice not in args.stock_voices:
                continue
            parts = [("held", held)]
            if name == "kille" and voice in args.seen_voices:
                parts.append(("seen", seen))
            for part, chosen in parts:
                r = evaluate(recogniser, voice, chosen, args.snr, saved)
                print(
                    f"{voice:34} {name:6} {part:5} {r['wer']:6.1%} {r['acts']:9.1%}"
                    f" {r['rtf']:5.2f} {r['revokes']:11.2f}",
                    flush=True,
                )
    if not args.no_latency:
        times = latencies("festival:kal_diphone", args.snr)
        for label, values in (("wall", [w for w, _ in times]), ("CPU", [c for _, c in times])):
            print(
                f"end of speech -> first reply sample (spoken tutorial, {len(times)} turns),"
                f" {label}: median {statistics.median(values) * 1e3:.0f} ms,"
                f" max {max(values) * 1e3:.0f} ms"
            )
    for name, recogniser in models.items():
        wer, count = human_recordings(recogniser)
        print(f"pocketsphinx-testdata human recordings ({count}), {name} model: WER {wer:.1%}")


if __name__ == "__main__":
    main()
