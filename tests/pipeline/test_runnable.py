"""Programs made runnable step by step (cas.sim.repair, `+runnable=`), with the real planner on the
tabletop example domain (red on blue, white on yellow, green alone) and the home domain."""

from dataclasses import replace
from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.domain.model import Example
from cas.errors import BadInputError
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.sim.repair import made_runnable, without_detours, writes_every_step
from cas.sim.state import check_program, simulator_for

TABLETOP = Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml"
LAB = TABLETOP.parents[1] / "lab" / "lab.yaml"


@pytest.fixture(scope="module")
def tabletop():
    return load_domain(TABLETOP)


def repaired(domain, program: str, detours: bool = False) -> str:
    return " ".join(map(str, made_runnable(domain, parse_sequence(program), detours=detours).actions))


def test_the_operator_for_the_same_end_replaces_one_that_cannot_run(tabletop):
    # the red block stands on the blue one: holding it is unstacking it, not picking it up from the table
    assert repaired(tabletop, "pick_up(red_block)") == "unstack(red_block, blue_block)"
    assert repaired(tabletop, "unstack(green_block, yellow_block)") == "pick_up(green_block)"
    assert repaired(tabletop, "unstack(red_block, yellow_block) put_down(red_block)") == \
        "unstack(red_block, blue_block) put_down(red_block)"


def test_a_step_gets_the_steps_its_precondition_needs_when_that_is_shorter(tabletop):
    assert repaired(tabletop, "put_down(white_block)") == "unstack(white_block, yellow_block) put_down(white_block)"
    assert repaired(tabletop, "stack(red_block, green_block)") == "unstack(red_block, blue_block) stack(red_block, green_block)"
    assert repaired(tabletop, "pick_up(yellow_block)") == \
        "unstack(white_block, yellow_block) put_down(white_block) pick_up(yellow_block)"


def test_what_runs_stays_and_what_nothing_can_run_goes(tabletop):
    program = "unstack(red_block, blue_block) put_down(red_block) pick_up(blue_block) stack(blue_block, red_block)"
    result = made_runnable(tabletop, parse_sequence(program))
    assert " ".join(map(str, result.actions)) == program and result.changes == []
    assert repaired(tabletop, "stack(green_block, green_block)") == ""
    for program in ("pick_up(red_block) stack(red_block, white_block)", "put_down(blue_block) pick_up(green_block)"):
        out = made_runnable(tabletop, parse_sequence(program)).actions
        assert all(step.status == "ok" for step in check_program(tabletop, out)), program


def test_detours_go_but_a_round_trip_asked_for_stays(tabletop):
    assert repaired(tabletop, "pick_up(green_block) put_down(green_block) pick_up(green_block)") == "pick_up(green_block)"
    assert repaired(tabletop, "unstack(red_block, blue_block) put_down(red_block) pick_up(red_block) stack(red_block, white_block)") == \
        "unstack(red_block, blue_block) stack(red_block, white_block)"
    assert repaired(tabletop, "pick_up(green_block) put_down(green_block)") == "pick_up(green_block) put_down(green_block)"
    kept = "pick_up(green_block) put_down(green_block) pick_up(green_block)"
    assert repaired(tabletop, kept, detours=True) == kept
    assert [str(a) for a in without_detours(tabletop, parse_sequence(kept))] == ["pick_up(green_block)"]


def test_a_step_the_pddl_does_not_track_is_no_detour(tmp_path):
    # speech the PDDL leaves out changes no state; taking it out as a detour would drop what was asked
    text = TABLETOP.read_text().replace("actions:\n", "actions:\n  say:\n    description: say something\n"
                                        "    params: [{name: speech, types: [text]}]\n    keywords: [say, tell]\n", 1)
    text = text.replace("domain: tabletop.pddl", f"domain: {TABLETOP.with_suffix('.pddl')}")
    path = tmp_path / "talking_tabletop.yaml"
    path.write_text(text)
    talking = load_domain(path)
    assert not simulator_for(talking).sem.has_action("say")
    assert repaired(talking, 'pick_up(green_block) say("done")') == "pick_up(green_block) say(done)"
    # the detour around it still goes
    assert repaired(talking, 'say("here it goes") pick_up(green_block) put_down(green_block) pick_up(green_block)') == \
        'say("here it goes") pick_up(green_block)'


def test_in_the_lab_the_way_is_filled_in_and_what_was_asked_stays():
    # the lab's PDDL ties every step to its thing's room; the robot starts at the dock
    lab = load_domain(LAB)
    assert writes_every_step(lab)
    assert repaired(lab, "pick(gloves) hand_over(gloves, technician)") == \
        "go_to(storage_room) pick(gloves) go_to(bench_room) hand_over(gloves, technician)"
    # a repeat of what holds already goes, rather than being undone and done again
    result = made_runnable(lab, parse_sequence("go_to(office) pick(notebook) pick(notebook)"))
    assert " ".join(map(str, result.actions)) == "go_to(office) pick(notebook)"
    assert result.changes[0]["index"] == 2 and result.changes[0]["now"] == []
    # stopping what the initial state has off changes nothing, and the command asked for it
    assert repaired(lab, "go_to(bench_room) stop(incubator)") == "go_to(bench_room) stop(incubator)"
    # a second move to where the robot is changes nothing and repeats: it goes, and the order stays
    assert repaired(lab, "go_to(storage_room) pick(gloves) go_to(storage_room) go_to(bench_room) hand_over(gloves, student)") == \
        "go_to(storage_room) pick(gloves) go_to(bench_room) hand_over(gloves, student)"


