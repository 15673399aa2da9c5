"""The warehouse example domain (examples/domains/warehouse): a YAML file with its own PDDL whose people
write key steps only, so the planner fills in the way to each zone. Its development and held-out
reference sets are maintainer-written; every reference runs from the file's initial state (the way
filled in by the planner, as for the home), no command is a worked example, and none is in both sets."""

from pathlib import Path

import pytest

from cas.datasets import load_dataset
from cas.datasets.base import command_key
from cas.domain.load import load_domain
from cas.sim.state import check_program

FOLDER = Path(__file__).resolve().parents[2] / "examples" / "domains" / "warehouse"


@pytest.fixture(scope="module")
def warehouse():
    return load_domain(str(FOLDER / "warehouse.yaml"))


@pytest.mark.parametrize("records", ["dev", "reference"])
def test_every_reference_runs_and_no_command_is_a_worked_example(warehouse, records):
    items = load_dataset(str(FOLDER / f"{records}.jsonl"))
    assert len(items) >= 20 and all(i.meta.get("source") == "maintainer" and len(i.commands) == 1 for i in items)
    assert warehouse.pddl and warehouse.plan_style == "key_steps" and {i.domain for i in items} == {str(FOLDER / "warehouse.yaml")}
    for item in items:
        steps = check_program(warehouse, item.reference)
        # key steps: the planner fills in only the way to each zone
        assert item.reference and all(s.status in ("ok", "needs_steps") and all(a.name == "move_to" for a in s.implied)
                                      for s in steps), item.id
    mine = {command_key(c) for i in items for c in i.commands}
    assert len(mine) == len(items) and not mine & {command_key(e.command) for e in warehouse.examples}


def test_the_held_out_set_shares_no_command_with_the_dev_set():
    keys = [{command_key(c) for i in load_dataset(str(FOLDER / f"{records}.jsonl")) for c in i.commands}
            for records in ("dev", "reference")]
    assert not keys[0] & keys[1]


@pytest.mark.model
def test_the_warehouse_transcript_in_the_docs_is_what_the_real_model_gives(warehouse):
    """docs/examples.md shows the picking up before the hand-over and the way to the charging bay:
    the real default gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (FOLDER.parents[2] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/warehouse/warehouse.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    pipeline = pipeline_from_spec(warehouse, "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")
