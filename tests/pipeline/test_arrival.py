"""The way to each place, put in where a domain with no PDDL model leaves it out (cas.pipeline.arrival,
`+arrive=`), on the restaurant example domain (YAML only, `go_to(place)`) and domains written here."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.errors import BadInputError, DomainError
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.arrival import arrivals_of, arrived, command_locations, locations, navigation_action, object_locations, places
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.reported import reported_speech
from cas.pipeline.resolve import resolver_for

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


@pytest.fixture(scope="module")
def restaurant():
    return load_domain(DOMAINS / "restaurant" / "restaurant.yaml")


def arrive(domain, command: str, program: str, limit: int = 8) -> tuple[str, list[str]]:
    mentions = resolver_for(domain).mentions(command)
    actions, added, _ = arrived(domain, command, mentions, reported_speech(domain, command, mentions),
                             parse_sequence(program), limit)
    return " ".join(map(str, actions)), [str(a) for a in added]


def test_the_navigation_action_is_read_from_the_keywords_or_the_role(restaurant, home_domain, tmp_path):
    assert navigation_action(restaurant).name == "go_to"  # no role: what "go to" reads as
    assert places(restaurant) == {"kitchen", "bar", "entrance", "table_1", "table_2", "window_table"}
    assert navigation_action(home_domain) is None  # home's move_to takes `any`: every entity would be a place
    assert navigation_action(load_domain(DOMAINS / "tabletop" / "tabletop.yaml")) is None  # an arm does not drive
    path = tmp_path / "rover.yaml"
    path.write_text("""name: rover
types: {site: null, rock: null}
entities: {site: [crater, ridge], rock: [basalt]}
actions:
  go_to: {params: [{name: to, types: [rock]}], keywords: [go to]}
  drive: {params: [{name: site, types: [site]}], keywords: [travel], role: navigation}
  sample: {params: [{name: rock, types: [rock]}], keywords: [sample]}
""")
    assert navigation_action(load_domain(path)).name == "drive"  # the declared role wins over the keywords


def test_the_examples_say_which_steps_get_the_way(restaurant):
    # `go_to(table_1) serve(soup, table_1)` writes the way; `seat(guest, window_table)` right after the
    # greeting at the entrance does not
    assert arrivals_of(restaurant).before_steps is True
    assert arrivals_of(restaurant).without == {"seat"}


def test_a_place_the_program_leaves_out_is_gone_to_before_or_after_its_clause(restaurant):
    # "from": before the clause's step
    assert arrive(restaurant, "Get the pasta from the kitchen and serve it at the window table.",
                  "pick_up(pasta) serve(pasta, window_table)") == (
        "go_to(kitchen) pick_up(pasta) go_to(window_table) serve(pasta, window_table)",
        ["go_to(kitchen)", "go_to(window_table)"])
    # "for": after the clause's steps
    assert arrive(restaurant, "Go to the bar and fetch the wine for the window table.", "go_to(bar) pick_up(wine)")[0] == \
        "go_to(bar) pick_up(wine) go_to(window_table)"
    # a clause with no step of its own: at the end
    assert arrive(restaurant, "Clear the window table, then go back to the kitchen.", "go_to(window_table) clear(window_table)")[0] == \
        "go_to(window_table) clear(window_table) go_to(kitchen)"


def test_a_step_at_a_place_gets_the_way_unless_the_examples_show_it_without(restaurant):
    assert arrive(restaurant, "Take the order at table two.", "take_order(table_2)") == (
        "go_to(table_2) take_order(table_2)", ["go_to(table_2)"])
    assert arrive(restaurant, "Seat the customer at table two.", "seat(guest, table_2)") == ("seat(guest, table_2)", [])
    # already there: nothing added
    kept = "go_to(table_1) clear(table_1) take_order(table_1)"
    assert arrive(restaurant, "Clear table one and take the order.", kept) == (kept, [])


def test_nothing_is_added_for_what_is_to_be_said_or_beyond_the_limit(restaurant):
    # the chef is found in the kitchen (`location`); table two is only what is to be said
    assert arrive(restaurant, "Tell the chef that table two wants another salad.", 'say("table two wants another salad")') == (
        'go_to(kitchen) say("table two wants another salad")', ["go_to(kitchen)"])
    assert arrive(restaurant, "Bring the soup from the kitchen to table one.", "pick_up(soup) serve(soup, table_1)", limit=2) == (
        "pick_up(soup) serve(soup, table_1)", [])


def test_what_a_speech_verb_says_is_no_thing_to_fetch():
    hotel = load_domain(DOMAINS / "hotel" / "hotel.yaml")
    # "room service" is also the breakfast tray's name, found at the restaurant
    assert arrive(hotel, "Knock on the suite door and announce room service.", 'knock(room_205) announce("room service")') == (
        'navigate(room_205) knock(room_205) announce("room service")', ["navigate(room_205)"])
    # a place that is not what the verb says is gone to, though a step says its words
    ward = load_domain(DOMAINS / "ward" / "ward.yaml")
    assert arrive(ward, "Look for the nurse at the front desk.", 'find(nurse) speak("the nurse at the front desk")')[0] == \
        'navigate(nurses_station) find(nurse) speak("the nurse at the front desk")'


def test_out_of_says_where_a_thing_comes_from():
    from cas.pipeline.wording import only_after

    lab = load_domain(DOMAINS / "lab" / "lab.yaml")
    command = "Take the sample rack out of the freezer and put it in the centrifuge."
    assert only_after(command, resolver_for(lab).mentions(command), "from") == ["freezer"]
    inside = "Put the rack in the middle of the freezer."
    assert only_after(inside, resolver_for(lab).mentions(inside), "from") == []


def test_a_thing_is_fetched_from_where_the_file_says_it_is_found(restaurant, tmp_path):
    assert arrivals_of(restaurant).fetch == "pick_up"  # `go_to(kitchen) pick_up(soup)` in a worked example
    assert arrive(restaurant, "Serve the soup to table two.", "serve(soup, table_2)") == (
        "go_to(kitchen) pick_up(soup) go_to(table_2) serve(soup, table_2)",
        ["go_to(kitchen)", "pick_up(soup)", "go_to(table_2)"])
    # once taken, it is with the robot: the second step on it needs no fetching
    assert arrive(restaurant, "Take the wine to table one.", "pick_up(wine) go_to(table_1) serve(wine, table_1)")[0] == \
        "go_to(bar) pick_up(wine) go_to(table_1) serve(wine, table_1)"
    # a move after which nothing is done there is the program's own detour: taken out and reported
    mentions = resolver_for(restaurant).mentions("Bring coffee to table one.")
    actions, added, dropped = arrived(restaurant, "Bring coffee to table one.", mentions, [],
                                      parse_sequence("go_to(table_1) pick_up(coffee) go_to(table_1) serve(coffee, table_1)"), 8)
    assert " ".join(map(str, actions)) == "go_to(bar) pick_up(coffee) go_to(table_1) serve(coffee, table_1)"
    assert [str(a) for a in dropped] == ["go_to(table_1)"] and [str(a) for a in added] == ["go_to(bar)"]


def test_a_location_must_be_another_entity(tmp_path):
    path = tmp_path / "shop.yaml"
    path.write_text("""name: shop
