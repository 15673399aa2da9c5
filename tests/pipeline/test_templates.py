"""A worked example said the same way with other entities, its program adapted (cas.pipeline.templates,
the `template` generator of the generic default), on the hotel example domain and domains written here."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.domain.model import Example
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, config_from_options
from cas.pipeline.resolve import resolver_for
from cas.pipeline.templates import shape, template_program

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


@pytest.fixture(scope="module")
def hotel():
    return load_domain(DOMAINS / "hotel" / "hotel.yaml")


def adapted(domain, command: str, examples=None) -> str | None:
    found = template_program(domain, command, examples)
    return " ".join(map(str, found[0])) if found else None


def test_a_shape_is_the_words_without_determiners_and_each_mention_as_its_type(hotel):
    command = "Bring an extra pillow to room 101."
    assert shape(hotel, command, resolver_for(hotel).mentions(command)) == ("bring", "<item>", "to", "<room>")
    assert shape(hotel, "Bring fresh towels to room 102.", resolver_for(hotel).mentions("Bring fresh towels to room 102.")) \
        == ("bring", "<item>", "to", "<room>")


def test_the_example_said_the_same_way_is_adapted_with_the_way_to_where_the_thing_is(hotel):
    # the worked example "Bring fresh towels to room 102." with the pillow (found in the laundry too) and room 101
    assert adapted(hotel, "Bring an extra pillow to room 101.") == \
        "navigate(laundry) load(pillow) navigate(room_101) knock(room_101) unload(pillow, guest)"
    # the key is found at the front desk: the way to the laundry becomes the way there
    assert adapted(hotel, "Bring a key card to the suite.") == \
        "navigate(front_desk) load(room_key) navigate(room_205) knock(room_205) unload(room_key, guest)"
    # the luggage is found nowhere: the example's way to where its thing was does not fit
    assert adapted(hotel, "Bring the suitcases to room 101.") is None
    # free text says the command's words
    assert adapted(hotel, "Tell the receptionist that room 205 is ready.") == 'navigate(front_desk) announce("room 205 is ready")'


def test_a_command_is_read_again_without_where_its_thing_comes_from(hotel):
    """"Bring the newspaper from the front desk to room 101" is the example "Bring fresh towels to room
    102" said with a source: read without it, the way goes where the command says the thing is."""
    assert adapted(hotel, "Bring the newspaper from the front desk to room 101") == \
        "navigate(front_desk) load(newspaper) navigate(room_101) knock(room_101) unload(newspaper, guest)"
    # towels are found in the laundry, but the command says the front desk
    assert adapted(hotel, "Bring the towels from the front desk to room 101").startswith("navigate(front_desk) load(towels)")
    # the luggage is found nowhere the file says; where the command says, it is
    assert adapted(hotel, "Bring the luggage from the front desk to room 205") == \
        "navigate(front_desk) load(luggage) navigate(room_205) knock(room_205) unload(luggage, guest)"
    assert adapted(hotel, "Bring the luggage from the front desk to room 205 now") is None  # said otherwise still


def test_no_template_where_the_command_is_said_otherwise_or_names_nothing(hotel):
    for command in ("Take fresh towels to room 102.",      # another verb
                    "Bring fresh towels to room 102 now.",  # another word
                    "Bring towels and a pillow to room 102.",  # another number of mentions
                    "Go charge your battery."):            # no mention: that is retrieval, not a template
        assert adapted(hotel, command) is None, command


def test_entities_must_map_one_to_one_and_steps_stay_admissible(tmp_path):
    path = tmp_path / "desk.yaml"
    path.write_text("""name: desk
types: {person: null, thing: null}
entities: {person: [ann, bob], thing: [pen, cup]}
actions:
  give: {params: [{name: what, types: [thing]}, {name: to, types: [person]}], keywords: [give]}
  thank: {params: [{name: who, types: [person]}], keywords: [thank]}
examples:
  - {command: Give the pen to ann and thank ann., actions: 'give(pen, ann) thank(ann)'}
  - {command: Give the pen to ann and thank bob., actions: 'give(pen, ann) thank(bob)'}
""")
    desk = load_domain(path)
    assert adapted(desk, "Give the cup to bob and thank bob.") == "give(cup, bob) thank(bob)"  # the first example
    assert adapted(desk, "Give the cup to bob and thank ann.") == "give(cup, bob) thank(ann)"  # the second
    # a pool of the caller's own, in its order
    pool = [Example("Thank ann.", tuple(parse_sequence("thank(ann)")))]
    assert adapted(desk, "Thank bob.", pool) == "thank(bob)" and adapted(desk, "Thank bob.") is None


def test_the_generic_default_takes_the_template_with_no_model_call(hotel):
    from cas.pipeline.pipeline import resolve_default

    assert "template" in resolve_default("default", hotel)
    llm = ScriptedLLM(["charge()"])
    options = dict(o.split("=", 1) for o in resolve_default("default", hotel).split("+")[1:])
    result = Pipeline(hotel, llm, config_from_options(options)).translate("Bring an extra pillow to room 101.")
    assert result.chosen == "template" and result.raw["translation"] == ""
    assert " ".join(map(str, result.actions)) == \
        "navigate(laundry) load(pillow) navigate(room_101) knock(room_101) unload(pillow, guest)"
    # said otherwise: the model is asked, as before
    other = Pipeline(hotel, ScriptedLLM(["navigate(room_101)"]), config_from_options(options)).translate("Go to room 101.")
    assert other.chosen != "template" and other.raw["translation"] == "navigate(room_101)"


def test_a_command_of_an_example_s_shape_with_a_subtype_is_adapted_where_no_example_has_its_very_types(tmp_path):
    """"Take the markers to the meeting room" (a `room`, which is a `place`) beside the example "Take
    the package to the reception" (a `place`): the example's program, adapted; an example of the very
    types still comes first, and a step the subtype cannot take still rules the example out."""
    path = tmp_path / "floor.yaml"
    path.write_text("""name: floor
types: {place: null, room: place, item: null}
entities:
  place: [reception, mail_room, supply_closet]
  room: [meeting_room]
  item: [{name: package, location: mail_room}, {name: markers, location: supply_closet}]
actions:
  go_to: {params: [{name: where, types: [place]}], keywords: [go], role: navigation}
  pick_up: {params: [{name: what, types: [item]}], keywords: [pick up]}
  drop_off: {params: [{name: what, types: [item]}, {name: at, types: [place]}], keywords: [leave]}
  ring: {params: [{name: at, types: [room]}], keywords: [ring]}
examples:
  - command: Take the package to the reception.
    actions: go_to(mail_room) pick_up(package) go_to(reception) drop_off(package, reception)
""")
    floor = load_domain(path)
    assert shape(floor, "Take the markers to the meeting room.", resolver_for(floor).mentions("Take the markers to the meeting room.")) \
        == ("take", "<item>", "to", "<room>")
    assert adapted(floor, "Take the markers to the meeting room.") == \
        "go_to(supply_closet) pick_up(markers) go_to(meeting_room) drop_off(markers, meeting_room)"
    rooms = [Example("Take the package to the meeting room.", tuple(parse_sequence("go_to(mail_room) pick_up(package) ring(meeting_room)"))),
             *floor.examples]
    assert adapted(floor, "Take the markers to the meeting room.", rooms) == \
        "go_to(supply_closet) pick_up(markers) ring(meeting_room)"  # the very types first
    places = [Example("Ring at the meeting room.", tuple(parse_sequence("ring(meeting_room)")))]
    assert adapted(floor, "Ring at the reception.", places) is None  # a place is no room: ring cannot take it
