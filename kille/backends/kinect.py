"""Kinect v1 (Xbox 360 models 1414 / 1473) through libfreenect's Python binding ``freenect``.

Discovery uses pyusb (the Kinect shows up as three USB devices of vendor 045e: camera 02ae, motor
02b0, audio 02ad). Frames come from libfreenect's synchronous API: colour as RGB, depth either
registered to the colour camera in millimetres (``depth=registered``, the default) or the raw
11-bit values (``depth=raw``, converted to metres as in :mod:`kille.backends.kinect_depth`; the
only mode fakenect replays). Install with ``pip install 'kille[kinect]'``, which builds the binding
against libfreenect (Debian: ``apt-get install libfreenect-dev``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from kille.backends.base import LIVE, Backend
from kille.backends.kinect_depth import millimetres_to_metres, raw_to_metres
from kille.backends.spec import BackendSpec
from kille.errors import BackendError, DeviceError
from kille.frame import KINECT_V1, RGBDFrame

MICROSOFT = 0x045E
"""USB vendor id of the Kinect's devices."""
KINECT_PARTS = {0x02AE: "camera", 0x02B0: "motor", 0x02AD: "audio"}
"""USB product ids of the Kinect v1's three devices."""
DEPTH_MODES = ("registered", "raw")

_INSTALL_BINDING = (
    "install the binding with: pip install 'kille[kinect]' (it builds against libfreenect;"
    " Debian: apt-get install libfreenect-dev first)"
)


@dataclass(frozen=True)
class KinectPart:
    """One USB device of an attached Kinect."""

    part: str
    vendor: int
    product: int
    bus: int
    address: int

    def describe(self) -> str:
        """One line for ``kille devices``."""
        return (
            f"Kinect {self.part:<6} {self.vendor:04x}:{self.product:04x}"
            f"  bus {self.bus:03d} device {self.address:03d}"
        )


def find_kinect_parts() -> list[KinectPart]:
    """The Kinect USB devices attached, sorted by bus and address.

    Raises:
        DeviceError: pyusb is not installed or finds no libusb.
    """
    try:
        import usb.core
    except ImportError:
        raise DeviceError("listing USB devices needs pyusb: pip install 'kille[kinect]'") from None
    try:
        found = usb.core.find(find_all=True, idVendor=MICROSOFT)
        devices = list(found) if found is not None else []
    except usb.core.NoBackendError:
        raise DeviceError(
            "pyusb finds no libusb library: install libusb (Debian: apt-get install libusb-1.0-0)"
        ) from None
    parts = [
        KinectPart(KINECT_PARTS[d.idProduct], d.idVendor, d.idProduct, int(d.bus), int(d.address))
        for d in devices
        if d.idProduct in KINECT_PARTS
    ]
    return sorted(parts, key=lambda part: (part.bus, part.address))


def load_freenect() -> ModuleType:
    """Import libfreenect's Python binding.

    Raises:
        DeviceError: The binding is not installed or cannot load libfreenect (with the fix).
    """
    try:
        import freenect
    except ModuleNotFoundError:
        raise DeviceError(f"the freenect binding is not installed: {_INSTALL_BINDING}") from None
    except ImportError as error:
        raise DeviceError(
            f"the freenect binding cannot load libfreenect ({error}); install libfreenect"
            " (Debian: apt-get install libfreenect0.5) or rebuild the binding: " + _INSTALL_BINDING
        ) from None
    result: ModuleType = freenect
    return result


class KinectBackend(Backend):
    """Live frames from a Kinect v1.

    Args:
        index: Which Kinect (0 for the first).
        depth_mode: ``registered`` (millimetres aligned to colour) or ``raw`` (11-bit values).
    """

    capabilities = frozenset({LIVE})

    def __init__(self, index: int = 0, depth_mode: str = "registered") -> None:
        super().__init__()
        if depth_mode not in DEPTH_MODES:
            raise BackendError(f"unknown Kinect depth mode {depth_mode!r} (known: registered, raw)")
        self.index = index
        self.depth_mode = depth_mode
        self._freenect: Any = None

    def _connect(self) -> None:
        freenect = load_freenect()
        context = freenect.init()
        if context is None:
            raise DeviceError(
                "libfreenect cannot start (no USB access?): check that libusb works and that you"
                " may use USB devices (udev rules of libfreenect, or run as root)"
            )
        try:
            count = int(freenect.num_devices(context))
        finally:
            freenect.shutdown(context)
        if self.index >= count:
            found = "no Kinect found" if count == 0 else f"{count} Kinect(s) found"
            raise DeviceError(
                f"no Kinect with index {self.index}: {found}; plug one in (and power it), then"
                " check with 'kille devices'"
            )
        self._freenect = freenect

    def _release(self) -> None:
        self._freenect.sync_stop()
        self._freenect = None

    def read(self) -> RGBDFrame:
        """Grab the next colour and depth images.

        Raises:
            DeviceError: The Kinect stopped delivering frames (unplugged, USB error).
        """
        self._require_open()
        freenect = self._freenect
        mode = (
            freenect.DEPTH_REGISTERED if self.depth_mode == "registered" else freenect.DEPTH_11BIT
        )
        depth = freenect.sync_get_depth(self.index, mode)
        video = freenect.sync_get_video(self.index, freenect.VIDEO_RGB)
        if depth is None or video is None:
            raise DeviceError(f"Kinect {self.index} delivers no frames (unplugged? USB error?)")
        raw = np.asarray(depth[0], dtype=np.uint16)
        metres = (
            millimetres_to_metres(raw) if self.depth_mode == "registered" else raw_to_metres(raw)
        )
        rgb = np.ascontiguousarray(video[0], dtype=np.uint8)
        return RGBDFrame(rgb, metres, KINECT_V1, time.monotonic())


def backend_from_spec(spec: BackendSpec, base_dir: Path | None) -> KinectBackend:
    """``kinect``, ``kinect:INDEX``, with ``?depth=registered|raw``."""
    spec.check_options({"depth"})
    target = spec.target.strip() or "0"
    if not target.isdigit():
        raise BackendError(f"backend spec {spec.text!r}: the Kinect index must be a number")
    return KinectBackend(int(target), spec.options.get("depth", "registered"))
