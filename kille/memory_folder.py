"""A memory directory whose every file is checked: ``manifest.json`` records each file's SHA-256.

Writers hand :meth:`MemoryFolder.write` the bytes of the files they save. Under a lock (other
processes may share the folder: the perception and dialogue nodes do; the lock is ``flock`` on the
folder), the manifest first records
the new digests as *pending*, then every file is written whole, then the manifest records them as
current; so whatever moment a save is killed at, each file matches a digest the manifest accepts.
A file the manifest does not match when it is about to be replaced is moved aside to
``NAME.damaged``, not overwritten.

Reading (:meth:`MemoryFolder.read`) never writes. A file that does not match its digest, a file
the manifest does not cover, or a folder of kille files without a manifest (saved by a kille from
before manifests) raises :class:`~kille.errors.ModelFileError` naming the file; with
``salvage=True`` damaged files are skipped (listed in :attr:`MemoryFolder.skipped`) and uncovered
ones read as they are, and the next save writes a complete manifest. Opening a folder removes the
temporaries a killed save left behind.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import re
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from kille.errors import ModelFileError
from kille.files import remove_stale_temporaries, write_atomically

MANIFEST_FILE = "manifest.json"
MANIFEST_FORMAT = "kille-memory-manifest"
VERSION = 1
_NAMES = r"(objects\.json|relations\.json|lexicon\.yaml|objects-[0-9a-f]+\.npz)"
MEMORY_NAMES = re.compile(f"^{_NAMES}$")
"""The files a memory holds besides its manifest."""
_OLD_TEMPORARY = re.compile(rf"^\.{_NAMES}\.[a-z0-9_]{{8}}$")


class MemoryFolder:
    """The files of one memory directory, read against and written with its manifest.

    Args:
        directory: The folder (it need not exist until something is written).
        salvage: Skip files that fail their check and read the ones the manifest does not cover,
            instead of refusing them.
    """

    def __init__(self, directory: str | Path, salvage: bool = False) -> None:
        self.directory = Path(directory)
        self.salvage = salvage
        self.skipped: list[Path] = []
        self._accepted: dict[str, set[str]] | None = None
        if self.directory.is_dir():
            remove_stale_temporaries(self.directory)
            _remove_old_temporaries(self.directory)

    # -- reading ----------------------------------------------------------------------------

    def names(self) -> list[str]:
        """The memory files present (manifest excluded)."""
        try:
            return sorted(p.name for p in self.directory.iterdir() if MEMORY_NAMES.match(p.name))
        except OSError:
            return []

    def holds_memory(self) -> bool:
        """True when the folder holds a manifest or any memory file."""
        return bool(self.names()) or (self.directory / MANIFEST_FILE).exists()

    def read(self, name: str) -> bytes | None:
        """The checked bytes of file ``name``; None when it is absent (or skipped when salvaging).

        Raises:
            ModelFileError: The file cannot be read, does not match the manifest, or is not
                covered by one (unless salvaging).
        """
        path = self.directory / name
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as error:
            raise ModelFileError(f"cannot read: {error.strerror}", path=path) from error
        accepted = self._digests()
        if name not in accepted:
            if self.salvage:
                return data
            if (self.directory / MANIFEST_FILE).exists():
                raise ModelFileError(
                    f"not covered by {MANIFEST_FILE} (load with --salvage to read it as it is)",
                    path=path,
                )
            raise ModelFileError(
                f"this memory has no {MANIFEST_FILE} (saved by an older kille, or not kille's):"
                " nothing can be checked; load it with --salvage to adopt it as it is (the next"
                " save writes its manifest)",
                path=path,
            )
        if _digest(data) not in accepted[name]:
            if self.salvage:
                self.skipped.append(path)
                return None
            raise ModelFileError(
                f"damaged: its SHA-256 does not match {MANIFEST_FILE} (load with --salvage to"
                " read the other files; nothing was changed)",
                path=path,
            )
        return data

    def _digests(self) -> dict[str, set[str]]:
        if self._accepted is None:
            self._accepted = self._read_manifest(strict=not self.salvage)
        return self._accepted

    def _read_manifest(self, strict: bool) -> dict[str, set[str]]:
        """Every file's accepted digests (current and pending); empty without a manifest."""
        path = self.directory / MANIFEST_FILE
        try:
            document = _manifest_document(path)
        except ModelFileError:
            if strict:
                raise
            return {}
        if document is None:
            return {}
        accepted: dict[str, set[str]] = {}
        for section in ("files", "pending"):
            for name, digest in document[section].items():
                accepted.setdefault(name, set()).add(digest)
        return accepted

    # -- writing ----------------------------------------------------------------------------

    def write(self, files: Mapping[str, bytes], remove: Iterable[str] = ()) -> None:
        """Write ``files`` (name → bytes) whole and record them; delete the ``remove`` files.

        Raises:
            ModelFileError: A file cannot be written (what was written before is intact).
        """
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise ModelFileError(
                f"cannot create the memory directory: {error.strerror}", path=self.directory
            ) from error
        with self._locked():
            current = self._current_files()
            digests = {name: _digest(data) for name, data in files.items()}
            self._write_manifest(current, pending=digests)
            for name, data in files.items():
                self._set_aside_if_damaged(name, current)
                self._write(self.directory / name, data)
            current.update(digests)
            for name in remove:
                (self.directory / name).unlink(missing_ok=True)
                current.pop(name, None)
            self._write_manifest(current, pending={})
        self._accepted = None

    def _current_files(self) -> dict[str, str]:
        """The recorded digests of the files present; a damaged or missing manifest adopts
        nothing (the files it no longer covers need --salvage to be read)."""
        try:
            document = _manifest_document(self.directory / MANIFEST_FILE)
        except ModelFileError:
            document = None
        files = dict(document["files"]) if document is not None else {}
        return {name: digest for name, digest in files.items() if (self.directory / name).exists()}

    def _set_aside_if_damaged(self, name: str, current: Mapping[str, str]) -> None:
        path = self.directory / name
        if name not in current or not path.exists():
            return
        try:
            damaged = _digest(path.read_bytes()) != current[name]
            if damaged:
                os.replace(path, path.with_name(name + ".damaged"))
        except OSError as error:
            raise ModelFileError(f"cannot set a damaged file aside: {error}", path=path) from error

    def _write_manifest(self, files: Mapping[str, str], pending: Mapping[str, str]) -> None:
        body = {"files": dict(sorted(files.items())), "pending": dict(sorted(pending.items()))}
        document = {
            "format": MANIFEST_FORMAT,
            "version": VERSION,
            **body,
            "sha256": _digest(_canonical(body)),
        }
        self._write(self.directory / MANIFEST_FILE, json.dumps(document, indent=2) + "\n")

    @staticmethod
    def _write(path: Path, data: bytes | str) -> None:
        try:
            write_atomically(path, data)
        except OSError as error:
            raise ModelFileError(f"cannot write: {error.strerror}", path=path) from error

    @contextmanager
    def _locked(self) -> Iterator[None]:
        """Hold an exclusive lock on the folder itself (no lock file is left behind)."""
        try:
            descriptor = os.open(self.directory, os.O_RDONLY | os.O_DIRECTORY)
        except OSError as error:
            raise ModelFileError(f"cannot lock: {error.strerror}", path=self.directory) from error
        try:
            fcntl.flock(descriptor, fcntl.LOCK_EX)
            yield
        finally:
            os.close(descriptor)


