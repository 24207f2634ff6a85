"""Writing files whole: the one helper every kille writer uses (memory, :save, :view, recordings,
reports, converted domains).

A file is written to a temporary file beside it, flushed to disk and moved into place with
``os.replace``, so a reader sees the old file or the new one, never half of one. The temporary is
created with mode 0666 filtered by the process's umask, as ``open()`` creates files, so what kille
writes has the permissions the user's other tools give. Temporaries are named
``.NAME.kille-XXXXXXXX.tmp``; one a killed process left behind is removed by
:func:`remove_stale_temporaries`. This module imports nothing of kille's: every package may use it.
"""

from __future__ import annotations

import os
import re
import secrets
import time
from pathlib import Path

_TEMPORARY = re.compile(r"^\..+\.kille-[0-9a-f]{8}\.tmp$")
STALE_AFTER = 60.0
"""Seconds after which a temporary of kille's naming is taken as left by a killed process."""


def temporary_name(path: Path) -> Path:
    """A fresh temporary beside ``path``, of kille's naming."""
    return path.with_name(f".{path.name}.kille-{secrets.token_hex(4)}.tmp")


def write_atomically(path: str | Path, data: bytes | str) -> None:
    """Write ``data`` (text is UTF-8) to ``path`` whole, through a temporary and a rename.

    Raises:
        OSError: The file cannot be written; the old one, if any, is left as it was.
    """
    target = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    temporary = temporary_name(target)
    descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(descriptor, "wb") as stream:
            stream.write(payload)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, target)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


def is_temporary(name: str) -> bool:
    """True when ``name`` is one of :func:`write_atomically`'s temporaries."""
    return bool(_TEMPORARY.match(name))


def remove_stale_temporaries(folder: str | Path, older_than: float = STALE_AFTER) -> list[Path]:
    """Delete the temporaries of kille's naming in ``folder`` not touched for ``older_than``
    seconds (younger ones may belong to a save in progress); returns the paths removed."""
    removed: list[Path] = []
    now = time.time()
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        if not (is_temporary(entry.name) and entry.is_file(follow_symlinks=False)):
            continue
        try:
            if now - entry.stat(follow_symlinks=False).st_mtime >= older_than:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            continue
    return removed