def test_where_the_command_says_a_thing_is_beats_the_files_guess():
    # the file puts the rack on the bench; "get the sample rack from the cold room" puts it there
    lab = load_domain(LAB)
    program = parse_sequence("go_to(cold_room) pick(sample_rack) put_in(sample_rack, centrifuge)")
    moved = made_runnable(lab, program, moved={"sample_rack": "cold_room"}).actions
    assert " ".join(map(str, moved)) == "go_to(cold_room) pick(sample_rack) go_to(bench_room) put_in(sample_rack, centrifuge)"
    # by the file's facts the trip to the cold room is a detour
    assert " ".join(map(str, made_runnable(lab, program).actions)) == \
        "go_to(bench_room) pick(sample_rack) put_in(sample_rack, centrifuge)"
    # one fact ties the thing to a place of the new place's type: it is the one replaced
    sim = simulator_for(lab)
    facts = sim.relocated(sim.sem.init, {"sample_rack": "cold_room", "centrifuge": "office", "nobody": "dock"})
    assert ("item_in", "sample_rack", "cold_room") in facts and ("item_in", "sample_rack", "bench_room") not in facts
    assert ("machine_in", "centrifuge", "office") in facts and len(facts) == len(sim.sem.init)


def test_auto_reads_whether_people_write_every_step_from_the_examples(tabletop, home_domain):
    assert writes_every_step(tabletop)
    # the shipped files say `plan_style: key_steps`, and their examples agree: grab(soda) without opening
    # the fridge, people leave steps out
    for domain in (home_domain, load_domain("virtualhome")):
        assert domain.plan_style == "key_steps" and not writes_every_step(domain)
        assert not writes_every_step(replace(domain, plan_style=None))
    # the tabletop file says `every_step`; without that, its examples say it; a file's `key_steps` wins
    assert tabletop.plan_style == "every_step"
    undeclared = replace(tabletop, plan_style=None)
    assert writes_every_step(undeclared) and not writes_every_step(replace(tabletop, plan_style="key_steps"))
    half_written = (Example("Stack the blue block on the green one", tuple(parse_sequence("stack(blue_block, green_block)"))),)
    assert not writes_every_step(replace(undeclared, examples=undeclared.examples + half_written))
    # one-step examples run with nothing filled in, but show no step written for another's sake
    one_step = (Example("Grab the green block", tuple(parse_sequence("pick_up(green_block)"))),
                Example("Take the red one", tuple(parse_sequence("unstack(red_block, blue_block)"))))
    assert not writes_every_step(replace(undeclared, examples=one_step))


def test_the_pipeline_repairs_where_auto_says_so_and_reports_it(tabletop, home_domain):
    pool = [Example("Pick up the green block", tuple(parse_sequence("pick_up(green_block)")))]
    assert PipelineConfig().runnable == "auto"
    answers = {"auto": ["unstack(red_block, blue_block)"], "on": ["unstack(red_block, blue_block)"],
               "off": ["pick_up(red_block)"]}
    for switch, expected in answers.items():
        cfg = config_from_options({"mode": "edit", "runnable": switch})
        result = Pipeline(tabletop, ScriptedLLM(["pick_up(red_block)"]), cfg, examples=pool).translate("Pick up the red block")
        assert [str(a) for a in result.actions] == expected, switch
        assert bool(result.runnable) == (switch != "off")
        assert result.to_dict()["runnable"] == result.runnable
    # the home's people leave steps out: auto changes nothing there
    home_pool = [Example("Bring me a soda", tuple(parse_sequence("grab(soda) deliver(soda, user)")))]
    result = Pipeline(home_domain, ScriptedLLM(["grab(soda) deliver(soda, user)"]), config_from_options({"mode": "edit"}),
                      examples=home_pool).translate("Bring me a soda")
    assert [str(a) for a in result.actions] == ["grab(soda)", "deliver(soda, user)"] and result.runnable == []


def test_a_bad_value_is_named():
    with pytest.raises(BadInputError, match=r"\+runnable=maybe: use auto, on, fill, off"):
        config_from_options({"runnable": "maybe"})


@pytest.mark.model
def test_the_embedded_model_in_the_tabletop_domain_gives_steps_that_each_run(tabletop):
    """Through the real default model: every step of each answer runs where it stands, and each
    change the repair made is listed."""
    from cas.datasets.jsonl import read_items
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(tabletop, "default", use_cache=False)
    unrepaired = pipeline_from_spec(tabletop, "default+runnable=off", use_cache=False)
    changed = 0
    for item in read_items(TABLETOP.parent / "dev.jsonl")[:6]:
        result = pipeline.translate(item.command)
        assert result.actions and [s.status for s in check_program(tabletop, result.actions)] == ["ok"] * len(result.actions)
        before = unrepaired.translate(item.command).actions
        assert (result.actions != before) == bool(result.runnable), item.command
        changed += bool(result.runnable)
    assert changed  # the unrepaired answers have steps that cannot run, which the repair changes
