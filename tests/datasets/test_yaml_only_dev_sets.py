"""The example domains written as a YAML file with no PDDL (examples/domains/restaurant, hotel, office,
library and ward), their development sets and the restaurant's, hotel's, office's and library's held-out
reference sets: every
reference action one the domain admits, maintainer-written, and no command a worked example of the
file or in both of a domain's sets (settings of the generic default are chosen on the dev sets)."""

from pathlib import Path

import pytest

from cas.datasets import load_dataset
from cas.datasets.base import command_key
from cas.domain.load import load_domain

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"
FOLDER = DOMAINS / "restaurant"


@pytest.mark.parametrize("name, records", [("restaurant", "dev"), ("restaurant", "reference"), ("ward", "dev"),
                                           ("hotel", "dev"), ("hotel", "reference"),
                                           ("office", "dev"), ("office", "reference"),
                                           ("library", "dev"), ("library", "reference")])
def test_every_reference_action_is_admissible_and_no_command_is_a_worked_example(name, records):
    folder = DOMAINS / name
    items = load_dataset(str(folder / f"{records}.jsonl"))
    assert len(items) >= 20 and all(i.meta.get("source") == "maintainer" and len(i.commands) == 1 for i in items)
    domain = load_domain(str(folder / f"{name}.yaml"))
    assert not domain.pddl and {i.domain for i in items} == {str(folder / f"{name}.yaml")}
    for item in items:
        assert item.reference and all(domain.check(a) is None for a in item.reference), item.id
    mine = {command_key(c) for i in items for c in i.commands}
    assert len(mine) == len(items) and not mine & {command_key(e.command) for e in domain.examples}


@pytest.mark.parametrize("name", ["restaurant", "hotel", "office", "library", "lab"])  # the lab has PDDL: tests/datasets/test_lab_domain.py
def test_a_held_out_reference_set_shares_no_command_with_its_dev_set(name):
    keys = [{command_key(c) for i in load_dataset(str(DOMAINS / name / f"{records}.jsonl")) for c in i.commands}
            for records in ("dev", "reference")]
    assert not keys[0] & keys[1]


@pytest.mark.model
def test_the_generic_default_has_the_keyword_reading_through_the_real_model():
    """Through the real embedded model, `default` in this domain (no `default_model`) proposes the
    command's keyword reading beside the model's translation, and the verbs the command names are done."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(load_domain(str(FOLDER / "restaurant.yaml")), "default", use_cache=False)
    result = pipeline.translate("Take the order at the window table.")
    assert {c["source"] for c in result.candidates} == {"model", "keywords"}
    assert "take_order(window_table)" in [str(a) for a in result.actions]
    said = pipeline.translate("Tell the chef that table two wants another salad.")
    assert 'say("Table two wants another salad.")' in [str(a) for a in said.actions]


@pytest.mark.model
def test_the_generic_default_goes_where_the_command_says_through_the_real_model():
    """Through the real embedded model, `default` in the ward domain (no PDDL, no `default_model`) goes
    to the place the command fetches from before anything is taken there (cas.pipeline.arrival)."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(load_domain(str(DOMAINS / "ward" / "ward.yaml")), "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Bring a blanket from the supply room to room 102.").actions]
    assert "navigate(supply_room)" in steps
    taken = [i for i, s in enumerate(steps) if s.startswith("pick(")]
    assert all(steps.index("navigate(supply_room)") < i for i in taken), steps


@pytest.mark.model
def test_the_restaurant_transcript_in_the_docs_is_what_the_real_model_gives():
    """docs/examples.md shows the way to the kitchen and to the table for a command that names
    neither the kitchen nor a fetch: the real default gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (DOMAINS.parents[1] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/restaurant/restaurant.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    pipeline = pipeline_from_spec(load_domain(str(FOLDER / "restaurant.yaml")), "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")


@pytest.mark.model
def test_the_hotel_default_fetches_and_goes_where_the_command_says_through_the_real_model():
    """Through the real embedded model, `default` in the hotel domain: a command said as a worked example
    is adapted from it with no model call (cas.pipeline.templates); "to the guest in room 205" takes the
    tray where the guest is, after it is fetched where the file says it is (cas.pipeline.arrival)."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(load_domain(str(DOMAINS / "hotel" / "hotel.yaml")), "default", use_cache=False)
    pillow = pipeline.translate("Bring an extra pillow to room 101.")
    assert pillow.chosen == "template" and [str(a) for a in pillow.actions] == [
        "navigate(laundry)", "load(pillow)", "navigate(room_101)", "knock(room_101)", "unload(pillow, guest)"]
    steps = [str(a) for a in pipeline.translate("Deliver the breakfast tray to the guest in room 205.").actions]
    order = [steps.index(s) for s in ("navigate(restaurant)", "load(breakfast_tray)", "navigate(room_205)",
                                      "unload(breakfast_tray, guest)")]
    assert order == sorted(order), steps


@pytest.mark.model
def test_the_hotel_transcript_in_the_docs_is_what_the_real_model_gives():
    """docs/examples.md shows the tray fetched where it is found and the way to the room where the
    command says the guest is: the real default gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (DOMAINS.parents[1] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/hotel/hotel.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    pipeline = pipeline_from_spec(load_domain(str(DOMAINS / "hotel" / "hotel.yaml")), "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")


@pytest.mark.model
def test_the_office_transcript_in_the_docs_is_what_the_real_model_gives():
    """docs/examples.md shows a hand-over to whom the verb names before the thing and a report told
    to each of two addressees, with the way to each: the real default gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (DOMAINS.parents[1] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/office/office.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    pipeline = pipeline_from_spec(load_domain(str(DOMAINS / "office" / "office.yaml")), "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")


@pytest.mark.model
def test_the_library_transcript_in_the_docs_is_what_the_real_model_gives():
    """docs/examples.md shows the library default fetching for a person it names with no "to" and
    telling another what the command reports without a "that": the real default gives those lines."""
    import re

    from cas.datasets.pools import pipeline_from_spec

    doc = (DOMAINS.parents[1] / "docs" / "examples.md").read_text(encoding="utf-8")
    shown = re.search(r'\$ cas translate --domain examples/domains/library/library.yaml "([^"]+)"\n(.*?)\n```', doc, re.S)
    assert shown is not None
    library = load_domain(str(DOMAINS / "library" / "library.yaml"))
    pipeline = pipeline_from_spec(library, "default", use_cache=False)
    assert [str(a) for a in pipeline.translate(shown.group(1)).actions] == shown.group(2).split("\n")
