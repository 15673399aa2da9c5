"""Clause coverage (cas.pipeline.coverage): a clause the program leaves out is translated on its own and
its steps put in, in the command's order; a clause the program does, in any words, is left alone."""

import pytest

from cas.actions import parse_sequence
from cas.domain.model import Example
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.coverage import asked_instead, carried_things, cover_clauses, doing, in_order, insert_at, left_out, rebound, standalone
from cas.pipeline.parts import command_parts
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.reported import reported_speech
from cas.pipeline.resolve import resolver_for


def acts(text):
    return list(parse_sequence(text))


def clauses_of(domain, command):
    return command_parts(domain, command)


def test_a_clause_with_neither_its_action_nor_its_entity_is_left_out(home_domain):
    command = "Turn on the bedroom lamp and open the front door"
    clauses = clauses_of(home_domain, command)
    assert [c.text for c in clauses] == ["Turn on the bedroom lamp", "open the front door"]
    assert left_out(home_domain, clauses, acts("activate(bedroom_lamp)")) == [1]
    # done in the program's own words: its action, its kin, or its entity under another action
    assert left_out(home_domain, clauses, acts("activate(bedroom_lamp) open(refrigerator)")) == []
    greet = clauses_of(home_domain, "Turn on the bedroom lamp and greet my roommate")
    assert left_out(home_domain, greet, acts('activate(bedroom_lamp) ask("how are you?")')) == []  # speech's kin
    assert left_out(home_domain, clauses, acts("activate(bedroom_lamp) close(front_door)")) == []
    assert left_out(home_domain, clauses, acts("activate(bedroom_lamp) open(front_door)")) == []


def test_a_clause_is_done_by_any_action_its_verb_may_be(home_domain):
    """"Get the bags from my roommate": "get" is `grab` and "get ... from" is `receive`; a program that
    grabs them does the clause (the verbs verifier prefers the longer reading; coverage takes both)."""
    clauses = clauses_of(home_domain, "Get the bags from my roommate and store them in the refrigerator.")
    assert {"grab", "receive"} <= clauses[0].evidence.verb_actions
    program = acts("grab(groceries) open(refrigerator) place(groceries, refrigerator) close(refrigerator)")
    assert left_out(home_domain, clauses, program) == []


def test_clauses_that_ask_for_nothing_or_are_not_steps_are_never_left_out(home_domain):
    for command in ("Close the front door and the back door",  # "the back door": no verb of its own
                    "Find my phone, it's probably in the kitchen",
                    "Wait for the guests, then greet them"):  # `wait` is extraneous
        clauses = clauses_of(home_domain, command)
        assert left_out(home_domain, clauses, acts("close(front_door) find(phone) say(\"hello\")")) == [], command
    clauses = clauses_of(home_domain, "Turn on the bedroom lamp and vacuum the hallway")
    assert left_out(home_domain, clauses, acts("activate(bedroom_lamp)")) == [1]  # "vacuum" stands where a verb does
    # one clause is left out only where the program does none of what it asks (and it asks for more
    # than the way)
    clauses = clauses_of(home_domain, "Vacuum the kitchen")
    assert left_out(home_domain, clauses, []) == [0] and left_out(home_domain, clauses, acts("vacuum(kitchen)")) == []
    command = "Tell my roommate that dinner is ready and to come down"
    clauses = clauses_of(home_domain, command)
    assert [c.text for c in clauses][-1] == "to come down"
    assert left_out(home_domain, clauses, acts('approach(roommate) say("Dinner is ready.")')) == []  # it goes on



def test_what_is_to_be_said_asks_for_no_action(home_domain):
    command = "Tell my roommate to switch off the lamp and vacuum the kitchen"
    report = (command.index("to switch"), command.index(" and"))
    program = acts("deactivate(bedroom_lamp) vacuum(kitchen)")
    assert left_out(home_domain, command_parts(home_domain, command, [report]), program) == [0]  # no speech
    assert left_out(home_domain, command_parts(home_domain, command), program) == []  # "switch off" read as a verb


def test_a_part_that_reports_something_is_done_by_speech_alone(home_domain):
    """"Give the mail to my roommate and tell them the car is in the garage": the giving is a step on
    the roommate, but it tells them nothing; a part that asks to speak without a report is done by a
    step on whom it names, as before ("greet my roommate" after "go to" them)."""
    command = "Give the mail to my roommate and tell them the car is in the garage"
    report = (command.index("the car"), len(command))
    parts = command_parts(home_domain, command, [report])
    assert [p.says for p in parts] == [False, True]
    assert left_out(home_domain, parts, acts("grab(mail) deliver(mail, roommate)")) == [1]
    assert left_out(home_domain, parts, acts('grab(mail) deliver(mail, roommate) say("the car is in the garage")')) == []
    greet = command_parts(home_domain, "Give the mail to my roommate and greet them")
    assert left_out(home_domain, greet, acts("grab(mail) deliver(mail, roommate)")) == []
    # "tell" is also the story action: a story read is no telling of what the part reports
    command = "Tell my nephew it's time for bed and read him Snow White"
    parts = command_parts(home_domain, command, [(command.index("it's"), command.index(" and"))])
    assert left_out(home_domain, parts, acts("approach(nephew) tell(snow_white)")) == [0]
    assert left_out(home_domain, parts, acts('approach(nephew) say("time for bed") tell(snow_white)')) == []


def test_an_entity_name_is_no_verb(home_domain):
    """"the clean dishes" names an entity: its "clean" does not ask for `wipe`."""
    command = "Wipe the countertop and then put the clean dishes in the kitchen cabinets"
    clauses = clauses_of(home_domain, command)
    assert left_out(home_domain, clauses, acts("wipe(countertop)")) == [1]


def test_a_pronoun_is_sent_as_what_was_named_before(home_domain):
    command = "Pick up the keys and bring them to me"
    clauses = clauses_of(home_domain, command)
    assert standalone(clauses[1]) == "bring keys to me"
    assert standalone(clauses[0]) == "Pick up the keys"
    # the pronoun's antecedent is what the clause names: "find them" is done by grabbing the keys
    clauses = clauses_of(home_domain, "Grab my keys and find them")
    assert left_out(home_domain, clauses, acts("grab(keys)")) == []
    # but a part that names something of its own is done only by a step on that
    clauses = clauses_of(home_domain, "Find my keys and bring them to me")
    assert left_out(home_domain, clauses, acts("grab(keys)")) == [1]
    assert left_out(home_domain, clauses, acts("grab(keys) deliver(keys, user)")) == []


