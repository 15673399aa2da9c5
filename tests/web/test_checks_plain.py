"""The check panel tells the truth in plain words: program-level flags against the command, every
message in words a person reads, and the state after each step (real domain files, the real PDDL
checker, the real app through its HTTP API)."""

from __future__ import annotations

import re

import pytest

from cas.actions import Action, parse_sequence
from cas.domain.load import load_domain
from cas.web import checks
from cas.web.checks import check_actions
from cas.web.flags import program_flags
from cas.web.wording import fact_words, step_words
from tests.kitchen_domain import KITCHEN, write_kitchen
from tests.web.conftest import local_client, scripted_llm

PDDL_NOTATION = re.compile(r"\([a-z_]+ [a-z_]|_[a-z]|\bnot a\b|\bneeds \(")


def _check(domain, program: str, command: str = "") -> dict:
    return check_actions(domain, parse_sequence(program), command=command)


# --- 1. wrong programs are not called fine ----------------------------------------------------------

def test_a_dropped_part_and_the_opposite_verb_are_flagged_and_the_program_is_not_fine(home_domain):
    result = _check(home_domain, "activate(living_room_lamp)", "turn off the lamp and vacuum the living room")
    assert result["steps"][0]["status"] == "ok"  # every step can happen ...
    texts = {f["kind"]: f["text"] for f in result["flags"]}
    assert texts["uncovered"] == "nothing does 'vacuum the living room'"
    # ... but it does the opposite of what was asked (the opposites come from the actions' descriptions)
    assert texts["opposite"] == "step 1 would turn a device on, but 'turn off the lamp' asks to turn a device off"
    assert result["summary"]["status"] == "mismatch" and "fine" not in result["summary"]["text"]


def test_speech_that_echoes_the_command_is_flagged(home_domain):
    result = _check(home_domain, 'say("Bring me a soda from the kitchen")', "Bring me a soda from the kitchen")
    echo = [f for f in result["flags"] if f["kind"] == "echo"]
    assert echo and echo[0]["index"] == 0 and "repeats the command" in echo[0]["text"]
    assert result["summary"]["status"] == "mismatch"


def test_a_right_program_is_fine_and_implied_steps_count_as_done(home_domain):
    result = _check(home_domain, "move_to(kitchen) grab(soda) deliver(soda, user)", "Bring me a soda from the kitchen")
    assert result["flags"] == [] and result["summary"] == {"status": "needs_steps", "text": "1 step needs steps before it"}
    # "grab the soda" is done by the steps the checker adds before deliver
    implied = _check(home_domain, "deliver(soda, user)", "Grab the soda and bring it to me")
    assert implied["flags"] == []


def test_no_command_means_no_flags_and_a_fine_program_says_so(home_domain):
    result = _check(home_domain, "move_to(kitchen)")
    assert result["flags"] == [] and result["summary"] == {"status": "ok", "text": "The program is fine"}
    assert _check(home_domain, "")["summary"]["status"] == "empty"


@pytest.mark.parametrize("command, program", [
    ("Turn the lamp off", "activate(living_room_lamp)"),  # a particle verb with words between its parts
    ("Turn off the light", "activate(living_room_lamp)"),  # "light" names the lamp here, not "turn on"
])
def test_the_command_is_read_as_a_person_says_it(home_domain, command, program):
    assert [f["kind"] for f in _check(home_domain, program, command)["flags"]] == ["opposite"]


def test_the_domains_own_worked_examples_get_no_flag(home_domain):
    """A flag claims the program is wrong: the maintainers' programs for their commands must not get one."""
    for example in home_domain.examples:
        assert program_flags(home_domain, example.command, list(example.actions)) == [], example.command


def test_flags_come_from_the_domain_file_not_from_names_in_python(tmp_path):
    """Another domain's keywords and descriptions give its flags (a kitchen with its own verbs)."""
    text = KITCHEN.replace("grab: {params: [{name: object, types: [item]}], keywords: [grab, take]}",
                           "grab: {params: [{name: object, types: [item]}], keywords: [grab, take]}\n"
                           "  wash: {params: [{name: object, types: [item]}], keywords: [wash, rinse]}")
    kitchen = load_domain(write_kitchen(tmp_path, text))
    flags = program_flags(kitchen, "take the knife and rinse the apple", [Action("grab", ("knife",))])
    assert [f["text"] for f in flags] == ["nothing does 'rinse the apple'"]


# --- 2. plain words, one notation ------------------------------------------------------------------

def test_every_reason_is_plain_words_with_the_checkers_own_kept_as_detail(home_domain):
    program = ('grab(car) deliver(soda, user) vacuum(garage) activate(clock) open(table) fly() say("") '
               'grab(soda, user) grab(zebra)')
    steps = check_actions(home_domain, parse_sequence(program))["steps"]
    assert [s["reason"] for s in steps] == [
        "the car is not something the robot can pick up",
        "the robot must be holding the soda first",
        "the robot must be at the garage first",
        "the clock must not be on first",
        "this can never happen: the table cannot be opened",
        "the robot has no action called 'fly'",
        "the speech is empty: write what to say",
        "'grab' takes 1 value, but this step gives 2",
        "the robot knows nothing called 'zebra'",
    ]
    for step in steps:
        assert not PDDL_NOTATION.search(step["reason"]), step["reason"]
    assert steps[1]["detail"] == "needs (holding soda)"  # the PDDL reason, for whoever wants it


