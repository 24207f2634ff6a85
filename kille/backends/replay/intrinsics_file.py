"""The ``intrinsics.yaml`` side file that kille writes next to a recording (fx, fy, cx, cy)."""

from __future__ import annotations

from pathlib import Path

import yaml

from kille.errors import RecordingError
from kille.frame import KINECT_V1, Intrinsics

INTRINSICS_FILE = "intrinsics.yaml"
_KEYS = ("fx", "fy", "cx", "cy")


def read_intrinsics(folder: Path) -> Intrinsics:
    """The intrinsics stored in ``folder``, or the Kinect v1 defaults when there is no file.

    Raises:
        RecordingError: The file exists but is not a mapping of the four numbers.
    """
    path = folder / INTRINSICS_FILE
    if not path.exists():
        return KINECT_V1
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as error:
        raise RecordingError(f"cannot read camera intrinsics: {error}", path=path) from None
    if not isinstance(data, dict) or not all(
        isinstance(data.get(key), int | float) for key in _KEYS
    ):
        raise RecordingError(f"expected numbers {', '.join(_KEYS)}", path=path)
    return Intrinsics(*(float(data[key]) for key in _KEYS))


def write_intrinsics(folder: Path, intrinsics: Intrinsics) -> None:
    """Store the intrinsics in ``folder``."""
    values = {key: float(getattr(intrinsics, key)) for key in _KEYS}
    (folder / INTRINSICS_FILE).write_text(yaml.safe_dump(values, sort_keys=False), encoding="utf-8")
