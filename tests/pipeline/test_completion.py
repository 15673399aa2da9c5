"""Completion from the neighbours (cas.pipeline.completion): what a majority of the voters do to the
state, and the chosen program does not, is added from the nearest; nothing else is."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import parse_domain
from cas.domain.model import Example
from cas.errors import BadInputError
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.completion import completed
from cas.pipeline.pipeline import Pipeline, config_from_options


def acts(text):
    return list(parse_sequence(text))


STORE = "grab(apple) open(refrigerator) place(apple, refrigerator) close(refrigerator)"


def test_a_step_most_voters_share_that_reaches_their_state_is_added_where_the_nearest_has_it(home_domain):
    program, added = completed(home_domain, acts("grab(apple) close(refrigerator)"), [acts(STORE)] * 3, 8)
    assert [str(a) for a in added] == ["place(apple, refrigerator)"]
    assert [str(a) for a in program] == ["grab(apple)", "place(apple, refrigerator)", "close(refrigerator)"]
    # `open` changes nothing the voters' final states keep (the fridge is closed again): not added


def test_nothing_is_added_without_a_majority_a_state_to_reach_or_room(home_domain):
    lone = [acts(STORE), acts("grab(apple)"), acts("vacuum(kitchen)")]
    assert completed(home_domain, acts("grab(apple)"), lone, 8)[1] == []  # one voter of three places it
    assert completed(home_domain, acts(STORE), [acts(STORE)] * 3, 8)[1] == []  # already there
    assert completed(home_domain, acts("grab(apple)"), [acts(STORE)] * 3, 1)[1] == []  # at the step limit
    assert completed(home_domain, acts("grab(apple)"), [], 8)[1] == []
    excluded = completed(home_domain, acts("grab(apple)"), [acts(STORE)] * 3, 8, excluded=["refrigerator"])
    assert excluded[1] == []  # what the command names only as something to say is never added


def test_a_domain_without_pddl_gets_nothing(tmp_path: Path):
    text = """
name: plain
entities: {thing: [cup, table]}
actions:
  grab: {params: [{name: object, types: [thing]}], keywords: [grab]}
  put: {params: [{name: object, types: [thing]}, {name: place, types: [thing]}], keywords: [put]}
"""
    domain = parse_domain(text)
    assert completed(domain, acts("grab(cup)"), [acts("grab(cup) put(cup, table)")] * 3, 8)[1] == []


def test_the_pipeline_completes_the_chosen_edit_and_says_what_it_added(home_domain):
    pool = [Example(f"Put the {x} in the fridge", tuple(acts(STORE.replace("apple", x)))) for x in ("soda", "cake", "pie")]
    command = "Put the apple in the fridge"
    for switch, added in (("off", []), ("on", ["place(apple, refrigerator)"])):
        cfg = config_from_options({"mode": "edit", "candidates": "2", "verifiers": "consensus=1", "voters": "3",
                                   "complete": switch})
        result = Pipeline(home_domain, ScriptedLLM(["grab(apple)", "grab(apple)"]), cfg, examples=pool).translate(command)
        assert [str(a) for a in result.completed] == added
        assert result.to_dict()["completed"] == [a.to_dict() for a in result.completed]
    assert "place(apple, refrigerator)" in [str(a) for a in result.actions]



def test_the_spec_option_is_on_or_off():
    assert config_from_options({"complete": "on"}).completion and not config_from_options({}).completion
    with pytest.raises(BadInputError):
        config_from_options({"complete": "maybe"})


def test_no_step_the_command_rules_out_or_that_undoes_the_program(home_domain):
    """Neighbours for "turn on the lamp" switch it on; the answer to "turn off the lamp" must stay off."""
    on = [acts("activate(bedroom_lamp)")] * 3
    assert completed(home_domain, acts("vacuum(living_room)"), on, 8)[1] == acts("activate(bedroom_lamp)")
    assert completed(home_domain, acts("vacuum(living_room)"), on, 8, opposed=["activate"])[1] == []
    assert completed(home_domain, acts("deactivate(bedroom_lamp) vacuum(living_room)"), on, 8)[1] == []
