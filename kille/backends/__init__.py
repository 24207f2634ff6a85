"""Sensor sources behind one small protocol, and a registry by name (see ``docs/backends.md``).

>>> from kille.backends import open_backend
>>> with open_backend("synthetic:small") as backend:  # doctest: +SKIP
...     frame = backend.read()
"""

from kille.backends.base import Backend, FunctionBackend
from kille.backends.registry import create_backend, known_schemes, open_backend, register_scheme
from kille.errors import EndOfStream
from kille.frame import Intrinsics, RGBDFrame

__all__ = [
    "Backend",
    "EndOfStream",
    "FunctionBackend",
    "Intrinsics",
    "RGBDFrame",
    "create_backend",
    "known_schemes",
    "open_backend",
    "register_scheme",
]
