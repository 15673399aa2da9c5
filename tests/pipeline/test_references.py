"""Counted, ordinal and generic mentions read as the entities they mean (cas.pipeline.references), on a
domain written here (an office, not the shipped home), so the readings are shown to come from names
and facts, not from words about a particular house."""

import pytest

from cas.domain.load import load_domain
from cas.errors import BadInputError
from cas.llm.registry import spec_options
from cas.pipeline.entities import infer_entities
from cas.pipeline.pipeline import PipelineConfig, config_from_options
from tests.office_domain import write_office


@pytest.fixture(scope="module")
def office(tmp_path_factory):
    return write_office(tmp_path_factory.mktemp("office"))


def named(domain, command, references=True):
    return infer_entities(domain, command, None, source="command", references=references).entities


@pytest.mark.parametrize("command, expected", [
    ("Greet the second visitor.", ["visitor_2"]),
    ("Greet the third guest.", ["visitor_3"]),
    ("Welcome both visitors.", ["visitor_1", "visitor_2"]),
    ("Welcome each of the two guests.", ["visitor_1", "visitor_2"]),
    ("Greet every visitor.", ["visitor_1", "visitor_2", "visitor_3"]),
    ("Greet the visitor, then the other visitor.", ["visitor_1", "visitor_2"]),
    ("Greet the visitor.", ["visitor_1"]),  # nothing counted: the resolver's reading stands
    # a count counts the mention right after it, not one past a preposition or another mention
    ("Take two staplers to visitor.", ["stapler", "visitor_1"]),
    ("Give both staplers the visitor.", ["stapler", "visitor_1"]),
    ("Bring the stapler to both visitors.", ["stapler", "visitor_1", "visitor_2"]),
    # an ordinal whose noun is left out: of what the nearest numbered mention before it names
    ("Give the stapler to the first visitor and the blue folder to the second.", ["stapler", "visitor_1", "blue_folder", "visitor_2"]),
    ("Greet the first visitor, then the third one.", ["visitor_1", "visitor_3"]),
    ("The second time, greet the visitor.", ["visitor_1"]),  # an ordinal with its own noun is no visitor
])
def test_numbered_instances_follow_ordinals_and_counts(office, command, expected):
    assert named(office, command) == expected


def test_an_ordinal_beyond_the_instances_keeps_the_plain_reading(office):
    assert named(office, "Greet the ninth visitor.") == ["visitor_1"]


def test_the_generic_light_is_the_one_the_domain_puts_in_the_named_room(office):
    # `light` is office_light's alias; the initial state puts ceiling_light in the lab
    assert named(office, "Turn on the light in the lab.") == ["ceiling_light", "lab"]
    # the same words twice are the same thing
    assert named(office, "Go to the lab, turn on the light, then turn the light off.") == ["lab", "ceiling_light"]
    assert named(office, "Turn on the light in the office.") == ["office_light", "office"]
    # a name that begins with the room's relates them too (no fact needed)
    assert named(office, "Go to the hall and turn on the light.") == ["hall", "hall_light"]


def test_a_generic_mention_is_not_read_as_what_another_mention_names(office):
    # the lab relates the generic light to the ceiling light, which the command names already: two lights
    assert named(office, "Turn on the ceiling light in the lab and the light.") == ["ceiling_light", "lab", "office_light"]
    assert named(office, "Turn on the light in the lab.") == ["ceiling_light", "lab"]


def test_a_spelled_out_name_is_never_reread(office):
    assert named(office, "Go to the lab and switch on the office light.") == ["lab", "office_light"]
    assert named(office, "Put it on the table in the lab.") == ["table", "lab"]  # singular: the table it says


def test_a_plural_single_word_name_means_the_related_siblings(office):
    # `table` is a name and the head of coffee_table; the lab holds the coffee table
    assert named(office, "Wipe the tables in the lab.") == ["coffee_table", "lab"]


def test_quantified_plurals_take_every_sibling(office):
    assert named(office, "Turn on all the lights.") == ["office_light", "ceiling_light", "hall_light"]
    assert named(office, "Turn on the lights.") == ["office_light"]  # a plain plural is not a quantifier


def test_a_head_noun_names_its_only_entity(office):
    assert named(office, "Bring the folder.") == ["blue_folder"]


def test_an_ambiguous_head_noun_needs_a_relation(office):
    assert named(office, "Look at the shelf.") == []  # lab_shelf or hall_shelf: no guess
    assert named(office, "Look at the shelf in the hall.") == ["hall_shelf", "hall"]


def test_references_off_is_the_resolver_alone(office):
    assert named(office, "Welcome both visitors.", references=False) == ["visitor_1"]
    assert named(office, "Turn on the light in the lab.", references=False) == ["office_light", "lab"]
    assert named(office, "Bring the folder.", references=False) == []


def test_the_pipeline_option(office):
    assert PipelineConfig().references is True
    assert config_from_options({"references": "off"}).references is False
    assert config_from_options({"references": "on"}).references is True
    assert spec_options("smollm2+references=off")[1] == {"references": "off"}  # a model spec takes it
    with pytest.raises(BadInputError, match="use on or off"):
        config_from_options({"references": "maybe"})


