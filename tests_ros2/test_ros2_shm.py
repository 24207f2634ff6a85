"""Fast DDS's shared-memory files of a killed rclpy process are removed after it
(``kille.net.fastdds_shm``), and those of a live one are left alone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

from kille.net.fastdds_shm import in_use, mapped_files, remove_unused

NODE = """
from kille.net.ros2_session import Ros2Session
from kille.net.wire import WireFormat
import os, sys
wire = WireFormat(domain_id=int(os.environ["ROS_DOMAIN_ID"]), distro=os.environ["ROS_DISTRO"])
session = Ros2Session(wire, sys.argv[1])
print("ready", flush=True)
sys.stdin.readline()
session.close()
"""
TEARDOWN_FAULTS = (0, -signal.SIGSEGV)
"""How the survivor may end: closing a Fast DDS participant after a shared-memory peer was
SIGKILLed segfaulted once in about a dozen runs (session 6, in ``destroy_node``, not found in
kille's code). The survivor runs in a process of its own so that such a fault cannot take the
test run with it; what this test checks is the files."""


def node(name: str) -> subprocess.Popen[str]:
    """A process holding one kille ROS 2 session, ready once it has printed so."""
    process = subprocess.Popen(
        [sys.executable, "-c", NODE, name], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    assert process.stdout is not None and "ready" in process.stdout.readline()
    return process


def test_a_killed_processs_segments_are_removed_and_a_live_ones_kept() -> None:
    survivor = node("kille_survivor")
    doomed = node("kille_doomed")
    try:
        files = mapped_files(doomed.pid)  # its own segments and ports, and peers' it reads
        os.kill(doomed.pid, signal.SIGKILL)
        doomed.wait(timeout=10)
        ours = {file for file in mapped_files(survivor.pid) if in_use(file)}
        left = {file for file in files if file.exists() and not in_use(file)}
        segments = {file for file in left if "port" not in file.name}
        assert segments, "SIGKILL left no segment behind?"
        removed = set(remove_unused(files | ours))
        assert left <= removed and not any(file.exists() for file in left)
        assert {file.with_name(file.name + "_el") for file in segments} <= removed
        assert ours and all(file.exists() for file in ours) and not removed & ours
    finally:
        if doomed.poll() is None:
            doomed.kill()
            doomed.wait()
        survivor.communicate("\n", timeout=20)
    assert mapped_files(doomed.pid) == set()
    assert survivor.returncode in TEARDOWN_FAULTS
