"""A small XML element tree that remembers where each element starts (line and column).

``xml.etree`` forgets line numbers, so the OpenDial reader parses with expat directly. Comments
and processing instructions are dropped; external entities are never fetched.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from xml.parsers import expat

from kille.engine.readers.validation import Where
from kille.errors import DomainError


@dataclass(frozen=True)
class XmlElement:
    """One element: tag, attributes, child elements, its own text, and where it starts."""

    tag: str
    attributes: Mapping[str, str]
    children: tuple[XmlElement, ...]
    text: str
    where: Where

    def attribute(self, name: str) -> str | None:
        """The attribute's value, or None when it is absent."""
        return self.attributes.get(name)


@dataclass
class _Open:
    tag: str
    attributes: dict[str, str]
    where: Where
    children: list[XmlElement] = field(default_factory=list)
    text: list[str] = field(default_factory=list)

    def close(self) -> XmlElement:
        attributes = MappingProxyType(self.attributes)
        text = "".join(self.text)
        return XmlElement(self.tag, attributes, tuple(self.children), text, self.where)


def parse_xml_file(path: Path) -> XmlElement:
    """The root element of an XML file.

    Raises:
        DomainError: when the file cannot be read or is not well-formed XML.
    """
    try:
        data = path.read_bytes()
    except OSError as error:
        raise DomainError(f"cannot read the file: {error.strerror}", path=path) from None
    return parse_xml(data, str(path))


MAX_DEPTH = 100
"""Levels of elements a document may nest (OpenDial's domains nest about 10)."""
MAX_ELEMENTS = 200_000
"""Elements a document may have."""


def parse_xml(data: bytes | str, path: str) -> XmlElement:
    """The root element of an XML document; ``path`` names it in errors.

    Raises:
        DomainError: when the document is not well-formed XML, declares an encoding Python does
            not know, or nests deeper than :data:`MAX_DEPTH` or has more than
            :data:`MAX_ELEMENTS` elements.
    """
    parser = expat.ParserCreate()
    stack: list[_Open] = [_Open("#document", {}, Where(path))]
    count = 0

    def start(tag: str, attributes: dict[str, str]) -> None:
        nonlocal count
        where = Where(path, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
        count += 1
        if len(stack) > MAX_DEPTH:
            raise where.error(f"elements nested more than {MAX_DEPTH} levels deep")
        if count > MAX_ELEMENTS:
            raise where.error(f"more than {MAX_ELEMENTS:,} elements")
        stack.append(_Open(tag, attributes, where))

    def end(tag: str) -> None:
        element = stack.pop().close()
        stack[-1].children.append(element)

    def characters(text: str) -> None:
        stack[-1].text.append(text)

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
    try:
        parser.Parse(data, True)
    except expat.ExpatError as error:
        message = expat.ErrorString(error.code)
        raise DomainError(
            f"not well-formed XML: {message}", path=path, line=error.lineno, column=error.offset + 1
        ) from None
    except (LookupError, ValueError) as error:  # an encoding Python does not know
        raise DomainError(f"cannot read the XML: {error}", path=path, line=1) from None
    return stack[0].children[0]