def test_taking_a_thing_up_does_not_do_a_part_that_asks_for_more_with_it(home_domain):
    """"put the clean dishes in the cabinets" is not done by `grab(clean_dishes)` (the home's fetch
    step); a part that asks for taking it is."""
    command = "Wipe the counter and then put the clean dishes in the cabinets"
    parts = clauses_of(home_domain, command)
    assert left_out(home_domain, parts, acts("wipe(countertop) grab(clean_dishes)")) == [1]
    assert left_out(home_domain, parts, acts("wipe(countertop) place(clean_dishes, kitchen_cabinets)")) == []
    taking = clauses_of(home_domain, "Wipe the counter and then take the clean dishes")
    assert left_out(home_domain, taking, acts("wipe(countertop) grab(clean_dishes)")) == []


def test_a_reporting_parts_pronoun_is_whom_it_is_said_to_not_what_was_carried(home_domain):
    """"Give the rubber duck to my nephew and tell him it's bath time": "him" is the nephew, not the duck
    the program carries (`carried_things`)."""
    command = "Give the rubber duck to my nephew and tell him it's bath time"
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    assert parts[1].says
    carried = carried_things(home_domain, acts("grab(rubber_duck) deliver(rubber_duck, nephew)"))
    assert carried == ["rubber_duck"]
    assert standalone(parts[1], carried=carried) == "tell nephew it's bath time"
    assert standalone(parts[1]) == "tell rubber duck and nephew it's bath time"  # nothing carried: every antecedent
    # a part that reports nothing keeps every antecedent ("bring them to me" is the keys) ...
    keys = clauses_of(home_domain, "Pick up the keys and bring them to me")
    assert standalone(keys[1], carried=["keys"]) == "bring keys to me"
    # ... but "him" or "her" is a person, not the thing carried
    story = clauses_of(home_domain, "Give the toy elephant to my nephew and tell him a story")
    assert standalone(story[1], carried=["toy_elephant"]) == "tell nephew a story"
    # and "it" beside them is the thing carried: "bring it to her" brings the apple to the friend
    apple = clauses_of(home_domain, "Pick up the apple from the kitchen and bring it to her")
    assert standalone(apple[1], carried=["apple"]).startswith("bring apple to ")


def test_a_parts_asked_step_may_be_on_an_entity_of_a_type_it_names_by_its_word(home_domain):
    """"tell nephew a story" as `approach(nephew) tell(paddington)`: the story is one the part asks
    for by its type's word; a step on an unnamed entity of another type is still the model's guess."""
    steps = acts("approach(nephew) tell(paddington) grab(phone)")
    assert doing(home_domain, steps, {"tell"}, ["nephew"], kinds=["story"]) == acts("approach(nephew) tell(paddington)")
    assert doing(home_domain, steps, {"tell"}, ["nephew"]) == acts("approach(nephew)")
    # an entity the part may mean by a word no mention took ("the cabinets": two entities' word)
    dishes = clauses_of(home_domain, "put the clean dishes in the cabinets")
    steps = acts("open(kitchen_cabinets) grab(clean_dishes) place(clean_dishes, kitchen_cabinets)")
    assert doing(home_domain, steps, {"place"}, ["clean_dishes"], meant=["kitchen_cabinets"]) == steps[1:]
    assert doing(home_domain, steps, {"place"}, ["clean_dishes"]) == acts("grab(clean_dishes)")
    assert dishes[0].evidence.entities == ("clean_dishes",)  # the resolver took "cabinets" for no one
    # a step a later asked one undoes is none of the part's ("lock the front door")
    assert doing(home_domain, acts("open(front_door) grab(mail) close(front_door)"), {"close"}, ["front_door"]) == \
        acts("close(front_door)")


def test_an_after_part_goes_before_the_part_it_follows(home_domain):
    command = "Open the front door after you vacuum the hallway"
    parts = clauses_of(home_domain, command)
    assert [(p.text, p.rank) for p in parts] == [("Open the front door", 1), ("after you vacuum the hallway", 0)]
    program, added, _ = cover_clauses(home_domain, parts, acts("open(front_door)"), 8, lambda text: acts("vacuum(hallway)"))
    assert [str(a) for a in program] == ["vacuum(hallway)", "open(front_door)"]


def test_a_translation_that_does_not_do_what_the_part_asks_gets_the_parts_keyword_reading(home_domain):
    command = "Switch the bedroom lamp on and read Hamlet to my nephew."
    parts = command_parts(home_domain, command)
    # the wrong story is the small model's guess, not the part; the keyword reading tells the one it names
    program, added, _ = cover_clauses(home_domain, parts, acts("activate(bedroom_lamp)"), 8,
                                      lambda text: acts("approach(nephew) tell(lord_of_the_rings)"))
    assert [str(a) for a in program] == ["activate(bedroom_lamp)", "approach(nephew)", "tell(hamlet)"]
    # a translation that does it keeps its own steps only
    program, _, _ = cover_clauses(home_domain, parts, acts("activate(bedroom_lamp)"), 8, lambda text: acts("tell(hamlet)"))
    assert [str(a) for a in program] == ["activate(bedroom_lamp)", "tell(hamlet)"]
    # the way to a place is a step the keyword reading adds only where people write the way they are
    # told (the home); VirtualHome's people, who write key steps, leave it out
    walk = "Walk to the kitchen and sort the groceries."
    program, _, _ = cover_clauses(home_domain, command_parts(home_domain, walk), acts("grab(groceries)"), 8,
                                  lambda text: acts("activate(living_room_lamp)"))
    assert [str(a) for a in program] == ["move_to(kitchen)", "grab(groceries)"]
    from cas.domain.load import load_domain

    vh = load_domain("virtualhome")
    program, _, _ = cover_clauses(vh, command_parts(vh, walk), acts("grab(groceries)"), 8, lambda text: acts("sit(sofa)"))
    assert [str(a) for a in program] == ["grab(groceries)"]


def test_the_steps_go_in_the_commands_order_and_keep_the_limit(home_domain):
    command = "Turn on the bedroom lamp, open the front door and vacuum the kitchen"
    sent = []

    def translate(text):
        sent.append(text)
        return acts("open(front_door)")

    program, added, texts = cover_clauses(home_domain, command_parts(home_domain, command), acts("activate(bedroom_lamp) vacuum(kitchen)"), 8, translate)
    assert [str(a) for a in program] == ["activate(bedroom_lamp)", "open(front_door)", "vacuum(kitchen)"]
    assert [str(a) for a in added] == ["open(front_door)"] and texts == sent == ["open the front door"]
    full = cover_clauses(home_domain, command_parts(home_domain, command), acts("activate(bedroom_lamp) vacuum(kitchen)"), 2, translate)
    assert full[1] == []  # no room under the step limit
    again = cover_clauses(home_domain, command_parts(home_domain, command), acts("activate(bedroom_lamp) vacuum(kitchen)"), 8,
                          lambda text: acts("activate(bedroom_lamp)"))
    # what the program already has is not added twice; what the part asks, its keyword reading does
    assert [str(a) for a in again[1]] == ["open(front_door)"]


