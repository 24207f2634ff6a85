"""Every XML domain of OpenDial's repository loads, or is refused for the reason OpenDial 1.4
itself refuses it, and converts to YAML that loads back as the same domain."""

from pathlib import Path

import pytest

from kille.engine import load_domain
from kille.engine.writers.domain_compare import same_domain
from kille.engine.writers.writer import write_yaml
from kille.errors import DomainError

REPOSITORY = Path(__file__).parent / "data" / "opendial_repository"
DOMAINS = sorted(str(p.relative_to(REPOSITORY)) for p in REPOSITORY.rglob("*.xml"))

REFUSED = {
    # file: (what kille says, what Java OpenDial says: the same fault)
    "domains/examples/woz-dialogue.xml": (
        "<interaction> is not an OpenDial domain element",
        "Invalid tag in <domain>: userTurn",
    ),
    "test/domains/woz-dialogue.xml": (
        "<interaction> is not an OpenDial domain element",
        "Invalid tag in <domain>: userTurn",
    ),
    "test/domains/dialogue.xml": (
        "<interaction> is not an OpenDial domain element",
        "Invalid tag in <domain>: userTurn",
    ),
    "test/domains/domain-demo-importstate.xml": (
        "<state> is not an OpenDial domain element",
        "Invalid tag in <domain>: variable",
    ),
    "test/domains/basictest.xml": ("unknown relation 'partial'", "invalid relation: partial"),
    "test/domains/basicfulltest.xml": ("unknown relation 'partial'", "invalid relation: partial"),
    "test/domains/basicplanningtest.xml": (
        "unknown relation 'partial'",
        "invalid relation: partial",
    ),
    "test/domains/hritest.xml": (
        "not well-formed XML",
        'Element type "if" must be followed by either attribute specifications',
    ),
}
"""The domains OpenDial refuses too (``benchmarks/opendial_java.py check`` shows its reasons)."""


def test_every_domain_of_the_repository_is_here() -> None:
    assert len(DOMAINS) == 82
    assert set(REFUSED) <= set(DOMAINS)


@pytest.mark.parametrize("name", DOMAINS)
def test_domain_loads_or_is_refused_as_by_opendial(name: str) -> None:
    if name in REFUSED:
        with pytest.raises(DomainError) as caught:
            load_domain(REPOSITORY / name)
        assert REFUSED[name][0] in caught.value.message
        assert caught.value.path is not None and caught.value.line is not None
        return
    domain = load_domain(REPOSITORY / name)
    assert domain.models or domain.initial_state or domain.parameters or domain.settings


@pytest.mark.parametrize(
    "name",
    [name for name in DOMAINS if name not in REFUSED],
)
def test_domain_converts_to_yaml_and_back(name: str, tmp_path: Path) -> None:
    domain = load_domain(REPOSITORY / name)
    converted = tmp_path / (Path(name).stem + ".yaml")
    converted.write_text(write_yaml(domain), encoding="utf-8")
    assert same_domain(load_domain(converted), domain)
