"""A backend whose frames come from the camera topics: what a remote process reads instead of a
sensor (the dialogue node's visual searches use it).

It takes frames only while it is being read: the first read subscribes to the camera topics, and
the subscriptions end once no read has come for ``linger`` seconds. A dialogue node that grounds
an utterance now and then thus costs the camera (and the network between them) nothing between
turns, instead of 65 MB/s of frames it would not look at.
"""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Callable

from kille.backends.base import LIVE, Backend
from kille.errors import BackendError
from kille.frame import RGBDFrame
from kille.net.frames import FramePairer, describe_arrivals
from kille.net.session import Received, Session, Subscription
from kille.net.topics import CAMERA_DEPTH, CAMERA_INFO_TOPIC, CAMERA_RGB

FRAME_TIMEOUT = 5.0
"""Seconds :meth:`NetworkCamera.read` waits for a frame before it gives up."""
LINGER = 3.0
"""Seconds the camera topics stay subscribed after the last read."""


class NetworkCamera(Backend):
    """Frames published by a camera node.

    Args:
        session: The session the camera topics are subscribed on.
        timeout: Seconds a read waits for a new frame.
        linger: Seconds the subscriptions outlive the last read.
    """

    capabilities = frozenset({LIVE})

    def __init__(
        self, session: Session, timeout: float = FRAME_TIMEOUT, linger: float = LINGER
    ) -> None:
        super().__init__()
        self.session = session
        self.timeout = timeout
        self.linger = linger
        self._pairer = FramePairer()
        self._arrived = threading.Condition()
        self._newest: RGBDFrame | None = None
        self._fresh = False
        self._subscriptions: list[Subscription] = []
        self._readers = 0
        self._timer: threading.Timer | None = None
        self._timers_started = 0

    @property
    def subscribed(self) -> bool:
        """Whether the camera topics are subscribed now."""
        with self._arrived:
            return bool(self._subscriptions)

    def _release(self) -> None:
        with self._arrived:
            self._stop_timer()
            subscriptions = self._take_subscriptions()
        self._undeclare(subscriptions)

    def read(self) -> RGBDFrame:
        """The next frame that arrives (one not returned before).

        Raises:
            BackendError: No new frame within the timeout (no camera node running?).
        """
        self._require_open()
        with self._arrived:
            self._readers += 1
            self._stop_timer()
            try:
                self._subscribe()
                before = Counter(self._pairer.counts)
                if not self._arrived.wait_for(lambda: self._fresh, timeout=self.timeout):
                    raise BackendError(self._no_frame(Counter(self._pairer.counts) - before))
                self._fresh = False
                assert self._newest is not None
                return self._newest
            finally:
                self._readers -= 1
                self._start_timer()

    def _no_frame(self, arrived: Counter[str]) -> str:
        """Why a read found no frame, from what ``arrived`` while it waited."""
        if not +arrived:
            return (
                f"no camera frame on {CAMERA_RGB.name} within {self.timeout:g} s:"
                " is a camera node running and connected?"
            )
        return (
            f"no whole camera frame within {self.timeout:g} s, though"
            f" {describe_arrivals(arrived)} arrived (a frame needs the three of one stamp):"
            " the camera's large messages are lost on the way (a ROS 2 camera driver on"
            ' Fast DDS defaults? See "Camera drivers" in docs/distributed.md)'
        )

    def _subscribe(self) -> None:
        """Subscribe to the camera topics unless subscribed (lock held)."""
        if not self._subscriptions:
            for part, topic in (
                ("rgb", CAMERA_RGB),
                ("depth", CAMERA_DEPTH),
                ("camera_info", CAMERA_INFO_TOPIC),
            ):
                subscription = self.session.subscribe(
                    topic.name, topic.msgtype, self._add(part), topic.qos
                )
                self._subscriptions.append(subscription)

    def _start_timer(self) -> None:
        """End the subscriptions ``linger`` seconds from now unless read again (lock held)."""
        self._timers_started += 1
        self._timer = threading.Timer(self.linger, self._expire, (self._timers_started,))
        self._timer.daemon = True
        self._timer.start()

    def _stop_timer(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None

    def _expire(self, timer: int) -> None:
        """The linger timer ``timer`` ran out: end the subscriptions, unless a read came since."""
        with self._arrived:
            if self._readers or timer != self._timers_started:
                return
            subscriptions = self._take_subscriptions()
        self._undeclare(subscriptions)

    def _take_subscriptions(self) -> list[Subscription]:
        """Forget the subscriptions (lock held; the caller undeclares them outside it) and the
        frame not yet read, which would be stale by the next subscription."""
        subscriptions, self._subscriptions = self._subscriptions, []
        self._fresh = False
        return subscriptions

    @staticmethod
    def _undeclare(subscriptions: list[Subscription]) -> None:
        for subscription in subscriptions:
            subscription.undeclare()

    def _add(self, part: str) -> Callable[[Received], None]:
        def add(received: Received) -> None:
            frame = self._pairer.add(part, received.message)
            if frame is None:
                return
            with self._arrived:
                self._newest, self._fresh = frame, True
                self._arrived.notify_all()

        return add