POOL = [Example("Turn on the bedroom lamp", tuple(acts("activate(bedroom_lamp)"))),
        Example("Open the front door", tuple(acts("open(front_door)")))]


def test_the_pipeline_translates_the_left_out_clause_and_reports_it(home_domain):
    command = "Turn on the bedroom lamp and open the front door"
    for switch, expected in (("off", ["activate(bedroom_lamp)"]), ("on", ["activate(bedroom_lamp)", "open(front_door)"])):
        llm = ScriptedLLM(["activate(bedroom_lamp)", "open(front_door)"])
        cfg = config_from_options({"mode": "edit", "clauses": switch})
        result = Pipeline(home_domain, llm, cfg, examples=POOL).translate(command)
        assert [str(a) for a in result.actions] == expected
        assert [str(a) for a in result.clauses_added] == expected[1:]
        assert len(llm.prompts) == len(expected)  # one call for the command, one for the clause
        if switch == "on":
            assert result.raw["clause@1"] == "open the front door"
            assert result.to_dict()["clauses_added"] == [{"name": "open", "args": ["front_door"]}]


def test_the_setting_is_off_by_default_and_a_bad_value_is_refused(home_domain):
    from cas.errors import BadInputError

    assert PipelineConfig().clauses is False
    with pytest.raises(BadInputError, match="clauses"):
        config_from_options({"clauses": "maybe"})


@pytest.mark.model
def test_real_model_gets_the_part_it_dropped(home_domain):
    """The shipped home editor drops the second part of this command (its neighbour has one step); with
    `clauses` it is translated on its own, through the real model and grammar."""
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain
    from cas.llm.registry import get_llm
    from cas.pipeline.pipeline import resolve_default

    domain = load_domain("home")
    spec = resolve_default("default+clauses=on", domain)
    pipeline = pipeline_from_spec(domain, spec, llm=get_llm(spec, use_cache=False))
    result = pipeline.translate("Turn on the lamp in the master bedroom and open the front door")
    names = [str(a) for a in result.actions]
    assert "activate(master_bedroom_lamp)" in names and "open(front_door)" in names, names
    assert names.index("activate(master_bedroom_lamp)") < names.index("open(front_door)")


def test_the_way_to_a_later_step_is_left_out_where_the_domains_people_write_it(home_domain):
    """VirtualHome's people leave "walk to the kitchen" out of their programs of key actions before
    what is done there, and its worked examples show it; the home's write the way they are told
    ("go to the bedroom and read Cinderella": `move_to(bedroom) tell(cinderella)`), and a domain whose
    examples never tell the robot to go somewhere is told by the command itself."""
    from cas.domain.load import load_domain
    from cas.pipeline.coverage import ways_written

    vh = load_domain("virtualhome")
    assert not ways_written(vh) and ways_written(home_domain)
    command = "Walk to the kitchen, open the fridge and go to the bedroom"
    assert left_out(home_domain, clauses_of(home_domain, command), acts("open(refrigerator)")) == [0, 2]
    walk = "Walk to the kitchen, open the fridge and walk to the bedroom"
    assert left_out(vh, clauses_of(vh, walk), acts("open(fridge)")) == [2]  # the last walk leads to nothing
    # the home default's translation of the left-out way is its keyword reading, where the model's is not
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(home_domain, "default", use_cache=False).translate(
        "Go to the bathroom and open the fridge.").actions]
    assert steps[:1] == ["move_to(bathroom)"] and "open(refrigerator)" in steps, steps


def test_only_the_steps_that_do_the_clause_are_added(home_domain):
    from cas.pipeline.coverage import doing

    steps = acts("activate(living_room_lamp) move_to(kitchen) grab(phone)")
    assert [str(s) for s in doing(home_domain, steps, {"move_to"}, ["kitchen"])] == ["move_to(kitchen)"]
    assert doing(home_domain, steps, {"grab"}, []) == []  # "take the parcel": the phone is a guess
    assert doing(home_domain, acts("activate(living_room_lamp)"), {"move_to"}, []) == []
    door = acts("open(front_door) close(front_door) grab(popcorn)")
    assert [str(s) for s in doing(home_domain, door, {"grab"}, ["front_door"])] == ["open(front_door)"]
    dishes = acts("open(kitchen_cabinets) grab(clean_dishes) place(clean_dishes, kitchen_cabinets) close(kitchen_cabinets)")
    assert [str(s) for s in doing(home_domain, dishes, {"place"}, ["clean_dishes", "kitchen_cabinets"])] == [
        "open(kitchen_cabinets)", "grab(clean_dishes)", "place(clean_dishes, kitchen_cabinets)"]
    # what a pronoun stands for was acted on already: its first step is no step of the part ("put them
    # in the cupboard" after "grab the dishes"), the asked step on it is
    again = acts("grab(clean_dishes) open(kitchen_cabinets) place(clean_dishes, kitchen_cabinets)")
    assert [str(s) for s in doing(home_domain, again, {"place"}, ["clean_dishes", "kitchen_cabinets"], ["clean_dishes"])] == [
        "open(kitchen_cabinets)", "place(clean_dishes, kitchen_cabinets)"]


def test_a_part_keeps_what_its_words_meant_in_the_whole_command(home_domain):
    """"the lamp" of "go to the bedroom, ..., turn the lamp off" is the bedroom's (the pipeline's
    reading of the whole command); read alone it would be another lamp."""
    from cas.pipeline.resolve import Mention

    command = "Go to the bedroom, then turn the lamp off"
    lamp = command.index("lamp")
    bedroom = command.index("bedroom")
    mentions = [Mention("bedroom", bedroom, bedroom + 7, "bedroom"), Mention("bedroom_lamp", lamp, lamp + 4, "lamp")]
    parts = command_parts(home_domain, command, (), mentions)
    assert parts[1].evidence.entities == ("bedroom_lamp",) and "deactivate" in parts[1].evidence.verb_actions
    assert standalone(parts[1], mentions) == "turn the bedroom lamp off"
    assert left_out(home_domain, parts, acts("move_to(bedroom) deactivate(bedroom_lamp)")) == []


