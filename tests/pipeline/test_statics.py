"""Static preconditions limit the grammar's arguments (cas.domain.statics): a workshop domain written
here, the shipped home domain, and the real embedded default."""

from pathlib import Path

import pytest

from cas.actions import Action
from cas.domain.grammar import sequence_constraint
from cas.domain.load import load_domain
from cas.domain.statics import static_requirements, static_violations, statically_admissible
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options

WORKSHOP = """\
name: workshop
types: {place: null, machine: null, part: null}
entities:
  place: [bench, shelf, floor]
  machine: [drill, lathe, press]
  part: [bolt, gear, anvil]
actions:
  start: {params: [{name: machine, types: [machine]}], keywords: [start, switch on]}
  lift: {params: [{name: part, types: [part]}], keywords: [lift, pick up]}
  inspect: {params: [{name: part, types: [part]}], keywords: [inspect]}
  store: {params: [{name: part, types: [part]}, {name: where, types: [place]}], keywords: [store, put]}
pddl:
  domain: workshop.pddl
  init: [powered drill, powered lathe, heavy anvil, fragile gear, shelving shelf]
"""

WORKSHOP_PDDL = """\
(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :existential-preconditions)
  (:types place machine part - object)
  (:predicates (powered ?m - machine) (running ?m - machine) (heavy ?p - part) (fragile ?p - part)
               (held ?p - part) (shelving ?l - place) (at ?p - part ?l - place))
  (:action start :parameters (?m - machine) :precondition (and (powered ?m) (not (running ?m))) :effect (running ?m))
  (:action lift :parameters (?p - part) :precondition (and (not (heavy ?p)) (not (held ?p))) :effect (held ?p))
  (:action inspect :parameters (?p - part) :precondition (or (heavy ?p) (fragile ?p)) :effect (and))
  (:action store :parameters (?p - part ?l - place)
    :precondition (and (held ?p) (exists (?x - part) (and (shelving ?l) (not (held ?x)))))
    :effect (and (not (held ?p)) (at ?p ?l))))
"""


@pytest.fixture
def workshop(tmp_path: Path):
    (tmp_path / "workshop.yaml").write_text(WORKSHOP, encoding="utf-8")
    (tmp_path / "workshop.pddl").write_text(WORKSHOP_PDDL, encoding="utf-8")
    return load_domain(str(tmp_path / "workshop.yaml"))


def test_requirements_are_the_static_literals_every_satisfying_state_needs(workshop):
    req = static_requirements(workshop)
    assert req is not None
    assert req.by_action["start"] == {0: (("powered", True),)}  # `running` changes: not static
    assert req.by_action["lift"] == {0: (("heavy", False),)}  # a negative literal: not heavy
    assert "inspect" not in req.by_action  # a disjunction requires neither literal
    assert req.by_action["store"] == {1: (("shelving", True),)}  # through `exists`, of the place only
    assert statically_admissible(workshop, "start", 0, ["drill", "lathe", "press"]) == ["drill", "lathe"]
    assert statically_admissible(workshop, "lift", 0, ["bolt", "gear", "anvil"]) == ["bolt", "gear"]
    assert statically_admissible(workshop, "inspect", 0, ["bolt", "anvil"]) == ["bolt", "anvil"]
    program = [Action("start", ("press",)), Action("lift", ("gear",)), Action("store", ("gear", "floor")),
               Action("store", ("gear", "shelf"))]
    assert static_violations(workshop, program) == [0, 2]


def test_the_grammar_offers_only_what_the_static_preconditions_allow(workshop):
    named = ["press", "lathe", "anvil", "bolt", "floor", "shelf"]
    gbnf = sequence_constraint(workshop, named, strict=True).gbnf()
    assert 'act-start ::= "start(" ent-machine-p-powered ")"' in gbnf
    assert 'ent-machine-p-powered ::= "lathe"' in gbnf  # the press has no power
    assert 'ent-part-p-not-heavy ::= "bolt"' in gbnf  # the anvil is too heavy to lift
    assert 'ent-part-p ::= "bolt" | "anvil"' in gbnf  # inspect: either may be inspected
    assert 'ent-place-p-shelving ::= "shelf"' in gbnf
    loose = sequence_constraint(workshop, named, strict=True, statics=False).gbnf()
    assert 'ent-machine-p ::= "lathe" | "press"' in loose and "powered" not in loose
    # only the unpowered press named: `start` cannot be written at all, as for an entity of no fitting type
    only_press = sequence_constraint(workshop, ["press", "bolt"], strict=True).gbnf()
    assert "act-start" not in only_press and "act-lift" in only_press
    assert "act-start" in sequence_constraint(workshop, ["press", "bolt"], strict=True, statics=False).gbnf()


