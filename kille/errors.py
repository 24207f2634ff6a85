"""The one error hierarchy of kille.

Every error a user can cause (a bad domain file, a corrupt recording, a missing device, an old model
file) is a :class:`KilleError` whose message names what went wrong and where: the file, the line and
column when known, and the rule involved.
"""

from __future__ import annotations

from pathlib import Path


class KilleError(Exception):
    """Base of every error kille raises on purpose.

    Args:
        message: What went wrong, in words a user understands.
        path: The file involved, if any.
        line: 1-based line in that file, if known.
        column: 1-based column in that file, if known.
        rule: The id of the rule (or other named element) involved, if any.
    """

    def __init__(
        self,
        message: str,
        *,
        path: str | Path | None = None,
        line: int | None = None,
        column: int | None = None,
        rule: str | None = None,
    ) -> None:
        self.message = message
        self.path = str(path) if path is not None else None
        self.line = line
        self.column = column
        self.rule = rule
        super().__init__(self.__str__())

    def location(self) -> str:
        """The ``file:line:column`` prefix, as much of it as is known."""
        if self.path is None:
            return ""
        where = self.path
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        return where

    def __str__(self) -> str:
        parts = []
        where = self.location()
        if where:
            parts.append(where)
        if self.rule is not None:
            parts.append(f"rule '{self.rule}'")
        parts.append(self.message)
        return ": ".join(parts)


class DomainError(KilleError):
    """A dialogue domain (YAML or OpenDial XML) is malformed or invalid."""


class TemplateError(DomainError):
    """A template string cannot be parsed."""


class ExpressionError(DomainError):
    """An arithmetic expression (probability, utility, template function) is malformed."""


class EngineError(KilleError):
    """The dialogue engine cannot carry out an update (a rule cycle, a bad value)."""


class BackendError(KilleError):
    """A sensor source cannot be opened or read."""


class DeviceError(BackendError):
    """A hardware device (a Kinect) is missing or cannot be used."""


class RecordingError(BackendError):
    """A recording is missing, corrupt or of an unknown layout."""


class EndOfStream(BackendError):
    """A finite source (a recording without looping) has no more frames."""


class SceneError(KilleError):
    """A synthetic scene description is invalid."""


class PerceptionError(KilleError):
    """Perception cannot process a frame or a request."""


class ModelFileError(KilleError):
    """A saved model is corrupt, of an unknown version, or cannot be written."""


class ParseError(KilleError):
    """Language input or a lexicon file cannot be processed."""


class SpeechError(KilleError):
    """Audio that cannot be read, a word that cannot be pronounced, a missing speech component."""


class ScenarioError(KilleError):
    """A scenario file is malformed."""


class NetConfigError(KilleError):
    """A distributed-mode setting that cannot be used."""


class CommandError(KilleError):
    """A command that cannot be read or carried out."""


class WireError(KilleError):
    """A message, key or attachment that does not fit kille's wire format."""


def yaml_place(error: Exception) -> tuple[int | None, int | None]:
    """The 1-based line and column a PyYAML error points at (where the problem is, else its
    context), or None for each when it has no mark."""
    mark = getattr(error, "problem_mark", None) or getattr(error, "context_mark", None)
    if mark is None:
        return None, None
    return mark.line + 1, mark.column + 1
