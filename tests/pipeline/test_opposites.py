"""The opposite verb put right (cas.pipeline.opposites): a step is turned round only where the command
plainly asks for its opposite, names its entity, and the step is the program's last on it."""

import pytest

from cas.actions import parse_sequence
from cas.domain.model import Example
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.opposites import turned_round, undone_at_once
from cas.pipeline.parts import asked, command_parts
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.resolve import resolver_for


def turn(domain, command, program, reported=()):
    mentions = resolver_for(domain).mentions(command)
    parts = command_parts(domain, command, reported, mentions)
    actions, turned = turned_round(domain, parts, mentions, list(parse_sequence(program)))
    return [str(a) for a in actions], [str(a) for a in turned]


def test_the_step_the_command_asks_the_opposite_of_is_turned_round(home_domain):
    assert turn(home_domain, "Turn off the bedroom lamp", "activate(bedroom_lamp)") == (
        ["deactivate(bedroom_lamp)"], ["deactivate(bedroom_lamp)"])
    program, turned = turn(home_domain, "Lock the front door, then turn off the living room lamp and the bedroom lamp",
                           "close(front_door) activate(living_room_lamp) activate(bedroom_lamp)")
    assert program == ["close(front_door)", "deactivate(living_room_lamp)", "deactivate(bedroom_lamp)"]


def test_nothing_is_turned_where_the_command_is_not_plain(home_domain):
    # the opposite is already there, or both verbs are asked for
    assert turn(home_domain, "Turn off the bedroom lamp", "activate(bedroom_lamp) deactivate(bedroom_lamp)")[1] == []
    assert turn(home_domain, "Turn on the bedroom lamp and turn off the living room lamp",
                "activate(bedroom_lamp) activate(living_room_lamp)")[1] == []
    # the way in, not the end: open before putting something inside
    assert turn(home_domain, "Put the groceries in the refrigerator and close it",
                "grab(groceries) open(refrigerator) place(groceries, refrigerator)")[1] == []
    # an entity the command does not name, or names only in a part that asks for something else
    assert turn(home_domain, "Turn off the bedroom lamp", "activate(living_room_lamp)")[1] == []
    assert turn(home_domain, "Put the phone on the bedside table and turn off the bedroom lamp",
                "activate(phone) deactivate(bedroom_lamp)")[1] == []
    # "light" inside the entity's name is no verb; what is to be said asks for nothing
    command = "Tell my roommate to turn off the bedroom lamp"
    report = (command.index("to turn"), len(command))
    assert turn(home_domain, command, "approach(roommate) activate(bedroom_lamp)", [report])[1] == []


def test_the_pipeline_turns_round_and_reports_it(home_domain):
    pool = [Example("Turn on the bedroom lamp", tuple(parse_sequence("activate(bedroom_lamp)")))]
    assert PipelineConfig().opposites is False
    for switch, expected in (("off", ["activate(bedroom_lamp)"]), ("on", ["deactivate(bedroom_lamp)"])):
        cfg = config_from_options({"mode": "edit", "opposites": switch})
        result = Pipeline(home_domain, ScriptedLLM(["activate(bedroom_lamp)"]), cfg, examples=pool).translate(
            "Turn off the bedroom lamp")
        assert [str(a) for a in result.actions] == expected
        assert [str(a) for a in result.turned] == expected[len(expected) - (switch == "on"):]


