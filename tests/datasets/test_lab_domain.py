"""The lab example domain (examples/domains/lab): a YAML file with its own PDDL, whose navigation action
takes rooms and whose PDDL ties every step to its thing's room. Its development and held-out reference
sets are maintainer-written; every reference runs from the file's initial state with nothing filled in,
and no command is a worked example (that none is in both sets: tests/datasets/test_yaml_only_dev_sets.py)."""

from pathlib import Path

import pytest

from cas.datasets import load_dataset
from cas.datasets.base import command_key
from cas.domain.load import load_domain
from cas.sim.state import check_program

FOLDER = Path(__file__).resolve().parents[2] / "examples" / "domains" / "lab"


@pytest.fixture(scope="module")
def lab():
    return load_domain(str(FOLDER / "lab.yaml"))


@pytest.mark.parametrize("records", ["dev", "reference"])
def test_every_reference_runs_as_written_and_no_command_is_a_worked_example(lab, records):
    items = load_dataset(str(FOLDER / f"{records}.jsonl"))
    assert len(items) >= 20 and all(i.meta.get("source") == "maintainer" and len(i.commands) == 1 for i in items)
    assert lab.pddl and {i.domain for i in items} == {str(FOLDER / "lab.yaml")}
    for item in items:
        steps = check_program(lab, item.reference)
        assert item.reference and all(s.status == "ok" and not s.implied for s in steps), item.id
    mine = {command_key(c) for i in items for c in i.commands}
    assert len(mine) == len(items) and not mine & {command_key(e.command) for e in lab.examples}


@pytest.mark.model
def test_the_default_writes_every_step_and_the_way_to_whom_it_tells_through_the_real_model(lab):
    """Through the real embedded model and planner, `default` in the lab (a domain with PDDL whose people
    write every step) fetches from the thing's room, brings it to the person's room, and goes to the
    person it speaks to, which the PDDL alone cannot say (speech has no PDDL action here)."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(lab, "default", use_cache=False)
    assert pipeline.repairs_runs() and pipeline.arrives()
    steps = [str(a) for a in pipeline.translate("Fetch a box of gloves from the stockroom for the student.").actions]
    assert steps == ["go_to(storage_room)", "pick(gloves)", "go_to(bench_room)", "hand_over(gloves, student)"]
    told = pipeline.translate("Run the centrifuge, then let the professor know it has started.")
    steps = [str(a) for a in told.actions]
    assert steps[-2:] == ["go_to(office)", 'tell("it has started")'], steps
    assert "start(centrifuge)" in steps and steps.index("start(centrifuge)") < steps.index("go_to(office)")


@pytest.mark.model
def test_the_lab_transcript_in_the_docs_is_what_the_real_model_gives(lab):
    """docs/examples.md shows the way to the machine's room and to the person told: the real default
    gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (FOLDER.parents[2] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/lab/lab.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    pipeline = pipeline_from_spec(lab, "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")
