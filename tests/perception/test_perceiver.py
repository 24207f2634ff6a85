import pytest
from perception_frames import Patch, frame_with

from kille.errors import ModelFileError, PerceptionError
from kille.perception.observation import Observer
from kille.perception.perceiver import Perception


def _frames(seed, shift=(0, 0), scans=2, first_seed=0):
    patch = Patch(260, 180, 120, 110, 0.85, seed)
    return [frame_with([patch], noise=4, shift=shift, seed=first_seed + k) for k in range(scans)]


def _two_objects(book_x, mug_x):
    """A book and a mug side by side in the band."""
    return [
        frame_with(
            [Patch(book_x, 200, 90, 80, 0.8, seed=2), Patch(mug_x, 200, 90, 80, 0.9, seed=3)],
            noise=3,
            seed=k,
        )
        for k in range(2)
    ]


def test_a_teaching_session_through_the_facade(tmp_path):
    perception = Perception()
    perception.observe(_frames(1))
    perception.learn("cup")
    perception.observe(_frames(2))
    perception.learn("box")  # misheard
    assert perception.rename_last("book").label == "book"
    perception.observe(_frames(1, shift=(15, 5), first_seed=10))
    recognition = perception.recognise()
    assert recognition.label == "cup"
    assert [label for label, _ in recognition.ranking] == ["cup", "book"]
    perception.learn("cup")
    assert perception.reliability("cup").accuracy == 1.0
    perception.save(tmp_path)

    again = Perception().load(tmp_path)
    assert again.memory.labels == ["book", "cup"]
    assert again.recognise(perception.last_observation).label == "cup"
    assert again.unlearn_last().label == "cup"
    assert again.forget("cup") == 1


def test_relations_between_observed_objects(tmp_path):
    perception = Perception()
    for book_x, mug_x, description in [(100, 400, "to the left of"), (420, 120, "to the right of")]:
        book, mug = sorted(perception.observe_all(_two_objects(book_x, mug_x)), key=_depth)
        assert len(book.views) == 2
        perception.learn_relation(description, book, mug)
    book, mug = sorted(perception.observe_all(_two_objects(150, 450)), key=_depth)
    distribution = perception.describe_relation(book, mug)
    assert next(iter(distribution)) == "to the left of"
    perception.save(tmp_path)
    assert Perception().load(tmp_path).describe_relation(book, mug) == pytest.approx(distribution)


def _depth(observation):
    return observation.location[2]


def test_nothing_observed_yet_is_an_error():
    with pytest.raises(PerceptionError, match="nothing observed"):
        Perception().learn("cup")
    with pytest.raises(PerceptionError, match="no frames"):
        Perception().observe([])


def test_histograms_of_other_bins_do_not_load(tmp_path):
    perception = Perception()
    perception.observe(_frames(1))
    perception.learn("cup")
    perception.save(tmp_path)
    with pytest.raises(ModelFileError, match="colour histograms have 128 bins"):
        Perception(observer=Observer(hue_bins=8)).load(tmp_path)


def test_loading_keeps_the_memorys_settings(tmp_path):
    from kille.perception.memory import ObjectMemory

    papers = ObjectMemory(matcher="pairwise", colour_weight=0.0, size_weight=0.0,
                          shape_weight=0.0, refuse_unknown=False)  # fmt: skip
    perception = Perception(memory=papers)
    perception.observe(_frames(1))
    perception.learn("cup")
    perception.save(tmp_path)
    loaded = Perception(memory=ObjectMemory(**_settings(papers))).load(tmp_path).memory
    assert loaded is not papers and loaded.labels == ["cup"]
    assert _settings(loaded) == _settings(papers)


def _settings(memory):
    names = ("matcher", "colour_weight", "size_weight", "shape_weight", "refuse_unknown")
    return {name: getattr(memory, name) for name in names}
