"""Domain-file benchmark: loading OpenDial XML and YAML, writing YAML, on the step-by-step domain
and on generated domains of 100 and 1,000 rules (median and max of repeated runs, in ms).

Run: ``python benchmarks/domain_files.py`` (add ``--quick`` for fewer repetitions).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

from kille.engine.readers.loader import load_domain
from kille.engine.writers.writer import write_yaml

STEP_BY_STEP = (
    Path(__file__).resolve().parent.parent
    / "tests/engine/data/opendial/example-step-by-step_fixed.xml"
)


RULE = """
<rule id="r{n}">
  <case>
    <condition><if var="u_u" value="word{n} {{X}}" relation="contains"/></condition>
    <effect prob="0.7"><set var="a{n}" value="A({{X}})"/></effect>
  </case>
  <case>
    <condition operator="or">
      <if var="v" value="[a, b]" relation="in"/><if var="w" value="3" relation="&gt;"/>
    </condition>
    <effect><set var="a{n}" value="B" exclusive="false"/></effect>
  </case>
  <case><effect prob="0.5"><clear var="a{n}"/></effect></case>
</rule>
"""


def generated_xml(rules: int) -> str:
    """An XML domain with ``rules`` rules of three cases each, ten rules per model."""
    models = []
    for first in range(0, rules, 10):
        body = "".join(RULE.format(n=n) for n in range(first, min(first + 10, rules)))
        models.append(f'<model trigger="u_u" id="m{first}">{body}</model>')
    return "<domain>" + "".join(models) + "</domain>"


def timed(action: Callable[[], object], repetitions: int) -> tuple[float, float]:
    """Median and max wall time of ``action`` in milliseconds (after one warm-up run)."""
    action()
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        action()
        times.append((time.perf_counter() - start) * 1000)
    return statistics.median(times), max(times)


def report(name: str, action: Callable[[], object], repetitions: int) -> None:
    """Print one benchmark line."""
    median, worst = timed(action, repetitions)
    print(f"{name:<42} median {median:8.2f} ms   max {worst:8.2f} ms")


def main() -> None:
    """Run the benchmarks and print their figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    repetitions = 5 if parser.parse_args().quick else 30
    with tempfile.TemporaryDirectory() as scratch:
        directory = Path(scratch)
        sources = {"step-by-step": STEP_BY_STEP}
        for rules in (100, 1000):
            path = directory / f"generated{rules}.xml"
            path.write_text(generated_xml(rules), encoding="utf-8")
            sources[f"{rules} rules"] = path
        for name, xml in sources.items():
            domain = load_domain(xml)
            yaml_path = directory / f"{xml.stem}.yaml"
            yaml_path.write_text(write_yaml(domain), encoding="utf-8")
            report(f"load XML  ({name})", partial(load_domain, xml), repetitions)
            report(f"load YAML ({name})", partial(load_domain, yaml_path), repetitions)
            report(f"write YAML ({name})", partial(write_yaml, domain), repetitions)


if __name__ == "__main__":
    main()
