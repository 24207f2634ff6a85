"""The names distributed-mode settings choose from, apart from the modules that use them (the
command line offers them without loading Zenoh or rosbags)."""

from __future__ import annotations

from typing import Literal

Mode = Literal["peer", "client", "router"]
MODES: tuple[Mode, ...] = ("peer", "client", "router")

Transport = Literal["zenoh", "ros2"]
TRANSPORTS: tuple[Transport, ...] = ("zenoh", "ros2")
"""Zenoh in rmw_zenoh's layout, or rclpy on ROS 2's own middleware."""

KeyStyle = Literal["rmw_zenoh", "ros2dds"]
KEY_STYLES: tuple[KeyStyle, ...] = ("rmw_zenoh", "ros2dds")

DISTRO_NAMES = ("humble", "jazzy", "kilted", "rolling")
"""The ROS 2 distributions kille can speak to."""

DEPTH_ENCODINGS = ("32FC1", "16UC1")
"""How the camera node may encode depth (the first is the default)."""