def test_the_setting_reaches_the_grammar_and_the_coordination_and_can_be_turned_off(workshop):
    """On: the grammar's `start` takes the lathe only, and coordination starts no press ("the press and
    the lathe"). Off: both as before the setting."""
    assert PipelineConfig().statics is True
    assert config_from_options({"statics": "off"}).statics is False
    for statics, program in ((True, ["start(lathe)"]), (False, ["start(lathe)", "start(press)"])):
        llm = ScriptedLLM(["start(lathe)"])
        config = PipelineConfig(entities="command", statics=statics)
        result = Pipeline(workshop, llm, config).translate("Start the press and the lathe")
        start_rule = next(line for line in llm.params[-1].grammar.splitlines() if line.startswith("ent-machine"))
        assert [str(a) for a in result.actions] == program
        assert start_rule == ('ent-machine-p-powered ::= "lathe"' if statics else 'ent-machine-p ::= "lathe" | "press"')


def test_a_domain_without_pddl_keeps_every_argument(tmp_path: Path):
    (tmp_path / "plain.yaml").write_text(WORKSHOP.split("pddl:")[0], encoding="utf-8")
    plain = load_domain(str(tmp_path / "plain.yaml"))
    assert static_requirements(plain) is None
    assert statically_admissible(plain, "start", 0, ["press"]) == ["press"]
    assert static_violations(plain, [Action("start", ("press",))]) == []


def test_the_shipped_home_opens_only_what_opens_and_its_references_agree():
    from cas.datasets.registry import load_dataset

    home = load_domain("home")
    assert statically_admissible(home, "open", 0, ["bathroom", "refrigerator", "front_door"]) == ["refrigerator", "front_door"]
    assert statically_admissible(home, "activate", 0, ["bedroom_lamp", "desk"]) == ["bedroom_lamp"]
    gbnf = sequence_constraint(home, ["toy_elephant", "living_room_cabinets", "rubber_duck", "bathroom"], strict=True).gbnf()
    assert 'act-open ::= "open(" ent-location-item-p-openable ")"' in gbnf
    assert 'ent-location-item-p-openable ::= "living_room_cabinets"' in gbnf
    # people's programs break no static precondition: the constraint takes nothing a person writes
    for name in ("home-reference", "home-examples"):
        assert all(not static_violations(home, item.reference) for item in load_dataset(name)), name


def test_a_coordinated_copy_leaves_out_the_steps_no_state_allows():
    """The pair "the elephant in the cabinets and the duck in the bathroom": the cabinets are opened and
    closed, and the copy for the bathroom (a room: not `openable`) grabs and places only."""
    from cas.actions import parse_sequence
    from cas.pipeline.coordination import expand_coordination
    from cas.pipeline.entities import infer_entities

    home = load_domain("home")
    command = "Put the toy elephant in the living room cabinets and the rubber duck back in the bathroom."
    mentions = infer_entities(home, command, None, source="command").mentions
    program = parse_sequence("grab(toy_elephant)\nopen(living_room_cabinets)\n"
                             "place(toy_elephant, living_room_cabinets)\nclose(living_room_cabinets)")
    _, added = expand_coordination(home, command, mentions, program, 8)
    assert [str(a) for a in added] == ["grab(rubber_duck)", "place(rubber_duck, bathroom)"]
    _, added = expand_coordination(home, command, mentions, program, 8, statics=False)
    assert [str(a) for a in added] == ["grab(rubber_duck)", "open(bathroom)", "place(rubber_duck, bathroom)",
                                       "close(bathroom)"]


@pytest.mark.model
def test_the_home_default_no_longer_opens_the_bathroom():
    """Through the real embedded default: with the static preconditions off it opens and closes the
    bathroom (a room: not `openable`) to put the duck there; with them on, no step breaks them."""
    from cas.datasets.pools import pipeline_from_spec

    home = load_domain("home")
    command = "Put the toy elephant in the living room cabinets and the rubber duck back in the bathroom."
    on = pipeline_from_spec(home, "default", use_cache=False).translate(command)
    assert on.actions and static_violations(home, on.actions) == [], on.raw
    assert "place(rubber_duck, bathroom)" in [str(a) for a in on.actions], on.raw
    off = pipeline_from_spec(home, "default+statics=off", use_cache=False).translate(command)
    assert "open(bathroom)" in [str(a) for a in off.actions], off.raw
