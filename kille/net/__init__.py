"""Distributed mode: kille's parts as processes over Zenoh, in ROS 2's wire layout.

:mod:`kille.net.wire` owns the wire format, :mod:`kille.net.session` the publish/subscribe
interface (Zenoh or in-process), and the ``*_node`` modules the processes (``docs/distributed.md``).
"""