def test_the_parts_steps_are_put_in_the_order_the_parts_happen(home_domain):
    from cas.pipeline.coverage import in_order

    before = clauses_of(home_domain, "Before you vacuum the hallway, close the front door")
    program, moved = in_order(home_domain, before, acts("move_to(hallway) vacuum(hallway) close(front_door)"))
    # the way to the hallway goes with what is done there
    assert [str(a) for a in program] == ["close(front_door)", "move_to(hallway)", "vacuum(hallway)"]
    assert [str(a) for a in moved] == ["close(front_door)", "move_to(hallway)", "vacuum(hallway)"]
    # in order already, or no part out of the order of the words: as it was
    assert in_order(home_domain, before, acts("close(front_door) vacuum(hallway)"))[1] == []
    plain = clauses_of(home_domain, "Vacuum the hallway and close the front door")
    assert in_order(home_domain, plain, acts("close(front_door) vacuum(hallway)"))[1] == []
    # a program with the steps of one part only is left alone
    assert in_order(home_domain, before, acts("vacuum(hallway)"))[1] == []
    # with `by_words` (`+order` on), the parts' order of words too; a step no part asks for goes with
    # the next step on its entities
    assert [str(a) for a in in_order(home_domain, plain, acts("close(front_door) vacuum(hallway)"), by_words=True)[0]] == \
        ["vacuum(hallway)", "close(front_door)"]
    cake = clauses_of(home_domain, "Put the cake on the table and call everyone to dinner")
    assert [str(a) for a in in_order(home_domain, cake, acts('grab(cake) say("Dinner is ready!") place(cake, table)'),
                                     by_words=True)[0]] == ["grab(cake)", "place(cake, table)", 'say("Dinner is ready!")']
    # ... but the way to someone goes with what is done there, speech too
    goodbye = clauses_of(home_domain, "Say goodbye to the guests and open the front door for them.")
    steps = acts('approach(guest_1) say("Goodbye!") open(front_door)')
    assert in_order(home_domain, goodbye, steps, by_words=True)[0] == steps
    # ... past speech only: the rag taken up for the wiping stays with it
    rag = clauses_of(home_domain, "Wipe the bedside table and the desk, then drop the rag on the kitchen counter")
    steps = acts("grab(rag) wipe(bedside_table) wipe(desk) place(rag, countertop)")
    assert in_order(home_domain, rag, steps, by_words=True)[0] == steps


def test_a_name_before_whom_it_is_done_to_stands_where_a_verb_does(home_domain):
    """"call everyone to dinner": "call" names the phone too, but here it is the verb."""
    from cas.pipeline.parts import asked

    cake = clauses_of(home_domain, "Put the cake on the table and call everyone to dinner")
    assert "say" in asked(home_domain, cake[1])
    assert "say" not in asked(home_domain, clauses_of(home_domain, "Bring me the call")[0])


def test_the_pipeline_reports_the_steps_it_put_in_order(home_domain):
    command = "Before you vacuum the hallway, close the front door"
    answer = ["vacuum(hallway)\nclose(front_door)"]
    on = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"clauses": "on"})).translate(command)
    off = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"clauses": "off"})).translate(command)
    assert [str(a) for a in on.actions] == ["close(front_door)", "vacuum(hallway)"] and on.to_dict()["reordered"]
    assert [str(a) for a in off.actions] == ["vacuum(hallway)", "close(front_door)"] and off.reordered == []
    # the parts' order of words under `+order` (auto: on in the home), not with it off
    cake = "Put the cake on the table and call everyone to dinner"
    said = ['grab(cake)\nsay("Dinner is ready!")\nplace(cake, table)']
    ordered = Pipeline(home_domain, ScriptedLLM(said), config_from_options({"clauses": "on"})).translate(cake)
    assert ordered.actions[-1].name == "say" and [a.name for a in ordered.actions[:2]] == ["grab", "place"]
    kept = Pipeline(home_domain, ScriptedLLM(said), config_from_options({"clauses": "on", "order": "off"})).translate(cake)
    assert [a.name for a in kept.actions] == ["grab", "say", "place"]


def test_a_pronoun_part_s_first_step_on_its_antecedent_goes_in_only_where_the_program_has_none(home_domain):
    """"... and put them in the fridge": the steps on the leftovers the part's translation starts with
    go in where the program never touched them, and stay out where it did."""
    command = "Find the leftovers and put them in the fridge"
    parts = command_parts(home_domain, command)
    translation = acts("grab(leftovers) open(refrigerator) place(leftovers, refrigerator)")
    fresh = cover_clauses(home_domain, parts, acts("find(leftovers)"), 8, lambda text: translation)[1]
    assert [str(a) for a in fresh] == ["open(refrigerator)", "place(leftovers, refrigerator)"]
    untouched = cover_clauses(home_domain, parts, acts("move_to(kitchen)"), 8, lambda text: translation)[1]
    assert "grab(leftovers)" in [str(a) for a in untouched]


def test_an_extraneous_verb_at_a_place_the_program_never_goes_to_asks_for_the_way_there(home_domain):
    command = "Turn the living room lamp on, then wait for me in the hallway"
    parts = command_parts(home_domain, command)
    assert left_out(home_domain, parts, acts("activate(living_room_lamp)")) == [1]
    assert left_out(home_domain, parts, acts("activate(living_room_lamp) move_to(hallway)")) == []

    def no_model(text):
        raise AssertionError("the way to a place needs no model call")

    program, added, sent = cover_clauses(home_domain, parts, acts("activate(living_room_lamp)"), 8, no_model)
    # the way to the hallway, not to whom it waits for
    assert [str(a) for a in program] == ["activate(living_room_lamp)", "move_to(hallway)"] and sent == []
    # a wait that names no place asks for nothing
    assert left_out(home_domain, command_parts(home_domain, "Turn the lamp on, then wait a moment"),
                    acts("activate(living_room_lamp)")) == []