def test_words_are_derived_from_the_names_where_the_domain_file_has_no_phrases(tmp_path):
    kitchen = load_domain(write_kitchen(tmp_path))
    assert not kitchen.phrases
    step = check_actions(kitchen, [Action("put_in", ("apple", "bowl"))])["steps"][0]
    assert step["status"] == "needs_steps" and step["reason"] == "'holding' must be true of the apple first"
    assert check_actions(kitchen, [Action("grab", ("chef",))])["steps"][0]["reason"] == "the chef is not an item"
    assert fact_words(kitchen, ("in", "apple", "cup"), "not") == "'in' is not true of the apple and the cup"


def test_phrases_of_the_domain_file_are_used_in_every_mood(tmp_path):
    text = KITCHEN + ("phrases:\n  types: {item: something to pick up}\n  entities: {chef: the cook}\n"
                      "  facts: {holding: 'the robot has {1} in hand', in: '{1} is in {2}'}\n")
    kitchen = load_domain(write_kitchen(tmp_path, text))
    step = check_actions(kitchen, [Action("put_in", ("apple", "bowl"))])["steps"][0]
    assert step["reason"] == "the robot must have the apple in hand first"
    assert check_actions(kitchen, [Action("grab", ("chef",))])["steps"][0]["reason"] == \
        "the cook is not something to pick up"
    assert fact_words(kitchen, ("in", "knife", "bowl"), "not") == "the knife is not in the bowl"
    assert fact_words(kitchen, ("holding", "apple"), "must_not") == "the robot must not have the apple in hand"


def test_a_checker_that_gives_no_cause_keeps_its_own_words(home_domain):
    assert step_words(home_domain, Action("grab", ("soda",)), None, [], "not yet") == "not yet"


# --- 3. the state after each step -------------------------------------------------------------------

def test_the_states_after_each_step_come_from_the_pddl_simulation(home_domain):
    result = _check(home_domain, "move_to(kitchen) open(refrigerator) grab(soda) grab(car)")
    states = result["states"]
    assert {"fact": ["robot_at", "hallway"], "group": "robot_at", "text": "the robot is at the hallway"} in states["initial"]
    assert states["initial"][0]["group"] == "robot_at"  # the domain's phrase order: where the robot is first
    first, second, third, impossible = states["after"]
    assert [f["text"] for f in first["added"]] == ["the robot is at the kitchen"]
    assert [f["text"] for f in first["removed"]] == ["the robot is at the hallway"]
    assert [f["text"] for f in second["added"]] == ["the refrigerator is open"]
    assert [f["text"] for f in third["added"]] == ["the robot is holding the soda"]
    assert [f["text"] for f in third["removed"]] == ["the soda is at the refrigerator"]
    assert impossible["added"] == impossible["removed"] == [] and impossible["facts"] == third["facts"]


def test_no_states_without_pddl_semantics(home_domain, monkeypatch):
    monkeypatch.setattr(checks, "_pddl_checker", lambda: None)
    assert _check(home_domain, "move_to(kitchen)")["states"] is None


# --- the API ----------------------------------------------------------------------------------------

@pytest.fixture
def api(db_path):
    from cas.web.app import create_app

    # without the home default's repairs, which would mend this scripted program (the lamp turned off,
    # the dropped part translated): the flags must be seen on a wrong one
    model = "default+clauses=off+opposites=off"
    with local_client(create_app("home", model=model, llm=scripted_llm("activate(living_room_lamp)"), db_path=db_path)) as c:
        yield c


def test_the_check_route_takes_the_command_and_answers_flags_summary_and_states(api):
    body = {"actions": [{"name": "activate", "args": ["living_room_lamp"]}],
            "command": "Turn off the lamp and vacuum the living room"}
    data = api.post("/api/check", json=body).json()
    assert data["summary"]["status"] == "mismatch"
    assert [f["kind"] for f in data["flags"]] == ["opposite", "uncovered"]
    assert data["states"]["after"][0]["added"][0]["text"] == "the living room lamp is on"
    # without the command (an older client) the same check, without flags
    old = api.post("/api/check", json={"actions": body["actions"]}).json()
    assert old["flags"] == [] and old["summary"]["status"] == "ok" and old["steps"] == data["steps"]
    assert api.post("/api/check", json={**body, "command": "x" * 2001}).status_code == 422


def test_translate_checks_its_result_against_its_command(api):
    data = api.post("/api/translate", json={"command": "Turn off the lamp and vacuum the living room"}).json()
    assert data["actions"] == [{"name": "activate", "args": ["living_room_lamp"]}]
    assert data["check"]["summary"]["status"] == "mismatch"
    assert "nothing does 'vacuum the living room'" in [f["text"] for f in data["check"]["flags"]]
