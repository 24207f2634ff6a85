"""Backend specs: strings such as ``synthetic:tabletop?seed=3`` or ``replay:run1?loop=1&rate=30``.

A spec is ``SCHEME[:TARGET][?NAME=VALUE&NAME=VALUE...]``. The scheme picks the backend, the target
is what it opens (a scene, a recording, a device index) and the options tune it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from kille.errors import BackendError

_TRUE = {"1", "true", "yes", "on"}
_FALSE = {"0", "false", "no", "off"}


@dataclass(frozen=True)
class BackendSpec:
    """A parsed backend spec.

    Attributes:
        text: The spec as given.
        scheme: The backend's name (``synthetic``, ``replay``, ``kinect``...).
        target: What follows the colon, without options ('' when absent).
        options: The ``NAME=VALUE`` options.
    """

    text: str
    scheme: str
    target: str = ""
    options: dict[str, str] = field(default_factory=dict)

    @classmethod
    def parse(cls, text: str) -> BackendSpec:
        """Parse a spec string.

        Raises:
            BackendError: The spec is empty or an option is not ``NAME=VALUE``.
        """
        body, _, query = text.partition("?")
        scheme, _, target = body.partition(":")
        if not scheme:
            raise BackendError(f"empty backend spec {text!r}: expected SCHEME[:TARGET][?OPTIONS]")
        options: dict[str, str] = {}
        for item in filter(None, query.split("&")):
            name, equals, value = item.partition("=")
            if not equals or not name:
                raise BackendError(f"backend spec {text!r}: option {item!r} is not NAME=VALUE")
            options[name] = value
        return cls(text=text, scheme=scheme.strip().lower(), target=target, options=options)

    def check_options(self, known: set[str]) -> None:
        """Raise a BackendError naming any option the backend does not know."""
        unknown = sorted(set(self.options) - known)
        if unknown:
            allowed = ", ".join(sorted(known)) or "none"
            raise BackendError(
                f"backend spec {self.text!r}: unknown option(s) {', '.join(unknown)}"
                f" (known for {self.scheme}: {allowed})"
            )

    def flag(self, name: str, default: bool = False) -> bool:
        """A boolean option (1/0, true/false, yes/no, on/off)."""
        value = self.options.get(name)
        if value is None:
            return default
        if value.lower() in _TRUE:
            return True
        if value.lower() in _FALSE:
            return False
        raise BackendError(f"backend spec {self.text!r}: option {name}={value!r} is not a boolean")

    def number(self, name: str, default: float | None = None) -> float | None:
        """A non-negative numeric option."""
        value = self.options.get(name)
        if value is None:
            return default
        try:
            number = float(value)
        except ValueError:
            number = -1.0
        if not number >= 0:
            raise BackendError(
                f"backend spec {self.text!r}: option {name}={value!r} is not a number >= 0"
            )
        return number

    def integer(self, name: str, default: int | None = None) -> int | None:
        """A non-negative integer option."""
        value = self.options.get(name)
        if value is None:
            return default
        if not value.isdigit():
            raise BackendError(
                f"backend spec {self.text!r}: option {name}={value!r} is not an integer >= 0"
            )
        return int(value)


def loop_spec(spec: str) -> str:
    """A replay spec that loops (a scenario's camera keeps delivering frames)."""
    if not spec.startswith("replay:") or "loop=" in spec:
        return spec
    return f"{spec}{'&' if '?' in spec else '?'}loop=1"