types: {place: null, thing: null}
entities:
  place: [counter]
  thing: [{name: bread, location: bakery}, {name: milk, location: milk}]
actions:
  go_to: {params: [{name: place, types: [place]}], keywords: [go to]}
""")
    with pytest.raises(DomainError) as info:
        load_domain(path)
    assert "entities.thing[0].location: entity 'bread' has location 'bakery', which is not an entity" in str(info.value)
    assert "entities.thing[1].location: entity 'milk' has location itself" in str(info.value)


def test_auto_is_on_without_pddl_or_where_people_write_every_step_and_the_pipeline_reports_what_it_added(
        restaurant, home_domain):
    assert PipelineConfig().arrive == "auto"
    answer = ["pick_up(soup)\nserve(soup, table_1)"]
    command = "Bring the soup from the kitchen to table one."  # the soup is found in the kitchen too
    for switch, expected in (("auto", "go_to(kitchen) pick_up(soup) go_to(table_1) serve(soup, table_1)"),
                             ("off", "pick_up(soup) serve(soup, table_1)")):
        result = Pipeline(restaurant, ScriptedLLM(answer), config_from_options({"arrive": switch})).translate(command)
        assert " ".join(map(str, result.actions)) == expected
        assert [str(a) for a in result.arrived] == ([] if switch == "off" else ["go_to(kitchen)", "go_to(table_1)"])
        assert "arrived" in result.to_dict()
    # with a PDDL model: off where people write key steps (home, VirtualHome: the way is no key step) or
    # the robot does not move (the tabletop); on in the lab, whose people write every step
    for domain in (home_domain, load_domain(DOMAINS / "tabletop" / "tabletop.yaml"), load_domain("virtualhome")):
        assert domain.pddl and not Pipeline(domain, ScriptedLLM([""]), PipelineConfig()).arrives(), domain.name
    assert Pipeline(load_domain(DOMAINS / "lab" / "lab.yaml"), ScriptedLLM([""]), PipelineConfig()).arrives()
    with pytest.raises(BadInputError, match=r"\+arrive=maybe: use auto, on, off"):
        config_from_options({"arrive": "maybe"})


def test_cas_domain_says_what_the_way_to_places_reads(tmp_path):
    """`cas domain` shows the navigation action, what the examples say, the locations, and warns of a
    location that is no place; `--json` has the same under `arrival` (None where `auto` leaves it off)."""
    import json

    from typer.testing import CliRunner

    from cas.cli import app

    runner = CliRunner()
    text = runner.invoke(app, ["domain", str(DOMAINS / "restaurant" / "restaurant.yaml")]).stdout
    assert "the way to places (+arrive): go_to, before steps at a place (not seat); things fetched with pick_up " \
        "(also before serve where nothing took them)" in text
    assert "  found at bar: water, coffee, wine" in text
    data = json.loads(runner.invoke(app, ["domain", str(DOMAINS / "restaurant" / "restaurant.yaml"), "--json"]).stdout)
    assert data["arrival"]["navigation"] == "go_to" and data["entities"]["soup"]["location"] == "kitchen"
    assert data["arrival"]["carried"] == ["serve"] and data["arrival"]["search"] is None
    ward = runner.invoke(app, ["domain", str(DOMAINS / "ward" / "ward.yaml")]).stdout
    assert "things fetched with pick (also before drop_off where nothing took them); people looked for with find" in ward
    assert json.loads(runner.invoke(app, ["domain", "home", "--json"]).stdout)["arrival"] is None
    # a domain with PDDL whose people write every step: where things are comes from its initial state
    lab = runner.invoke(app, ["domain", str(DOMAINS / "lab" / "lab.yaml")]).stdout
    assert "the way to places (+arrive): go_to" in lab and "  found at office: notebook, professor" in lab
    path = tmp_path / "shop.yaml"
    path.write_text("""name: shop
