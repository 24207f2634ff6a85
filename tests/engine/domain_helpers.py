"""Writing domain files for tests and catching the errors they raise."""

from pathlib import Path
from textwrap import dedent

import pytest

from kille.engine.domain import Domain
from kille.engine.readers.loader import load_domain
from kille.errors import DomainError

OPENDIAL = Path(__file__).parent / "data" / "opendial"
"""Copies of OpenDial 1.4's own domains (MIT, (c) 2011-2015 Pierre Lison)."""


def write(directory: Path, name: str, text: str) -> Path:
    """Write ``text`` (dedented) to ``directory/name`` and return the path."""
    path = directory / name
    path.write_text(dedent(text).lstrip("\n"), encoding="utf-8")
    return path


def load_text(directory: Path, name: str, text: str) -> Domain:
    """Write a domain file and load it."""
    return load_domain(write(directory, name, text))


def load_error(directory: Path, name: str, text: str) -> DomainError:
    """Write a domain file, load it, and return the DomainError it raises."""
    path = write(directory, name, text)
    with pytest.raises(DomainError) as caught:
        load_domain(path)
    return caught.value


def where(error: DomainError) -> tuple[str | None, int | None, int | None, str | None]:
    """The file name, line, column and rule of an error."""
    name = Path(error.path).name if error.path else None
    return name, error.line, error.column, error.rule