def test_what_the_command_forbids_is_asked_for_by_no_part_and_taken_out(home_domain):
    from cas.actions import parse_sequence
    from cas.llm.scripted import ScriptedLLM
    from cas.pipeline.candidates import keyword_candidate
    from cas.pipeline.opposites import forbidden_steps
    from cas.pipeline.parts import asked, command_parts
    from cas.pipeline.pipeline import Pipeline, config_from_options
    from cas.pipeline.verifiers import command_evidence

    command = "Vacuum the hallway, but don't open the front door."
    parts = command_parts(home_domain, command)
    assert [sorted(asked(home_domain, p)) for p in parts] == [["vacuum"], []]
    ev = command_evidence(home_domain, command, [])
    assert ev.verb_actions == {"vacuum"} and "open" in ev.opposed and ev.forbidden == {"open"}
    assert [str(a) for a in keyword_candidate(home_domain, command).actions] == ["vacuum(hallway)"]
    assert [str(a) for a in keyword_candidate(home_domain, "Never open the fridge.").actions] == []
    # "don't forget to" asks for it
    assert [str(a) for a in keyword_candidate(home_domain, "Don't forget to close the front door.").actions] == \
        ["close(front_door)"]
    # within one clause, what comes before the negation is still asked for
    assert command_evidence(home_domain, "Vacuum the hallway but do not open the front door.", []).verb_actions == {"vacuum"}
    # "without" forbids too, and asks for nothing it reads after it
    without = command_evidence(home_domain, "Vacuum the hallway without opening the door.", [])
    assert without.verb_actions == {"vacuum"} and without.forbidden == {"open"}
    program = list(parse_sequence("vacuum(hallway)\nopen(front_door)\nopen(refrigerator)"))
    kept, out = forbidden_steps(home_domain, parts, program)
    assert [str(a) for a in kept] == ["vacuum(hallway)", "open(refrigerator)"] and [str(a) for a in out] == ["open(front_door)"]
    # where a part asks for it, nothing is forbidden
    both = command_parts(home_domain, "Open the fridge, but don't open the front door, then open it again.")
    assert forbidden_steps(home_domain, both, program)[1] == []
    # in a condition, a keyword after "is" tells a state that holds: "open" is asked for by no part
    cond = "If the front door is open, close it."
    assert [sorted(asked(home_domain, p)) for p in command_parts(home_domain, cond)] == [[], ["close"]]
    assert [str(a) for a in keyword_candidate(home_domain, cond).actions] == ["close(front_door)"]
    assert command_evidence(home_domain, "Close the front door if it is open.", []).forbidden == {"open"}
    opened = Pipeline(home_domain, ScriptedLLM(["open(front_door)\nclose(front_door)"]), config_from_options({"opposites": "on"}))
    assert [str(a) for a in opened.translate(cond).actions] == ["close(front_door)"]
    # outside a condition, "is" tells nothing: "open the door that is closed" asks for `open`
    assert command_evidence(home_domain, "Open the door, it is closed.", []).verb_actions >= {"open"}
    answer = ["vacuum(hallway)\nopen(front_door)"]
    on = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"opposites": "on"})).translate(command)
    assert [str(a) for a in on.actions] == ["vacuum(hallway)"]
    assert any(r.reason == "the command says not to do it, or that it holds already" for r in on.removed)
    off = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"opposites": "off"})).translate(command)
    assert [str(a) for a in off.actions] == ["vacuum(hallway)", "open(front_door)"]


def test_a_step_the_asked_next_step_undoes_is_taken_out(home_domain):
    """"Close the front door" as `open(front_door) close(front_door)`: the opening is undone at once;
    an opening the command asks for too stays, and so does one with a step between (the way in)."""
    def undone(command, program):
        parts = command_parts(home_domain, command, (), resolver_for(home_domain).mentions(command))
        kept, out = undone_at_once(home_domain, parts, list(parse_sequence(program)))
        return [str(a) for a in kept], [str(a) for a in out]

    assert undone("Turn the living room lamp off and close the front door",
                  "deactivate(living_room_lamp) open(front_door) close(front_door)") == (
        ["deactivate(living_room_lamp)", "close(front_door)"], ["open(front_door)"])
    assert undone("Open the front door and then close it", "open(front_door) close(front_door)")[1] == []
    assert undone("Put the groceries in the fridge and close it",
                  "open(refrigerator) place(groceries, refrigerator) close(refrigerator)")[1] == []

    # the other way round: the asked step, then a step that undoes it at once
    assert undone("Open the front door for the guest", "open(front_door) close(front_door)") == (
        ["open(front_door)"], ["close(front_door)"])
    assert undone("Put the cake in the fridge", "open(refrigerator) grab(cake) place(cake, refrigerator) "
                  "close(refrigerator)")[1] == []  # nothing asks for the opening: the way in, closed after