types: {place: null, thing: null, person: null}
entities:
  place: [counter]
  person: [clerk]
  thing: [{name: bread, location: clerk}]
actions:
  go_to: {params: [{name: place, types: [place]}], keywords: [go to]}
""")
    shown = runner.invoke(app, ["domain", str(path)])
    assert shown.exit_code == 0
    assert "warning: the location of bread (clerk) is not a place go_to takes; it is not gone to" in shown.stdout


def test_a_file_whose_examples_never_move_the_robot_gets_no_way(tmp_path):
    """Its people write key actions only: no place is gone to, and `cas domain` says why."""
    from typer.testing import CliRunner

    from cas.cli import app

    path = tmp_path / "quiet.yaml"
    path.write_text("""name: quiet
types: {place: null, thing: null}
entities: {place: [kitchen, hall], thing: [{name: soup, location: kitchen}]}
actions:
  go_to: {params: [{name: place, types: [place]}], keywords: [go to]}
  pick_up: {params: [{name: thing, types: [thing]}], keywords: [get, pick up]}
  drop: {params: [{name: thing, types: [thing]}, {name: place, types: [place]}], keywords: [leave]}
examples:
  - {command: Leave the soup in the hall., actions: 'pick_up(soup) drop(soup, hall)'}
""")
    domain = load_domain(path)
    assert navigation_action(domain).name == "go_to" and arrivals_of(domain).writes_way is False
    assert arrive(domain, "Get the soup from the kitchen and leave it in the hall.", "pick_up(soup) drop(soup, hall)") == (
        "pick_up(soup) drop(soup, hall)", [])
    shown = CliRunner().invoke(app, ["domain", str(path)]).stdout
    assert "the way to places (+arrive): none (no worked example uses go_to)" in shown


def test_in_a_domain_with_pddl_the_initial_state_says_where_things_are():
    lab = load_domain(DOMAINS / "lab" / "lab.yaml")
    found = locations(lab)
    assert found["gloves"] == "storage_room" and found["professor"] == "office" and found["freezer"] == "cold_room"
    assert not set(found) & places(lab)  # a room is nowhere
    # the person the command addresses is gone to before what is said to them, in the report's clause
    assert arrive(lab, "Run the centrifuge, then let the professor know it has started.",
                  'go_to(bench_room) start(centrifuge) tell("it has started")')[0] == \
        'go_to(bench_room) start(centrifuge) go_to(office) tell("it has started")'


def test_an_entity_the_initial_state_puts_in_two_places_has_no_location(tmp_path):
    text = (DOMAINS / "lab" / "lab.yaml").read_text().replace("    - item_in buffer bench_room\n",
                                                                "    - item_in buffer bench_room\n    - item_in buffer cold_room\n")
    text = text.replace("domain: lab.pddl", f"domain: {DOMAINS / 'lab' / 'lab.pddl'}")
    path = tmp_path / "lab.yaml"
    path.write_text(text)
    found = locations(load_domain(path))
    assert "buffer" not in found and found["gloves"] == "storage_room"


INN = """name: inn
types: {place: null, room: place, item: null, person: null}
entities:
  place: [{name: front_desk, aliases: [front desk, lobby]}, laundry]
  room: [{name: room_1, aliases: [room one]}, {name: room_2, aliases: [room two]}]
  item: [{name: towels, location: laundry}, {name: key, location: front_desk}, {name: bags, aliases: [suitcases]}]
  person: [guest, {name: clerk, location: front_desk}]
actions:
  navigate: {params: [{name: place, types: [place]}], keywords: [go, drive], role: navigation}
  load: {params: [{name: item, types: [item]}], keywords: [take, get, pick up]}
  unload: {params: [{name: item, types: [item]}, {name: recipient, types: [person]}], keywords: [give, hand]}
  knock: {params: [{name: room, types: [room]}], keywords: [knock]}
examples:
  - {command: Bring towels to room two., actions: 'navigate(laundry) load(towels) navigate(room_2) knock(room_2) unload(towels, guest)'}
