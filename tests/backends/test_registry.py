from __future__ import annotations

from pathlib import Path

import pytest

from kille.backends.base import FunctionBackend
from kille.backends.registry import create_backend, known_schemes, open_backend, register_scheme
from kille.backends.spec import BackendSpec
from kille.backends.synthetic import SyntheticBackend
from kille.backends.synthetic.scene import bundled_scene_path
from kille.errors import BackendError, SceneError

from .conftest import make_frame


def test_spec_parsing_splits_scheme_target_and_options() -> None:
    spec = BackendSpec.parse("replay:/data/run 1?loop=1&rate=30")
    assert (spec.scheme, spec.target) == ("replay", "/data/run 1")
    assert spec.options == {"loop": "1", "rate": "30"}
    assert spec.flag("loop") is True
    assert spec.number("rate") == 30.0
    assert BackendSpec.parse("kinect").target == ""


@pytest.mark.parametrize("text", ["", ":x", "replay:x?loop"])
def test_malformed_specs_are_rejected(text: str) -> None:
    with pytest.raises(BackendError):
        BackendSpec.parse(text)


def test_bad_option_values_name_the_option() -> None:
    spec = BackendSpec.parse("replay:x?loop=maybe&rate=fast")
    with pytest.raises(BackendError, match="loop='maybe'"):
        spec.flag("loop")
    with pytest.raises(BackendError, match="rate='fast'"):
        spec.number("rate")


def test_unknown_scheme_lists_the_known_ones() -> None:
    with pytest.raises(BackendError) as caught:
        create_backend("webcam:0")
    message = str(caught.value)
    assert "webcam" in message
    for scheme in ("synthetic", "replay", "kinect"):
        assert scheme in message
    assert set(known_schemes()) >= {"synthetic", "replay", "kinect"}


def test_bundled_scene_by_name_opens() -> None:
    backend = open_backend("synthetic:small?seed=3")
    with backend:
        assert isinstance(backend, SyntheticBackend)
        assert backend.is_open
        assert backend.scene.seed == 3
        assert backend.read().shape == (480, 640)


def test_scene_path_is_relative_to_base_dir(tmp_path: Path) -> None:
    (tmp_path / "mine.yaml").write_text(bundled_scene_path("small").read_text())
    backend = create_backend("synthetic:mine.yaml", base_dir=tmp_path)
    assert isinstance(backend, SyntheticBackend)
    assert not backend.is_open
    assert Path(backend.scene.source) == tmp_path / "mine.yaml"


def test_missing_scene_names_the_file_and_the_bundled_scenes(tmp_path: Path) -> None:
    with pytest.raises(SceneError) as caught:
        create_backend("synthetic:nowhere.yaml", base_dir=tmp_path)
    assert str(tmp_path / "nowhere.yaml") in str(caught.value)
    assert "tabletop" in str(caught.value)


def test_unknown_option_is_rejected() -> None:
    with pytest.raises(BackendError, match="unknown option.*colour"):
        create_backend("synthetic:small?colour=red")


def test_registered_scheme_builds_test_doubles() -> None:
    register_scheme("double", lambda spec, base: FunctionBackend(make_frame))
    with open_backend("double") as backend:
        assert backend.read().shape == (4, 6)
