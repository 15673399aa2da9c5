"""The tabletop example domain's development set (examples/domains/tabletop/dev.jsonl): loadable,
maintainer-written, every reference a plan the scene can run step by step, and apart from the pool the
model is shown and the reference set that is reported (settings for a new domain are chosen on it)."""

from pathlib import Path

from cas.datasets import load_dataset
from cas.datasets.base import command_key
from cas.domain.load import load_domain
from cas.sim.state import check_program

FOLDER = Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop"


def test_every_reference_runs_in_the_scene_without_a_filled_in_step():
    items = load_dataset(str(FOLDER / "dev.jsonl"))
    assert len(items) >= 25 and all(i.meta.get("source") == "maintainer" and len(i.commands) == 1 for i in items)
    domain = load_domain(items[0].domain)
    for item in items:
        assert [c.status for c in check_program(domain, item.reference)] == ["ok"] * len(item.reference), item.id


def test_no_command_is_in_the_pool_or_the_reference_set():
    mine = {command_key(c) for i in load_dataset(str(FOLDER / "dev.jsonl")) for c in i.commands}
    others = {command_key(c) for name in ("examples.jsonl", "reference.jsonl") for i in load_dataset(str(FOLDER / name))
              for c in i.commands}
    assert len(mine) >= 25 and others and not mine & others, sorted(mine & others)
