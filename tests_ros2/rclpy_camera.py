"""A camera driver written with rclpy alone: publishes ``sensor_msgs/Image`` colour (rgb8), depth
(16UC1, millimetres) and ``sensor_msgs/CameraInfo`` on kille's camera topics, best effort, built
with rclpy's own message classes (the pixels come from kille's synthetic scene).

    python -m tests_ros2.rclpy_camera [RATE]
"""

from __future__ import annotations

import sys
import time

import numpy as np
import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header

from kille.backends.registry import open_backend
from kille.backends.scene_steps import apply_scene_step


def main() -> None:
    rate = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0
    with open_backend("synthetic:small") as backend:
        apply_scene_step(backend, "show", "cup-1")
        frame = backend.read()
    rclpy.init()
    node = rclpy.create_node("rclpy_camera")
    qos = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
    colour = node.create_publisher(Image, "/kille/camera/rgb", qos)
    depth = node.create_publisher(Image, "/kille/camera/depth", qos)
    info = node.create_publisher(CameraInfo, "/kille/camera/camera_info", qos)
    height, width = frame.shape
    millimetres = np.nan_to_num(frame.depth * 1000.0, nan=0.0).astype("<u2")
    k = frame.intrinsics
    print("rclpy camera ready", flush=True)
    while rclpy.ok():
        now = time.time_ns()
        head = Header(frame_id="rclpy_camera")
        head.stamp.sec, head.stamp.nanosec = divmod(now, 1_000_000_000)
        rgb = Image(header=head, height=height, width=width, encoding="rgb8", step=width * 3)
        rgb.data = np.ascontiguousarray(frame.rgb).tobytes()
        raw = Image(header=head, height=height, width=width, encoding="16UC1", step=width * 2)
        raw.data = millimetres.tobytes()
        camera = CameraInfo(header=head, height=height, width=width, distortion_model="plumb_bob")
        camera.d = [0.0] * 5
        camera.k = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
        camera.p = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
        for publisher, message in ((colour, rgb), (depth, raw), (info, camera)):
            publisher.publish(message)
        time.sleep(1.0 / rate)


if __name__ == "__main__":
    main()
