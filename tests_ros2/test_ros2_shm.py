"""Fast DDS's shared-memory files of a killed rclpy process are removed after it
(``kille.net.fastdds_shm``), and those of a live one are left alone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

from kille.net.fastdds_shm import mapped_files, remove_unused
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
        files = mapped_files(doomed.pid)
        segments = {file for file in files if "port" not in file.name}
        assert segments, "the process mapped no Fast DDS segment"
        ours = mapped_files(os.getpid())
        assert ours and not segments & ours
        os.kill(doomed.pid, signal.SIGKILL)
        doomed.wait(timeout=10)
        assert all(file.exists() for file in segments), "SIGKILL left nothing behind?"
        removed = set(remove_unused(files | ours))
        assert segments <= removed
        assert {file.with_name(file.name + "_el") for file in segments} <= removed
        assert not any(file.exists() for file in segments)
        assert all(file.exists() for file in ours) and not removed & ours
    finally:
        if doomed.poll() is None:
            doomed.kill()
            doomed.wait()
        live.close()
    assert mapped_files(doomed.pid) == set()
