"""Synthetic table-top scenes rendered to RGB-D frames with ground truth."""

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene import Pose, Scene, SceneObject, bundled_scenes
from kille.backends.synthetic.scene_reader import load_scene, parse_scene

__all__ = [
    "Pose",
    "Scene",
    "SceneObject",
    "SyntheticBackend",
    "bundled_scenes",
    "load_scene",
    "parse_scene",
]
