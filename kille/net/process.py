"""A node process set up for steady message latency: how long a busy thread keeps the
interpreter, and what the garbage collector walks.

A node's transport thread (Zenoh's callback thread, the rclpy take loop) needs the interpreter
for every message, while the node's workers (perception segmenting and recognising, dialogue
grounding) run Python for milliseconds at a time. CPython makes a waiting thread wait up to its
switch interval (5 ms by default) before the running one must let go: half of a 10 ms frame
budget. Set to :data:`SWITCH_INTERVAL_S`. And a full collection walks every object the process
holds: about 110,000 after a perception node's set-up, 150 ms on the shared 2-core machine, now
and then. :func:`settle` moves those set-up objects out of the collector's way (``gc.freeze``).
"""

from __future__ import annotations

import gc
import sys

SWITCH_INTERVAL_S = 0.0005
"""The longest a thread holding the interpreter keeps a waiting one out (CPython: 0.005)."""


def settle() -> None:
    """Call once a node is set up: the short switch interval, and everything allocated so far
    left out of later garbage collections (it is collected no more; what is made later is)."""
    sys.setswitchinterval(SWITCH_INTERVAL_S)
    gc.collect()
    gc.freeze()