def as_folder(directory: str | Path | MemoryFolder) -> MemoryFolder:
    """``directory`` as a :class:`MemoryFolder` (a strict one when given a path)."""
    return directory if isinstance(directory, MemoryFolder) else MemoryFolder(directory)


def _manifest_document(path: Path) -> dict[str, Any] | None:
    """The checked manifest, or None when there is none."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError) as error:
        raise ModelFileError(f"cannot read: {error}", path=path) from error
    try:
        document = json.loads(text)
    except (json.JSONDecodeError, RecursionError) as error:
        raise ModelFileError("damaged: not a valid manifest", path=path) from error
    if not (
        isinstance(document, dict)
        and document.get("format") == MANIFEST_FORMAT
        and document.get("version") == VERSION
        and all(_is_digest_map(document.get(key)) for key in ("files", "pending"))
    ):
        raise ModelFileError(f"damaged: not a {MANIFEST_FORMAT} of version {VERSION}", path=path)
    body = {"files": document["files"], "pending": document["pending"]}
    if document.get("sha256") != _digest(_canonical(body)):
        raise ModelFileError("damaged: its SHA-256 does not match its content", path=path)
    return document


def _is_digest_map(value: Any) -> bool:
    return isinstance(value, dict) and all(
        isinstance(k, str) and isinstance(v, str) for k, v in value.items()
    )


def _canonical(value: Any) -> bytes:
    return json.dumps(value, sort_keys=True, separators=(",", ":")).encode("utf-8")


def _digest(data: bytes | str) -> str:
    return hashlib.sha256(data.encode("utf-8") if isinstance(data, str) else data).hexdigest()


def _remove_old_temporaries(folder: Path) -> None:
    """Remove the ``.NAME.XXXXXXXX`` temporaries of memory files older killes left behind."""
    for path in folder.iterdir():
        if _OLD_TEMPORARY.match(path.name):
            path.unlink(missing_ok=True)