def test_a_step_is_turned_where_its_opposite_is_only_on_other_arguments(home_domain):
    """"Turn off every lamp" as `deactivate(bedroom_lamp) activate(living_room_lamp)`: the deactivation
    of another lamp does not keep the activation of this one."""
    program, turned = turn(home_domain, "Turn off the bedroom lamp and the living room lamp",
                           "deactivate(bedroom_lamp) activate(living_room_lamp)")
    assert program == ["deactivate(bedroom_lamp)", "deactivate(living_room_lamp)"]
    assert turned == ["deactivate(living_room_lamp)"]


def test_the_fetch_of_a_thing_only_a_forbidden_step_is_for_goes_too(tmp_path):
    """"Don't pour any more gin for the gentleman" as `pick(gin)`: the gin is picked up only to pour it."""
    from cas.domain.load import load_domain
    from cas.pipeline.opposites import forbidden_steps
    from cas.pipeline.parts import command_parts
    from tests.user_domains import BAR, write_domain

    bar = load_domain(write_domain(tmp_path, BAR))
    parts = command_parts(bar, "Don't pour any more gin for the gentleman.")
    kept, out = forbidden_steps(bar, parts, list(parse_sequence("pick(gin)")))
    assert kept == [] and [str(a) for a in out] == ["pick(gin)"]
    # a thing another part asks to do something with is still fetched for it
    both = command_parts(bar, "Put the gin back on the shelf, but don't pour any.")
    assert forbidden_steps(bar, both, list(parse_sequence("pick(gin) place(gin, shelf)")))[1] == []


def test_the_fetch_for_a_forbidden_step_goes_with_it(home_domain):
    """"Vacuum the hallway, but don't give the cake to my friend" as `vacuum(hallway) grab(cake)
    deliver(cake, friend)`: the giving is forbidden, and the cake was grabbed only to give it."""
    from cas.pipeline.opposites import forbidden_steps

    parts = command_parts(home_domain, "Vacuum the hallway, but don't give the cake to my friend.")
    kept, out = forbidden_steps(home_domain, parts, list(parse_sequence("vacuum(hallway) grab(cake) deliver(cake, friend)")))
    assert [str(a) for a in kept] == ["vacuum(hallway)"] and [str(a) for a in out] == ["deliver(cake, friend)", "grab(cake)"]


def test_what_only_a_forbidding_part_names_is_dealt_with_by_no_step(home_domain):
    """"Give the candy to my nephew but don't tell my roommate" as `grab(candy) deliver(candy, roommate)
    deliver(candy, nephew)`: the roommate is only whom not to tell."""
    from cas.pipeline.opposites import forbidden_steps

    parts = command_parts(home_domain, "Give the candy to my nephew but don't tell my roommate.")
    kept, out = forbidden_steps(home_domain, parts, list(parse_sequence("grab(candy) deliver(candy, roommate) deliver(candy, nephew)")))
    assert [str(a) for a in kept] == ["grab(candy)", "deliver(candy, nephew)"] and [str(a) for a in out] == ["deliver(candy, roommate)"]



def test_virtualhomes_default_keeps_a_device_on_that_the_command_turns_on():
    """"I turn the dishwasher on and wait" was edited as `switch_on(dishwasher) switch_off(dishwasher)`:
    with people's "turn on" among VirtualHome's keywords and `+opposites` in its default, the switching
    off goes; without the setting it stays."""
    from cas.domain.load import load_domain
    from cas.pipeline.pipeline import resolve_default

    vh = load_domain("virtualhome")
    assert "+opposites=on" in resolve_default("default", vh)
    answer = ["open(dishwasher)\nswitch_on(dishwasher)\nswitch_off(dishwasher)"]
    command = "I open the dishwasher. I turn the dishwasher on and wait."
    for switch, expected in (("on", ["open(dishwasher)", "switch_on(dishwasher)"]),
                             ("off", ["open(dishwasher)", "switch_on(dishwasher)", "switch_off(dishwasher)"])):
        result = Pipeline(vh, ScriptedLLM(answer), config_from_options({"opposites": switch})).translate(command)
        assert [str(a) for a in result.actions] == expected


