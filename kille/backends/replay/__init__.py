"""Replay of recordings: TUM RGB-D folders, libfreenect record dumps, ROS 1 and ROS 2 bags."""

from kille.backends.replay.backend import Recording, ReplayBackend
from kille.backends.replay.freenect_dump import FreenectDump
from kille.backends.replay.tum import TumFolder, write_tum

__all__ = ["FreenectDump", "Recording", "ReplayBackend", "TumFolder", "write_tum"]