def test_a_guess_at_a_place_the_command_only_sends_the_robot_to_becomes_the_way_there(home_domain):
    """"Go to the kitchen, get some chips and bring them to me" as `grab(chips) deliver(chips, user)
    vacuum(kitchen)`: nothing asks to vacuum, and the kitchen is only where "go to" sends the robot."""
    command = "Go to the kitchen, get some chips and bring them to me"
    parts = command_parts(home_domain, command, (), resolver_for(home_domain).mentions(command))
    program, made = asked_instead(home_domain, parts, acts("grab(chips) deliver(chips, user) vacuum(kitchen)"))
    assert [str(a) for a in program] == ["move_to(kitchen)", "grab(chips)", "deliver(chips, user)"]
    assert [str(a) for a in made] == ["move_to(kitchen)"]
    # a step a part asks for, a step on what the command does not name, and a part that asks for more
    # than the way stay as they are
    for program in ("move_to(kitchen) grab(chips) deliver(chips, user)", "open(refrigerator) grab(chips) deliver(chips, user)"):
        assert asked_instead(home_domain, parts, acts(program))[1] == []
    # what the program does elsewhere on what another part names is no guess at one place ("vacuum"
    # here is inside the name "vacuum cleaner", so no part asks for it)
    run = "Could you run the vacuum cleaner through the kitchen and then down the hallway?"
    parts_run = command_parts(home_domain, run, (), resolver_for(home_domain).mentions(run))
    assert asked_instead(home_domain, parts_run, acts("vacuum(kitchen) vacuum(hallway)"))[1] == []
    take = "Take the toy elephant to the bedroom"
    parts = command_parts(home_domain, take, (), resolver_for(home_domain).mentions(take))
    assert asked_instead(home_domain, parts, acts("grab(toy_elephant) place(toy_elephant, bedroom)"))[1] == []
    # a step on what two parts name, one of which only sends the robot to a place: with the thing
    # grabbed by a step of its own, the step is the way there
    head = "Head to the garage and grab the basketball."
    parts = command_parts(home_domain, head, (), resolver_for(home_domain).mentions(head))
    program, made = asked_instead(home_domain, parts, acts("grab(basketball) deliver(basketball, garage)"))
    assert [str(a) for a in program] == ["move_to(garage)", "grab(basketball)"] and [str(a) for a in made] == ["move_to(garage)"]
    # not where nothing else deals with the thing, nor where the part that names the place asks for more
    assert asked_instead(home_domain, parts, acts("deliver(basketball, garage)"))[1] == []
    bring = "Go to the garage and bring the basketball to the kitchen."
    parts = command_parts(home_domain, bring, (), resolver_for(home_domain).mentions(bring))
    assert asked_instead(home_domain, parts, acts("grab(basketball) deliver(basketball, kitchen)"))[1] == []


def test_a_left_out_parts_steps_go_before_a_step_only_a_later_part_asks_for(home_domain):
    """"Give my friend the leftovers and say goodbye" as `approach(friend) say(...)`: the giving goes in
    before the `say`, which only the later part asks for, though the `say` names no entity."""
    command = "Give my friend the leftovers and say goodbye."
    parts = command_parts(home_domain, command, (), resolver_for(home_domain).mentions(command))
    assert insert_at(home_domain, acts('approach(friend) say("goodbye")'), parts, 0) == 1
    assert insert_at(home_domain, acts('approach(friend)'), parts, 0) == 1  # nothing later: at the end


def test_a_step_is_bound_to_the_object_of_the_verb_that_asks_for_it(home_domain):
    """"Grab the broom from the garage and sweep the kitchen" as `vacuum(garage)`: the sweeping is the
    kitchen's, the garage only where the broom comes from."""
    def bind(command, program, sources=()):
        mentions = resolver_for(home_domain).mentions(command)
        parts = command_parts(home_domain, command, (), mentions)
        out, made, _ = rebound(home_domain, command, parts, acts(program), mentions, sources)
        return [str(a) for a in out], [str(a) for a in made]

    command = "Grab the broom from the garage and sweep the kitchen"
    assert bind(command, "grab(broom) vacuum(garage)", ["garage"]) == (["grab(broom)", "vacuum(kitchen)"], ["vacuum(kitchen)"])
    # the step on the object there already: the wrong one goes (where the broom comes from; "table"
    # the model wrote for the end table the command names)
    assert bind(command, "grab(broom) vacuum(garage) vacuum(kitchen)", ["garage"]) == (["grab(broom)", "vacuum(kitchen)"], [])
    assert bind("Fetch the rag and clean the end table", "grab(rag) wipe(table) wipe(end_table)")[0] == \
        ["grab(rag)", "wipe(end_table)"]
    # a particle between the verb and its object ("wipe down the kitchen counter")
    assert bind("Please wipe down the kitchen counter and then put the clean dishes in the cabinets.",
                "wipe(countertop) wipe(table) grab(clean_dishes)")[0] == ["wipe(countertop)", "grab(clean_dishes)"]
    assert bind(command, "grab(broom) vacuum(kitchen)", ["garage"])[1] == []
    # the garage named for its own sake is not the editor's slip
    assert bind(command, "grab(broom) vacuum(garage)")[1] == []
    # two parts ask for it: which is whose is not plain
    assert bind("Vacuum the kitchen and vacuum the hallway", "vacuum(garage)")[1] == []
    # an entity after a preposition is no object of the verb
    assert bind("Give the candy to my nephew", "grab(candy) deliver(candy, user)")[1] == []
    # an entity the command does not name at all is, where the pipeline reads "the lamp in the master
    # bedroom" as that room's lamp (cas.pipeline.references)
    lamp = "Turn on the lamp in the master bedroom and open the door"
    llm = ScriptedLLM(["activate(living_room_lamp)\nopen(front_door)"])
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(lamp)
    assert [str(a) for a in result.actions] == ["activate(master_bedroom_lamp)", "open(front_door)"]
    assert [str(a) for a in result.turned] == ["activate(master_bedroom_lamp)"]


def test_the_way_told_first_goes_before_what_no_part_names(home_domain):
    """"Go to the kitchen and wash the dishes" as `open(kitchen_cabinets) wipe(kitchen_cabinets)`: the
    cabinets are no part's, and no part up to the way asks to open or wipe, so the way goes first."""
    parts = command_parts(home_domain, "Go to the kitchen and wash the dishes.")
    assert insert_at(home_domain, acts("open(kitchen_cabinets) wipe(kitchen_cabinets)"), parts, 0) == 0


def test_a_step_another_part_asks_for_does_not_do_this_one(tmp_path):
    """"Clean the entrance, then restock the bread" as `restock(bread, entrance)`: the entrance is used,
    but by the step the second part asks for, so the first is left out; a step of its own kin on the
    entity still does it."""
    from cas.domain.load import load_domain
    from tests.user_domains import STORE, write_domain

    store = load_domain(write_domain(tmp_path, STORE))
    parts = command_parts(store, "Clean the entrance, then restock the bread.")
    assert left_out(store, parts, acts("go_to(entrance) pick(bread) restock(bread, entrance)")) == [0]
    assert left_out(store, parts, acts("clean(entrance) restock(bread, dairy)")) == []


def test_speech_that_says_the_left_out_part_back_is_not_put_in(home_domain):
    """A left-out part's own translation that says the part back (`say("tell my roommate a story.")`)
    does not do it; the rest of what it does goes in."""
    parts = command_parts(home_domain, "Switch on the living room lamp and tell my roommate a story.")
    program, added, _ = cover_clauses(home_domain, parts, acts("activate(living_room_lamp)"), 8,
                                      lambda text: acts('approach(roommate) say("tell my roommate a story.")'))
    assert [str(a) for a in program] == ["activate(living_room_lamp)", "approach(roommate)"]