def test_a_state_the_command_says_to_keep_is_undone_by_no_step(home_domain):
    """"Turn off the bedroom lamp but leave the living room lamp on" (round 23: "... but leave the
    projector running" turned the projector off too): the part that keeps a state asks for nothing,
    and a step that undoes it goes, though another part asks for the same action on something else."""
    from cas.pipeline.opposites import forbidden_steps, kept_as_they_are
    from cas.pipeline.pairs import undoing
    from cas.pipeline.postprocess import kept_state
    from cas.pipeline.verifiers import command_evidence

    assert kept_state("leave the projector running".split()) == (0, "running")
    assert kept_state("keep the door closed for the guests".split()) == (0, "closed")
    assert kept_state("leave the phone on the coffee table".split()) is None  # put somewhere
    assert kept_state("keep the receipt".split()) is None
    assert kept_state("leave the light on in the hallway".split()) == (0, "on")
    assert undoing(home_domain, "on") == {"deactivate"} and undoing(home_domain, "closed") == {"open"}
    assert undoing(home_domain, "upside") == frozenset()

    command = "Turn off the bedroom lamp but leave the living room lamp on."
    parts = command_parts(home_domain, command)
    assert [sorted(asked(home_domain, p)) for p in parts] == [["deactivate"], []]
    assert kept_as_they_are(home_domain, parts) == [(frozenset({"living_room_lamp"}), frozenset({"deactivate"}))]
    assert "place" not in command_evidence(home_domain, "Leave the light on in the hallway.", []).verb_actions
    program = list(parse_sequence("deactivate(bedroom_lamp)\ndeactivate(living_room_lamp)"))
    kept, out = forbidden_steps(home_domain, parts, program)
    assert [str(a) for a in kept] == ["deactivate(bedroom_lamp)"] and [str(a) for a in out] == ["deactivate(living_room_lamp)"]
    # "leave it on the table" is a putting: nothing is kept, the step stays
    put = command_parts(home_domain, "Grab the phone and leave it on the coffee table.")
    assert kept_as_they_are(home_domain, put) == []


def test_the_left_out_part_is_done_where_the_kept_state_was_all_the_model_wrote(home_domain):
    """The model turned off only the lamp to keep on: the step goes, and the part it left out is
    translated on its own (before, a program emptied by a removal was left empty)."""
    def respond(prompt: str) -> str:  # the whole command: the wrong lamp; its first part alone: the right one
        task = prompt.split("Your task")[-1]
        return "deactivate(living_room_lamp)" if "leave" in task else "deactivate(bedroom_lamp)"

    pipe = Pipeline(home_domain, ScriptedLLM(respond), config_from_options({"opposites": "on", "clauses": "on"}))
    result = pipe.translate("Turn off the bedroom lamp but leave the living room lamp on.")
    assert [str(a) for a in result.actions] == ["deactivate(bedroom_lamp)"]
    assert [r.text for r in result.removed] == ["deactivate(living_room_lamp)"]


@pytest.mark.model
def test_the_real_home_default_keeps_the_lamp_the_command_says_to_leave_on(home_domain):
    """Through the real embedded model and the home default: no step turns off the lamp to leave on."""
    from cas.datasets.pools import pipeline_from_spec

    result = pipeline_from_spec(home_domain, "default", use_cache=False).translate(
        "Turn off the bedroom lamp but leave the living room lamp on.")
    assert "deactivate(living_room_lamp)" not in [str(a) for a in result.actions], result.actions


def test_the_opposite_a_particle_asks_for_is_read_from_the_descriptions(home_domain):
    from cas.pipeline.pairs import opposite, turned_by

    assert opposite(home_domain, "activate", "deactivate") and opposite(home_domain, "open", "close")
    assert turned_by(home_domain, "deactivate", "on") == "activate"
    assert turned_by(home_domain, "activate", "off") == "deactivate"
    assert turned_by(home_domain, "deactivate", "off") is None  # it says "off" already
    assert turned_by(home_domain, "place", "on") is None  # "on" there is where, no opposite pair
    assert turned_by(home_domain, "deactivate", "sideways") is None
