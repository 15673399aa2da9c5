"""Entities a command implies (cas.pipeline.implied): derived from a domain's PDDL, through the real home
domain and its initial state, a tool domain written as files, and the pipeline with a scripted model
(the grammar it is given, the choice the verifiers make) and the real embedded one."""

from pathlib import Path

import pytest

from cas.domain.load import load_domain, parse_domain
from cas.errors import BadInputError
from cas.pipeline.implied import implied_entities
from cas.pipeline.pipeline import DEFAULT_IMPLIED, Pipeline, PipelineConfig, config_from_options
from cas.pipeline.scripted import two_step_llm

ON = ("neighbours", "domain")


def test_the_soda_implies_the_fridge_it_is_in_and_the_kitchen_the_fridge_is_in(home_domain):
    implied = implied_entities(home_domain, ["user", "soda"])
    assert list(implied) == ["refrigerator", "kitchen"]
    assert "item_at soda refrigerator" in implied["refrigerator"] and "in_room refrigerator kitchen" in implied["kitchen"]
    # the fridge's other contents, other rooms, the robot's own place: no precondition on the soda names them
    assert not {"cake", "water", "living_room", "hallway", "rag"} & set(implied)


def test_one_hop_and_only_what_a_named_entity_needs(home_domain):
    # the table is in the kitchen; what else is in the kitchen is not the table's business
    assert list(implied_entities(home_domain, ["table"])) == ["kitchen"]
    # a room links to nothing a precondition on it needs
    assert implied_entities(home_domain, ["living_room"]) == {}
    # the groceries are in the car in the garage; the fridge is in the kitchen: taken in turn, named ones never repeated
    both = implied_entities(home_domain, ["groceries", "refrigerator"])
    assert list(both) == ["car", "kitchen", "garage"]
    assert list(implied_entities(home_domain, ["groceries", "refrigerator"], limit=2)) == ["car", "kitchen"]
    assert implied_entities(home_domain, ["soda", "refrigerator"]) == {"kitchen": implied_entities(home_domain, ["soda"])["kitchen"]}


def test_another_domain_its_own_relations():
    tabletop = load_domain(Path(__file__).resolve().parents[2] / "examples/domains/tabletop/tabletop.yaml")
    # to pick up the blue block, the red one on it must come off first (unstack's precondition)
    assert list(implied_entities(tabletop, ["blue_block"])) == ["red_block"]
    assert implied_entities(tabletop, ["green_block"]) == {}


WORKSHOP = """\
name: workshop
types: {room: null, item: null, tool: item}
entities:
  room: [shed, porch]
  item: [bucket, plank]
  tool: TOOLS
actions:
  go: {params: [{name: place, types: [room]}], keywords: [go]}
  grab: {params: [{name: object, types: [item]}], keywords: [grab, take]}
  dust: {params: [{name: thing, types: [item]}], keywords: [dust]}
pddl:
  domain: workshop.pddl
  init: [at bucket shed, at plank porch, at duster shed]
"""

WORKSHOP_PDDL = """\
(define (domain workshop)
  (:requirements :strips :typing :existential-preconditions)
  (:types tool - item
          room item - object)
  (:predicates (robot_in ?r - room) (at ?i - item ?r - room) (holding ?i - item))
  (:action go :parameters (?r - room) :precondition (and) :effect (robot_in ?r))
  (:action grab :parameters (?i - item) :precondition (exists (?r - room) (and (at ?i ?r) (robot_in ?r)))
    :effect (holding ?i))
  (:action dust :parameters (?i - item) :precondition (exists (?t - tool) (holding ?t)) :effect (and)))
"""


def workshop(tmp_path, tools):
    (tmp_path / "workshop.pddl").write_text(WORKSHOP_PDDL)
    path = tmp_path / "workshop.yaml"
    path.write_text(WORKSHOP.replace("TOOLS", f"[{', '.join(tools)}]"))
    return load_domain(path)


def test_a_tool_a_precondition_needs_is_implied_by_type_when_it_is_one_of_few(tmp_path):
    domain = workshop(tmp_path, ["duster"])
    implied = implied_entities(domain, ["plank"])
    assert list(implied) == ["porch", "duster"]  # where the plank is (grab), the only tool (dust)
    assert "needs a tool" in implied["duster"]
    assert "shed" not in implied  # the duster's shed: nothing is followed from an implied entity


def test_a_type_of_many_is_not_opened(tmp_path):
    domain = workshop(tmp_path, ["duster", "brush", "mop"])
    assert list(implied_entities(domain, ["plank"])) == ["porch"]


def test_a_domain_without_pddl_implies_nothing():
    domain = parse_domain("name: bare\ntypes: {thing: null}\nentities: {thing: [box]}\n"
                          "actions: {take: {params: [{name: x, types: [thing]}]}}\n")
    assert implied_entities(domain, ["box"]) == {}


