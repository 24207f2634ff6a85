"""The distributed-mode commands in process: settings errors name the file, a camera publishes a
set number of frames and stops, signal handlers are given back."""

from __future__ import annotations

import io
import signal
import socket
from pathlib import Path

import pytest

from kille.cli import main


def free_endpoint() -> str:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


def test_bad_settings_file_is_an_error_naming_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    settings = tmp_path / "net.yaml"
    settings.write_text("domain_id: -1\n")
    code = main(["node", "perception", "--memory", str(tmp_path / "m"), "--config", str(settings)])
    assert code == 1
    error = capsys.readouterr().err
    assert "kille: error:" in error and str(settings) in error and "0..232" in error


def test_unknown_backend(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["node", "camera", "--backend", "nope:x", "--listen", free_endpoint()]) == 1
    assert "unknown backend 'nope'" in capsys.readouterr().err


def test_camera_publishes_its_frames_and_stops(capsys: pytest.CaptureFixture[str]) -> None:
    handler = signal.getsignal(signal.SIGINT)
    arguments = ["node", "camera", "--backend", "synthetic:small", "--show", "cup-1"]
    code = main([*arguments, "--frames", "3", "--rate", "100", "--listen", free_endpoint()])
    assert code == 0
    captured = capsys.readouterr()
    assert "kille: camera ready" in captured.out
    assert "published 3 frame(s)" in captured.err
    assert signal.getsignal(signal.SIGINT) is handler


def test_camera_show_of_an_unknown_object(capsys: pytest.CaptureFixture[str]) -> None:
    missing = ["node", "camera", "--backend", "synthetic:small", "--show", "unicorn-9"]
    assert main([*missing, "--frames", "1", "--listen", free_endpoint()]) == 1
    assert "unicorn-9" in capsys.readouterr().err


def test_console_without_a_dialogue_node(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("\nWhat is this?\nIs this a cup?\n"))
    code = main(["node", "console", "--timeout", "0.2", "--listen", free_endpoint()])
    assert code == 0  # the console goes on: the dialogue node may be restarting
    assert capsys.readouterr().err.count("nobody listens on /kille/hear:") == 2
    monkeypatch.setattr("sys.stdin", io.StringIO("What is this?\n"))
    assert main(["node", "console", "--by-word", "--timeout", "0.2"]) == 0
    assert "nobody listens on /kille/hear/word" in capsys.readouterr().err
