"""The step people write before another even in key steps only (cas.pipeline.fetching, `+fetch=`): the
fetch before a step the worked examples only do to a thing after taking it, and the way to where a
step of no parameters is done; on the warehouse example domain (PDDL, key steps) and domains written here."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.errors import BadInputError
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.fetching import fetch_reading, taken_again, with_fetches
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.resolve import resolver_for

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


@pytest.fixture(scope="module")
def warehouse():
    return load_domain(DOMAINS / "warehouse" / "warehouse.yaml")


def fetched(domain, program: str, limit: int = 8) -> str:
    return " ".join(map(str, with_fetches(domain, parse_sequence(program), limit)[0]))


def test_the_fetch_step_and_the_carried_actions_are_read_from_the_worked_examples(warehouse, tmp_path):
    assert fetch_reading(warehouse) == ("pick", frozenset({"place", "hand"}))
    # the office's examples go somewhere between the taking and the giving: still the taking (the way to
    # places puts it in there, so the fetch option is off: `test_the_pipeline_option_and_what_it_reports`)
    assert fetch_reading(load_domain(DOMAINS / "office" / "office.yaml")) == ("pick_up", frozenset({"give", "drop_off"}))
    path = tmp_path / "shelf.yaml"
    path.write_text("""name: shelf
types: {item: null, person: null}
entities: {item: [box], person: [clerk]}
actions:
  pick: {params: [{name: what, types: [item]}], keywords: [pick up]}
  hand: {params: [{name: what, types: [item]}, {name: who, types: [person]}], keywords: [give]}
examples:
  - {command: Give the box to the clerk., actions: 'hand(box, clerk)'}
