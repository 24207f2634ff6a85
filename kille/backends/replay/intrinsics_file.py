"""The ``intrinsics.yaml`` side file that kille writes next to a recording (fx, fy, cx, cy)."""

from __future__ import annotations

from pathlib import Path

import yaml

from kille.errors import RecordingError
from kille.frame import KINECT_V1, Intrinsics
from kille.yaml_reader import YamlMap, load_yaml_file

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
    data = load_yaml_file(path, RecordingError)
    if not isinstance(data, YamlMap) or not all(
        isinstance(data.get(key), int | float) for key in _KEYS
    ):
        line = data.line if isinstance(data, YamlMap) else 1
        raise RecordingError(
            f"camera intrinsics: expected numbers {', '.join(_KEYS)}", path=path, line=line
        )
    return Intrinsics(*(float(data[key]) for key in _KEYS))


def write_intrinsics(folder: Path, intrinsics: Intrinsics) -> None:
    """Store the intrinsics in ``folder``."""
    values = {key: float(getattr(intrinsics, key)) for key in _KEYS}
    (folder / INTRINSICS_FILE).write_text(yaml.safe_dump(values, sort_keys=False), encoding="utf-8")
