"""The examples of docs/engine.md run as written."""

import doctest
import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_engine_doc_examples_run(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    failures, tried = doctest.testfile(
        os.fspath(ROOT / "docs" / "engine.md"), module_relative=False, verbose=False
    )
    assert tried >= 8
    assert failures == 0
