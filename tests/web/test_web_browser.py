"""The page in a real browser: Debian's Chromium, headless, driven by Selenium.

One server (uvicorn on a free loopback port, the agent in-process) and one browser for the
module. With ``KILLE_SCREENSHOTS=DIR`` the screenshots are also written to DIR (docs/web.md's
come from ``KILLE_SCREENSHOTS=docs/web``).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

pytest.importorskip("selenium")
pytest.importorskip("uvicorn")

from headless_chromium import browser, installed, served  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import Select  # noqa: E402

from kille.backends.registry import open_backend  # noqa: E402
from kille.web.session import WebSession, open_session  # noqa: E402

TABLE = (0, 255, 255)
REFERENT = (255, 0, 255)
"""Outline colours of the page's style sheet (RGB)."""

pytestmark = pytest.mark.slow  # a browser and a server: seconds

if not installed():
    pytest.skip(
        "needs Debian's chromium and chromium-driver (bash .ci/install-system-packages)",
        allow_module_level=True,
    )


class Served:
    """The server, its session and the browser."""

    def __init__(self, session: WebSession, url: str, driver: Any, memory: Path) -> None:
        self.session, self.url, self.driver, self.memory = session, url, driver, memory

    def js(self, script: str) -> Any:
        return self.driver.execute_script(f"return {script};")

    def wait(self, condition: Callable[[], Any], seconds: float = 15.0) -> Any:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            value = condition()
            if value:
                return value
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {condition}")

    def stage(self, name: str) -> np.ndarray:
        """A screenshot of the camera stage (RGB, the image's own pixels)."""
        png = self.driver.find_element(By.ID, "stage").screenshot_as_png
        keep(name, png)
        image = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
        return cv2.cvtColor(image, cv2.COLOR_BGR2RGB)


def keep(name: str, png: bytes) -> None:
    folder = os.environ.get("KILLE_SCREENSHOTS")
    if folder:
        Path(folder).mkdir(parents=True, exist_ok=True)
        (Path(folder) / name).write_bytes(png)


@pytest.fixture(scope="module", name="served")
def served_page(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Served]:
    memory = tmp_path_factory.mktemp("memory")
    session = open_session("synthetic:tabletop", open_backend, memory, scans=2, fps=15)
    with served(session) as url, browser() as driver:
        driver.get(url)
        yield Served(session, url, driver, memory)


def names(selector: str) -> str:
    """A script giving the sorted ``data-name``s of the elements ``selector`` matches."""
    return f"[...document.querySelectorAll('{selector}')].map(p => p.dataset.name).sort().join()"


def box_of(mask: np.ndarray) -> tuple[int, int, int, int]:
    """The bounding box (x0, y0, x1, y1) of a mask's pixels."""
    ys, xs = np.nonzero(mask)
    return int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())


def coloured(image: np.ndarray, colour: tuple[int, int, int], tolerance: int = 40) -> np.ndarray:
    return np.all(np.abs(image.astype(int) - colour) <= tolerance, axis=2)


def iou(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    x0, y0, x1, y1 = max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3])
    inter = max(0, x1 - x0 + 1) * max(0, y1 - y0 + 1)
    area = lambda r: (r[2] - r[0] + 1) * (r[3] - r[1] + 1)  # noqa: E731
    return inter / (area(a) + area(b) - inter)


def test_the_page_loads_and_follows_the_camera(served: Served) -> None:
    assert "kille" in served.driver.title
    served.wait(lambda: served.js("kille.frames") >= 5)
    assert served.driver.find_element(By.ID, "status").text == "connected"
    depth = "document.getElementById('depth').naturalWidth"  # every other frame has one
    assert served.wait(lambda: served.js(depth)) == 320  # as the page shows it


def test_the_outlined_boxes_are_where_the_scene_says(served: Served) -> None:
    count = "document.querySelectorAll('#overlay polygon.segment.table').length"
    served.wait(lambda: served.js(count) >= 8)
    time.sleep(0.3)  # the outlines are drawn
    outlined = coloured(served.stage("camera.png"), TABLE)
    # each object (but a banana lying flat, about 120 pixels, below what the table-top
    # segmenter takes) is traced: most of its true boundary has an outline pixel within 3
    # pixels; and the outlines lie on the objects, nowhere else
    truth = served.session.newest_frame().ground_truth
    near_outline = cv2.dilate(outlined.astype(np.uint8), np.ones((7, 7), np.uint8)) > 0
    traced = {}
    for name, mask in truth["masks"].items():
        if mask.sum() < 400 or name == truth["focus"]:
            continue
        solid = mask.astype(np.uint8)
        boundary = (solid - cv2.erode(solid, np.ones((3, 3), np.uint8))) > 0
        traced[name] = round(float((boundary & near_outline).sum() / boundary.sum()), 3)
    assert len(traced) >= 8
    assert all(share >= 0.75 for share in traced.values()), str(sorted(traced.items()))
    objects = np.any([m for m in truth["masks"].values()], axis=0).astype(np.uint8)
    near_objects = cv2.dilate(objects, np.ones((9, 9), np.uint8)) > 0
    assert (outlined & ~near_objects).sum() < 0.02 * outlined.sum()


