"""An rclpy node alone: prints every ``std_msgs/String`` on a topic, one line each, as
``ros2 topic echo`` would.

    python -m tests_ros2.rclpy_listener TOPIC
"""

from __future__ import annotations

import sys

import rclpy
from std_msgs.msg import String


def main() -> None:
    rclpy.init()
    node = rclpy.create_node("rclpy_listener")
    node.create_subscription(String, sys.argv[1], lambda m: print(m.data, flush=True), 10)
    print("rclpy listener ready", flush=True)
    rclpy.spin(node)


if __name__ == "__main__":
    main()