"""


@pytest.fixture
def inn(tmp_path):
    path = tmp_path / "inn.yaml"
    path.write_text(INN)
    return load_domain(path)


def test_where_the_command_says_a_thing_or_person_is_wins_for_that_command(inn):
    """"to the guest in room one", "the suitcases from the lobby": the place right after the entity says
    where it is; a direct object's "in"/"at" says where it goes, and is left to the first reading."""
    told = lambda command: command_locations(inn, command, resolver_for(inn).mentions(command), places(inn))  # noqa: E731
    assert told("Give the key to the guest in room one.") == {"guest": "room_1"}
    assert told("Take the suitcases from the lobby to room two.") == {"bags": "front_desk"}
    assert told("Leave the towels in room two.") == {}  # where they go
    assert told("Give the key to the guest.") == {}
    # out of, and a source that is no place: where that machine or person is
    assert told("Take the suitcases out of the lobby.") == {"bags": "front_desk"}
    assert told("Get the suitcases from the clerk.") == {"bags": "front_desk"}
    assert told("Get the suitcases from the guest.") == {}  # nobody knows where the guest is
    # the key is fetched where it is, then the robot goes where the guest is
    assert arrive(inn, "Give the key to the guest in room one.", "unload(key, guest)")[0] == \
        "navigate(front_desk) load(key) navigate(room_1) unload(key, guest)"
    # without the reading the room before the step would be a detour, taken out
    assert arrive(inn, "Give the key to the guest in room one.", "navigate(room_1) unload(key, guest)")[0] == \
        "navigate(front_desk) load(key) navigate(room_1) unload(key, guest)"
    # the program's move to the far place before the pick-up is no way to it: the robot fetches the bags first
    assert arrive(inn, "Take the suitcases from the lobby to room two.", "navigate(room_2) load(bags) knock(room_2)")[0] == \
        "navigate(front_desk) load(bags) navigate(room_2) knock(room_2)"


def test_each_entity_of_a_step_is_gone_to_where_it_is(inn):
    """A step on a thing and a person, each found somewhere: the thing is fetched, then the robot goes to
    the person; a thing already taken is not fetched again."""
    assert arrive(inn, "Give the towels to the clerk.", "unload(towels, clerk)")[0] == \
        "navigate(laundry) load(towels) navigate(front_desk) unload(towels, clerk)"
    assert arrive(inn, "Give the towels to the clerk.", "load(towels) unload(towels, clerk)")[0] == \
        "navigate(laundry) load(towels) navigate(front_desk) unload(towels, clerk)"


def test_a_move_to_where_the_robot_already_is_is_taken_out():
    """"Collect the breakfast tray from room 101 and take it back to the restaurant": the way to room 101
    goes in before the pick-up, so the model's own move there after it is none."""
    hotel = load_domain(DOMAINS / "hotel" / "hotel.yaml")
    command = "Collect the breakfast tray from room 101 and take it back to the restaurant."
    mentions = resolver_for(hotel).mentions(command)
    actions, _, dropped = arrived(hotel, command, mentions, [], parse_sequence("load(breakfast_tray) navigate(room_101)"), 8)
    assert " ".join(map(str, actions)) == "navigate(room_101) load(breakfast_tray) navigate(restaurant)"
    assert [str(a) for a in dropped] == ["navigate(room_101)"]


def test_a_verb_s_object_is_where_the_command_says_where_no_step_on_it_takes_a_place(restaurant):
    """"Welcome the guests at table two": the guests are at table two, so the robot goes there to greet
    them; "serve the soup at table two" says where the soup goes (the step takes the table)."""
    command = "Welcome the guests at table two, then take their order."
    mentions = resolver_for(restaurant).mentions(command)
    where = places(restaurant)
    assert object_locations(restaurant, command, mentions, where, parse_sequence("greet(guest) take_order(table_2)")) == {"guest": "table_2"}
    served = "Serve the soup at table two."
    assert object_locations(restaurant, served, resolver_for(restaurant).mentions(served), where,
                            parse_sequence("serve(soup, table_2)")) == {}
    assert arrive(restaurant, command, "greet(guest) take_order(table_2)")[0] == \
        "go_to(table_2) greet(guest) take_order(table_2)"
    # after a verb whose actions take the thing and something more, the place is where it goes
    hotel = load_domain(DOMAINS / "hotel" / "hotel.yaml")
    dropped = "Drop off the towels in room 101."
    assert object_locations(hotel, dropped, resolver_for(hotel).mentions(dropped), places(hotel),
                            parse_sequence("load(towels) unload(towels, guest)")) == {}
    picked = "Pick up the towels in room 101."
    assert object_locations(hotel, picked, resolver_for(hotel).mentions(picked), places(hotel),
                            parse_sequence("load(towels)")) == {"towels": "room_101"}


