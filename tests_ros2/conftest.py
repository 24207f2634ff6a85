"""The suite against ROS 2 itself: run in an environment with ROS 2's wheels (``.ci/run`` makes
one: ``.venv-ros2``), never in kille's main one.

Every run gets a ROS domain of its own and discovery on this host only, for this process and the
processes it starts."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("ROS_DISTRO", "jazzy")  # the wheels installed: jazzy or kilted
os.environ["ROS_DOMAIN_ID"] = str(1 + os.getpid() % 100)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.pop("ROS_LOCALHOST_ONLY", None)
os.environ.pop("RMW_IMPLEMENTATION", None)  # ROS 2's default: Fast DDS from the wheels


@pytest.fixture(scope="session")
def domain_id() -> int:
    return int(os.environ["ROS_DOMAIN_ID"])