""")
    assert fetch_reading(load_domain(path)) == (None, frozenset())  # no example takes a thing first


def test_the_fetch_step_is_read_past_steps_on_other_things(tmp_path):
    """A vet clinic's "Bring a bandage to the vet" is `take(bandage) find(vet) hand(bandage, vet)`: the
    search between is on someone else, so the taking is still what comes before the handing; and its
    examples never go anywhere, so the way to places fetches nothing and the fetch option is on."""
    from tests.user_domains import VET, write_domain

    vet = load_domain(write_domain(tmp_path, VET))
    assert fetch_reading(vet) == ("take", frozenset({"hand"}))
    llm = ScriptedLLM(["hand(leash, owner)"])
    pipeline = Pipeline(vet, llm, PipelineConfig())
    assert pipeline.arrives() and pipeline.fetches()
    assert [str(a) for a in pipeline.translate("Bring the leash to the owner in the waiting room.").actions] == \
        ["take(leash)", "hand(leash, owner)"]


def test_a_carried_step_on_a_thing_nothing_took_gets_the_fetch_first(warehouse):
    assert fetched(warehouse, "hand(order_sheet, packer)") == "pick(order_sheet) hand(order_sheet, packer)"
    # a step that does not take it (a scan) is no taking
    assert fetched(warehouse, "scan(small_box) place(small_box, aisle_2)") == \
        "scan(small_box) pick(small_box) place(small_box, aisle_2)"
    # taken already, or beyond the step limit: as it was
    assert fetched(warehouse, "pick(tape) hand(tape, packer)") == "pick(tape) hand(tape, packer)"
    assert fetched(warehouse, "hand(order_sheet, packer)", limit=1) == "hand(order_sheet, packer)"


def test_a_step_of_no_parameters_done_at_one_place_gets_the_way_there(warehouse):
    assert fetched(warehouse, "pick(pallet) place(pallet, aisle_2) charge()") == \
        "pick(pallet) place(pallet, aisle_2) move_to(charging_bay) charge()"
    assert fetched(warehouse, "move_to(charging_bay) charge()") == "move_to(charging_bay) charge()"


def test_the_pipeline_option_and_what_it_reports(warehouse):
    """auto is on where the way to places is off (the warehouse: PDDL, key steps); the steps added are
    reported under `fetched`; `+fetch=off` leaves the program as the model wrote it."""
    assert config_from_options({"fetch": "off"}).fetch == "off"
    with pytest.raises(BadInputError, match=r"\+fetch=sometimes: use auto, on, off"):
        config_from_options({"fetch": "sometimes"})
    llm = ScriptedLLM(["hand(labels, packer)"])
    result = Pipeline(warehouse, llm, PipelineConfig()).translate("Give the labels to the packer.")
    assert [str(a) for a in result.actions] == ["pick(labels)", "hand(labels, packer)"]
    assert result.to_dict()["fetched"] == [{"name": "pick", "args": ["labels"]}]
    off = Pipeline(warehouse, llm, PipelineConfig(fetch="off")).translate("Give the labels to the packer.")
    assert [str(a) for a in off.actions] == ["hand(labels, packer)"]
    # where the way to places is on, it fetches things itself (the office), and this is off
    office = load_domain(DOMAINS / "office" / "office.yaml")
    assert not Pipeline(office, llm, PipelineConfig()).fetches()


@pytest.mark.model
def test_a_robot_that_holds_one_thing_takes_each_coordinated_thing_in_turn(warehouse):
    """"Fetch the small box and the tape and take them to the shipping area": the warehouse robot picks
    one thing up only with its hand empty (its PDDL's `handempty`), so each is taken and put down in turn,
    as its people write, though no way to a zone is written; without the PDDL model's say the order stays."""
    command = "Fetch the small box and the tape and take them to the shipping area."
    answer = ["pick(small_box)\npick(tape)\nplace(small_box, shipping_area)\nplace(tape, shipping_area)"]
    result = Pipeline(warehouse, ScriptedLLM(answer), PipelineConfig()).translate(command)
    assert [str(a) for a in result.actions] == \
        ["pick(small_box)", "place(small_box, shipping_area)", "pick(tape)", "place(tape, shipping_area)"]
    off = Pipeline(warehouse, ScriptedLLM(answer), PipelineConfig(fetch="off")).translate(command)
    assert [str(a) for a in off.actions] == answer[0].split("\n")


def test_the_real_generic_default_fetches_before_the_hand_over(warehouse):
    """Through the real embedded model, `default` in the warehouse (no `default_model`) gives what it is
    asked to give with the taking first."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(warehouse, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Hand the shipping labels to the supervisor.").actions]
    assert "hand(labels, supervisor)" in steps and steps.index("pick(labels)") < steps.index("hand(labels, supervisor)")


def test_a_thing_in_hand_is_not_taken_again(home_domain, warehouse):
    """`grab(popcorn) open(refrigerator) grab(popcorn)`: the popcorn is held; the second grab goes (and
    the pipeline says so). Taken again after any step on it (left, given, put down), it stays; a domain
    whose examples show no fetch step (VirtualHome) is left as it is."""
    program = parse_sequence("grab(popcorn) open(refrigerator) grab(popcorn) deliver(popcorn, user)")
    assert taken_again(home_domain, program) == (
        parse_sequence("grab(popcorn) open(refrigerator) deliver(popcorn, user)"), parse_sequence("grab(popcorn)"))
    left = parse_sequence("grab(popcorn) place(popcorn, table) grab(popcorn)")
    assert taken_again(home_domain, left) == (left, [])
    assert taken_again(warehouse, parse_sequence("pick(tape) pick(labels) pick(tape)"))[1] == parse_sequence("pick(tape)")
    # any other step on the thing may have let it go: a block put down is picked up again
    tabletop = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml")
    down = parse_sequence("pick_up(blue_block) put_down(blue_block) pick_up(blue_block)")
    assert taken_again(tabletop, down) == (down, [])
    # a domain whose way to places reads the fetch step (the office's `pick_up`)
    office = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "office" / "office.yaml")
    assert taken_again(office, parse_sequence("pick_up(mail) pick_up(badge) pick_up(mail)"))[1] == parse_sequence("pick_up(mail)")
    vh = load_domain("virtualhome")
    twice = parse_sequence("grab(plate) walk(kitchen) grab(plate)")
    assert taken_again(vh, twice) == (twice, [])
    result = Pipeline(home_domain, ScriptedLLM(["grab(chips)\nmove_to(living_room)\ngrab(chips)\ndeliver(chips, user)"] * 3),
                      config_from_options({})).translate("Bring me the chips.")
    assert [str(a) for a in result.actions].count("grab(chips)") == 1
    assert any(r.text == "grab(chips)" and "in hand already" in r.reason for r in result.removed)


def test_a_thing_taken_by_one_fetch_step_may_be_done_by_the_other(tmp_path):
    """A kitchen whose examples boil the pasta before serving it reads `cook` as the examples' fetch
    step, and its way to places reads `take`: "take the eggs out of the fridge and fry them" cooks what
    it took, so `cook(eggs)` after `take(eggs)` is no taking again; `take(eggs)` twice still is."""
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    fried = parse_sequence("go_to(fridge) take(eggs) cook(eggs)")
    assert taken_again(chef, fried) == (fried, [])
    assert taken_again(chef, parse_sequence("take(eggs) take(eggs)"))[1] == parse_sequence("take(eggs)")
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(chef, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Take the eggs out of the fridge and fry them.").actions]
    assert "take(eggs)" in steps and "cook(eggs)" in steps, steps


def test_a_thing_left_where_the_command_does_not_say_and_taken_on_is_not_left_there(home_domain):
    """"Carry the toy elephant upstairs to the bedroom" as the elephant put in the living room's
    cabinets and then delivered to the bedroom: the cabinets (and their opening) go. A place the
    command names stays, and so does a step with the thing taken again between."""
    from cas.pipeline.fetching import left_on_the_way

    program = parse_sequence("grab(toy_elephant) open(living_room_cabinets) place(toy_elephant, living_room_cabinets) "
                             "deliver(toy_elephant, bedroom)")
    kept, gone = left_on_the_way(home_domain, program, ["toy_elephant", "bedroom"])
    assert [str(a) for a in kept] == ["grab(toy_elephant)", "deliver(toy_elephant, bedroom)"]
    assert [str(a) for a in gone] == ["open(living_room_cabinets)", "place(toy_elephant, living_room_cabinets)"]
    assert left_on_the_way(home_domain, program, ["toy_elephant", "bedroom", "living_room_cabinets"])[1] == []
    again = parse_sequence("grab(toy_elephant) place(toy_elephant, table) grab(toy_elephant) deliver(toy_elephant, bedroom)")
    assert left_on_the_way(home_domain, again, ["toy_elephant", "bedroom"])[1] == []


def test_the_embedded_default_carries_the_elephant_to_the_bedroom(home_domain):
    """Through the embedded model: the elephant was left in a cabinet on the way."""
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(home_domain, "default", use_cache=False)
             .translate("Carry the toy elephant upstairs to the bedroom.").actions]
    assert steps == ["grab(toy_elephant)", "deliver(toy_elephant, bedroom)"]


def test_a_thing_left_where_the_next_step_takes_it_again_is_not_left(home_domain):
    """"Go to the kitchen, open the fridge and take out the leftovers" as `open(refrigerator)
    place(leftovers, refrigerator) close(refrigerator) grab(leftovers)`: no part asks for the putting,
    and the next step on the leftovers takes them, so the putting goes. A putting the command asks for
    stays, and so does one whose thing is not taken again."""
    from cas.pipeline.fetching import left_and_taken
    from cas.pipeline.parts import asked_by_any, command_parts

    def kept(command, program):
        parts = command_parts(home_domain, command)
        actions, gone = left_and_taken(home_domain, asked_by_any(home_domain, parts), parse_sequence(program))
        return " ".join(map(str, actions)), [str(a) for a in gone]

    assert kept("Go to the kitchen, open the fridge and take out the leftovers.",
                "move_to(kitchen) open(refrigerator) place(leftovers, refrigerator) close(refrigerator) grab(leftovers)") == \
        ("move_to(kitchen) open(refrigerator) close(refrigerator) grab(leftovers)", ["place(leftovers, refrigerator)"])
    assert kept("Put the leftovers on the table and then take them again.",
                "place(leftovers, table) grab(leftovers)")[1] == []
    assert kept("Open the fridge and take out the leftovers.", "open(refrigerator) place(leftovers, refrigerator)")[1] == []
    llm = ScriptedLLM(["open(refrigerator)\nplace(leftovers, refrigerator)\nclose(refrigerator)\ngrab(leftovers)"] * 4)
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(
        "Open the fridge and take out the leftovers.")
    assert "place(leftovers, refrigerator)" not in [str(a) for a in result.actions]
    assert any("takes again" in r.reason for r in result.removed)


def test_a_thing_taken_is_not_left_where_it_was_unless_asked(home_domain):
    """"Open the cabinets in the living room and get the candy" as `... grab(candy)
    place(candy, living_room_cabinets)`: the candy starts there (the home's initial facts) and no part
    asks for putting it anywhere, so the putting goes; "put the candy back" asks for it."""
    from cas.pipeline.fetching import left_where_it_was, starting_places
    from cas.pipeline.parts import asked_by_any, command_parts

    assert starting_places(home_domain)["candy"] == "living_room_cabinets"

    def kept(command, program):
        asked = asked_by_any(home_domain, command_parts(home_domain, command))
        actions, gone = left_where_it_was(home_domain, asked, parse_sequence(program))
        return " ".join(map(str, actions)), [str(a) for a in gone]

    assert kept("Open the cabinets in the living room and get the candy.",
                "open(living_room_cabinets) grab(candy) place(candy, living_room_cabinets)") == \
        ("open(living_room_cabinets) grab(candy)", ["place(candy, living_room_cabinets)"])
    assert kept("Take the candy and put it back.", "grab(candy) place(candy, living_room_cabinets)")[1] == []
    assert kept("Get the candy.", "grab(candy) place(candy, table)")[1] == []  # somewhere else: not where it was
    llm = ScriptedLLM(["open(living_room_cabinets)\ngrab(candy)\nplace(candy, living_room_cabinets)"] * 4)
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(
        "Open the cabinets in the living room and get the candy.")
    assert [str(a) for a in result.actions] == ["open(living_room_cabinets)", "grab(candy)"]


def test_what_the_command_never_names_is_not_moved_where_it_asks_for_no_moving(home_domain):
    """"Close the fridge door" as `open(refrigerator) grab(groceries) place(groceries, refrigerator)
    close(refrigerator)`, a neighbour's groceries put away: the command asks for no moving, so the
    groceries' steps go, and the opening only they used is undone at once. A thing taken to be used
    ("clean the table" takes the rag), and a command that asks for moving, keep their steps."""
    from cas.pipeline.fetching import moved_unasked
    from cas.pipeline.parts import asked_by_any, command_parts

    def kept(command, program):
        asked = asked_by_any(home_domain, command_parts(home_domain, command))
        named = {m.entity for m in resolver_for(home_domain).mentions(command)}
        actions, gone, served = moved_unasked(home_domain, asked, named, parse_sequence(program))
        return " ".join(map(str, actions)), [str(a) for a in gone + served]

    assert kept("Close the fridge door.",
                "open(refrigerator) grab(groceries) place(groceries, refrigerator) close(refrigerator)") == \
        ("open(refrigerator) close(refrigerator)", ["place(groceries, refrigerator)", "grab(groceries)"])
    # where the command does not name the fridge, its opening served only the moving and goes too
    assert kept("Go to the kitchen and wait there.",
                "open(refrigerator) grab(groceries) open(refrigerator) place(groceries, refrigerator)") == \
        ("", ["place(groceries, refrigerator)", "grab(groceries)", "open(refrigerator)", "open(refrigerator)"])
    assert kept("Go to the kitchen.", "move_to(kitchen) grab(groceries) place(groceries, countertop) wipe(table)")[0] == \
        "move_to(kitchen) wipe(table)"
    assert kept("Clean the dining table.", "grab(rag) wipe(table)")[1] == []
    assert kept("Put the groceries away.", "grab(groceries) place(groceries, refrigerator)")[1] == []
    llm = ScriptedLLM(["open(refrigerator)\ngrab(groceries)\nplace(groceries, refrigerator)\nclose(refrigerator)"] * 4)
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on", "opposites": "on"})).translate(
        "Close the fridge door.")
    assert [str(a) for a in result.actions] == ["close(refrigerator)"]


@pytest.mark.model
def test_the_real_default_opens_no_fridge_for_a_neighbours_groceries(home_domain):
    """Through the real embedded model and the home's default: "go to the kitchen and wait there" moves
    none of the groceries its neighbours put away, and where the editor moved them through the fridge,
    no step on the fridge is left either (the command never names it). What the editor writes besides
    depends on what it computed before (llama.cpp's prompt cache), so only that is asserted."""
    from cas.datasets.pools import pipeline_from_spec

    result = pipeline_from_spec(home_domain, "default", use_cache=False).translate("Go to the kitchen and wait there.")
    assert not any(a.args[0] == "groceries" and len(a.args) > 1 for a in result.actions)  # not moved
    moved = [r for r in result.removed if r.reason.startswith("it moves what the command never names")]
    if any("refrigerator" in r.action.args for r in moved if r.action is not None):
        assert "refrigerator" not in {arg for a in result.actions for arg in a.args}


def test_a_program_does_not_end_by_taking_up_again_what_it_used(home_domain):
    """VirtualHome's editor often ends with `put_back(pen, desk) grab(pen)`: the last step takes up a
    thing the program took and then used or put down, which no person's program does, so it goes.
    VirtualHome's taking is read from its keywords (it shows no fetch step); a last taking of
    something new, or of a thing never used, stays."""
    from cas.pipeline.fetching import taken_up_at_the_end, taking_actions

    vh = load_domain("virtualhome")
    assert taking_actions(vh) == frozenset({"grab"})
    program = parse_sequence("grab(pen) write(paper) put_back(pen, desk) grab(pen)")
    assert taken_up_at_the_end(vh, program) == (program[:-1], [program[-1]])
    new = parse_sequence("grab(pen) write(paper) put_back(pen, desk) grab(paper)")
    assert taken_up_at_the_end(vh, new) == (new, [])
    twice = parse_sequence("walk(desk) grab(pen) grab(pen)")
    assert taken_up_at_the_end(vh, twice) == (twice, [])
    assert taken_up_at_the_end(home_domain, parse_sequence("grab(keys) place(keys, table) grab(keys)"))[1] == \
        parse_sequence("grab(keys)")
