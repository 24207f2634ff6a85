"""Take a subscription's serialized messages straight from rcl, with the whole message info.

Jazzy's rclpy (7.1) hands Python a message's source timestamp and sequence numbers but not its
publisher's gid (Kilted's 9.1 does). rcl has it: ``rcl_take_serialized_message`` fills an
``rmw_message_info_t`` whose ``publisher_gid`` is the gid ``ros2 topic info -v`` lists. This
module calls it through ctypes on the rcl that rclpy's extension is linked with, into one buffer
that is reused for every message (rclpy allocates and frees one per message).

The structures are those of ``rmw/types.h`` and ``rcutils/types/uint8_array.h`` of Jazzy and
Kilted (the gid storage is 16 bytes since Iron); with an older rclpy (Humble's 3.x, 24-byte gids)
:func:`supported` is False and rclpy's own take is used (no gid).
"""

from __future__ import annotations

import ctypes
import importlib.metadata
import threading
from typing import Any

from rclpy.impl.implementation_singleton import rclpy_implementation

from kille.errors import WireError

RCL_RET_OK = 0
RCL_RET_SUBSCRIPTION_TAKE_FAILED = 401
GID_STORAGE_SIZE = 16
"""``RMW_GID_STORAGE_SIZE`` of Jazzy and later."""
INITIAL_CAPACITY = 4096
"""The buffer's first size; rmw grows it to the largest message taken."""
FIRST_SUPPORTED_RCLPY = 4
"""rclpy's major version of Iron, the first distro with 16-byte gids."""


def supported() -> bool:
    """Whether the installed rclpy's rcl has the structures this module knows."""
    try:
        major = importlib.metadata.version("rclpy").split(".")[0]
    except importlib.metadata.PackageNotFoundError:
        return False
    return major.isdigit() and int(major) >= FIRST_SUPPORTED_RCLPY


class _Allocator(ctypes.Structure):
    _fields_ = [
        ("allocate", ctypes.c_void_p),
        ("deallocate", ctypes.c_void_p),
        ("reallocate", ctypes.c_void_p),
        ("zero_allocate", ctypes.c_void_p),
        ("state", ctypes.c_void_p),
    ]


class _SerializedMessage(ctypes.Structure):
    """``rcutils_uint8_array_t`` (``rcl_serialized_message_t``)."""

    _fields_ = [
        ("buffer", ctypes.POINTER(ctypes.c_uint8)),
        ("buffer_length", ctypes.c_size_t),
        ("buffer_capacity", ctypes.c_size_t),
        ("allocator", _Allocator),
    ]


class _Gid(ctypes.Structure):
    _fields_ = [
        ("implementation_identifier", ctypes.c_char_p),
        ("data", ctypes.c_uint8 * GID_STORAGE_SIZE),
    ]


class _MessageInfo(ctypes.Structure):
    """``rmw_message_info_t``."""

    _fields_ = [
        ("source_timestamp", ctypes.c_int64),
        ("received_timestamp", ctypes.c_int64),
        ("publication_sequence_number", ctypes.c_uint64),
        ("reception_sequence_number", ctypes.c_uint64),
        ("publisher_gid", _Gid),
        ("from_intra_process", ctypes.c_bool),
    ]


class _ErrorString(ctypes.Structure):
    _fields_ = [("str", ctypes.c_char * 1024)]


def _library() -> ctypes.CDLL:
    """rclpy's extension module; its symbol lookups reach the rcl and rcutils it is linked
    with (the ones rclpy's handles belong to)."""
    library = ctypes.CDLL(rclpy_implementation.__file__)
    library.rcl_take_serialized_message.argtypes = (
        ctypes.c_void_p,
        ctypes.POINTER(_SerializedMessage),
        ctypes.POINTER(_MessageInfo),
        ctypes.c_void_p,
    )
    library.rcl_take_serialized_message.restype = ctypes.c_int
    library.rcutils_get_default_allocator.restype = _Allocator
    library.rcutils_uint8_array_init.argtypes = (
        ctypes.POINTER(_SerializedMessage),
        ctypes.c_size_t,
        ctypes.POINTER(_Allocator),
    )
    library.rcutils_uint8_array_init.restype = ctypes.c_int
    library.rcutils_uint8_array_fini.argtypes = (ctypes.POINTER(_SerializedMessage),)
    library.rcutils_get_error_string.restype = _ErrorString
    return library


class SerializedTaker:
    """Takes serialized messages of rclpy subscriptions into one buffer of its own; one thread
    at a time (a take loop's), the lock guards against :meth:`close` meanwhile."""

    def __init__(self) -> None:
        self._rcl = _library()
        self._message = _SerializedMessage()
        self._info = _MessageInfo()
        self._lock = threading.Lock()
        allocator = self._rcl.rcutils_get_default_allocator()
        if self._rcl.rcutils_uint8_array_init(
            ctypes.byref(self._message), INITIAL_CAPACITY, ctypes.byref(allocator)
        ):
            raise WireError(f"rcutils could not allocate a message buffer: {self._error()}")
        self._open = True

    def take(self, subscription: Any) -> tuple[bytes, dict[str, Any]] | None:
        """The next message of ``subscription`` (an rclpy subscription's handle, entered) as
        its CDR bytes and its message info, in rclpy's keys with ``publisher_gid`` as Kilted's
        rclpy gives it (``{"implementation_identifier": ..., "data": bytes}``); None when none
        is waiting.

        Raises:
            WireError: rcl failed (its message).
        """
        with self._lock:
            if not self._open:
                return None
            status = self._rcl.rcl_take_serialized_message(
                subscription.pointer, ctypes.byref(self._message), ctypes.byref(self._info), None
            )
            if status == RCL_RET_SUBSCRIPTION_TAKE_FAILED:
                return None
            if status != RCL_RET_OK:
                raise WireError(f"rcl could not take a message ({status}): {self._error()}")
            data = ctypes.string_at(self._message.buffer, self._message.buffer_length)
            info = self._info
            identifier = info.publisher_gid.implementation_identifier or b""
            return data, {
                "source_timestamp": info.source_timestamp,
                "received_timestamp": info.received_timestamp,
                "publication_sequence_number": info.publication_sequence_number,
                "reception_sequence_number": info.reception_sequence_number,
                "publisher_gid": {
                    "implementation_identifier": identifier.decode(),
                    "data": bytes(info.publisher_gid.data),
                },
            }

    def close(self) -> None:
        """Free the buffer (once no take is running); later takes return None."""
        with self._lock:
            if self._open:
                self._open = False
                self._rcl.rcutils_uint8_array_fini(ctypes.byref(self._message))

    def _error(self) -> str:
        message = bytes(self._rcl.rcutils_get_error_string().str)
        self._rcl.rcutils_reset_error()
        return message.decode(errors="replace")
