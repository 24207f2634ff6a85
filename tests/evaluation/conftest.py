"""One reduced objects run shared by the evaluation tests that need trained models."""

from __future__ import annotations

from pathlib import Path

import pytest

from kille.cli import main


@pytest.fixture(scope="session")
def objects_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The folder of ``kille eval objects`` with 2 rounds over 3 categories."""
    out = tmp_path_factory.mktemp("objects")
    arguments = ["--rounds", "2", "--categories", "3", "--scans", "3", "--seed", "1"]
    folders = ["--out", str(out), "--models", str(out / "models")]
    assert main(["eval", "objects", *arguments, *folders, "--no-progress"]) == 0
    return out
