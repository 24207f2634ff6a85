"""Backends by name: ``open_backend("synthetic:tabletop")`` and friends.

Each scheme maps to a factory ``(spec, base_dir) -> Backend`` in its own module, imported only when
the scheme is used, so optional dependencies (rosbags, freenect) are needed only by the backends
that use them.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from pathlib import Path

from kille.backends.base import Backend
from kille.backends.spec import BackendSpec
from kille.errors import BackendError

BackendFactory = Callable[[BackendSpec, Path | None], Backend]
"""Builds a configured (not yet open) backend from a parsed spec and the base directory."""

_FACTORIES: dict[str, str | BackendFactory] = {
    "synthetic": "kille.backends.synthetic.backend:backend_from_spec",
    "replay": "kille.backends.replay.formats:backend_from_spec",
    "kinect": "kille.backends.kinect:backend_from_spec",
}


def register_scheme(scheme: str, factory: BackendFactory) -> None:
    """Make ``scheme:...`` specs build backends with ``factory`` (replaces an existing scheme)."""
    _FACTORIES[scheme.lower()] = factory


def known_schemes() -> tuple[str, ...]:
    """The schemes specs may use, sorted."""
    return tuple(sorted(_FACTORIES))


def create_backend(spec: str, base_dir: Path | None = None) -> Backend:
    """A configured backend for ``spec``, not yet open.

    Args:
        spec: ``synthetic:SCENE[?...]``, ``replay:PATH[?loop=1&rate=30]``, ``kinect[:INDEX]``.
        base_dir: Relative paths in the spec are taken relative to this directory.

    Raises:
        BackendError: Unknown scheme or bad options (the message lists what is known).
    """
    parsed = BackendSpec.parse(spec)
    factory = _FACTORIES.get(parsed.scheme)
    if factory is None:
        raise BackendError(
            f"unknown backend {parsed.scheme!r} in spec {spec!r};"
            f" known backends: {', '.join(known_schemes())}"
        )
    if isinstance(factory, str):
        factory = _load_factory(factory)
    return factory(parsed, base_dir)


def open_backend(spec: str, base_dir: Path | None = None) -> Backend:
    """A backend for ``spec``, already open; close it (or use it in a ``with`` block) when done.

    Example:
        >>> with open_backend("synthetic:tabletop") as backend:  # doctest: +SKIP
        ...     frame = backend.read()
    """
    return create_backend(spec, base_dir).open()


def resolve_path(target: str, base_dir: Path | None) -> Path:
    """The spec's target as a path, relative to ``base_dir`` when it is relative."""
    path = Path(target).expanduser()
    if base_dir is not None and not path.is_absolute():
        path = base_dir / path
    return path


def _load_factory(reference: str) -> BackendFactory:
    module_name, _, function_name = reference.partition(":")
    factory: BackendFactory = getattr(importlib.import_module(module_name), function_name)
    return factory
