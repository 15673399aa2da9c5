import pytest

from cas.actions import Action
from cas.domain.load import load_domain, parse_domain
from cas.errors import DomainError

PAPER_ENTITIES = ("master_bedroom_lamp bedside_table desk master_bedroom hallway bathroom car garage bedroom "
                  "bedroom_lamp refrigerator kitchen_cabinets countertop kitchen back_door table living_room "
                  "living_room_lamp entrance coffee_table front_door living_room_cabinets vacuum clock").split()
TASK_TRACES_ACTIONS = ("move_to approach find grab place deliver receive open close activate deactivate say ask "
                       "tell vacuum wipe wait").split()


def test_home_domain_has_the_paper_entities_and_task_traces_actions(home_domain):
    assert set(PAPER_ENTITIES) <= set(home_domain.entities)
    assert set(home_domain.actions) == set(TASK_TRACES_ACTIONS)
    assert {"phone", "roommate", "guest_1", "cinderella"} <= set(home_domain.entities)


def test_types_and_fitting(home_domain):
    grab = home_domain.actions["grab"].params[0]
    assert home_domain.fits("apple", grab)
    assert not home_domain.fits("car", grab)
    assert home_domain.is_a("kitchen", "location")
    assert home_domain.check(Action("grab", ("car",))) is not None
    assert home_domain.check(Action("grab", ("apple",))) is None
    assert "unknown action" in home_domain.check(Action("fly", ()))
    assert "argument" in home_domain.check(Action("place", ("apple",)))


def test_examples_are_admissible(home_domain):
    assert len(home_domain.examples) >= 3
    for ex in home_domain.examples:
        assert all(home_domain.check(a) is None for a in ex.actions)


def test_virtualhome_domain_loads():
    vh = load_domain("virtualhome")
    assert len(vh.actions) >= 70 and "walk" in vh.actions


MINIMAL = """
name: tiny
types: {place: null, thing: null}
entities: {place: [kitchen], thing: [cup]}
actions:
  go: {params: [{name: to, types: [place]}], keywords: [walk]}
"""


def test_minimal_domain_file_parses():
    d = parse_domain(MINIMAL)
    assert d.name == "tiny" and d.candidates(d.actions["go"].params[0]) == ["kitchen"]


@pytest.mark.parametrize(
    "text, message",
    [
        ("name: x\nentities: {}\n", "missing required key 'actions'"),
        ("[1, 2]", "must be a mapping"),
        ("name: x\ntypes: {a: b}\nentities: {a: [e]}\nactions: {go: {}}", "unknown parent"),
        ("name: x\ntypes: {a: null}\nentities: {b: [e]}\nactions: {go: {}}", "unknown type 'b'"),
        ("name: x\ntypes: {a: null}\nentities: {a: [E x]}\nactions: {go: {}}", "lower_snake_case"),
        ("name: x\ntypes: {a: null}\nentities: {a: [e, e]}\nactions: {go: {}}", "defined twice"),
        ("name: x\ntypes: {a: null}\nentities: {a: [e]}\nactions: {go: {params: [{name: p, types: [zz]}]}}", "unknown type 'zz'"),
        ("name: x\ntypes: {a: null}\nentities: {a: [e]}\nactions: {go: {}}\nexamples: [{command: c, actions: 'fly(e)'}]", "unknown action"),
        ("name: x\n  bad: [", "not valid YAML"),
    ],
)
def test_invalid_domains_give_clear_errors(text, message):
    with pytest.raises(DomainError, match=message):
        parse_domain(text)


def test_unknown_domain_path():
    with pytest.raises(DomainError, match="no domain"):
        load_domain("/nonexistent/domain.yaml")


def test_a_copy_of_a_domain_builds_what_it_derives_anew():
    """`dataclasses.replace(domain, plan_style=...)` is another domain: what was read from the first
    (here whether its people write every step) must not be served to the copy."""
    from dataclasses import replace
    from pathlib import Path

    from cas.sim.repair import writes_every_step

    tabletop = load_domain(str(Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml"))
    undeclared = replace(tabletop, plan_style=None)
    assert writes_every_step(undeclared)  # read from its worked examples, and kept in its own store
    unlike = replace(undeclared, examples=())
    assert not writes_every_step(unlike) and writes_every_step(undeclared)
    assert undeclared.derived("probe", lambda: 1) == 1 and unlike.derived("probe", lambda: 2) == 2
