"""A small progress bar on stderr: redrawn in place on a terminal, plain lines otherwise."""

from __future__ import annotations

import sys
from typing import TextIO

WIDTH = 30
"""Characters of the bar."""

PLAIN_STEPS = 10
"""Lines a non-terminal stream gets over a whole run (one every 10 %)."""


class Progress:
    """Counts steps of a long run and shows how far it is.

    Args:
        total: Steps of the whole run.
        label: What runs (shown before the bar).
        stream: Where to write (stderr by default).
        enabled: False writes nothing.
    """

    def __init__(
        self, total: int, label: str, stream: TextIO | None = None, enabled: bool = True
    ) -> None:
        self.total = max(total, 1)
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.done = 0
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._last_plain = -1

    def advance(self, steps: int = 1) -> None:
        """Count ``steps`` more steps as done and show the new state."""
        self.done = min(self.done + steps, self.total)
        if self.enabled:
            self._show()

    def close(self) -> None:
        """End the bar's line (on a terminal)."""
        if self.enabled and self._tty:
            self.stream.write("\n")
            self.stream.flush()

    def _show(self) -> None:
        fraction = self.done / self.total
        if self._tty:
            filled = round(WIDTH * fraction)
            bar = "#" * filled + "-" * (WIDTH - filled)
            self.stream.write(f"\r{self.label} [{bar}] {self.done}/{self.total}")
            self.stream.flush()
            return
        step = int(fraction * PLAIN_STEPS)
        if step != self._last_plain:
            self._last_plain = step
            self.stream.write(f"{self.label}: {self.done}/{self.total} ({fraction:.0%})\n")
            self.stream.flush()
