"""Fast DDS's shared-memory files of a process, removed once nothing uses them.

Fast DDS's shared-memory transport keeps each participant's segment and each port as a file in
``/dev/shm`` (``fastrtps_<16 hex digits>``, ``fastrtps_port<N>``; ``fastdds_…`` from Fast DDS 3
on), each beside a lock file (``…_el`` or ``…_sl``) that every process using it holds with
``flock``, and a port beside a semaphore (``sem.…_mutex``). A process that exits removes its
own; a killed one leaves them (64 MB a participant with kille's profile). Supervisors that kill
processes (kille's ROS 2 tests, ``benchmarks/net.py``) read a process's files before the kill
and remove afterwards those no live process holds — what eProsima's ``fastdds shm clean`` does
for every file of the directory.
"""

from __future__ import annotations

import fcntl
import os
import re
from collections.abc import Iterable
from pathlib import Path

SHM_DIRECTORY = Path("/dev/shm")
SHM_FILE = re.compile(r"^fast(rtps|dds)_(port\d+|[0-9a-f]{16})$")
LOCK_SUFFIXES = ("_el", "_sl")


def mapped_files(pid: int) -> set[Path]:
    """The Fast DDS segments and ports process ``pid`` has mapped (none when it is gone)."""
    try:
        maps = Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return set()
    found = set()
    for line in maps.splitlines():
        fields = line.split(maxsplit=5)
        if len(fields) == 6:
            path = Path(fields[5].removesuffix(" (deleted)"))
            if path.parent == SHM_DIRECTORY and SHM_FILE.match(path.name):
                found.add(path)
    return found


def remove_unused(files: Iterable[Path]) -> list[Path]:
    """Remove each of ``files`` (segments or ports, as :func:`mapped_files` names them) with its
    lock files and semaphore, unless a live process holds one of its locks; the paths removed."""
    removed = []
    for file in files:
        if in_use(file):
            continue
        locks = [file.with_name(file.name + suffix) for suffix in LOCK_SUFFIXES]
        for path in (file, *locks, file.with_name(f"sem.{file.name}_mutex")):
            try:
                path.unlink()
            except FileNotFoundError:
                continue
            removed.append(path)
    return removed


def in_use(file: Path) -> bool:
    """Whether a live process holds one of the segment's or port's lock files."""
    return any(_held(file.with_name(file.name + suffix)) for suffix in LOCK_SUFFIXES)


def _held(lock: Path) -> bool:
    """Whether some process holds ``lock`` with flock (a missing file: no)."""
    try:
        descriptor = os.open(lock, os.O_RDONLY)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(descriptor)
    return False