def test_the_embedded_default_goes_to_the_place_a_part_sends_it_to(home_domain):
    """Through the embedded model: "head to the garage and grab the basketball" was
    `grab(basketball) deliver(basketball, garage)`, the basketball carried to where it was fetched."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Head to the garage and grab the basketball.").actions]
    assert steps == ["move_to(garage)", "grab(basketball)"]


def test_a_left_out_part_that_reports_something_keeps_the_speech_that_says_it(home_domain):
    """"Pick up the phone, say my roommate is out, and leave it on the table": the part's own speech has
    nearly the part's words, which is what the part asks to be said, not the part said back."""
    command = "Pick up the phone, say my roommate is out, and leave it on the table."
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    program, added, sent = cover_clauses(home_domain, parts, acts("grab(phone) place(phone, table)"), 12,
                                         lambda text: acts('say("My roommate is out.")'), mentions)
    assert sent == ["say my roommate is out"] and [str(a) for a in added] == ['say("My roommate is out.")']


def test_a_command_of_one_part_is_left_out_where_the_program_does_none_of_what_it_asks(home_domain):
    """"Sweep the entrance with the broom" as `grab(broom)`: the one part asks to vacuum and nothing
    vacuums; the way alone ("walk through the hallway") and a program that does the asked step stay as
    they are. A part that reports something is left out by a program that says nothing ("tell my
    friend the pie is in the fridge" as a delivery) and done by one that speaks."""
    def out(command, program):
        return left_out(home_domain, clauses_of(home_domain, command), acts(program))

    assert out("Sweep the entrance with the broom.", "grab(broom)") == [0]
    assert out("Sweep the entrance with the broom.", "grab(broom) vacuum(entrance)") == []
    assert out("Walk through the hallway.", "open(front_door)") == []
    command = "Tell my roommate that dinner is ready."
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    assert left_out(home_domain, parts, acts("approach(roommate)")) == [0]
    assert left_out(home_domain, parts, acts('approach(roommate) say("Dinner is ready.")')) == []


def test_a_command_that_only_speaks_keeps_no_step_on_what_it_never_names(home_domain):
    """"Tell my friend the pie is in the fridge" as a delivery of the groceries: the one part reports
    something and nothing says it, so it is translated on its own; the steps on the groceries, which
    the command never names, go (with their reason), and the step on the friend it names stays."""
    command = "Tell my friend the pie is in the fridge."
    llm = ScriptedLLM(["grab(groceries)\ndeliver(groceries, friend)", 'approach(friend)\nsay("The pie is in the fridge.")'])
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in result.actions] == ["approach(friend)", 'say("The pie is in the fridge.")']
    assert sorted(r.text for r in result.removed if "does not name" in r.reason) == \
        ["deliver(groceries, friend)", "grab(groceries)"]
    # where the clause says it without going to the friend, the delivery to them becomes the way there
    bare = Pipeline(home_domain, ScriptedLLM(["grab(groceries)\ndeliver(groceries, friend)", 'say("The pie is in the fridge.")']),
                    config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in bare.actions] == ["approach(friend)", 'say("The pie is in the fridge.")']
    kept = Pipeline(home_domain, ScriptedLLM(["approach(friend)", 'say("The pie is in the fridge.")']),
                    config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in kept.actions] == ["approach(friend)", 'say("The pie is in the fridge.")']


def test_waking_someone_is_speech_said_as_waking_and_in_its_parts_order(home_domain):
    """"Go to the bedroom and wake my roommate up" as `approach(roommate) say("Go!") move_to(bedroom)`:
    the speech has no word of its own and the command names a kind of speech (waking), so it says
    that; and the waking part owns the speech, so the parts' steps go in the parts' order."""
    command = "Go to the bedroom and wake my roommate up."
    llm = ScriptedLLM(['approach(roommate)\nsay("Go!")\nmove_to(bedroom)'] * 3)
    steps = [str(a) for a in Pipeline(home_domain, llm, config_from_options({"clauses": "on", "order": "on"}))
             .translate(command).actions]
    assert steps[:2] == ["move_to(bedroom)", "approach(roommate)"] and steps[2].startswith('say("Wake up')
    # speech of another keyword in a command of no kind of speech stays as it is
    plain = Pipeline(home_domain, ScriptedLLM(['grab(candy)\nsay("Give the candy!")\ndeliver(candy, nephew)'] * 3),
                     config_from_options({"clauses": "on"})).translate("Give the candy to my nephew but don't tell my roommate.")
    assert not any(str(a).startswith('say("Wake') or "o'clock" in str(a) for a in plain.actions)


def test_the_embedded_default_says_what_a_one_part_command_reports(home_domain):
    """Through the embedded model: the pie is said to be in the fridge, nothing is delivered; and the
    waking says no "Go" (which edit is chosen varies with the engine's state across a long test run, so
    the order of the parts is checked with the scripted stand-in above)."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    pie = [str(a) for a in pipeline.translate("Tell my friend the pie is in the fridge.").actions]
    assert pie[0] == "approach(friend)" and pie[1].startswith('say(') and "fridge" in pie[1].lower()
    assert not any(s.startswith(("grab(", "deliver(")) for s in pie)
    woken = [str(a) for a in pipeline.translate("Go to the bedroom and wake my roommate up.").actions]
    assert any(s.startswith("say(") for s in woken) and not any(s.startswith(('say("Go")', 'say("Go!")')) for s in woken)


def test_a_step_of_a_kind_only_another_part_asks_for_does_not_do_this_part(home_domain):
    """"Put the phone on the bedside table and turn off the bedroom lamp" as `activate(phone)
    deactivate(bedroom_lamp)`: a switching nobody asks for, put on the phone, is the other part's kind
    of step; the putting is left out, and once its own steps are in, the switching goes (with its
    reason). A part that asks for speech ("greet them") is done by a step on whom it names, as before."""
    command = "Put the phone on the bedside table and turn off the bedroom lamp."
    assert left_out(home_domain, clauses_of(home_domain, command), acts("activate(phone) deactivate(bedroom_lamp)")) == [0]
    assert left_out(home_domain, clauses_of(home_domain, command),
                    acts("grab(phone) place(phone, bedside_table) deactivate(bedroom_lamp)")) == []
    greet = clauses_of(home_domain, "Give the mail to my roommate and greet them")
    assert left_out(home_domain, greet, acts("grab(mail) deliver(mail, roommate)")) == []
    llm = ScriptedLLM(["activate(phone)\ndeactivate(bedroom_lamp)", "grab(phone)\nplace(phone, bedside_table)"])
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in result.actions] == ["grab(phone)", "place(phone, bedside_table)", "deactivate(bedroom_lamp)"]
    assert any(r.text == "activate(phone)" and "kind of step another part asks for" in r.reason for r in result.removed)


def test_a_step_on_what_no_part_names_goes_with_the_one_part_that_asks_for_it(home_domain):
    """"Give my nephew the toy elephant and read him a story" as the story first: `tell(snow_white)` is
    the reading's (a story named by its kind), so the giving goes first, in the order of the words."""
    command = "Give my nephew the toy elephant and read him a story."
    mentions = resolver_for(home_domain).mentions(command)
    parts = command_parts(home_domain, command, [], mentions)
    program, moved = in_order(home_domain, parts, acts("approach(nephew) tell(snow_white) grab(toy_elephant) "
                                                        "deliver(toy_elephant, nephew)"), by_words=True)
    assert [str(a) for a in program] == ["grab(toy_elephant)", "deliver(toy_elephant, nephew)", "approach(nephew)",
                                         "tell(snow_white)"] and moved


