"""``kille router`` and ``kille node camera|perception|dialogue|console``: kille's parts as
processes over Zenoh, in ROS 2's wire layout (``docs/distributed.md``)."""

from __future__ import annotations

import argparse
import queue
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kille.errors import KilleError
from kille.net.choices import DEPTH_ENCODINGS, DISTRO_NAMES, KEY_STYLES, MODES, TRANSPORTS

if TYPE_CHECKING:
    from kille.net.config import NetConfig
    from kille.net.session import Session

DEFAULT_ROUTER_ENDPOINT = "tcp/127.0.0.1:7447"
STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT)


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``router`` and ``node``."""
    router = subparsers.add_parser("router", help="run a Zenoh router for kille's processes")
    _network_options(router)
    router.set_defaults(handler=run_router)

    node = subparsers.add_parser("node", help="run one of kille's parts as a process")
    nodes = node.add_subparsers(dest="node", metavar="NODE", required=True)

    camera = nodes.add_parser("camera", help="publish a backend's frames as ROS 2 images")
    _network_options(camera)
    camera.add_argument("--backend", required=True, help="backend spec, e.g. synthetic:tabletop")
    camera.add_argument("--show", metavar="ID", help="first present this object (scene control)")
    camera.add_argument("--rate", type=float, default=30.0, help="frames per second (30)")
    camera.add_argument("--frames", type=int, help="stop after this many frames")
    camera.add_argument("--frame-id", default="kille_camera", help="header frame id")
    camera.add_argument(
        "--depth-encoding",
        choices=DEPTH_ENCODINGS,
        default=DEPTH_ENCODINGS[0],
        help=f"depth in metres (32FC1) or millimetres (16UC1); default {DEPTH_ENCODINGS[0]}",
    )
    camera.set_defaults(handler=run_camera)

    perception = nodes.add_parser("perception", help="detect, learn and recognise over topics")
    _network_options(perception)
    perception.add_argument(
        "--memory", required=True, type=Path, help="memory directory (loaded, autosaved)"
    )
    perception.add_argument("--scans", type=int, default=10, help="frames a command observes")
    perception.set_defaults(handler=run_perception)

    dialogue = nodes.add_parser("dialogue", help="the agent's engine, parser and rules")
    _network_options(dialogue)
    dialogue.add_argument("--rules", type=Path, help="dialogue domain (default: kille's rules)")
    dialogue.add_argument("--memory", type=Path, help="keep the lexicon in this directory")
    dialogue.set_defaults(handler=run_dialogue)

    speech = nodes.add_parser("speech", help="recognise speech into words, speak the replies")
    _network_options(speech)
    speech.add_argument("--speech", nargs="+", type=Path, metavar="FILE.wav", help="say these")
    speech.add_argument("--microphone", action="store_true", help="listen on the microphone")
    speech.add_argument("--stock-model", action="store_true", help="PocketSphinx's general model")
    speech.add_argument(
        "--new-nouns", action="store_true", help="teaching sentences may name new nouns"
    )
    speech.add_argument("--voice", help="speak replies on the sound device (espeak:en-us ...)")
    speech.add_argument("--say-to", type=Path, metavar="DIR", help="write replies as WAV files")
    speech.add_argument(
        "--timeout",
        type=float,
        default=30.0,
        help="seconds to wait for a dialogue node, and for each reply (30)",
    )
    speech.set_defaults(handler=run_speech)

    console = nodes.add_parser("console", help="the tutor's side: type, read the replies")
    _network_options(console)
    console.add_argument(
        "--timeout", type=float, default=30.0, help="seconds to wait for a reply (30)"
    )
    console.add_argument(
        "--by-word",
        action="store_true",
        help="send each line word by word, as an incremental recogniser would",
    )
    console.set_defaults(handler=run_console)


def _network_options(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("network (flags override the --config file)")
    group.add_argument("--config", type=Path, help="YAML settings file")
    group.add_argument(
        "--transport", choices=TRANSPORTS, help="zenoh (default) or ros2 (rclpy, ROS 2's RMW)"
    )
    group.add_argument("--mode", choices=MODES, help="zenoh mode (peer; router for `router`)")
    group.add_argument(
        "--listen", action="append", metavar="ENDPOINT", help="listen here (repeatable)"
    )
    group.add_argument(
        "--connect", action="append", metavar="ENDPOINT", help="connect here (repeatable)"
    )
    group.add_argument(
        "--shared-memory",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="zenoh shared memory between local processes (default on)",
    )
    group.add_argument("--domain-id", type=int, help="ROS_DOMAIN_ID (0)")
    group.add_argument("--distro", choices=DISTRO_NAMES, help="ROS 2 distro (jazzy)")
    group.add_argument("--key-style", choices=KEY_STYLES, help="rmw_zenoh (default) or ros2dds")
    group.add_argument("--bridge-namespace", help="zenoh-bridge-ros2dds namespace (ros2dds)")


def _net_config(args: argparse.Namespace, **defaults: Any) -> NetConfig:
    from kille.net.config import load_net_config

    overrides = {
        "transport": args.transport,
        "mode": args.mode,
        "listen": args.listen,
        "connect": args.connect,
        "shared_memory": args.shared_memory,
        "domain_id": args.domain_id,
        "distro": args.distro,
        "key_style": args.key_style,
        "bridge_namespace": args.bridge_namespace,
    }
    return load_net_config(args.config, defaults, **overrides)


@contextmanager
def _stop_on_signals() -> Iterator[threading.Event]:
    """An event set by SIGTERM or SIGINT while the block runs (the old handlers come back)."""
    stop = threading.Event()

    def request_stop(signum: int, frame: object) -> None:
        stop.set()

    previous = {number: signal.signal(number, request_stop) for number in STOP_SIGNALS}
    try:
        yield stop
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _announce(what: str, session: Session) -> None:
    """Settle the process (:func:`kille.net.process.settle`) and print the ready line."""
    from kille.net.process import settle

    settle()
    zid = getattr(session, "zid", None)  # a Zenoh session's id; an rclpy node has its name
    where = f"zid {zid}" if zid is not None else f"node {session.node}"
    print(f"kille: {what} ready, {where}", flush=True)


def run_router(args: argparse.Namespace) -> int:
    """Run a Zenoh router until SIGTERM or SIGINT."""
    import zenoh

    from kille.net.session import zenoh_config

    config = _net_config(args, mode="router", listen=[DEFAULT_ROUTER_ENDPOINT])
    with _stop_on_signals() as stop:
        session = zenoh.open(zenoh_config(config))
        try:
            listening = ", ".join(config.listen)
            print(f"kille: router on {listening} ready, zid {session.zid()}", flush=True)
            stop.wait()
        finally:
            session.close()
    return 0


def run_camera(args: argparse.Namespace) -> int:
    """Publish frames until the source ends, ``--frames`` were sent, or a signal."""
    from kille.backends.registry import open_backend
    from kille.net.camera_node import CameraNode
    from kille.net.session import open_session

    config = _net_config(args)
    with (
        _stop_on_signals() as stop,
        open_backend(args.backend) as backend,
        open_session(config, "kille_camera") as session,
    ):
        camera = CameraNode(session, backend, args.rate, args.frame_id, args.depth_encoding)
        if args.show is not None:
            camera.apply("show", args.show)
        _announce("camera", session)
        try:
            published = camera.run(stop, args.frames)
        finally:
            camera.close()
    print(f"kille: camera published {published} frame(s)", file=sys.stderr, flush=True)
    return 0


def run_perception(args: argparse.Namespace) -> int:
    """Serve perception until SIGTERM or SIGINT."""
    from kille.net.perception_node import PerceptionNode
    from kille.net.session import open_session

    config = _net_config(args)
    with _stop_on_signals() as stop, open_session(config, "kille_perception") as session:
        node = PerceptionNode(session, args.memory, scans=args.scans).start()
        _announce("perception", session)
        try:
            stop.wait()
        finally:
            node.stop()
    return 0


def run_dialogue(args: argparse.Namespace) -> int:
    """Answer utterances until SIGTERM or SIGINT."""
    from kille.agent.agent import RULES
    from kille.net.dialogue_node import DialogueNode
    from kille.net.session import open_session

    config = _net_config(args)
    with _stop_on_signals() as stop, open_session(config, "kille_dialogue") as session:
        node = DialogueNode(session, args.rules or RULES, args.memory).start()
        _announce("dialogue", session)
        try:
            stop.wait()
        finally:
            node.stop()
    return 0


def run_speech(args: argparse.Namespace) -> int:
    """Say the recordings (each reply awaited), then listen on the microphone or speak replies
    until SIGTERM or SIGINT; without a microphone the node ends after the recordings, if any."""
    from kille.net.session import open_session
    from kille.net.speech_node import SpeechNode
    from kille.net.topics import DIALOGUE_HEAR_NBEST
    from kille.speech.devices import Microphone
    from kille.speech.lexicon_recogniser import LexiconRecogniser
    from kille.speech.synthesis import DEFAULT_VOICE, Loudspeaker, WavFolder, voice

    speak: Callable[[str], object] | None = None
    if args.say_to is not None:
        speak = WavFolder(args.say_to, voice(args.voice or DEFAULT_VOICE)).speak
    elif args.voice is not None:
        speak = Loudspeaker(voice(args.voice)).speak
    blocks = Microphone() if args.microphone else None
    if blocks is not None and speak is not None:
        speak = blocks.muting(speak)
    config = _net_config(args)
    with _stop_on_signals() as stop, open_session(config, "kille_speech") as session:
        node = SpeechNode(
            session, LexiconRecogniser(stock=args.stock_model, open_nouns=args.new_nouns), speak
        ).start()
        node.models.recogniser(node.lexicon)
        _announce("speech", session)
        if args.speech and not node.wait_for_dialogue(args.timeout):
            print(
                f"kille: speech: no dialogue node subscribed to {DIALOGUE_HEAR_NBEST.name} within"
                f" {args.timeout:g} s: nothing said",
                file=sys.stderr,
                flush=True,
            )
            node.stop()
            return 1
        try:
            for path in args.speech or []:
                print(f"heard: {node.hear_file(path).text or '(nothing)'}", flush=True)
                _print_replies(node.replies, args.timeout)
            if blocks is not None:
                node.listen(blocks, lambda: not stop.is_set())
            elif not args.speech:
                stop.wait()
        finally:
            node.stop()
    return 0


def _print_replies(replies: queue.Queue[str], timeout: float) -> None:
    """The replies to an utterance: the first within ``timeout``, then any that follow at once."""
    try:
        print(f"kille: {replies.get(timeout=timeout)}", flush=True)
        while True:
            print(f"kille: {replies.get(timeout=0.5)}", flush=True)
    except queue.Empty:
        return


def run_console(args: argparse.Namespace) -> int:
    """Send each typed line to the dialogue node and print its replies, until end of input."""
    from kille.net.console_client import ConsoleClient
    from kille.net.session import open_session

    config = _net_config(args)
    with open_session(config, "kille_console") as session:
        client = ConsoleClient(session, args.timeout)
        _announce("console", session)
        for line in sys.stdin:
            text = line.strip()
            if not text:
                continue
            try:
                turn = client.turn_by_words(text) if args.by_word else client.turn(text)
            except KilleError as error:  # the dialogue node may be restarting: keep the console
                print(f"kille: {error}", file=sys.stderr, flush=True)
                continue
            for reply in turn.replies:
                print(f"kille: {reply}", flush=True)
    return 0