def test_the_setting_and_its_spec_option():
    assert "domain" not in DEFAULT_IMPLIED and PipelineConfig().implied == DEFAULT_IMPLIED
    assert config_from_options({"implied": "neighbours,domain"}).implied == ON
    assert config_from_options({"implied": "domain"}).implied == ("domain",)
    assert config_from_options({"implied": "none"}).implied == ()
    with pytest.raises(BadInputError, match="unknown implied-entity source"):
        config_from_options({"implied": "fridge"})
    with pytest.raises(BadInputError):
        PipelineConfig(implied=("everything",))


SODA_PLAN = "move_to(kitchen)\nopen(refrigerator)\ngrab(soda)\ndeliver(soda, user)"


def test_the_grammar_offers_the_implied_entities_and_the_prompt_does_not_list_them(home_domain):
    for implied, offered in ((DEFAULT_IMPLIED, False), (ON, True)):
        llm = two_step_llm("", SODA_PLAN)
        result = Pipeline(home_domain, llm, PipelineConfig(implied=implied)).translate("Bring me a soda")
        grammar = llm.params[-1].grammar
        assert ('"refrigerator"' in grammar) is offered and ('"kitchen"' in grammar) is offered
        assert "refrigerator" not in llm.prompts[-1]  # the prompt lists what the command names
        if offered:
            assert result.entities == ["user", "soda", "refrigerator", "kitchen"]
            assert result.entity_sources == {"user": "command", "soda": "command", "refrigerator": "implied", "kitchen": "implied"}
            assert "item_at soda refrigerator" in result.implied_entities["refrigerator"]
            assert result.to_dict()["implied_entities"] == result.implied_entities
            # provenance gives command words only: the implied fridge came from none
            assert result.provenance == [[], [], ["soda"], ["soda", "me"]]
        else:
            assert result.entities == ["user", "soda"] and result.implied_entities == {}


def test_the_verifiers_no_longer_count_the_implied_fridge_against_the_plan(home_domain):
    """With the keyword reading as a rival candidate, the model's plan through the kitchen and the fridge
    loses on `focus` (entities the command does not name); with the domain's implied entities it scores
    as the keyword reading does (of equal scores, the keyword reading is chosen: verifiers.choose), and
    wins where it does more of what the command asks."""
    chosen = {}
    for implied in (DEFAULT_IMPLIED, ON):
        cfg = PipelineConfig(generators=("model", "keywords"), implied=implied, fetch="off")  # the plans as chosen
        result = Pipeline(home_domain, two_step_llm("", SODA_PLAN), cfg).translate("Bring me a soda")
        chosen[implied] = result
    off, on = chosen[DEFAULT_IMPLIED], chosen[ON]
    assert off.chosen == "keywords" and [str(a) for a in off.actions] == ["deliver(soda, user)"]
    assert on.candidates[0]["scores"]["focus"] == 1.0 > off.candidates[0]["scores"]["focus"]
    assert on.candidates[0]["scores"]["total"] == on.candidates[1]["scores"]["total"] > off.candidates[0]["scores"]["total"]
    # "get me a soda from the fridge" names the fridge: the keyword reading has no step on it, the plan wins
    cfg = PipelineConfig(generators=("model", "keywords"), implied=ON)
    fridge = Pipeline(home_domain, two_step_llm("", SODA_PLAN), cfg).translate("Bring me a soda from the fridge")
    assert fridge.chosen == "model" and "open(refrigerator)" in [str(a) for a in fridge.actions]


@pytest.mark.model
def test_real_model_with_implied_entities_stays_in_the_grammar(home_domain):
    from cas.llm.registry import get_llm

    result = Pipeline(home_domain, get_llm("smollm2", use_cache=False), PipelineConfig(implied=ON)).translate(
        "Bring me a soda")
    assert result.actions, result.raw
    assert result.entity_sources["refrigerator"] == result.entity_sources["kitchen"] == "implied"
    used = {a for action in result.actions for a in action.args if a in home_domain.entities}
    assert used <= set(result.entities), result.raw  # the grammar offered the named and implied entities only
    assert all(home_domain.check(a) is None for a in result.actions)


def test_the_spec_option_on_the_command_line(tmp_path, cas_home):
    import json

    from typer.testing import CliRunner

    from cas.cli import app

    script = tmp_path / "script.json"
    script.write_text(json.dumps({"default": SODA_PLAN}))
    runner = CliRunner()
    out = runner.invoke(app, ["translate", "Bring me a soda", "--json", "--model", f"scripted:{script}+implied=neighbours,domain"])
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    assert data["entity_sources"]["refrigerator"] == "implied" and "refrigerator" in data["implied_entities"]
    out = runner.invoke(app, ["translate", "Bring me a soda", "--model", f"scripted:{script}+implied=everything"])
    assert out.exit_code == 2 and out.output.startswith("cas: ") and "implied-entity source" in out.output