def test_the_object_after_a_room_that_modifies_it_is_what_the_verb_asks(home_domain):
    """"Clean the kitchen countertop with the rag" as `wipe(countertop) wipe(table)`: the countertop is
    the object of "clean" though "kitchen" comes between, so the table's wiping is a wrong twin."""
    command = "Clean the kitchen countertop with the rag."
    mentions = resolver_for(home_domain).mentions(command)
    parts = command_parts(home_domain, command, [], mentions)
    program, made, doubled = rebound(home_domain, command, parts, acts("wipe(countertop) wipe(table)"), mentions)
    assert [str(a) for a in program] == ["wipe(countertop)"] and [str(a) for a in doubled] == ["wipe(table)"]


def test_the_embedded_default_sweeps_the_entrance(home_domain):
    """Through the embedded model: the broom was grabbed and nothing swept."""
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(home_domain, "default", use_cache=False)
             .translate("Sweep the entrance with the broom.").actions]
    assert "vacuum(entrance)" in steps


DISHWASHER = ("Go to the kitchen.  Find the dishwasher.  Open the dishwasher.  Find the plates.  Load the plates "
              "into the dishwasher.  Find the soap.  Load the soap into the dishwasher.  Close the dishwasher.  "
              "Turn on the dishwasher.")


def test_another_parts_own_step_on_the_entity_does_not_do_this_part():
    """"... Open the dishwasher. ... Close the dishwasher. Turn on the dishwasher." as steps that open,
    load and close it: each of those is another part's own step (what it asks, or a step on what it
    alone names: "load the plates into the dishwasher" in words the keywords lack), so the last part is
    left out. A part that names the entity only by its pronoun claims no step: "unstack the red block
    and put it on the table" is done by `put_down(red_block)` for both parts, as before."""
    from cas.domain.load import load_domain

    vh = load_domain("virtualhome")
    parts = command_parts(vh, DISHWASHER)
    assert parts[-1].text == "Turn on the dishwasher" and left_out(vh, parts, acts(
        "open(dishwasher) grab(plate) put_back(plate, dishwasher) close(dishwasher)")) == [len(parts) - 1]
    assert left_out(vh, parts, acts("open(dishwasher) grab(plate) put_back(plate, dishwasher) close(dishwasher) "
                                    "switch_on(dishwasher)")) == []
    tabletop = load_domain("examples/domains/tabletop/tabletop.yaml")
    blocks = command_parts(tabletop, "Unstack the red block and put it on the table.")
    assert left_out(tabletop, blocks, acts("put_down(red_block)")) == []


def test_the_embedded_virtualhome_default_turns_on_the_dishwasher_it_loaded():
    """Through the embedded model, editing the training programs the development split is kept apart
    from: the edit opened, loaded and closed the dishwasher and never turned it on."""
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain

    vh = load_domain("virtualhome")
    pipeline = pipeline_from_spec(vh, "default+examples=virtualhome-eup@train-fit", use_cache=False)
    steps = [str(a) for a in pipeline.translate(DISHWASHER).actions]
    assert steps[-1] == "switch_on(dishwasher)" and "close(dishwasher)" in steps


def test_a_part_that_reports_in_words_no_keyword_reads_asks_for_speech(home_domain):
    """"Thank the janitor for cleaning the kitchen": the home's speech actions list no "thank", yet the
    part asks to say something; a program that only wipes is left without it, and the part's keyword
    reading says what it reports. A program that speaks does the part."""
    command = "Thank the janitor for cleaning the kitchen."
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    wiped = acts("wipe(countertop) wipe(table)")
    assert left_out(home_domain, parts, wiped) == [0]
    assert left_out(home_domain, parts, acts('say("Thank you!")')) == []
    program, added, sent = cover_clauses(home_domain, parts, wiped, 8, lambda text: wiped, mentions)
    assert sent == ["Thank the janitor for cleaning the kitchen"] and [a.name for a in added] == ["say"]
    two = "Open the front door and thank the janitor for cleaning the kitchen."
    mentions = resolver_for(home_domain).mentions(two)
    said = [(r.start, r.end) for r in reported_speech(home_domain, two, mentions)]
    assert left_out(home_domain, command_parts(home_domain, two, said, mentions), acts("open(front_door)")) == [1]


def test_the_embedded_default_says_the_thanks_and_the_congratulations(home_domain):
    """Through the embedded model: the thanks were the command said back, or wiping the kitchen."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    thanks = [str(a) for a in pipeline.translate("Thank the janitor for cleaning the kitchen.").actions]
    assert 'say("Thank you for cleaning the kitchen!")' in thanks
    nephew = [str(a) for a in pipeline.translate("Congratulate my nephew on his new job.").actions]
    assert nephew == ["approach(nephew)", 'say("Congratulations on your new job!")']


def test_a_reporting_part_is_told_only_by_speech_with_its_words_where_speech_is_short(home_domain):
    """"Thank my roommate for doing the dishes and ask them to take out the trash" as the thanks alone:
    with fewer speech steps than parts that report, the request is left out; said, it is done."""
    command = "Thank my roommate for doing the dishes and ask them to take out the trash."
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    assert left_out(home_domain, parts, acts('approach(roommate) say("Thank you for doing the dishes!")')) == [1]
    assert left_out(home_domain, parts, acts('approach(roommate) say("Thank you for doing the dishes!") '
                                             'ask("Could you take out the trash?")')) == []


def test_a_part_that_opens_with_a_kind_of_speech_asks_for_it(home_domain):
    """"... open the front door and welcome them": no keyword of the home's reads "welcome", yet the part
    asks to say something; where neither the translation nor the keywords say it, what anyone says."""
    parts = command_parts(home_domain, "Open the front door and welcome them.")
    program = acts("open(front_door) approach(guest_1)")
    assert left_out(home_domain, parts, program) == [1]
    _, added, _ = cover_clauses(home_domain, parts, program, 8, lambda text: acts("approach(guest_1)"))
    assert [str(a) for a in added] == ['say("Welcome!")']


def test_the_embedded_default_welcomes_the_guests_and_asks_for_the_trash(home_domain):
    """Through the embedded model: the welcome was never said, and the request was the thanks' place."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    welcome = pipeline.translate("When the guests arrive, open the front door and welcome them.").actions
    assert [a.name for a in welcome][-1] == "say" and "front_door" in welcome[0].args
    trash = [str(a) for a in pipeline.translate(
        "Thank my roommate for doing the dishes and ask them to take out the trash.").actions]
    assert trash == ["approach(roommate)", 'say("Thank you for doing the dishes!")', 'ask("Could you take out the trash?")']


