"""Building dialogue systems from YAML text in tests."""

from pathlib import Path
from textwrap import dedent

from kille.engine.readers.loader import load_domain
from kille.engine.system import DialogueSystem


def make_system(
    text: str, directory: Path, planner: bool = False, **settings: object
) -> DialogueSystem:
    """A started system for the YAML domain ``text`` (written to ``directory``)."""
    path = directory / "domain.yaml"
    path.write_text(dedent(text), encoding="utf-8")
    system = DialogueSystem(load_domain(path), planner=planner, settings=settings)
    system.start()
    return system