def test_a_quantified_type_name_means_the_entities_of_that_type(office):
    """"Every room", "both rooms", "every item": a type's name after a quantifier or a count; without
    one it names nothing ("the room"), and a count takes the first ones."""
    assert named(office, "Go to every room.") == ["lab", "office", "hall"]
    assert named(office, "Go to both rooms.") == ["lab", "office"]
    assert named(office, "Bring every item to the hall.") == ["blue_folder", "stapler", "hall"]
    assert named(office, "Go to the room.") == []
    assert named(office, "Go to every room.", references=False) == []
    # a word the head-noun reading gave one entity: "all the tables" of a restaurant is every table
    from pathlib import Path

    restaurant = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "restaurant" / "restaurant.yaml")
    assert named(restaurant, "Clear all the tables.") == ["table_1", "table_2", "window_table"]
    assert named(restaurant, "Clear the table.") == ["window_table"]
    assert named(restaurant, "Clear the window table.") == ["window_table"]
    # a head noun two names end in, however short; its plural needs no quantifier
    warehouse = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "warehouse" / "warehouse.yaml")
    assert named(warehouse, "Scan both boxes.") == ["small_box", "large_box"]
    assert named(warehouse, "Scan the boxes.") == ["small_box", "large_box"]
    assert named(warehouse, "Scan the box.") == []  # which one: nothing says


def test_the_shipped_home_reads_the_room_lamp_and_both_guests():
    home = load_domain("home")
    assert "bedroom_lamp" in named(home, "Turn on the bedroom light.")
    assert "living_room_lamp" not in named(home, "Turn on the bedroom light.")
    assert named(home, "Welcome both guests.") == ["guest_1", "guest_2"]


def test_every_member_of_a_group_in_a_place_is_those_the_place_relates_to():
    """"Close all the cabinets in the kitchen": the kitchen's cabinets (a name and a fact relate them),
    not the living room's; without the place, or with a place that relates to none, every one."""
    home = load_domain("home")
    assert named(home, "Close all the cabinets in the kitchen.") == ["kitchen_cabinets", "kitchen"]
    assert named(home, "Close all the cabinets.") == ["kitchen_cabinets", "living_room_cabinets"]
    assert named(home, "Close all the cabinets in the garage.") == ["kitchen_cabinets", "living_room_cabinets", "garage"]


@pytest.mark.model
def test_the_home_default_model_turns_on_the_named_rooms_lamp():
    """Through the real embedded default (the home edit adapter, three edits): the lamp the model may use
    is the bedroom's, so it cannot switch on the living room's for "the bedroom light"."""
    from cas.datasets.pools import pipeline_from_spec

    home = load_domain("home")
    result = pipeline_from_spec(home, "default", use_cache=False).translate("Turn on the bedroom light.")
    assert "bedroom_lamp" in result.entities and "living_room_lamp" not in result.entities
    assert [str(a) for a in result.actions if a.name == "activate"] == ["activate(bedroom_lamp)"], result.raw
    off = pipeline_from_spec(home, "default+references=off", use_cache=False).translate("Turn on the bedroom light.")
    assert "living_room_lamp" in off.entities  # the resolver alone reads `light` as the alias says


def test_what_is_to_be_said_relates_no_mention():
    # in the lab, the freezer stands in the cold room, and "bench" is the bench room's one-word alias: the
    # freezer inside the report must not turn the room the robot announces in into the freezer's
    from pathlib import Path

    lab = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "lab" / "lab.yaml")
    command = "Announce at the bench that the freezer door is open."
    inference = infer_entities(lab, command, None, source="command")
    assert inference.entities == ["bench_room"] and inference.reported_only == ["freezer"]
    # without the reading of reported speech, the freezer counts, and relates
    assert infer_entities(lab, command, None, source="command", reported=False).entities == ["cold_room", "freezer"]
    # an alias of several words is a name, whatever else the command names
    assert named(lab, "Go to the main lab and stop the freezer.") == ["bench_room", "freezer"]
    assert named(lab, "Go to the bench and stop the freezer.") == ["cold_room", "freezer"]


def test_a_name_that_is_the_verb_of_its_clause_is_read_as_the_verb():
    """"Vacuum the hallway": the home's vacuum is named where the verb is; "switch on the vacuum" and
    "bring the vacuum" name it."""
    from cas.pipeline.references import verb_mentions
    from cas.pipeline.resolve import resolver_for

    home = load_domain("home")

    def verbs(command):
        return [m.entity for m in verb_mentions(home, command, resolver_for(home).mentions(command))]

    assert verbs("Vacuum the hallway.") == ["vacuum"]
    assert verbs("Please vacuum the hallway and then vacuum my bedroom.") == ["vacuum", "vacuum"]
    assert verbs("Switch on the vacuum and clean the bedroom.") == []
    assert verbs("Bring the vacuum to the hallway.") == []