def test_where_the_examples_write_no_way_before_steps_the_place_said_of_an_object_is_gone_to_for_its_own_sake(tmp_path):
    """With no example going to a place right before a step there, the second reading never runs, so
    "the lights in the meeting room" must not hold the meeting room back from the first."""
    path = tmp_path / "office.yaml"
    path.write_text("""name: office
types: {room: null, device: null}
entities: {room: [meeting_room, lobby], device: [lights]}
actions:
  goto: {params: [{name: room, types: [room]}], keywords: [go to]}
  switch_off: {params: [{name: device, types: [device]}], keywords: [turn off, switch off]}
examples:
  - command: Turn off the lights in the lobby.
    actions: 'goto(lobby) switch_off(lights)'
""")
    office = load_domain(path)
    assert arrivals_of(office).before_steps is False
    assert arrive(office, "Turn off the lights in the meeting room.", "switch_off(lights)")[0] == \
        "goto(meeting_room) switch_off(lights)"


def test_a_thing_the_examples_only_leave_after_fetching_is_fetched_first():
    """The ward's example takes the medicine before it drops it off ("from the pharmacy" says where it
    was), so `pick` is its fetch and `drop_off` is carried: "deliver the medication to room 101" picks
    it up before the way to the room, where nothing says where it is."""
    ward = load_domain(DOMAINS / "ward" / "ward.yaml")
    assert arrivals_of(ward).fetch == "pick" and arrivals_of(ward).carried == {"drop_off"}
    assert arrive(ward, "Deliver the medication to room 101.", "navigate(room_101) drop_off(medicine, room_101)")[0] == \
        "pick(medicine) navigate(room_101) drop_off(medicine, room_101)"
    # fetched already: nothing added
    assert arrive(ward, "Take the sample to the lab.", "pick(sample) navigate(lab) drop_off(sample, lab)")[0] == \
        "pick(sample) navigate(lab) drop_off(sample, lab)"
    # an action the examples never show after a fetch is not carried: the chart may be in hand already
    assert arrive(ward, "Give the chart to the doctor.", "hand_over(chart, doctor)")[0] == "hand_over(chart, doctor)"


def test_a_step_at_a_place_written_without_the_way_leaves_the_robot_there(restaurant):
    """`seat` is shown without the way (the robot leads the guests there): after seating them at table
    one the robot is at table one, so taking their order needs no way there."""
    assert arrive(restaurant, "Seat the guests at table one and take their order.",
                  "seat(guest, table_1) take_order(table_1)")[0] == "seat(guest, table_1) take_order(table_1)"


def test_a_thing_found_elsewhere_for_the_step_just_done_is_fetched_before_the_way_there(restaurant):
    """"Bring the pasta and a glass of wine to the window table": the pasta is in the kitchen and the wine
    at the bar; both are fetched, then both served, as the people of the dev set write "coffee and wine"."""
    assert arrive(restaurant, "Bring the pasta and a glass of wine to the window table.",
                  "serve(pasta, window_table) serve(wine, window_table)")[0] == (
        "go_to(kitchen) pick_up(pasta) go_to(bar) pick_up(wine) go_to(window_table) serve(pasta, window_table) "
        "serve(wine, window_table)")
    # another step between: the robot has done more there, and goes for the wine after
    assert arrive(restaurant, "Serve the pasta at the window table, clear it, then serve the wine there.",
                  "serve(pasta, window_table) clear(window_table) serve(wine, window_table)", limit=10)[0] == (
        "go_to(kitchen) pick_up(pasta) go_to(window_table) serve(pasta, window_table) clear(window_table) "
        "go_to(bar) pick_up(wine) go_to(window_table) serve(wine, window_table)")


def test_a_move_before_the_steps_of_an_earlier_clause_goes_where_its_clause_is(inn):
    """The model's way to the laundry first, for "... to room one and then go to the laundry": it is read
    as a place the program leaves out, and goes after the steps of the clause before."""
    program, added = arrive(inn, "Bring the key to room one and then go to the laundry.",
                            "navigate(laundry) load(key) knock(room_1) unload(key, guest)")
    assert program == "navigate(front_desk) load(key) navigate(room_1) knock(room_1) unload(key, guest) navigate(laundry)"
    # in its place, it stays; after a clause's first step, it may be on the way of that clause's later steps
    assert arrive(inn, "Go to the laundry and take the towels.", "navigate(laundry) load(towels)")[0] == \
        "navigate(laundry) load(towels)"
    assert arrive(inn, "Pick up the key and take it to room one.", "load(key) navigate(room_1) unload(key, guest)")[0] == \
        "navigate(front_desk) load(key) navigate(room_1) unload(key, guest)"


