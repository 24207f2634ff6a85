"""Taught nouns in the distributed dialogue node's visual searches: perception ranks the objects.

The object memory lives in the perception process, the searches run in the dialogue process; both
receive the same camera frames. To check whether an object of a frame is a "cup", the dialogue node
sends perception a ``rank`` command naming the frame by its stamp and the object by its pixel box
and mask; perception recognises the object in its copy of that frame and answers with every
label's score. The labels perception announces say which nouns were taught. The colour saliency of
a taught noun is not available remotely (its map is flat), so attention does not steer by it.
"""

from __future__ import annotations

import base64
from collections.abc import Callable, Collection

import numpy as np

from kille.errors import KilleError, PerceptionError
from kille.frame import RGBDFrame
from kille.net.frames import frame_stamp
from kille.net.perception_client import PerceptionClient
from kille.perception.learned_nouns import MIN_SCORE
from kille.perception.saliency import FloatMap, FrameContext
from kille.perception.segment import Box, SegmentedObject, segment_from_mask


def segment_arguments(frame: RGBDFrame, segment: SegmentedObject) -> dict[str, str]:
    """The ``rank`` command's fields for a segment: the frame's stamp, the box ``x,y,w,h`` and the
    mask within the box (bits packed row by row, base64)."""
    crop = segment.mask[segment.box.slices()]
    return {
        "stamp": str(frame_stamp(frame)),
        "box": ",".join(str(value) for value in segment.box.as_list()),
        "mask": base64.b64encode(np.packbits(crop, axis=None).tobytes()).decode("ascii"),
    }


def segment_from_arguments(arguments: dict[str, str], frame: RGBDFrame) -> SegmentedObject:
    """The segment :func:`segment_arguments` describes, in ``frame``.

    Raises:
        PerceptionError: A box or mask that cannot be read or does not fit the frame.
    """
    try:
        x, y, width, height = (int(value) for value in arguments["box"].split(","))
        packed = np.frombuffer(base64.b64decode(arguments["mask"], validate=True), np.uint8)
    except (ValueError, KeyError) as error:
        raise PerceptionError(f"cannot read the segment: {error}") from None
    box = Box(x, y, width, height)
    if width < 1 or height < 1 or box.expanded(0, frame.shape) != box:
        raise PerceptionError(f"box {x},{y},{width},{height} does not fit the frame")
    if packed.size * 8 < width * height:
        raise PerceptionError(f"the mask has fewer bits than box {x},{y},{width},{height}")
    mask = np.zeros(frame.shape, dtype=bool)
    bits = np.unpackbits(packed, count=width * height).astype(bool)
    mask[box.slices()] = bits.reshape(height, width)
    return segment_from_mask(frame, mask, 0)


class RemoteLearnedNouns:
    """Taught nouns checked by the perception node (a
    :class:`~kille.perception.learned_nouns.NounRecogniser`).

    Args:
        client: The connection to the perception node.
        labels: The labels perception announced last (called at every use).
        min_score: See :data:`~kille.perception.learned_nouns.MIN_SCORE`.
    """

    def __init__(
        self,
        client: PerceptionClient,
        labels: Callable[[], Collection[str]],
        min_score: float = MIN_SCORE,
    ) -> None:
        self.client = client
        self.labels = labels
        self._min_score = min_score

    @property
    def min_score(self) -> float:
        """See :data:`~kille.perception.learned_nouns.MIN_SCORE`."""
        return self._min_score

    def knows(self, noun: str) -> bool:
        """Whether perception announced ``noun`` among its labels."""
        return noun in self.labels()

    def ranking(self, context: FrameContext, segment: SegmentedObject) -> dict[str, float]:
        """Every label's score for the segment, from perception (once per frame and object).

        Raises:
            PerceptionError: Perception did not answer, or could not rank the object (it no
                longer has the frame, say).
        """
        key = ("remote-nouns", segment.box, segment.pixel_count)
        if key not in context.memo:
            context.memo[key] = self._request(context.frame, segment)
        ranking: dict[str, float] = context.memo[key]
        return ranking

    def colour_likelihood(self, noun: str, context: FrameContext) -> FloatMap:
        """Flat: the label's colours stay with perception."""
        return np.ones(context.rows.size, dtype=np.float32)

    def _request(self, frame: RGBDFrame, segment: SegmentedObject) -> dict[str, float]:
        try:
            result = self.client.request("rank", **segment_arguments(frame, segment))
        except KilleError as error:
            raise PerceptionError(f"perception could not rank an object: {error}") from None
        if not result.get("ok"):
            raise PerceptionError(f"perception could not rank an object: {result.get('error')}")
        return {str(label): float(score) for label, score in result.get("ranking", [])}