def test_a_kind_of_speech_after_a_report_is_not_said_by_the_report(home_domain):
    """"Tell my roommate dinner is ready and thank them": one speech step says the report, and the
    thanks, which no keyword of the home's reads, are left out until said."""
    command = "Tell my roommate dinner is ready and thank them."
    mentions = resolver_for(home_domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(home_domain, command, mentions)]
    parts = command_parts(home_domain, command, said, mentions)
    assert left_out(home_domain, parts, acts('approach(roommate) say("Dinner is ready.")')) == [1]
    assert left_out(home_domain, parts, acts('approach(roommate) say("Dinner is ready.") say("Thank you!")')) == []


def test_a_command_that_only_speaks_and_speaks_keeps_no_step_on_what_it_never_names(home_domain):
    """The program speaks itself and the one part asks for nothing but speech: its steps on what the
    command never names go ("tell my roommate her keys are on the end table" as `approach(roommate)
    receive(groceries) say(...)`), but the way to a place ("tell everyone dinner is ready" in the
    living room); an unnamed person is no one to go to ("say that dinner is ready" as
    `approach(friend) say(...)`), and where nothing goes to whom the command names, the way to them
    comes before the speech ("remind my roommate ..." as `grab(phone) say(...)`)."""
    def steps(command, program):
        pipeline = Pipeline(home_domain, ScriptedLLM([program] * 4), config_from_options({"clauses": "on"}))
        result = pipeline.translate(command)
        return [str(a) for a in result.actions], [r.text for r in result.removed if "only for speech" in r.reason]

    assert steps("Tell my roommate that her keys are on the end table.",
                 'approach(roommate)\nreceive(groceries)\nsay("your keys are on the end table.")') == \
        (["approach(roommate)", 'say("Your keys are on the end table.")'], ["receive(groceries)"])
    assert steps("Remind my roommate to take out the trash.", 'grab(phone)\nsay("take out the trash.")') == \
        (["approach(roommate)", 'say("Don\'t forget to take out the trash.")'], ["grab(phone)"])
    assert steps("Say that dinner is ready.", 'approach(friend)\nsay("dinner is ready!")') == \
        (['say("Dinner is ready.")'], ["approach(friend)"])
    assert steps("Tell everyone dinner is ready.", 'move_to(living_room)\nsay("dinner is ready!")') == \
        (["move_to(living_room)", 'say("Dinner is ready.")'], [])
    # a part that asks for more than speech keeps its steps
    assert steps("Tell my roommate dinner is ready and bring her the groceries.",
                 'approach(roommate)\nsay("dinner is ready!")\ngrab(groceries)\ndeliver(groceries, roommate)')[1] == []


def test_an_entity_named_only_by_the_verb_is_the_other_entity_the_command_names(tmp_path):
    """A farm's "Feed the sheep some hay" names its chicken feed (`feed`) with the verb alone: the
    editor's `pick_up(feed) feed(sheep, feed)` feeds them the hay the command names. Where the feed
    is named as a thing too, or nothing else named fits, the steps stay."""
    from cas.domain.load import load_domain
    from cas.pipeline.coverage import unverbed
    from tests.user_domains import FARM, write_domain

    farm = load_domain(write_domain(tmp_path, FARM))

    def rebound_verb(command, program):
        mentions = resolver_for(farm).mentions(command)
        actions, turned = unverbed(farm, command, acts(program), mentions)
        return " ".join(map(str, actions)), [str(a) for a in turned]

    assert rebound_verb("Feed the sheep some hay.", "pick_up(feed) feed(sheep, feed)") == \
        ("pick_up(hay) feed(sheep, hay)", ["pick_up(hay)", "feed(sheep, hay)"])
    assert rebound_verb("Feed the hens the feed.", "pick_up(feed) feed(chickens, feed)")[1] == []
    assert rebound_verb("Feed the chickens.", "pick_up(feed) feed(chickens, feed)")[1] == []
    assert rebound_verb("Please water the orchard.", "go(orchard) water(orchard)")[1] == []
    llm = ScriptedLLM(["pick_up(feed)\nfeed(sheep, feed)"] * 4)
    result = Pipeline(farm, llm, config_from_options({"clauses": "on"})).translate("Feed the sheep some hay.")
    assert "feed(sheep, hay)" in [str(a) for a in result.actions]


def test_a_left_out_part_goes_before_a_step_only_later_parts_ask_for(tmp_path):
    """A farm's "Greet the customer and give her a dozen eggs" as `give(eggs, visitor)`: the greeting
    is left out, and its step goes before the giving, which only the later part asks for, though the
    customer it is given to is named first."""
    from cas.domain.load import load_domain
    from tests.user_domains import FARM, write_domain

    farm = load_domain(write_domain(tmp_path, FARM))
    command = "Greet the customer and give her a dozen eggs."
    parts = clauses_of(farm, command)
    assert insert_at(farm, acts("give(eggs, visitor)"), parts, 0) == 0
    llm = ScriptedLLM(["give(eggs, visitor)", 'tell(visitor, "Hello!")'])
    result = Pipeline(farm, llm, config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in result.actions][-2:] == ['tell(visitor, "Hello!")', "give(eggs, visitor)"]


def test_the_embedded_default_goes_to_whom_it_tells_and_takes_the_keys_to_the_car(home_domain):
    """Through the embedded model: a command that only speaks acts on nothing it never names, and keys
    taken to the car are placed in it."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    told = pipeline.translate("Tell my roommate that her keys are on the end table.")
    assert all(set(a.args) <= {"roommate"} for a in told.actions if a.name != "say")
    assert any(a.name == "say" for a in told.actions)
    keys = [str(a) for a in pipeline.translate("Take my keys to the car.").actions]
    assert "place(keys, car)" in keys


def test_the_embedded_default_does_not_put_back_what_it_gets(home_domain):
    """Through the embedded model: the candy got from the cabinets is not put back there, and closing
    the fridge moves nothing the command never names."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    candy = [str(a) for a in pipeline.translate("Open the cabinets in the living room and get the candy.").actions]
    assert "grab(candy)" in candy and "place(candy, living_room_cabinets)" not in candy
    fridge = [str(a) for a in pipeline.translate("Close the fridge door.").actions]
    assert "close(refrigerator)" in fridge and not any("groceries" in s for s in fridge)
