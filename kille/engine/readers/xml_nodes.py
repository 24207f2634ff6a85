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


def parse_xml(data: bytes | str, path: str) -> XmlElement:
    """The root element of an XML document; ``path`` names it in errors.

    Raises:
        DomainError: when the document is not well-formed XML.
    """
    parser = expat.ParserCreate()
    stack: list[_Open] = [_Open("#document", {}, Where(path))]

    def start(tag: str, attributes: dict[str, str]) -> None:
        where = Where(path, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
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
    return stack[0].children[0]