def test_things_coordinated_before_from_are_all_there_and_the_way_goes_before_the_first(inn, tmp_path):
    """"Pick up the keys and the documents from reception": both are at reception, so the robot goes
    there before taking the first, though the keys are in a clause before the one that names reception."""
    told = lambda command: command_locations(inn, command, resolver_for(inn).mentions(command), places(inn))  # noqa: E731
    assert told("Take the towels and the bags from the lobby to room two.") == {"towels": "front_desk", "bags": "front_desk"}
    assert told("Take the towels, the key and the bags from the lobby.") == \
        {"towels": "front_desk", "key": "front_desk", "bags": "front_desk"}
    assert told("Take the towels to room one and the bags from the lobby.") == {"bags": "front_desk"}  # not joined
    path = tmp_path / "office.yaml"
    path.write_text("""name: office
types: {location: null, object: null}
entities: {location: [reception, meeting_room], object: [keys, documents]}
actions:
  goto: {params: [{name: where, types: [location]}], keywords: [go to]}
  grasp: {params: [{name: what, types: [object]}], keywords: [pick up, grab]}
examples:
  - command: Grab the keys from the meeting room.
    actions: 'goto(meeting_room) grasp(keys)'
""")
    office = load_domain(path)
    command = "Pick up the keys and the documents from reception."
    assert arrive(office, command, "grasp(keys) grasp(documents)") == \
        ("goto(reception) grasp(keys) grasp(documents)", ["goto(reception)"])


def test_a_thing_for_someone_nobody_places_is_fetched_before_the_way_to_where_the_robot_meets_them(inn):
    """"Knock on room one and give the guest the key": the guest is where the robot went, so the key is
    fetched first, not handed over at the front desk where it was found. Someone the file places (the
    clerk at the front desk) is gone to where they are."""
    assert arrive(inn, "Knock on room one and give the guest the key.", "navigate(room_1) knock(room_1) unload(key, guest)")[0] == \
        "navigate(front_desk) load(key) navigate(room_1) knock(room_1) unload(key, guest)"
    assert arrive(inn, "Go to room two and give the guest the key.", "navigate(room_2) unload(key, guest)")[0] == \
        "navigate(front_desk) load(key) navigate(room_2) unload(key, guest)"
    assert arrive(inn, "Knock on room one and give the clerk the towels.", "knock(room_1) unload(towels, clerk)")[0] == \
        "navigate(room_1) knock(room_1) navigate(laundry) load(towels) navigate(front_desk) unload(towels, clerk)"


def test_an_action_of_no_parameters_every_example_does_at_one_place_gets_the_way_there(tmp_path):
    """`charge()`, which every example does right after going to the dock, is done there; `cas domain`
    says so. An action an example also does elsewhere, or with no way before it, has no place."""
    from typer.testing import CliRunner

    from cas.cli import app

    path = tmp_path / "inn.yaml"
    path.write_text(INN.replace("  knock:", "  charge: {params: [], keywords: [charge]}\n  beep: {params: [], keywords: [beep]}\n  knock:")
                    .replace("laundry]\n", "laundry, charging_dock]\n")
                    + "  - {command: Go charge., actions: 'navigate(charging_dock) charge()'}\n"
                    + "  - {command: Knock on room one and beep., actions: 'navigate(room_1) knock(room_1) beep()'}\n")
    inn = load_domain(path)
    assert dict(arrivals_of(inn).sited) == {"charge": "charging_dock"}
    assert arrive(inn, "Give the key to the clerk and then charge.", "unload(key, clerk) charge()")[0] == \
        "navigate(front_desk) load(key) unload(key, clerk) navigate(charging_dock) charge()"
    assert arrive(inn, "Give the key to the clerk and beep.", "unload(key, clerk) beep()")[0] == \
        "navigate(front_desk) load(key) unload(key, clerk) beep()"
    assert "  charge() is done at charging_dock" in CliRunner().invoke(app, ["domain", str(path)]).stdout


def test_things_coordinated_before_a_verb_s_object_in_a_place_are_there_too():
    """"Turn on the lights and the projector in the boardroom": both are in the boardroom, so the robot
    goes there before the first of them."""
    office = load_domain(DOMAINS / "office" / "office.yaml")
    command = "Turn on the lights and the projector in the boardroom."
    mentions = resolver_for(office).mentions(command)
    steps = parse_sequence("switch_on(lights) switch_on(projector)")
    assert object_locations(office, command, mentions, places(office), steps) == \
        {"projector": "meeting_room", "lights": "meeting_room"}
    assert arrive(office, command, "switch_on(lights) switch_on(projector)")[0] == \
        "go_to(meeting_room) switch_on(lights) switch_on(projector)"


def test_the_thing_for_someone_looked_for_is_fetched_before_the_search():
    """"Find the intern and give her the visitor badge": the robot takes the badge at reception first,
    then looks for her, then gives it; a person the file places is gone to as before ("find Ben",
    in his office, then the laptop, which is found nowhere, is picked up there)."""
    office = load_domain(DOMAINS / "office" / "office.yaml")
    assert arrive(office, "Find the intern and give her the visitor badge.", "find(intern) give(badge, intern)")[0] == \
        "go_to(reception) pick_up(badge) find(intern) give(badge, intern)"
    assert arrive(office, "Look for the intern and bring her a coffee.", "find(intern) give(coffee, intern)")[0] == \
        "go_to(kitchen) pick_up(coffee) find(intern) give(coffee, intern)"
    assert arrive(office, "Find Ben and give him the laptop.", "find(ben) give(laptop, ben)")[0] == \
        "go_to(office_b) find(ben) pick_up(laptop) give(laptop, ben)"


