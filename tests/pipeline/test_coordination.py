"""Coordinated entities done alike (cas.pipeline.coordination), on the office domain of the tests (not
the shipped home), and through the pipeline with a scripted model that does the verb once."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.coordination import coordinated_groups, expand_coordination, uncrossed
from cas.pipeline.entities import infer_entities
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.resolve import resolver_for
from cas.pipeline.scripted import two_step_llm
from tests.office_domain import write_office


@pytest.fixture(scope="module")
def office(tmp_path_factory):
    return write_office(tmp_path_factory.mktemp("office"))


def expand(domain, command, program, max_steps=8):
    mentions = infer_entities(domain, command, None, source="command").mentions
    actions, added = expand_coordination(domain, command, mentions, parse_sequence(program), max_steps)
    return " ".join(map(str, actions)), " ".join(map(str, added))


def groups(domain, command):
    return coordinated_groups(domain, command, infer_entities(domain, command, None, source="command").mentions)


def test_which_entities_are_coordinated(office):
    assert groups(office, "Switch on the hall light and the ceiling light.") == [["hall_light", "ceiling_light"]]
    assert groups(office, "Switch on the hall light, the ceiling light and the office light.") == [
        ["hall_light", "ceiling_light", "office_light"]]
    assert groups(office, "Welcome both visitors.") == [["visitor_1", "visitor_2"]]  # one mention read as two
    assert groups(office, "Switch on the hall light and some ceiling light.") == [["hall_light", "ceiling_light"]]
    # other words between, or entities of different types: not coordinated
    assert groups(office, "Go to the lab and switch on the hall light.") == []
    assert groups(office, "Switch on the hall light in the lab and the office light.") == []
    assert groups(office, "Switch on the hall light or the ceiling light.") == []  # a choice, not both


def test_the_step_on_one_is_done_on_the_other(office):
    assert expand(office, "Switch on the hall light and the ceiling light.", "switch_on(hall_light)") == (
        "switch_on(hall_light) switch_on(ceiling_light)", "switch_on(ceiling_light)")
    three = "Switch on the hall light, the ceiling light and the office light."
    assert expand(office, three, "switch_on(hall_light)")[0] == (
        "switch_on(hall_light) switch_on(ceiling_light) switch_on(office_light)")


def test_what_is_said_after_approaching_comes_along(office):
    program, added = expand(office, "Welcome both visitors.", 'greet(visitor_1) say("Welcome!") go_to(hall)')
    assert program == 'greet(visitor_1) say("Welcome!") greet(visitor_2) say("Welcome!") go_to(hall)'
    assert added == 'greet(visitor_2) say("Welcome!")'


def test_pairs_are_done_alike(office):
    command = "Take the folder to the lab and the stapler to the hall."
    program, added = expand(office, command, "bring(blue_folder) take_to(blue_folder, lab)")
    assert program == "bring(blue_folder) take_to(blue_folder, lab) bring(stapler) take_to(stapler, hall)"
    assert added == "bring(stapler) take_to(stapler, hall)"
    # the program already names the second pair's object: nothing to do
    assert expand(office, command, "take_to(blue_folder, lab) take_to(stapler, lab)")[1] == ""
    # the second pair done together and the first not: its steps for the first, before them
    assert expand(office, command, "bring(blue_folder) bring(stapler) take_to(stapler, hall)") == (
        "bring(blue_folder) take_to(blue_folder, lab) bring(stapler) take_to(stapler, hall)", "take_to(blue_folder, lab)")


def test_a_step_joining_one_to_another_is_done_for_each_named_beside_it(home_domain):
    """"Get me some water and a banana": both are taken, one is delivered; the other is delivered too,
    in the command's order, and what is done to one alone is done to the other. Blocks put on blocks
    are pairs, not one thing done to each."""
    assert expand(home_domain, "Get me some water and a banana.", "grab(water) grab(banana) deliver(water, user)") == (
        "grab(water) grab(banana) deliver(water, user) deliver(banana, user)", "deliver(banana, user)")
    assert expand(home_domain, "Get me some water and a banana.", "grab(water) grab(banana) deliver(banana, user)")[0] == \
        "grab(water) grab(banana) deliver(water, user) deliver(banana, user)"
    # the other taken later: given once taken, not before
    assert expand(home_domain, "Bring me a soda and some chips.", "grab(soda) deliver(soda, user) grab(chips)") == (
        "grab(soda) deliver(soda, user) grab(chips) deliver(chips, user)", "deliver(chips, user)")
    # a step on one of them alone is done for the other too, though the program names it elsewhere
    assert expand(home_domain, "Wipe the bedside table and the desk.", "grab(rag) wipe(bedside_table) place(rag, desk)")[0] == \
        "grab(rag) wipe(bedside_table) wipe(desk) place(rag, desk)"
    assert expand(home_domain, "Go get me an apple and a banana.", "grab(apple) deliver(banana, user)")[0] == \
        "grab(apple) grab(banana) deliver(apple, user) deliver(banana, user)"
    # each has steps of its own: nothing done to one alone is copied to the other
    assert expand(home_domain, "Wipe the desk and the table.", "grab(rag) wipe(desk) open(table)")[1] == ""
    from pathlib import Path

    from cas.domain.load import load_domain

    tabletop = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml")
    command = "Put the green block on the white block and the red block on the green one."
    program = "pick_up(green_block) stack(green_block, white_block) unstack(red_block, blue_block) stack(red_block, green_block)"
    assert expand(tabletop, command, program)[1] == ""


def test_nothing_is_added_when_every_entity_is_there_or_none_is(office):
    command = "Switch on the hall light and the ceiling light."
    assert expand(office, command, "switch_on(hall_light) switch_on(ceiling_light)")[1] == ""
    assert expand(office, command, "go_to(lab)")[1] == ""  # nothing acts on either
    assert expand(office, command, "switch_on(hall_light)", max_steps=1)[1] == ""  # the step limit holds


def test_the_pipeline_adds_the_step_and_says_so(office):
    command = "Switch on the hall light and the ceiling light."
    llm = two_step_llm("hall_light, ceiling_light", "switch_on(hall_light)")
    result = Pipeline(office, llm, PipelineConfig(mode="finetuned")).translate(command)
    assert [str(a) for a in result.actions] == ["switch_on(hall_light)", "switch_on(ceiling_light)"]
    assert result.to_dict()["coordinated"] == [{"name": "switch_on", "args": ["ceiling_light"]}]
    off = Pipeline(office, two_step_llm("hall_light, ceiling_light", "switch_on(hall_light)"),
                   config_from_options({"coordination": "off", "mode": "finetuned"})).translate(command)
    assert [str(a) for a in off.actions] == ["switch_on(hall_light)"] and off.coordinated == []


def test_things_no_type_joins_are_coordinated_where_the_same_parameters_take_them(home_domain):
    """The restaurant gives dishes and drinks no common type, yet "pick up" and "serve" take either:
    "the pasta and a glass of wine" are coordinated. A thing and a piece of furniture that only a
    parameter of "anything" takes alike are not ("the cabinet and the duck")."""
    from pathlib import Path

    from cas.domain.load import load_domain

    restaurant = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "restaurant" / "restaurant.yaml")
    assert restaurant.alike("pasta", "wine") and not restaurant.alike("pasta", "window_table")
    assert not home_domain.alike("kitchen_cabinets", "rubber_duck")
    command = "Bring the pasta and a glass of wine to the window table."
    assert groups(restaurant, command) == [["pasta", "wine"]]
    assert expand(restaurant, command, "serve(pasta, window_table)") == (
        "serve(pasta, window_table) serve(wine, window_table)", "serve(wine, window_table)")
    # a verb that is also an entity's name, right after "and", is no coordinated entity
    assert groups(home_domain, "Turn off the bedroom lamp and vacuum the living room.") == []


LAB = Path(__file__).resolve().parents[2] / "examples" / "domains" / "lab" / "lab.yaml"


def test_one_at_a_time_moves_each_member_s_steps_after_the_one_before_it():
    from cas.domain.load import load_domain
    from cas.pipeline.coordination import one_at_a_time

    lab = load_domain(LAB)
    command = "Get the gloves and the pipette tips and give them to the student."
    mentions = infer_entities(lab, command, None, source="command").mentions
    program = parse_sequence("pick(gloves) pick(pipette_tips) hand_over(gloves, student) hand_over(pipette_tips, student)")
    assert " ".join(map(str, one_at_a_time(lab, command, mentions, program))) == \
        "pick(gloves) hand_over(gloves, student) pick(pipette_tips) hand_over(pipette_tips, student)"
    single = "Give the gloves to the student."
    alone = infer_entities(lab, single, None, source="command").mentions
    assert one_at_a_time(lab, single, alone, program) == program  # nothing coordinated: as it was


def test_a_robot_that_holds_one_thing_does_the_coordinated_things_one_at_a_time_through_the_planner():
    """The lab's robot holds one item: two pick-ups in a row make the repair free its hand by putting
    the buffer in the centrifuge. Each in turn runs with nothing impossible, so that layout is kept."""
    from cas.domain.load import load_domain

    lab = load_domain(LAB)
    command = "Put the buffer and the sample rack in the freezer."
    llm = two_step_llm("buffer, sample_rack, freezer", "pick(buffer)\nput_in(buffer, freezer)")
    result = Pipeline(lab, llm, config_from_options({"generators": "model"})).translate(command)
    assert [str(a) for a in result.actions] == ["go_to(bench_room)", "pick(buffer)", "go_to(cold_room)", "put_in(buffer, freezer)",
                                               "go_to(bench_room)", "pick(sample_rack)", "go_to(cold_room)",
                                               "put_in(sample_rack, freezer)"]
    assert "put_in(buffer, centrifuge)" not in [str(a) for a in result.actions]


@pytest.mark.model
def test_the_real_model_s_lab_default_takes_the_two_things_one_at_a_time():
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain

    lab = load_domain(LAB)
    result = pipeline_from_spec(lab, "default", use_cache=False).translate("Put the buffer and the sample rack in the freezer.")
    names = [str(a) for a in result.actions]
    assert "put_in(buffer, freezer)" in names and "put_in(sample_rack, freezer)" in names, names
    assert names.index("put_in(buffer, freezer)") < names.index("pick(sample_rack)"), names


def test_things_past_where_one_comes_from_are_coordinated_and_play_one_part(home_domain):
    """"Bring me a water from the fridge and some crackers": the water and the crackers are joined past
    where the water comes from, so no step takes one as the other's place (`deliver(water, crackers)`
    goes, and says so) and both are brought; a place after "from" joined to another place is still
    a group of places."""
    from cas.domain.load import load_domain
    from cas.pipeline.coordination import across_parts

    command = "Bring me a water from the fridge and some crackers."
    mentions = resolver_for(home_domain).mentions(command)
    assert coordinated_groups(home_domain, command, mentions) == [["water", "crackers"]]
    kept, taken = across_parts(home_domain, command, mentions, parse_sequence("grab(water) deliver(water, crackers)"))
    assert (kept, taken) == (parse_sequence("grab(water)"), parse_sequence("deliver(water, crackers)"))
    # an action that joins things of one kind to each other keeps the step: a block on a block
    tabletop = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml")
    command = "Clear the top of the yellow block and the blue block."
    program = parse_sequence("pick_up(blue_block) stack(blue_block, yellow_block)")
    assert across_parts(tabletop, command, resolver_for(tabletop).mentions(command), program) == (program, [])
    command = "Get the chips from the kitchen and the living room."
    assert coordinated_groups(home_domain, command, resolver_for(home_domain).mentions(command)) == [["kitchen", "living_room"]]
    result = Pipeline(home_domain, ScriptedLLM(["grab(water)\ndeliver(water, crackers)"] * 3),
                      config_from_options({})).translate("Bring me a water from the fridge and some crackers.")
    assert [str(a) for a in result.actions] == ["grab(water)", "grab(crackers)", "deliver(water, user)", "deliver(crackers, user)"]
    assert any(r.text == "deliver(water, crackers)" and "together" in r.reason for r in result.removed)


def test_a_member_whose_steps_come_after_the_one_before_stays_with_its_own_fetch(home_domain):
    """"Give each guest a slice of pie" as a slice fetched for each guest in turn: the deliveries were
    moved up together, which left the later fetches at the end, taking slices to no one."""
    from cas.pipeline.coordination import one_at_a_time

    command = "Give each guest a slice of pie."
    program = list(parse_sequence("grab(pie) deliver(pie, guest_1) open(refrigerator) grab(pie) deliver(pie, guest_2)"))
    mentions = infer_entities(home_domain, command, None, source="command").mentions
    assert coordinated_groups(home_domain, command, mentions)  # every guest, in turn
    assert one_at_a_time(home_domain, command, mentions, program) == program


def test_a_step_that_crosses_two_pairs_is_done_on_the_pair_of_its_first_entity(home_domain):
    """"Give the apple to my nephew and the banana to my friend" as `grab(apple) deliver(apple,
    friend)`: the delivery is the apple's, to the nephew; then the pair is repeated for the banana and
    the friend. Where the first pair is done, a step on the second alone (`grab(banana)`) goes."""
    command = "Give the apple to my nephew and the banana to my friend."
    mentions = infer_entities(home_domain, command, None, source="command").mentions

    def fixed(program):
        actions, crossed = uncrossed(home_domain, command, mentions, parse_sequence(program))
        return " ".join(map(str, actions)), " ".join(map(str, crossed))

    assert fixed("grab(apple) deliver(apple, friend)") == ("grab(apple) deliver(apple, nephew)", "deliver(apple, friend)")
    assert fixed("grab(apple) deliver(apple, nephew) grab(banana)") == ("grab(apple) deliver(apple, nephew)", "grab(banana)")
    done = "grab(apple) deliver(apple, nephew) grab(banana) deliver(banana, friend)"
    assert fixed(done) == (done, "")
    result = Pipeline(home_domain, ScriptedLLM(["grab(apple)\ndeliver(apple, friend)"]), PipelineConfig()).translate(command)
    assert [str(a) for a in result.actions] == ["grab(apple)", "deliver(apple, nephew)", "grab(banana)", "deliver(banana, friend)"]
    assert any("mixes two pairs" in r.reason and r.text == "deliver(apple, friend)" for r in result.removed)
