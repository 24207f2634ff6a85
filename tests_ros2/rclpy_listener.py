"""An rclpy node alone: prints every ``std_msgs/String`` on a topic, one line each, as
``ros2 topic echo`` would; "ready" once its subscription has matched a publisher (messages
published before that, reliable or not, would not reach it).

    python -m tests_ros2.rclpy_listener TOPIC
"""

from __future__ import annotations

import sys

import rclpy
from std_msgs.msg import String


def main() -> None:
    rclpy.init()
    node = rclpy.create_node("rclpy_listener")
    subscription = node.create_subscription(
        String, sys.argv[1], lambda m: print(m.data, flush=True), 10
    )
    while subscription.get_publisher_count() == 0:
        rclpy.spin_once(node, timeout_sec=0.05)
    print("rclpy listener ready", flush=True)
    rclpy.spin(node)


if __name__ == "__main__":
    main()
