"""Fast DDS's shared-memory files of a killed rclpy process are removed after it
(``kille.net.fastdds_shm``), and those of a live one are left alone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

from kille.net.fastdds_shm import in_use, mapped_files, remove_unused
from kille.net.ros2_session import Ros2Session
from kille.net.wire import WireFormat

NODE = """
from kille.net.ros2_session import Ros2Session
from kille.net.wire import WireFormat
import os, sys
session = Ros2Session(WireFormat(domain_id=int(os.environ["ROS_DOMAIN_ID"])), "kille_doomed")
print("ready", flush=True)
sys.stdin.readline()
"""


def test_a_killed_processs_segments_are_removed_and_a_live_ones_kept() -> None:
    wire = WireFormat(domain_id=int(os.environ["ROS_DOMAIN_ID"]), distro=os.environ["ROS_DISTRO"])
    live = Ros2Session(wire, "kille_survivor")
    doomed = subprocess.Popen(
        [sys.executable, "-c", NODE], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert doomed.stdout is not None and "ready" in doomed.stdout.readline()
        files = mapped_files(doomed.pid)  # its own segments and ports, and peers' it reads
        os.kill(doomed.pid, signal.SIGKILL)
        doomed.wait(timeout=10)
        ours = {file for file in mapped_files(os.getpid()) if in_use(file)}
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
        live.close()
    assert mapped_files(doomed.pid) == set()