def test_an_utterance_typed_is_grounded_word_by_word_and_answered(served: Served) -> None:
    field = served.driver.find_element(By.ID, "utterance")
    field.send_keys("Do you see the red ")
    candidates = names("#overlay polygon.candidate")
    served.wait(lambda: served.js(candidates) == "apple-1,car-1")
    field.send_keys("object on the right?", Keys.ENTER)
    last = "document.querySelector('#dialogue li.kille:last-child .text')?.textContent"
    assert served.wait(lambda: served.js(last)) == "Yes, I see the red object on the right."
    referents = names("#overlay polygon.referent")
    served.wait(lambda: served.js(referents) == "car-1")
    served.wait(
        lambda: served.js("document.querySelector('#grounding .search.final img')?.complete")
    )
    magenta = coloured(served.stage("referent.png"), REFERENT, 60)
    x0, y0, x1, y1 = box_of(served.session.newest_frame().ground_truth["masks"]["car-1"])
    inside = magenta[y0 - 3 : y1 + 4, x0 - 3 : x1 + 4].sum()
    assert inside > 2 * ((x1 - x0) + (y1 - y0)), "the referent's outline is not drawn on it"
    assert magenta.sum() - inside < inside / 4, "something else is highlighted"
    assert served.js("kille.latencies.length") >= 1
    keep("page.png", served.driver.get_screenshot_as_png())


def test_early_feedback_is_shown_as_the_words_arrive(served: Served) -> None:
    """ "I do not see any purple object." in the dialogue before the utterance ends (the
    agent hears the words as they are typed, as from a recogniser)."""
    field = served.driver.find_element(By.ID, "utterance")
    early = "document.querySelector('#dialogue li.kille.early:last-child')"
    field.send_keys("Do you see the purple ")
    shown = served.wait(lambda: served.js(f"{early}?.querySelector('.text').textContent"))
    assert shown == "I do not see any purple object."
    heard = served.js(f"{early}.querySelector('.heard-so-far').textContent")
    assert heard == " (while you typed “do you see the purple …”)"
    assert served.js("document.getElementById('utterance').value") == "Do you see the purple "
    assert served.js("kille.feedback") == ["I do not see any purple object."]
    field.send_keys("object?", Keys.ENTER)
    last = "document.querySelector('#dialogue li.kille:last-child .text')?.textContent"
    assert served.wait(lambda: served.js(last) == "I could not find any purple object.")
    lines = served.js("[...document.querySelectorAll('#dialogue li')].map(li => li.className)")
    assert lines[-3:] == ["kille early", "user", "kille"]  # said before the utterance ended
    assert served.js("kille.feedback.length") == 1  # once per description


def test_the_state_view_updates_after_a_turn(served: Served) -> None:
    driver = served.driver
    Select(driver.find_element(By.ID, "scene-object")).select_by_value("cup-1")
    driver.find_element(By.CSS_SELECTOR, "[data-scene=show]").click()
    focus = names("#overlay polygon.segment.focus")
    served.wait(lambda: served.js(focus) == "cup-1")
    states = served.js("kille.states")
    field = driver.find_element(By.ID, "utterance")
    field.send_keys("This is a cup.", Keys.ENTER)
    last = "document.querySelector('#dialogue li.kille:last-child .text')?.textContent"
    served.wait(lambda: served.js(last) == "OK, I learned a cup.")
    served.wait(lambda: served.js("kille.states") > states)
    row = "document.querySelector('#categories tr[data-label=cup] td:nth-child(2)')?.textContent"
    assert served.wait(lambda: served.js(row)) == "1"
    act = "document.querySelector('#variables .var[data-name=a_u]')?.textContent"
    assert "Teach(cup)" in served.wait(lambda: served.js(act))
    bars = "document.querySelectorAll('#variables .var .bar').length"
    assert served.js(bars) >= len(served.js("kille.state.variables"))
    driver.find_element(By.CSS_SELECTOR, "#save-form button").click()
    served.wait(lambda: (served.memory / "lexicon.yaml").exists())


def test_relations_and_sampled_distributions_are_drawn(served: Served) -> None:
    served.driver.execute_script(
        "receive({...kille.state, relations: ["
        "{description: 'to the left of', offset: [-0.25, 0.0, 0.02]},"
        "{description: 'to the left of', offset: [-0.2, 0.0, -0.03]},"
        "{description: 'behind', offset: [0.0, 0.0, 0.3]}],"
        "variables: [{name: 'height', kind: 'continuous', mean: 0.2, sd: 0.05, min: 0.1,"
        " max: 0.3, samples: 1000, histogram: [[0.1, 0.2], [0.2, 0.5], [0.3, 0.3]]}]});"
    )
    examples = served.js(
        "[...document.querySelectorAll('#relations circle.example')]"
        ".map(c => c.getAttribute('cx') < 0 ? 'left' : 'middle').join()"
    )
    assert examples == "left,left,middle"
    summary = served.js("document.querySelector('#variables .var[data-name=height]').textContent")
    assert "1000 samples" in summary and "mean 0.200" in summary
    assert served.js("document.querySelectorAll('#variables .histogram div').length") == 3


def test_an_nbest_list_and_a_taught_nouns_colours_are_shown(served: Served) -> None:
    driver = served.driver  # a cup was taught above
    field = driver.find_element(By.ID, "utterance")
    field.send_keys("do you see a cup (0.6) ; do you see a cap (0.3)", Keys.ENTER)
    hypotheses = (
        "[...([...document.querySelectorAll('#dialogue li.user')].at(-1)"
        "?.querySelectorAll('.nbest li') || [])]"
        ".map(li => li.className + ':' + li.textContent).join('|')"
    )
    shown = served.wait(lambda: served.js(hypotheses))
    assert shown == "heard:0.600do you see a cup|:0.300do you see a cap"
    caption = "document.querySelector('#grounding .search.final .noun-colours figcaption')"
    text = served.wait(lambda: served.js(f"{caption}?.textContent"))
    assert "“cup”" in text and "1.00" in text
    assert served.wait(
        lambda: served.js("document.querySelector('#grounding .noun-colours img')?.naturalWidth")
    ) == 320
    keep("noun-colours.png", driver.find_element(By.ID, "talking").screenshot_as_png)
