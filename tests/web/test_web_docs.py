"""docs/web.md stays true: its messages are read as documented, its routes and options exist."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import pytest

pytest.importorskip("starlette")

from kille.commands import web as web_command  # noqa: E402
from kille.web.messages import MESSAGE_FIELDS, read_message  # noqa: E402

DOC = (Path(__file__).resolve().parents[2] / "docs" / "web.md").read_text(encoding="utf-8")


def test_every_documented_message_is_accepted_and_every_type_documented() -> None:
    blocks = re.findall(r"```json\n(.*?)```", DOC, re.DOTALL)
    messages = [json.loads(line) for block in blocks for line in block.splitlines() if line]
    assert all(read_message(message) == message for message in messages)
    assert {message["type"] for message in messages} == set(MESSAGE_FIELDS)


def test_every_route_is_documented() -> None:
    from kille.web import app

    routes = re.findall(r"``(GET|POST|WS) (/[\w./]*)``", app.__doc__ or "")
    assert len(routes) >= 6
    for method, path in routes:
        assert f"`{method} {path}`" in DOC, (method, path)


def test_every_option_is_documented() -> None:
    parser = argparse.ArgumentParser()
    web_command.register(parser.add_subparsers())
    command = parser._subparsers._group_actions[0].choices["web"]  # type: ignore[union-attr]
    options = [o for a in command._actions for o in a.option_strings if o.startswith("--")]
    assert options
    for option in options:
        if option != "--help":
            assert f"`{option}" in DOC, option