def test_a_place_named_after_a_negation_is_not_gone_to(inn):
    """"Don't go to the laundry, go to the front desk": the laundry is where the robot is not to go."""
    assert arrive(inn, "Don't go to the laundry, go to the front desk.", "navigate(front_desk)")[0] == "navigate(front_desk)"
    assert arrive(inn, "Don't go to the laundry; take the key to room one.", "load(key)")[0] == \
        "navigate(front_desk) load(key) navigate(room_1)"


def test_a_person_stays_where_they_are_found_or_where_a_step_took_them():
    """"Bring Anna her laptop and a coffee": after the kitchen the robot goes back to Anna's office
    with the coffee (a person is not carried along as a thing is); "escort the visitor to the meeting
    room and then get her some coffee": the coffee goes to the meeting room, where she is now."""
    office = load_domain(DOMAINS / "office" / "office.yaml")
    assert arrive(office, "Bring Anna her laptop and a coffee.", "pick_up(laptop) give(laptop, anna) give(coffee, anna)")[0] == \
        "pick_up(laptop) go_to(office_a) give(laptop, anna) go_to(kitchen) pick_up(coffee) go_to(office_a) give(coffee, anna)"
    assert arrive(office, "Escort the visitor to the meeting room and then get her some coffee.",
                  "escort(visitor, meeting_room) pick_up(coffee) give(coffee, visitor)")[0] == \
        "go_to(reception) escort(visitor, meeting_room) go_to(kitchen) pick_up(coffee) go_to(meeting_room) give(coffee, visitor)"


def test_on_a_place_says_where_the_things_before_it_are(tmp_path):
    """"Chop the onions and the carrots on the counter": both are chopped at the counter, so the way
    there comes before the first chop, not between; "put the pot on the stove" says where it goes, and
    no way is put in for it."""
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    assert arrive(chef, "Chop the onions and the carrots on the counter.", "chop(onions) chop(carrots)")[0] == \
        "go_to(counter) chop(onions) chop(carrots)"
    assert arrive(chef, "Put the pot on the stove.", "put(pot, stove)") == ("put(pot, stove)", [])


def test_the_way_to_where_a_thing_is_brought_comes_before_giving_it_to_someone_there(tmp_path):
    """"Bring the salad to the table for the diner": the robot goes to the table, then serves the diner
    there; "take the pot to the sink" still goes after taking it."""
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    assert arrive(chef, "Bring the salad to the table for the diner.", "serve(salad, guest)")[0] == \
        "go_to(table) serve(salad, guest)"
    assert arrive(chef, "Take the pot to the sink.", "take(pot)")[0] == "take(pot) go_to(sink)"


def test_speech_that_names_no_one_belongs_to_the_clause_that_speaks(restaurant):
    """"Clear table 2, then tell the chef" said as "I have cleared table 2" (cas.pipeline.done) names no
    entity and says no report: it is the second clause's step, so the way to the chef comes before it."""
    program, _ = arrive(restaurant, "Clear table 2, then tell the chef.", 'clear(table_2) say("I have cleared table 2")')
    assert program == 'go_to(table_2) clear(table_2) go_to(kitchen) say("I have cleared table 2")'


def test_a_step_on_a_thing_alone_is_done_where_it_is_without_taking_it(tmp_path):
    """"Turn on the projector in the classroom": the projector is a thing the fetch step could take,
    but switching it on takes it nowhere, so the robot goes there and switches it on; a step that
    takes a thing somewhere (to a person, to a place) still fetches it first."""
    from tests.user_domains import SCHOOL, write_domain

    school = load_domain(write_domain(tmp_path, SCHOOL))
    assert arrive(school, "Turn on the projector in the classroom.", "switch_on(projector)")[0] == \
        "go_to(classroom) switch_on(projector)"
    assert arrive(school, "Give the markers to the teacher.", "hand_over(markers, teacher)")[0] == \
        "go_to(storage_closet) pick_up(markers) hand_over(markers, teacher)"


def test_a_thing_put_back_where_it_is_found_is_taken_where_the_robot_is(tmp_path):
    """"Take the books back to the library": the books belong in the library, so they are not there now;
    the model's way to the library before taking them goes, and the robot takes them, then goes. A thing
    put somewhere else is still fetched from where it is found."""
    from tests.user_domains import SCHOOL, write_domain

    school = load_domain(write_domain(tmp_path, SCHOOL))
    program, _ = arrive(school, "Take the books back to the library.",
                        "go_to(library) pick_up(books) go_to(library) put_down(books, library)")
    assert program == "pick_up(books) go_to(library) put_down(books, library)"
    assert arrive(school, "Take the books to the office.", "pick_up(books) put_down(books, office)")[0] == \
        "go_to(library) pick_up(books) go_to(office) put_down(books, office)"


