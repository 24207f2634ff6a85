"""Keep freed frame buffers in the process instead of handing them back to the system.

Every camera message is a fresh buffer of up to 2 MB, several times over (the transport's,
the bytes object, the decoded arrays). glibc serves such buffers with ``mmap`` or from the top of
a thread's heap and gives them back when they are freed, so at 30 Hz each frame's pages were
faulted in and zeroed anew: half of a listener's CPU was the kernel's (page faults, page
clearing), 7 ms per frame over rclpy. With higher thresholds (glibc's ``mallopt``) freed buffers
are reused (about 5 ms per frame).
"""

from __future__ import annotations

import ctypes
import ctypes.util

M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD = 32 * 1024 * 1024
"""Buffers below this come from the heap (glibc's maximum on 64-bit systems)."""
TRIM_THRESHOLD = 64 * 1024 * 1024
"""Free memory a heap keeps before it gives some back (about 30 frames' buffers)."""


def keep_freed_buffers() -> bool:
    """Raise glibc's mmap and trim thresholds for this process; whether it could (False where
    the C library is not glibc)."""
    name = ctypes.util.find_library("c")
    if name is None:
        return False
    mallopt = getattr(ctypes.CDLL(name), "mallopt", None)
    if mallopt is None:
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    return bool(
        mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD) and mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD)
    )
