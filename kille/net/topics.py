"""The ROS topics of kille's processes and the message type each carries.

Listed in ``docs/distributed.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

from kille.net.wire import COMMAND_QOS, SENSOR_QOS, QoS


@dataclass(frozen=True)
class Topic:
    """A ROS topic with its message type and QoS.

    Attributes:
        name: The ROS name, e.g. ``/kille/camera/rgb``.
        msgtype: The message type, e.g. ``sensor_msgs/msg/Image``.
        qos: Publishers and subscribers of the topic use this QoS.
    """

    name: str
    msgtype: str
    qos: QoS


STRING = "std_msgs/msg/String"
IMAGE = "sensor_msgs/msg/Image"
CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
DETECTIONS = "vision_msgs/msg/Detection3DArray"

CAMERA_RGB = Topic("/kille/camera/rgb", IMAGE, SENSOR_QOS)
CAMERA_DEPTH = Topic("/kille/camera/depth", IMAGE, SENSOR_QOS)
CAMERA_INFO_TOPIC = Topic("/kille/camera/camera_info", CAMERA_INFO, SENSOR_QOS)
CAMERA_COMMAND = Topic("/kille/camera/command", STRING, COMMAND_QOS)
"""Scene steps for a camera whose backend controls its scene (``{"id", "step", "value"}``)."""
CAMERA_RESULT = Topic("/kille/camera/result", STRING, COMMAND_QOS)
"""What came of each scene step (``{"id", "ok", "error"}``)."""
PERCEPTION_DETECTIONS = Topic("/kille/perception/detections", DETECTIONS, SENSOR_QOS)
PERCEPTION_RECOGNITIONS = Topic("/kille/perception/recognitions", DETECTIONS, COMMAND_QOS)
"""Every recognition perception makes: the object's box with a hypothesis per known label."""
PERCEPTION_RELATIONS = Topic("/kille/perception/relations", STRING, COMMAND_QOS)
"""Every relation estimate perception makes, as JSON ``{"target", "landmark", "relations"}``."""
PERCEPTION_COMMAND = Topic("/kille/perception/command", STRING, COMMAND_QOS)
PERCEPTION_RESULT = Topic("/kille/perception/result", STRING, COMMAND_QOS)
PERCEPTION_LABELS = Topic(
    "/kille/perception/labels", STRING, QoS(reliable=True, depth=1, transient_local=True)
)
"""The labels perception knows, as JSON; late joiners get the latest (a publication cache)."""
DIALOGUE_HEAR = Topic("/kille/hear", STRING, COMMAND_QOS)
"""What the tutor says, one whole utterance per message."""
DIALOGUE_HEAR_WORD = Topic("/kille/hear/word", STRING, COMMAND_QOS)
"""What the tutor says as an incremental recogniser hears it: one word per message, parsed and
searched for at once; :data:`REVOKE_WORD` takes back the last word; an empty message ends the
utterance."""
REVOKE_WORD = "<revoke>"
"""The message on :data:`DIALOGUE_HEAR_WORD` that takes back the last word heard."""
DIALOGUE_HEAR_NBEST = Topic("/kille/hear/nbest", STRING, COMMAND_QOS)
"""A recogniser's n-best list for one utterance, as JSON ``{"text": probability, ...}``. While
words of an utterance are pending it ends that utterance, its words being the best hypothesis."""
DIALOGUE_SAY = Topic("/kille/say", STRING, COMMAND_QOS)
"""What the agent says, one reply per message."""
DIALOGUE_FEEDBACK = Topic("/kille/dialogue/feedback", STRING, COMMAND_QOS)
"""What the agent says before an utterance heard word by word ends ("I do not see any purple
object."), as JSON ``{"text", "heard", "reply_to"}``: the reply (also on :data:`DIALOGUE_SAY`),
the words heard so far and the word message it answers (as a turn's ``reply_to``)."""
DIALOGUE_TURN = Topic("/kille/dialogue/turn", STRING, COMMAND_QOS)
"""Each turn as JSON: ``{"user": ..., "act": ..., "replies": [...]}``."""
DIALOGUE_STATE = Topic(
    "/kille/dialogue/state", STRING, QoS(reliable=True, depth=1, transient_local=True)
)
"""The information state after every turn, as JSON ``{"variables": [...]}`` (each variable
summarised by :func:`kille.engine.summary.summarise`); late joiners get the latest."""
DIALOGUE_EVENT = Topic("/kille/dialogue/event", STRING, COMMAND_QOS)
"""Events for the agent other than utterances: ``scene-changed`` (it may look and speak)."""
ROBOT_COMMAND = Topic("/kille/robot/command", STRING, COMMAND_QOS)
"""The instructions the agent carries out ("Put the red shoe on the box."), for whatever moves
things: JSON ``{"verb", "target", "relation", "landmark"}`` (object ids as perception names them;
``relation`` ``location`` with ``landmark`` a region such as ``left``)."""
SCENE_CHANGED = "scene-changed"
"""The event on :data:`DIALOGUE_EVENT` that tells the agent something changed in view."""
