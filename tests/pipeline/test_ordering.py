"""The program's own steps in an order the PDDL model runs (cas.pipeline.ordering), through the real planner."""

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.pipeline.ordering import runnable_order
from cas.pipeline.pipeline import Pipeline, config_from_options
from cas.pipeline.scripted import ScriptedLLM


@pytest.fixture(scope="module")
def home():
    return load_domain("home")


def _order(domain, program: str) -> tuple[str, list[str]]:
    out, moved = runnable_order(domain, parse_sequence(program))
    return " ".join(map(str, out)), [str(a) for a in moved]


def test_a_step_the_next_one_needs_first_moves_before_it(home):
    assert _order(home, "grab(leftovers) open(refrigerator) place(leftovers, table)") == \
        ("open(refrigerator) grab(leftovers) place(leftovers, table)", ["open(refrigerator)"])
    assert _order(home, "grab(soda) open(refrigerator) deliver(soda, user)")[0] == \
        "open(refrigerator) grab(soda) deliver(soda, user)"


def test_the_way_to_a_place_does_not_reorder_the_commands_steps(home):
    # the robot may stand nearer the hallway; the command's order stays
    assert _order(home, "vacuum(bedroom) vacuum(hallway)") == ("vacuum(bedroom) vacuum(hallway)", [])
    assert _order(home, "open(refrigerator) grab(soda) deliver(soda, user)")[1] == []
    assert _order(home, "wipe(table)") == ("wipe(table)", [])


def test_a_domain_without_pddl_keeps_its_order():
    tabletop = load_domain("examples/domains/tabletop/tabletop.yaml")
    assert not Pipeline(tabletop, ScriptedLLM([]), config_from_options({"runnable": "off"})).orders()  # the domain's style decides
    office = load_domain("examples/domains/office/office.yaml")
    assert not office.pddl
    steps = parse_sequence("give(water, ben) pick_up(water)")  # no model says it cannot run: left to the other repairs
    assert runnable_order(office, steps) == (steps, [])


def test_auto_is_on_where_people_write_key_steps_in_a_domain_with_pddl(home):
    from cas.errors import BadInputError

    assert Pipeline(home, ScriptedLLM([]), config_from_options({})).orders()  # the home: PDDL, key steps
    assert not Pipeline(load_domain("examples/domains/tabletop/tabletop.yaml"), ScriptedLLM([]),
                        config_from_options({})).orders()  # every step made runnable: +runnable orders them
    tabletop = load_domain("examples/domains/tabletop/tabletop.yaml")
    assert not Pipeline(tabletop, ScriptedLLM([]), config_from_options({"runnable": "off"})).orders()  # the domain's style decides
    office = load_domain("examples/domains/office/office.yaml")
    assert not Pipeline(office, ScriptedLLM([]), config_from_options({})).orders()  # no PDDL
    assert Pipeline(office, ScriptedLLM([]), config_from_options({"order": "on"})).orders()
    with pytest.raises(BadInputError, match="order"):
        config_from_options({"order": "sometimes"})


def test_the_setting_reorders_and_reports_the_steps_moved(home):
    command = "Take the leftovers out of the fridge and put them on the table"
    for order, first in (("on", "open(refrigerator)"), ("off", "grab(leftovers)")):
        llm = ScriptedLLM(["grab(leftovers)\nopen(refrigerator)\nplace(leftovers, table)"])
        result = Pipeline(home, llm, config_from_options({"order": order})).translate(command)
        assert str(result.actions[0]) == first
        assert ("open(refrigerator)" in [str(a) for a in result.reordered]) is (order == "on")


def test_virtualhomes_default_leaves_the_editors_order_alone():
    """VirtualHome's people write key steps and it has PDDL, but its small editor's doubled steps made
    the reordering shuffle them on the dev split: its default says so (docs/pipeline-settings.md)."""
    from cas.pipeline.pipeline import resolve_default

    assert "+order=off" in resolve_default("default", load_domain("virtualhome"))


def test_only_a_step_that_may_enable_the_one_before_it_is_tried(home):
    """The PDDL says `open` makes true what `grab` asks for, and not the other way round; `grab` and
    `deliver` each make what the other asks for, so their order is the editor's and no planner call
    is made for it."""
    from cas.pipeline.ordering import enablers

    found = enablers(home)
    assert "open" in found["grab"] and "grab" not in found["open"]
    assert "deliver" in found["grab"] and "grab" in found["deliver"]
    assert not found["move_to"] and "move_to" not in found["vacuum"]  # the way is never tried
    assert _order(home, "deliver(soda, user) grab(soda)") == ("deliver(soda, user) grab(soda)", [])
