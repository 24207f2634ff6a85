"""The command line: commands of a missing extra say how to install it."""

import importlib
from types import ModuleType

import pytest

from kille import cli


def test_a_command_of_a_missing_extra_names_the_fix(monkeypatch, capsys) -> None:  # type: ignore[no-untyped-def]
    real_import = importlib.import_module

    def without_net(name: str, package: str | None = None) -> ModuleType:
        if name == "kille.commands.net":
            raise ModuleNotFoundError("No module named 'rosbags'", name="rosbags")
        return real_import(name, package)

    monkeypatch.setattr(cli.importlib, "import_module", without_net)
    assert cli.main(["node", "camera", "--backend", "synthetic:tabletop"]) == 1
    error = capsys.readouterr().err
    assert "kille[net]" in error and "rosbags" in error
    assert "pip install 'kille[net]'" in error and "is missing" not in error
    assert cli.main(["domain", "check", "dialogue_rules/step-by-step.yaml"]) == 0


def test_a_broken_kille_module_is_not_hidden(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    def broken(name: str, package: str | None = None) -> ModuleType:
        raise ModuleNotFoundError("No module named 'kille.net.gone'", name="kille.net.gone")

    monkeypatch.setattr(cli.importlib, "import_module", broken)
    with pytest.raises(ModuleNotFoundError):
        cli.build_parser()


def test_help_texts_speak_to_users(capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit):
        cli.main(["--help"])
    top = capsys.readouterr().out
    assert "main(argv)" not in top and "tutor" in top and "COMMAND --help" in top
    with pytest.raises(SystemExit):
        cli.main(["eval", "--help"])
    assert "simulated tutor" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        cli.main(["recognise", "--help"])
    matcher = capsys.readouterr().out.split("--matcher", 2)[-1]
    assert "FLANN" in matcher and "pairwise" in matcher
    with pytest.raises(SystemExit):
        cli.main(["node", "camera", "--help"])
    assert "default 32FC1" in " ".join(capsys.readouterr().out.split())


def test_the_command_line_starts_without_loading_the_parts() -> None:
    """``kille --help`` builds every command's parser; no engine, agent or perception loads."""
    import subprocess
    import sys

    probe = (
        "import sys; from kille.cli import build_parser; build_parser(); "
        "print(' '.join(m for m in sys.modules if m.startswith(('kille.', 'sklearn', 'cv2'))))"
    )
    loaded = subprocess.run(
        [sys.executable, "-c", probe], check=True, capture_output=True, text=True
    ).stdout.split()
    assert "kille.commands.run" in loaded
    heavy = [m for m in loaded if m.split(".")[0] in ("sklearn", "cv2")]
    parts = [m for m in loaded if m.split(".")[1] in ("engine", "agent", "perception", "parser")]
    assert heavy == [] and parts == []
