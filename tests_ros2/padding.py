"""Where a CDR (XCDR1, little endian) message has padding: a walker over rosbags' definitions."""

from __future__ import annotations

import struct
from typing import Any

from kille.net.wire import WireFormat

SIZES = {
    "bool": 1, "byte": 1, "char": 1, "int8": 1, "uint8": 1, "int16": 2, "uint16": 2,
    "int32": 4, "uint32": 4, "float32": 4, "int64": 8, "uint64": 8, "float64": 8,
}  # fmt: skip
HEADER = 4
BASE, NAME, ARRAY = 1, 2, 3  # rosbags' node types (SEQUENCE is 4)


class _Walker:
    def __init__(self, wire: WireFormat, data: bytes) -> None:
        self.wire = wire
        self.data = data
        self.offset = HEADER
        self.padding: set[int] = set()

    def align(self, size: int) -> None:
        while (self.offset - HEADER) % size:
            self.padding.add(self.offset)
            self.offset += 1

    def count(self) -> int:
        self.align(4)
        (value,) = struct.unpack_from("<I", self.data, self.offset)
        self.offset += 4
        return int(value)

    def message(self, msgtype: str) -> None:
        for _, node in self.wire.typestore.get_msgdef(msgtype).fields:
            self.node(node)

    def node(self, node: Any) -> None:
        kind, detail = node
        if kind == BASE:
            self.base(detail[0])
        elif kind == NAME:
            self.message(detail)
        elif kind == ARRAY:
            self.items(detail[0], detail[1])
        else:
            self.items(detail[0], self.count())

    def items(self, node: Any, count: int) -> None:
        kind, detail = node
        if kind == BASE and detail[0] in SIZES and count:
            self.align(SIZES[detail[0]])
            self.offset += SIZES[detail[0]] * count
            return
        for _ in range(count):
            self.node(node)

    def base(self, name: str) -> None:
        if name == "string":
            length = self.count()  # counting the terminating zero
            self.offset += length
        else:
            self.align(SIZES[name])
            self.offset += SIZES[name]


def padding_offsets(wire: WireFormat, data: bytes, msgtype: str) -> set[int]:
    """The offsets of the padding bytes of ``data``, a CDR ``msgtype`` (with its header); the
    walk must end at the end of ``data`` but for trailing padding to 4 bytes."""
    walker = _Walker(wire, data)
    walker.message(msgtype)
    assert 0 <= len(data) - walker.offset < 4, (len(data), walker.offset)
    return walker.padding | set(range(walker.offset, len(data)))