def test_a_move_of_a_later_clause_before_a_step_of_an_earlier_one_elsewhere_goes_after_it(tmp_path):
    """"Take the footballs to the gym and then go back to the classroom" written with the way back
    before the footballs are put down in the gym: the move is the second clause's, and it goes last."""
    from tests.user_domains import SCHOOL, write_domain

    school = load_domain(write_domain(tmp_path, SCHOOL))
    program, _ = arrive(school, "Take the footballs to the gym and then go back to the classroom.",
                        "pick_up(balls) go_to(gym) go_to(classroom) put_down(balls, gym)")
    assert program == "pick_up(balls) go_to(gym) put_down(balls, gym) go_to(classroom)"
    # a move on the way of a later step of the earlier clause, at no other place, stays
    hotel = load_domain(DOMAINS / "hotel" / "hotel.yaml")
    assert arrive(hotel, "Pick up the newspaper and take it to room 102.",
                  "load(newspaper) navigate(room_102) unload(newspaper, guest)")[0] == \
        "navigate(front_desk) load(newspaper) navigate(room_102) unload(newspaper, guest)"



SHOP = """\
name: shop
types: {place: null, person: null, thing: null}
entities:
  place: [workshop, storage_room, front_counter]
  person: [mechanic, customer]
  thing:
    - {name: spare_tube, aliases: [tube], location: storage_room}
    - {name: wrench, location: workshop}
    - {name: helmet, location: front_counter}
actions:
  walk_to: {description: walk to a place, params: [{name: place, types: [place]}], keywords: [walk to, go to], role: navigation}
  take: {description: take a thing, params: [{name: thing, types: [thing]}], keywords: [take, grab, get, fetch]}
  give:
    description: give the thing to a person
    params: [{name: thing, types: [thing]}, {name: person, types: [person]}]
    keywords: [give, hand, bring]
  drop_off:
    description: leave the thing at a place
    params: [{name: thing, types: [thing]}, {name: place, types: [place]}]
    keywords: [drop off, leave, put]
  put_away: {description: put a thing back where it is kept, params: [{name: thing, types: [thing]}], keywords: [put away]}
examples:
  - {command: Give the mechanic a wrench., actions: 'walk_to(workshop) take(wrench) give(wrench, mechanic)'}
  - {command: Leave a tube at the front counter., actions: 'walk_to(storage_room) take(spare_tube) drop_off(spare_tube, front_counter)'}
  - {command: Put the helmet away., actions: 'put_away(helmet)'}
"""


def test_where_people_go_only_to_fetch_the_way_is_written_before_the_fetch_alone(tmp_path):
    """A shop whose people write `walk_to` only to fetch a thing where it is kept (round 24's bike
    shop): no example goes to a place right before a step there (`drop_off(spare_tube, front_counter)`
    has no way before it), so before, nothing was fetched where it is found. Now the thing is fetched
    there, a step at a place still gets no way, and a step done where the thing is gets none either."""
    path = tmp_path / "shop.yaml"
    path.write_text(SHOP, encoding="utf-8")
    shop = load_domain(path)
    arrivals = arrivals_of(shop)
    assert (arrivals.before_steps, arrivals.fetch, arrivals.fetches_only) == (False, "take", True)
    # with PDDL the runnable repair writes what it needs, one thing at a time where the hand holds one:
    # the lab's examples go somewhere only before their fetch step too, and it does not read so
    lab = arrivals_of(load_domain(DOMAINS / "lab" / "lab.yaml"))
    assert (lab.before_steps, lab.fetch, lab.fetches_only) == (False, "pick", False)
    assert arrive(shop, "Give the customer a helmet.", "give(helmet, customer)")[0] == \
        "walk_to(front_counter) take(helmet) give(helmet, customer)"
    assert arrive(shop, "Bring a tube to the workshop.", "drop_off(spare_tube, workshop)")[0] == \
        "walk_to(storage_room) take(spare_tube) drop_off(spare_tube, workshop)"  # no walk_to(workshop) after
    assert arrive(shop, "Put the wrench away.", "put_away(wrench)") == ("put_away(wrench)", [])
    # through the pipeline, with the scripted model's answer
    result = Pipeline(shop, ScriptedLLM(["give(helmet, customer)"]), config_from_options({"arrive": "on"})) \
        .translate("Give the customer a helmet.")
    assert [str(a) for a in result.actions] == ["walk_to(front_counter)", "take(helmet)", "give(helmet, customer)"]


@pytest.mark.model
def test_the_real_default_fetches_where_people_go_only_to_fetch(tmp_path):
    """Through the real embedded model, the shop's default (no `default_model`) fetches the tube where it
    is kept before giving it."""
    from cas.datasets.pools import pipeline_from_spec

    path = tmp_path / "shop.yaml"
    path.write_text(SHOP, encoding="utf-8")
    shop = load_domain(path)
    steps = [str(a) for a in pipeline_from_spec(shop, "default", use_cache=False)
             .translate("Give the mechanic a spare tube.").actions]
    assert steps[:2] == ["walk_to(storage_room)", "take(spare_tube)"] and "give(spare_tube, mechanic)" in steps, steps
