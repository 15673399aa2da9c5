"""Candidates and verifiers: the keyword reading, retrieval with entity substitution, each verifier,
and the pipeline choosing among candidates (scripted model for control flow)."""

from pathlib import Path

import pytest

from cas.domain.model import Example
from cas.errors import BadInputError
from cas.llm.registry import spec_options
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.candidates import Candidate, clauses, keyword_candidate, substitute_entities
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.verifiers import DEFAULT_WEIGHTS, choose, command_evidence, parse_weights, score


def acts(*texts):
    from cas.actions import parse_sequence

    return tuple(parse_sequence("\n".join(texts)))


def test_clauses_cut_at_connectives_and_punctuation():
    assert clauses("Turn off the lamp and vacuum the room, then wait.") == ["Turn off the lamp", "vacuum the room", "wait"]


@pytest.mark.parametrize("command, expected", [
    ("Turn off the bedroom lamp and vacuum the living room", ["deactivate(bedroom_lamp)", "vacuum(living_room)"]),
    ("Please switch on the living room lamp", ["activate(living_room_lamp)"]),
    ("Open the fridge, grab the soda and put it on the table", ["open(refrigerator)", "grab(soda)", "place(soda, table)"]),
    # a particle verb with its object between its parts, where the clause has no keyword of its own
    ("Vacuum the hallway and turn the bedroom lamp off", ["vacuum(hallway)", "deactivate(bedroom_lamp)"]),
    ("Switch the living room lamp on", ["activate(living_room_lamp)"]),
])
def test_keyword_reading_follows_every_clause(home_domain, command, expected):
    assert [str(a) for a in keyword_candidate(home_domain, command).actions] == expected


def test_a_keyword_phrase_matches_with_its_last_word_plural(home_domain):
    """ "tell stories" is the keyword "tell story"; a word alone is not read in the singular ("lights")."""
    from cas.pipeline.postprocess import postprocessor_for

    post = postprocessor_for(home_domain)
    assert post.keywords_at(["tell", "stories"], 0) == (2, ["tell story", "tellstory"])
    assert post.keywords_at(["lights"], 0) == (0, [])
    assert post.keywords_at(["light"], 0) == (1, ["light"])


def test_keyword_reading_resolves_a_pronoun_to_an_earlier_entity(home_domain):
    cand = keyword_candidate(home_domain, "Grab the phone and give it to my roommate")
    assert cand.actions == acts("grab(phone)", "deliver(phone, roommate)")


@pytest.fixture(scope="module")
def tabletop():
    from pathlib import Path

    from cas.domain.load import load_domain

    return load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml")


@pytest.fixture(scope="module")
def lab():
    from cas.domain.load import load_domain

    return load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "lab" / "lab.yaml")


@pytest.fixture(scope="module")
def ward():
    from cas.domain.load import load_domain

    return load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "ward" / "ward.yaml")


def reading(domain, command: str) -> list[str]:
    return [str(a) for a in keyword_candidate(domain, command).actions]


def test_a_verb_whose_longer_keyword_goes_on_past_its_object_is_read_as_that_one(tabletop):
    """The tabletop's "put" is `put_down` and "put ... on" is `stack`: "put the yellow block on the green
    block" is the second; where it cannot be bound ("put the white block back on the table": no block
    to stack on) the one-word keyword is read; and the verbs verifier reads the command the same way."""
    assert reading(tabletop, "Put the yellow block on the green block.") == ["stack(yellow_block, green_block)"]
    assert reading(tabletop, "Put the white block back on the table.") == ["put_down(white_block)"]
    assert reading(tabletop, "Lift the red block off the blue block.") == ["unstack(red_block, blue_block)"]
    ev = command_evidence(tabletop, "Put the yellow block on the green block.", ["yellow_block", "green_block"])
    assert ev.verb_actions == {"stack"}


def test_a_pronoun_object_stands_for_what_the_previous_clause_acted_on(tabletop, home_domain):
    # not the entity named last ("the blue one"): the red cube, which the first clause lifts
    assert reading(tabletop, "Lift the red cube off the blue one and put it on the green cube.") == \
        ["unstack(red_block, blue_block)", "stack(red_block, green_block)"]
    assert reading(home_domain, "Find my phone and bring it to me.") == ["find(phone)", "deliver(phone, user)"]


def test_a_pronoun_object_the_previous_step_s_thing_cannot_be_is_the_latest_entity_that_fits(lab):
    # the plates are no machine: "switch it on" starts the incubator
    assert reading(lab, "Put the culture plates in the incubator and switch it on.") == \
        ["put_in(plates, incubator)", "start(incubator)"]


def test_a_verb_that_ends_a_clause_naming_nothing_acts_on_the_latest_entity_that_fits(home_domain):
    from cas.domain.load import load_domain

    hotel = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "hotel" / "hotel.yaml")
    assert reading(hotel, "Go to room 205, knock, and say housekeeping.") == \
        ["navigate(room_205)", "knock(room_205)", "announce(housekeeping)"]
    assert reading(hotel, "Go to room 101 and knock.") == ["navigate(room_101)", "knock(room_101)"]
    # nothing named before that fits: no step
    assert reading(home_domain, "Grab the soda and vacuum.") == ["grab(soda)"]


def test_where_a_thing_comes_from_is_the_last_entity_a_step_takes(home_domain, ward):
    # "take ... to" leaves the sample at the lab, not at room 101, where it comes from
    assert reading(ward, "Take the blood sample from room 101 to the lab.") == ["drop_off(sample, lab)"]
    assert reading(home_domain, "Take the leftovers out of the fridge and put them on the table.")[-1] == \
        "place(leftovers, table)"
    # a source still fills what nothing else fits
    assert reading(ward, "Bring the sample from the lab.") == ["drop_off(sample, lab)"]


@pytest.mark.parametrize("command, expected", [
    ("Before you vacuum the hallway, close the front door.", [1, 0]),
    ("Return to the dock after putting the buffer away.", [1, 0]),
    ("Wash the cup and dry it after you rinse it, then leave.", [0, 2, 1, 3]),
    # the order of the words where neither opens a clause in that way
    ("After clearing table one, bring the soup.", [0, 1]),
    ("Go to the kitchen. After you grab the cup, come back.", [0, 1, 2]),
    ("Put the cup down before the plate and go.", [0, 1]),
    ("Before bed.", [0]),
])
def test_clause_order_reads_before_and_after(command, expected):
    from cas.pipeline.candidates import clause_order

    assert clause_order(command) == expected


def test_the_keyword_reading_does_the_clauses_in_the_order_they_happen(home_domain, lab):
    assert reading(home_domain, "Before you vacuum the hallway, close the front door.") == \
        ["close(front_door)", "vacuum(hallway)"]
    assert reading(lab, "Return to the charging station after putting the buffer in the freezer.") == \
        ["put_in(buffer, freezer)", "go_to(dock)"]
    # the -ing form after "after" is the verb
    assert reading(home_domain, "After wiping the table, put the clean dishes in the cupboard.") == \
        ["wipe(table)", "place(clean_dishes, kitchen_cabinets)"]


def test_a_clause_that_leaves_the_verb_out_repeats_the_previous_one_with_its_entities(tabletop, home_domain):
    assert reading(tabletop, "Put the yellow block on the green block and the blue block on the yellow block.") == \
        ["stack(yellow_block, green_block)", "stack(blue_block, yellow_block)"]
    assert reading(home_domain, "Vacuum the bedroom, then the hallway.") == ["vacuum(bedroom)", "vacuum(hallway)"]
    # a clause that says more than entities and prepositions is no such clause
    assert reading(home_domain, "Find my phone, it's probably in the kitchen.") == ["find(phone)"]
    # the opposite particle after its entities asks for the opposite action (round 24: "turn the radio
    # off and the compressor on" turned both off), read from the domain's descriptions
    assert reading(home_domain, "Turn the bedroom lamp off and the living room lamp on.") == \
        ["deactivate(bedroom_lamp)", "activate(living_room_lamp)"]
    assert reading(home_domain, "Put the phone on the desk and the keys on the table.") == \
        ["place(phone, desk)", "place(keys, table)"]  # "on" before what it is on: a place, no particle


def test_a_verb_cut_from_what_it_takes_at_and_is_completed_by_the_clause_after(home_domain):
    """"Give the chips | and the soda to my friend": the first clause cannot bind `deliver` alone; with the
    second clause's entities it does, and the step is done for the soda (of the chips' kind) too, so the
    verifiers score the program coordination would make."""
    assert reading(home_domain, "Give the chips and the soda to my friend.") == \
        ["deliver(chips, friend)", "deliver(soda, friend)"]
    from pathlib import Path

    from cas.domain.load import load_domain

    lab = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "lab" / "lab.yaml")
    assert reading(lab, "Put the buffer and the sample rack in the freezer.") == \
        ["put_in(buffer, freezer)", "put_in(sample_rack, freezer)"]


def test_keyword_reading_says_what_the_speech_verb_reports(home_domain):
    """The report is what is said, after its addressee, and what it names is not acted on."""
    cand = keyword_candidate(home_domain, "Find your roommate and tell them they have a phone call")
    assert [str(a) for a in cand.actions] == ["find(roommate)", 'say("they have a phone call")']
    cand = keyword_candidate(home_domain, "Tell my roommate that the soda is in the fridge")
    assert [str(a) for a in cand.actions] == ['say("the soda is in the fridge")']
    cand = keyword_candidate(home_domain, "Let my roommate know the taxi arrives in 10 minutes")
    assert [str(a) for a in cand.actions] == ['say("the taxi arrives in 10 minutes")']
    # a keyword inside what is said is not the clause's verb
    cand = keyword_candidate(home_domain, "Tell my roommate that I will close the door")
    assert [str(a) for a in cand.actions] == ['say("i will close the door")']


def test_substitution_swaps_entities_of_the_same_type_only(home_domain):
    neighbour = acts("move_to(kitchen)", "grab(phone)", 'say("hi")')
    out = substitute_entities(home_domain, neighbour, ["bathroom", "roommate"])
    assert out == acts("move_to(bathroom)", "grab(phone)", 'say("hi")')  # no item named: phone stays


def evidence(domain, command, entities):
    return command_evidence(domain, command, entities)


def test_verbs_verifier_penalises_the_opposite_action(home_domain):
    ev = evidence(home_domain, "Turn off the bedroom lamp", ["bedroom_lamp"])
    right = score(home_domain, ev, Candidate("a", acts("deactivate(bedroom_lamp)")), DEFAULT_WEIGHTS)
    wrong = score(home_domain, ev, Candidate("b", acts("activate(bedroom_lamp)")), DEFAULT_WEIGHTS)
    assert right["verbs"] == 1.0 and wrong["verbs"] == 0.0
    assert right["total"] > wrong["total"]


def test_speech_verifier_flags_an_echo_of_the_command(home_domain):
    ev = evidence(home_domain, "Bring me a soda from the kitchen", ["soda", "kitchen"])
    echo = Candidate("a", acts('say("Bring me a soda from the kitchen")'))
    assert score(home_domain, ev, echo, DEFAULT_WEIGHTS)["speech"] == 0.0
    other = Candidate("b", acts('say("Here is your soda")'))
    assert score(home_domain, ev, other, DEFAULT_WEIGHTS)["speech"] == 1.0


def test_asked_verifier_flags_speech_where_every_clause_asks_for_a_silent_action(home_domain):
    """"Vacuum the kitchen and turn off the lamp": every clause names an action that says nothing, so a
    program that speaks says what no one asked. A clause with no keyword ("greet the guests"), a speech
    keyword or a report leaves speech free."""
    weights = {"asked": 1.0}
    talk = Candidate("a", acts("vacuum(kitchen)", 'say("done")'))
    quiet = Candidate("b", acts("vacuum(kitchen)"))
    for command, silent in (("Vacuum the kitchen and turn off the bedroom lamp.", True),
                            ("Vacuum the kitchen and greet the guests.", False),
                            ("Vacuum the kitchen and tell my roommate.", False)):
        ev = command_evidence(home_domain, command, ["kitchen"])
        assert ev.silent is silent, command
        assert score(home_domain, ev, talk, weights)["asked"] == (0.0 if silent else 1.0)
        assert score(home_domain, ev, quiet, weights)["asked"] == 1.0
    reported = command_evidence(home_domain, "Vacuum the kitchen.", ["kitchen"], reports=[["it", "is", "clean"]])
    assert not reported.silent
    assert DEFAULT_WEIGHTS["asked"] > 0 and parse_weights("speech=1")["asked"] == 0  # on in the generic default only


def test_a_keyword_whose_parts_have_a_possessive_between_binds_what_it_points_back_to():
    """"take their order": no keyword "take" alone, so not the "order" after it; "their" stands for
    the table the clause before named."""
    from pathlib import Path

    from cas.domain.load import load_domain

    restaurant = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "restaurant" / "restaurant.yaml")
    assert reading(restaurant, "Seat the guests at table one and take their order.") == \
        ["seat(guest, table_1)", "take_order(table_1)"]
    # nothing to point back to: no step
    assert reading(restaurant, "Greet the guests and take their order.") == ["greet(guest)"]


def test_speech_leaves_out_whom_it_is_said_to():
    """"Remind the patient in room 102 to drink some water" says "drink some water", not the patient's room."""
    from pathlib import Path

    from cas.domain.load import load_domain

    ward = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "ward" / "ward.yaml")
    assert reading(ward, "Remind the patient in room 102 to drink some water.") == ['speak("drink some water")']
    assert reading(ward, "Announce that visiting hours are over.") == ['speak("visiting hours are over")']
    # nothing after whom: the clause's words still make the step
    # nothing to tell but that the step before is done (cas.pipeline.done)
    assert reading(ward, "Find the doctor, then tell the nurse.") == ["find(doctor)", 'speak("I have found the doctor")']


def test_order_verifier_scores_steps_in_the_command_s_order_of_clauses():
    from pathlib import Path

    from cas.domain.load import load_domain

    ward = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "ward" / "ward.yaml")
    command = "Go to the supply room and get a blanket."
    ev = command_evidence(ward, command, ["supply_room", "blanket"])
    assert score(ward, ev, Candidate("a", acts("pick(blanket)", "navigate(supply_room)")), {"order": 1.0})["order"] == 0.0
    assert score(ward, ev, Candidate("b", acts("navigate(supply_room)", "pick(blanket)")), {"order": 1.0})["order"] == 1.0
    # a step of the second clause's action on another entity is not the clause's step
    later = "Take the blanket to room 102, then go to the nurses station."
    ev = command_evidence(ward, later, ["blanket", "room_102", "nurses_station"])
    program = acts("pick(blanket)", "navigate(room_102)", "drop_off(blanket, room_102)", "navigate(nurses_station)")
    assert score(ward, ev, Candidate("c", program), {"order": 1.0})["order"] == 1.0
    # "before" or "after" opening a clause tells the steps in another order than the words (`clause_order`)
    ev = command_evidence(ward, "Before you go to the supply room, get a blanket.", ["supply_room", "blanket"])
    assert score(ward, ev, Candidate("d", acts("pick(blanket)", "navigate(supply_room)")), {"order": 1.0})["order"] == 1.0
    assert score(ward, ev, Candidate("e", acts("navigate(supply_room)", "pick(blanket)")), {"order": 1.0})["order"] == 0.0
    ev = command_evidence(ward, "Go to the supply room after picking up the blanket.", ["supply_room", "blanket"])
    assert score(ward, ev, Candidate("f", acts("navigate(supply_room)", "pick(blanket)")), {"order": 1.0})["order"] == 0.0
    # elsewhere such a word leaves the order neutral
    ev = command_evidence(ward, "Go to the supply room and get a blanket first.", ["supply_room", "blanket"])
    assert score(ward, ev, Candidate("g", acts("pick(blanket)", "navigate(supply_room)")), {"order": 1.0})["order"] == 1.0
    assert DEFAULT_WEIGHTS["order"] > 0 and parse_weights("speech=1")["order"] == 0


def test_sources_verifier_flags_a_thing_left_where_the_command_says_it_comes_from(home_domain):
    """"from the kitchen" says where the soda comes from: a program that places it there scores 0; an
    entity also named otherwise ("... back on the table") is no source only."""
    from cas.pipeline.resolve import resolver_for
    from cas.pipeline.wording import only_after

    command = "Get the soda from the kitchen and put it on the table."
    sources = only_after(command, resolver_for(home_domain).mentions(command), "from")
    assert sources == ["kitchen"]
    ev = command_evidence(home_domain, command, ["soda", "kitchen", "table"], sources=sources)
    assert score(home_domain, ev, Candidate("a", acts("grab(soda)", "place(soda, kitchen)")), {"sources": 1.0})["sources"] == 0.0
    assert score(home_domain, ev, Candidate("b", acts("grab(soda)", "place(soda, table)")), {"sources": 1.0})["sources"] == 1.0
    both = "Take the cup from the table and put it back on the table."
    assert only_after(both, resolver_for(home_domain).mentions(both), "from") == []
    assert DEFAULT_WEIGHTS["sources"] > 0 and parse_weights("speech=1")["sources"] == 0


def test_reports_verifier_scores_how_fully_the_report_is_said(home_domain):
    """What the command reports, said in full, beats it shortened or said by one word; a program that
    says nothing scores 0 and a command that reports nothing leaves every program at 1."""
    command = "Tell my roommate the package in room 101 has arrived"
    ev = command_evidence(home_domain, command, ["roommate"], reports=[["the", "package", "in", "room", "101", "has", "arrived"]])
    weights = {"reports": 1.0}
    full = score(home_domain, ev, Candidate("a", acts("approach(roommate)", 'say("the package in room 101 has arrived")')), weights)
    short = score(home_domain, ev, Candidate("b", acts('say("the package has arrived")')), weights)
    word = score(home_domain, ev, Candidate("c", acts('say("arrived")')), weights)
    mute = score(home_domain, ev, Candidate("d", acts("approach(roommate)")), weights)
    assert full["reports"] == 1.0 > short["reports"] > word["reports"] > mute["reports"] == 0.0
    plain = command_evidence(home_domain, "Vacuum the kitchen", ["kitchen"])
    assert score(home_domain, plain, Candidate("e", acts("vacuum(kitchen)")), weights)["reports"] == 1.0
    assert DEFAULT_WEIGHTS["reports"] > 0  # on where a spec names no weights (the generic default)
    assert parse_weights("speech=1")["reports"] == 0  # off where a domain's default names its own


def test_entities_and_repeats_verifiers(home_domain):
    ev = evidence(home_domain, "Turn off the bedroom lamp and vacuum the living room", ["bedroom_lamp", "living_room"])
    half = score(home_domain, ev, Candidate("a", acts("deactivate(bedroom_lamp)", "deactivate(bedroom_lamp)")), DEFAULT_WEIGHTS)
    full = score(home_domain, ev, Candidate("b", acts("deactivate(bedroom_lamp)", "vacuum(living_room)")), DEFAULT_WEIGHTS)
    assert half["entities"] == 0.5 and full["entities"] == 1.0
    assert half["repeats"] == 0.5 and full["repeats"] == 1.0


def test_whom_a_report_is_said_to_is_dealt_with_by_saying_it():
    """"Tell the nurse that the patient in room 102 is awake": `speak(...)`, which takes no addressee,
    uses the nurse for `entities` (the search for her comes after the choice); a program that says
    nothing does not."""
    from cas.domain.load import load_domain
    from cas.pipeline.reported import reported_speech
    from cas.pipeline.resolve import resolver_for

    ward = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "ward" / "ward.yaml")
    command = "Tell the nurse that the patient in room 102 is awake."
    reports = reported_speech(ward, command, resolver_for(ward).mentions(command))
    assert [r.addressed for r in reports] == [("nurse",)]
    ev = command_evidence(ward, command, ["nurse"], addressed=reports[0].addressed)
    said = score(ward, ev, Candidate("a", acts('speak("the patient in room 102 is awake")')), DEFAULT_WEIGHTS)
    silent = score(ward, ev, Candidate("b", acts("navigate(room_102)")), DEFAULT_WEIGHTS)
    assert said["entities"] == 1.0 and silent["entities"] == 0.0
    assert score(ward, command_evidence(ward, command, ["nurse"]), Candidate("a", acts('speak("hi")')),
                 DEFAULT_WEIGHTS)["entities"] == 0.0  # without whom it is said to, as before


def test_executable_verifier_uses_the_pddl_model(home_domain):
    ev = evidence(home_domain, "Vacuum the kitchen", ["kitchen"])
    ok = score(home_domain, ev, Candidate("a", acts("vacuum(kitchen)")), {"executable": 1.0})
    assert ok["executable"] == 1.0


def test_choose_prefers_the_keyword_reading_then_the_earlier_candidate_on_ties(home_domain):
    ev = evidence(home_domain, "Vacuum the kitchen", ["kitchen"])
    same = [Candidate("model", acts("vacuum(kitchen)")), Candidate("model@2", acts("vacuum(kitchen)"))]
    best, scored = choose(home_domain, ev, same, DEFAULT_WEIGHTS)
    assert best == 0 and all("total" in c.scores for c in scored)
    # what the command's own words make wins where the verifiers cannot tell the two apart
    pair = [Candidate("model", acts("vacuum(kitchen)", "wait()")), Candidate("keywords", acts("vacuum(kitchen)"))]
    assert choose(home_domain, ev, pair, {"entities": 1.0})[0] == 1
    # the same program from both: the earlier
    same = [Candidate("model", acts("vacuum(kitchen)")), Candidate("keywords", acts("vacuum(kitchen)"))]
    assert choose(home_domain, ev, same, DEFAULT_WEIGHTS)[0] == 0


def test_of_equal_totals_the_one_that_does_the_command_s_verb_wins():
    """"Wait at the nurses station": the model's `navigate(nurses_station)` names the place (entities 1,
    verbs 0), the keyword reading's `wait()` does the verb (entities 0, verbs 1); the totals are equal,
    and the verb wins (the way to places then adds the way there)."""
    from pathlib import Path

    from cas.domain.load import load_domain

    ward = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "ward" / "ward.yaml")
    ev = command_evidence(ward, "Wait at the nurses station.", ["nurses_station"])
    pair = [Candidate("model", acts("navigate(nurses_station)")), Candidate("keywords", acts("wait()"))]
    best, scored = choose(ward, ev, pair, DEFAULT_WEIGHTS)
    assert scored[0].scores["total"] == scored[1].scores["total"] and best == 1
    # where `verbs` is not weighted (the home and VirtualHome defaults), the earlier one, as before
    assert choose(ward, ev, pair, {"entities": 1.0})[0] == 0


def test_pipeline_replaces_a_wrong_model_answer_by_the_keyword_reading(home_domain):
    llm = ScriptedLLM(lambda p: "activate(bedroom_lamp)\n\n")
    cfg = PipelineConfig(generators=("model", "keywords"))
    result = Pipeline(home_domain, llm, cfg).translate("Turn off the bedroom lamp and vacuum the living room")
    assert [str(a) for a in result.actions] == ["deactivate(bedroom_lamp)", "vacuum(living_room)"]
    assert result.chosen == "keywords"
    assert [c["source"] for c in result.candidates] == ["model", "keywords"]


def test_pipeline_keeps_a_good_model_answer(home_domain):
    llm = ScriptedLLM(lambda p: "deactivate(bedroom_lamp)\nvacuum(living_room)\n\n")
    cfg = PipelineConfig(generators=("model", "keywords"))
    result = Pipeline(home_domain, llm, cfg).translate("Turn off the bedroom lamp and vacuum the living room")
    assert result.chosen == "model"


def test_edit_mode_shows_one_neighbour_per_call_and_offers_its_entities(home_domain):
    pool = [Example("Go to the kitchen and grab the phone", acts("move_to(kitchen)", "grab(phone)")),
            Example("Vacuum the bathroom", acts("vacuum(bathroom)"))]
    llm = ScriptedLLM(lambda p: "grab(phone)\n\n")
    cfg = PipelineConfig(mode="edit", model_candidates=2)
    result = Pipeline(home_domain, llm, cfg, examples=pool).translate("Grab the phone in the kitchen")
    assert len(llm.prompts) == 2
    assert llm.prompts[0].startswith('Task: "Go to the kitchen and grab the phone"')  # nearest first
    assert "Vacuum the bathroom" in llm.prompts[1] and "grab the phone" not in llm.prompts[1].split("Your task")[0]
    assert "The actions available" not in llm.prompts[0]
    assert "bathroom" in llm.params[1].grammar  # the neighbour's entity is offered to the grammar
    assert [c["source"] for c in result.candidates] == ["model", "model@2"]


def test_options_from_a_model_spec():
    cfg = config_from_options({"mode": "edit", "generators": "model,retrieval", "candidates": "2",
                               "verifiers": "entities=2,verbs"})
    assert cfg.mode == "edit" and cfg.generators == ("model", "retrieval") and cfg.model_candidates == 2
    assert dict(cfg.verifier_weights)["entities"] == 2.0 and dict(cfg.verifier_weights)["speech"] == 0.0
    with pytest.raises(BadInputError):
        config_from_options({"generators": "oracle"})
    with pytest.raises(BadInputError):
        parse_weights("likelihood=1")
    with pytest.raises(BadInputError):
        config_from_options({"candidates": "many"})


def test_a_domain_names_what_default_means():
    from cas.domain.load import parse_domain
    from cas.errors import DomainError
    from cas.pipeline.pipeline import resolve_default

    text = """
name: tiny
default_model: smollm2+mode=edit+examples=home-examples
types: {room: null}
entities: {room: [kitchen]}
actions:
  move_to: {description: move, params: [{name: to, types: [room]}], keywords: [go]}
"""
    domain = parse_domain(text)
    assert domain.default_model == "smollm2+mode=edit+examples=home-examples"
    assert resolve_default("default", domain) == "smollm2+mode=edit+examples=home-examples"
    assert resolve_default("default+shots=2", domain).endswith("+shots=2")
    assert resolve_default("gemma3-270m", domain) == "gemma3-270m"
    # a domain that names none: the embedded default with the generic repairs, the spec's options winning
    bare = parse_domain(text.replace("default_model: smollm2+mode=edit+examples=home-examples\n", ""))
    assert bare.default_model is None
    assert resolve_default("default", bare) == "default+clauses=on+opposites=on+generators=model,keywords,template"
    cfg = config_from_options(spec_options(resolve_default("default+clauses=off+generators=model", bare))[1])
    assert cfg.clauses is False and cfg.opposites is True and cfg.generators == ("model",)
    assert resolve_default("smollm2", bare) == "smollm2"
    with pytest.raises(DomainError, match="default_model"):
        parse_domain(text.replace("default_model: smollm2+mode=edit+examples=home-examples", "default_model: 5"))


@pytest.mark.model
def test_real_model_with_keyword_candidates_keeps_every_clause(home_domain):
    from cas.llm.registry import get_llm

    cfg = PipelineConfig(generators=("model", "keywords"))
    result = Pipeline(home_domain, get_llm("smollm2", use_cache=False), cfg).translate(
        "Turn off the bedroom lamp and vacuum the living room")
    names = [a.name for a in result.actions]
    assert "deactivate" in names and "vacuum" in names and "activate" not in names
    assert {c["source"] for c in result.candidates} == {"model", "keywords"}


def test_consensus_picks_the_program_most_like_the_others(home_domain):
    from cas.pipeline.verifiers import consensus

    a = Candidate("model", acts("grab(phone)", 'say("hi")'))
    b = Candidate("retrieval@1", acts("grab(phone)", 'say("hello")', "vacuum(kitchen)"))
    c = Candidate("retrieval@2", acts("grab(phone)", 'say("hey")'))
    d = Candidate("retrieval@3", acts("vacuum(bathroom)"))
    agreement = consensus(home_domain, [a, b, c, d])
    assert agreement[0] == agreement[2] > agreement[1] > agreement[3]  # free text equal: a and c agree fully
    ev = evidence(home_domain, "Grab the phone and greet", ["phone"])
    best, scored = choose(home_domain, ev, [d, b, a, c], {"consensus": 1.0})
    assert scored[best].source == "model" and "consensus" in scored[best].scores


def test_a_settled_consensus_skips_the_last_edit(home_domain):
    """With consensus alone, two equal edits of three decide the choice: the third is not generated, and
    the answer is the one all three would give, whatever the third says."""
    from cas.pipeline.verifiers import settled

    pool = [Example(f"Put the {x} in the fridge", tuple(acts(f"grab({x})", f"place({x}, refrigerator)")))
            for x in ("soda", "cake", "pie")]
    same, other = "grab(apple)\nplace(apple, refrigerator)", "vacuum(kitchen)"
    cfg = config_from_options({"mode": "edit", "candidates": "3", "verifiers": "consensus=1"})
    for third in (other, same):
        llm = ScriptedLLM([same, same, third])
        result = Pipeline(home_domain, llm, cfg, examples=pool).translate("Put the apple in the fridge")
        assert len(llm.prompts) == 2 and [str(a) for a in result.actions] == ["grab(apple)", "place(apple, refrigerator)"]
    split = ScriptedLLM([same, other, same])  # the first two differ: the third is needed, and decides
    assert [str(a) for a in Pipeline(home_domain, split, cfg, examples=pool).translate("Put the apple in the fridge").actions] == [
        "grab(apple)", "place(apple, refrigerator)"]
    assert len(split.prompts) == 3
    # another verifier weighted: nothing is settled early
    weighted = config_from_options({"mode": "edit", "candidates": "3", "verifiers": "consensus=1,entities=1"})
    llm = ScriptedLLM([same, same, other])
    Pipeline(home_domain, llm, weighted, examples=pool).translate("Put the apple in the fridge")
    assert len(llm.prompts) == 3
    one = Candidate("model", acts("vacuum(kitchen)"))
    assert settled(home_domain, {"consensus": 1.0}, [one], 2) and not settled(home_domain, {"consensus": 1.0}, [], 1)
    # `settle`: the same stop with the neighbours' vote weighted too (no longer exact, so a setting)
    for settle, calls in (("on", 2), ("off", 3)):
        voted = config_from_options({"mode": "edit", "candidates": "3", "verifiers": "consensus=1,neighbours=1",
                                     "settle": settle})
        llm = ScriptedLLM([same, same, other])
        Pipeline(home_domain, llm, voted, examples=pool).translate("Put the apple in the fridge")
        assert len(llm.prompts) == calls
    assert not settled(home_domain, {"neighbours": 1.0}, [one, one], 3, agreement=True)  # no consensus: never


def test_the_neighbours_vote_for_the_edit_most_like_their_programs(home_domain):
    """Two edits disagree (consensus ties, so the first would be taken); the neighbours' programs, with
    the command's entities swapped in, side with the second, and outvote the order."""
    pool = [Example(f"Put the {x} in the fridge and close it", tuple(acts(f"grab({x})", "open(refrigerator)",
                                                                         f"place({x}, refrigerator)", "close(refrigerator)")))
            for x in ("soda", "cake")]
    short, full = "grab(apple)", "grab(apple)\nopen(refrigerator)\nplace(apple, refrigerator)\nclose(refrigerator)"
    command = "Put the apple in the fridge and close it"
    alone = config_from_options({"mode": "edit", "candidates": "2", "verifiers": "consensus=1"})
    voted = config_from_options({"mode": "edit", "candidates": "2", "verifiers": "consensus=1,neighbours=1"})
    assert Pipeline(home_domain, ScriptedLLM([short, full]), alone, examples=pool).translate(command).chosen == "model"
    result = Pipeline(home_domain, ScriptedLLM([short, full]), voted, examples=pool).translate(command)
    assert result.chosen == "model@2" and [c["scores"]["neighbours"] for c in result.candidates] == [0.4, 1.0]
    no_voters = command_evidence(home_domain, command, ["apple", "refrigerator"])
    assert score(home_domain, no_voters, Candidate("model", acts(short)), {"neighbours": 1.0})["neighbours"] == 1.0


def test_the_states_vote_scores_the_final_state_each_neighbour_would_grant(home_domain):
    """`states`: a candidate scores the mean final-state similarity it gets with each neighbour's
    simulated program as the reference. A different order that reaches the same state agrees fully; one
    that stops short of the neighbours' state scores less; without neighbours it is neutral."""
    from cas.pipeline.verifiers import state_agreement

    full = acts("grab(apple)", "open(refrigerator)", "place(apple, refrigerator)", "close(refrigerator)")
    reordered = Candidate("model", acts("open(refrigerator)", "grab(apple)", "place(apple, refrigerator)", "close(refrigerator)"))
    short = Candidate("model@2", acts("grab(apple)"))
    agreement = state_agreement(home_domain, [reordered, short], [full])
    assert agreement[0] == 1.0 and agreement[1] < 1.0
    assert state_agreement(home_domain, [reordered, short], []) == [1.0, 1.0]
    pool = [Example(f"Put the {x} in the fridge and close it", tuple(acts(f"grab({x})", "open(refrigerator)",
                                                                         f"place({x}, refrigerator)", "close(refrigerator)")))
            for x in ("soda", "cake")]
    cfg = config_from_options({"mode": "edit", "candidates": "2", "verifiers": "states=1"})
    llm = ScriptedLLM(["grab(apple)", "open(refrigerator)\ngrab(apple)\nplace(apple, refrigerator)\nclose(refrigerator)"])
    result = Pipeline(home_domain, llm, cfg, examples=pool).translate("Put the apple in the fridge and close it")
    assert result.chosen == "model@2" and [c["scores"]["states"] for c in result.candidates][1] == 1.0


def test_more_voters_than_edits_hear_more_neighbours(home_domain):
    """`voters`: the vote hears the k nearest neighbours' programs, not only the ones the edits were
    made from. Here the two nearest (edited) neighbours side with the short edit, the three after them
    with the full one, so five voters outvote two."""
    near = [Example(f"Put the {x} in the fridge and close it", tuple(acts(f"grab({x})"))) for x in ("soda", "cake")]
    far = [Example(f"Store the {x} in the fridge", tuple(acts(f"grab({x})", "open(refrigerator)", f"place({x}, refrigerator)",
                                                               "close(refrigerator)"))) for x in ("pie", "milk", "juice")]
    short, full = "grab(apple)", "grab(apple)\nopen(refrigerator)\nplace(apple, refrigerator)\nclose(refrigerator)"
    command = "Put the apple in the fridge and close it"
    chosen = {}
    for voters in ("0", "5"):
        cfg = config_from_options({"mode": "edit", "candidates": "2", "verifiers": "neighbours=1", "voters": voters})
        llm = ScriptedLLM([short, full])
        chosen[voters] = Pipeline(home_domain, llm, cfg, examples=far + near).translate(command).chosen
        assert len(llm.prompts) == 2  # voters cost no model call
    assert chosen == {"0": "model", "5": "model@2"}
    with pytest.raises(BadInputError):
        PipelineConfig(voters=-1)


def test_a_pool_smaller_than_the_edits_gives_one_edit_per_example(home_domain):
    """Five voters and three edits asked of a two-example pool: both examples are edited, none invented."""
    pool = [Example(f"Put the {x} in the fridge", tuple(acts(f"grab({x})", f"place({x}, refrigerator)"))) for x in ("soda", "cake")]
    cfg = config_from_options({"mode": "edit", "candidates": "3", "verifiers": "consensus=1,neighbours=1", "voters": "5"})
    llm = ScriptedLLM(["grab(apple)", "vacuum(kitchen)", "grab(apple)"])
    Pipeline(home_domain, llm, cfg, examples=pool).translate("Put the apple in the fridge")
    assert len(llm.prompts) == 2 and "cake" in llm.prompts[0] + llm.prompts[1] and "soda" in llm.prompts[0] + llm.prompts[1]


def test_a_verb_whose_actions_cannot_take_the_clause_s_entities_is_read_as_the_kin_that_can(tmp_path):
    """"bring it to reception" where `bring` only gives to a person: the action that takes the same
    thing and the place (`put_down`); only where it uses everything the clause names."""
    from cas.domain.load import load_domain

    path = tmp_path / "desk.yaml"
    path.write_text("""name: desk
types: {location: null, person: null, object: null}
entities: {location: [mailroom, reception], person: [alice], object: [package]}
actions:
  goto: {params: [{name: where, types: [location]}], keywords: [go to]}
  grasp: {params: [{name: what, types: [object]}], keywords: [pick up]}
  deliver: {params: [{name: what, types: [object]}, {name: who, types: [person]}], keywords: [bring, give]}
  put_down: {params: [{name: what, types: [object]}, {name: where, types: [location]}], keywords: [leave]}
""")
    desk = load_domain(path)
    assert reading(desk, "Pick up the package and bring it to reception.") == ["grasp(package)", "put_down(package, reception)"]
    assert reading(desk, "Bring the package to Alice.") == ["deliver(package, alice)"]  # the verb's own action
    assert reading(desk, "Bring Alice to reception.") == []  # no kin takes a person and a place
    # where the thing comes from is no parameter of the kin: it takes the thing and where it is sent
    assert reading(desk, "Bring the package from the mailroom to reception.") == ["put_down(package, reception)"]
    assert reading(desk, "Bring the package from the mailroom.") == ["grasp(package)"]
    # the verb cut from the place at "and": the kin takes each thing and the place the next clause names
    path.write_text(path.read_text().replace("object: [package]", "object: [package, letter]"))
    desk = load_domain(path)
    assert reading(desk, "Bring the package and the letter to reception.") == \
        ["put_down(package, reception)", "put_down(letter, reception)"]


def test_a_pronoun_for_a_person_taken_to_a_place_is_read_as_the_one_action_that_takes_both(tmp_path):
    """"Find the intern and bring her to the meeting room" where `bring` gives things to people: the
    one action that takes a person and a place (`escort`); none where two could, or none does."""
    from cas.domain.load import load_domain

    text = """name: floor
types: {place: null, person: null, item: null}
entities: {place: [meeting_room, kitchen], person: [intern], item: [coffee]}
actions:
  find: {params: [{name: who, types: [person]}], keywords: [find]}
  pick_up: {params: [{name: what, types: [item]}], keywords: [take, pick up]}
  give: {params: [{name: what, types: [item]}, {name: who, types: [person]}], keywords: [bring, give]}
  drop_off: {params: [{name: what, types: [item]}, {name: at, types: [place]}], keywords: [leave]}
  escort: {params: [{name: who, types: [person]}, {name: to, types: [place]}], keywords: [escort]}
"""
    path = tmp_path / "floor.yaml"
    path.write_text(text)
    floor = load_domain(path)
    assert reading(floor, "Find the intern and bring her to the meeting room.") == \
        ["find(intern)", "escort(intern, meeting_room)"]
    assert reading(floor, "Find the intern and take her to the kitchen.") == ["find(intern)", "escort(intern, kitchen)"]
    assert reading(floor, "Pick up the coffee and bring it to the kitchen.") == \
        ["pick_up(coffee)", "drop_off(coffee, kitchen)"]  # a thing: the same-object kin, as before
    path.write_text(text + "  wait_with: {params: [{name: who, types: [person]}, {name: at, types: [place]}], keywords: [wait]}\n")
    assert reading(load_domain(path), "Find the intern and bring her to the meeting room.") == ["find(intern)"]


def test_a_verb_whose_actions_take_other_things_or_none_is_the_one_action_that_takes_what_the_clause_names():
    """The restaurant's "take ... to" seats a person: "take a coffee to the window table" is the one
    action that takes a drink and a table (`serve`), and so is "a wine to the window table" where the
    verb was cut off at "and"; a person is still seated."""
    from pathlib import Path

    from cas.domain.load import load_domain

    restaurant = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "restaurant" / "restaurant.yaml")
    assert reading(restaurant, "Take a coffee to the window table.") == ["serve(coffee, window_table)"]
    assert reading(restaurant, "Take a coffee and a wine to the window table.") == ["serve(wine, window_table)"]
    assert reading(restaurant, "Take the guests to table one.") == ["seat(guest, table_1)"]
    assert reading(restaurant, "Don't take a coffee to the window table.") == []


def test_a_thing_no_action_can_give_where_the_clause_says_is_fetched(tmp_path):
    """"bring a coffee to the manager" where only tables are served: `pick_up(coffee)`, not nothing; a
    clause that names the thing alone ("put the coffee") still waits for the next to complete it."""
    from cas.domain.load import load_domain

    path = tmp_path / "cafe.yaml"
    path.write_text("""name: cafe
types: {table: null, person: null, drink: null}
entities: {table: [table_1], person: [manager], drink: [coffee, tea]}
actions:
  pick_up: {params: [{name: what, types: [drink]}], keywords: [pick up, fetch]}
  serve: {params: [{name: what, types: [drink]}, {name: at, types: [table]}], keywords: [bring, serve, put]}
""")
    cafe = load_domain(path)
    assert reading(cafe, "Bring a coffee to the manager.") == ["pick_up(coffee)"]
    assert reading(cafe, "Bring a coffee to table 1.") == ["serve(coffee, table_1)"]
    assert reading(cafe, "Put the coffee and the tea on table 1.") == ["serve(coffee, table_1)", "serve(tea, table_1)"]


def test_a_pronoun_s_place_is_never_where_the_command_says_the_thing_comes_from():
    """"Grab the package from the mail room and put it on Ben's desk": the mail room is where the
    package comes from, so no later step leaves it there (the one that takes the package and Ben does)."""
    from cas.domain.load import load_domain

    office = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "office" / "office.yaml")
    assert reading(office, "Grab the package from the mail room and put it on Ben's desk.") == \
        ["pick_up(package)", "give(package, ben)"]
    assert reading(office, "Grab the package from the mail room and put it in the meeting room.") == \
        ["pick_up(package)", "drop_off(package, meeting_room)"]
    # a place named otherwise still is the pronoun's
    assert reading(office, "Pick up the mail, go to reception and leave it there.") == \
        ["pick_up(mail)", "go_to(reception)", "drop_off(mail, reception)"]


def test_a_fetch_verb_that_sends_its_thing_somewhere_is_the_kin_that_takes_both():
    """"Take them to the shipping area" where "take" only picks up: `place(tape, shipping_area)`; to a
    person, the hand-over; a place the thing is in ("in aisle 1") keeps the pick-up."""
    from cas.domain.load import load_domain

    warehouse = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "warehouse" / "warehouse.yaml")
    assert reading(warehouse, "Fetch the tape and take it to the shipping area.") == \
        ["pick(tape)", "place(tape, shipping_area)"]
    assert reading(warehouse, "Take the tape to the packer.") == ["hand(tape, packer)"]
    assert reading(warehouse, "Pick up the small box in aisle 1.") == ["pick(small_box)"]
    assert reading(warehouse, "Take the pallet from the loading dock.") == ["pick(pallet)"]
    # where it comes from is no parameter of the step that sends it on
    assert reading(warehouse, "Take the pallet from the loading dock to aisle 2.") == ["place(pallet, aisle_2)"]


def test_a_verb_of_going_right_before_another_verb_reads_the_second():
    """"Go fetch the tape", "go knock on room 102": the going is the way to the step, not the step (the
    way to places writes it where people do). A verb of going is one the domain reads "go" as; a word
    inside a mention is no verb."""
    from cas.domain.load import load_domain

    root = Path(__file__).resolve().parents[2] / "examples" / "domains"
    warehouse = load_domain(root / "warehouse" / "warehouse.yaml")
    assert reading(warehouse, "Go fetch the tape.") == ["pick(tape)"]
    assert reading(warehouse, "Go get the labels from the office.") == ["pick(labels)"]
    assert reading(warehouse, "Put the small box in the shipping area and go charge.") == \
        ["place(small_box, shipping_area)", "charge()"]
    assert reading(warehouse, "Head over to aisle one.") == ["move_to(aisle_1)"]  # no verb after it
    assert reading(warehouse, "Go to the office.") == ["move_to(office)"]
    hotel = load_domain(root / "hotel" / "hotel.yaml")
    assert reading(hotel, "Go knock on room 102.") == ["knock(room_102)"]


def test_a_pronoun_finds_the_owner_a_possessive_names_inside_a_mention():
    """"Go to Ben's office and ask him if he needs anything": "him" is Ben, whom only the office's
    name names; the place stays the latest thing named, for a pronoun that fits a place."""
    from cas.domain.load import load_domain

    office = load_domain(Path(__file__).resolve().parents[2] / "examples" / "domains" / "office" / "office.yaml")
    assert reading(office, "Go to Ben's office and ask him if he needs anything.") == \
        ["go_to(office_b)", 'tell(ben, "if he needs anything")']
    assert reading(office, "Take the mail to Ben's office and leave it there.") == ["drop_off(mail, office_b)"]


def test_a_verbless_clause_naming_a_thing_of_the_last_kind_and_where_it_is_does_the_last_step_to_it(tmp_path):
    """"Wash the knife and the bowl in the sink" cut at "and": the bowl is of the knife's kind, the sink
    is where they are, so the gapped verb is washing, not the one action that takes a bowl and a sink
    (`put(bowl, sink)`); so is "grab the eggs and the bread from the pantry". A clause whose
    entities the last step takes all ("... and the blue block on the yellow block") is read as before."""
    from cas.domain.load import load_domain
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    assert keyword_candidate(chef, "Wash the knife and the bowl in the sink.").actions == acts("wash(knife)", "wash(bowl)")
    assert keyword_candidate(chef, "Grab the eggs and the bread from the pantry.").actions == acts("take(eggs)", "take(bread)")
    assert keyword_candidate(chef, "Put the pot on the stove and the plate on the table.").actions == \
        acts("put(pot, stove)", "put(plate, table)")


def test_a_tell_with_nothing_to_tell_says_the_step_before_is_done():
    """"Clear table 1 and tell the manager" says that table 1 is cleared, not `say("manager")`; "...
    and report it" reports what was done, not `report("it")`."""
    root = Path(__file__).resolve().parents[2] / "examples" / "domains"
    from cas.domain.load import load_domain

    restaurant = load_domain(root / "restaurant" / "restaurant.yaml")
    assert keyword_candidate(restaurant, "Clear table 1 and tell the manager.").actions == \
        acts("clear(table_1)", 'say("I have cleared table 1")')
    warehouse = load_domain(root / "warehouse" / "warehouse.yaml")
    steps = keyword_candidate(warehouse, "Put the large box in the shipping area and report it.").actions
    assert steps[-1].name == "report" and steps[-1].args[-1] == "I have put the large box in the shipping area", steps
    # a tell with something to say says it
    assert keyword_candidate(restaurant, "Clear table 1 and tell the manager it is free.").actions[-1] == \
        acts('say("it is free")')[0]


def test_speech_of_names_alone_is_no_speech(tmp_path):
    """`say("the chef")`, `report("it")`, `say("the eggs and bread")`: a small model filling the text of
    a step it should not have taken; the speech verifier scores it as it scores speech said back."""
    from cas.domain.load import load_domain
    from cas.pipeline.verifiers import names_only, score_speech
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    assert names_only(chef, "the chef") and names_only(chef, "it") and names_only(chef, "the eggs and bread")
    assert not names_only(chef, "the eggs are ready") and not names_only(chef, "Dinner is served.")
    assert names_only(chef, "a utensil.") and names_only(load_domain("home"), "a story.")
    evidence = command_evidence(chef, "Hand the spoon to the chef.", ["spoon", "chef"])
    assert score_speech(chef, evidence, Candidate("model", acts('say("the chef")'))) == 0.0
    assert score_speech(chef, evidence, Candidate("model", acts('say("here is the spoon")'))) == 1.0
    # a piece of what the command reports is no speech for nothing: the reported speech makes it whole
    home = load_domain("home")
    from cas.pipeline.reported import report_words, reported_speech
    from cas.pipeline.resolve import resolver_for

    command = "Tell my roommate to go to the kitchen."
    reports = [report_words(r) for r in reported_speech(home, command, resolver_for(home).mentions(command))]
    told = command_evidence(home, command, ["roommate", "kitchen"], reports=reports)
    assert score_speech(home, told, Candidate("model", acts('approach(roommate) say("to the kitchen.")'))) == 1.0
    assert score_speech(home, command_evidence(home, "Go to the kitchen.", ["kitchen"]),
                        Candidate("model", acts('say("to the kitchen.")'))) == 0.0


def test_a_thing_the_verbs_action_cannot_take_is_taken_by_the_action_that_takes_more(tmp_path):
    """"Hand the spoon to the chef" where only food is served to a person: the spoon is taken (`take`
    takes food and utensils), not left out, and not said (`say("the chef")`)."""
    from cas.domain.load import load_domain
    from tests.user_domains import CHEF, write_domain

    chef = load_domain(write_domain(tmp_path, CHEF))
    assert keyword_candidate(chef, "Hand the spoon to the chef.").actions == acts("take(spoon)")
    assert keyword_candidate(chef, "Hand the soup to the chef.").actions == acts("serve(soup, chef)")


def test_of_two_actions_that_use_as_many_entities_the_one_on_the_verbs_object_wins(tmp_path):
    """"Bring a cart to the customer at the entrance" where "bring" guides a person or hands a thing:
    both take two of the three things named, and handing acts on the cart the verb brings."""
    from cas.domain.load import load_domain
    from tests.user_domains import STORE, write_domain

    store = load_domain(write_domain(tmp_path, STORE))
    assert keyword_candidate(store, "Bring a cart to the customer at the entrance.").actions == acts("hand(cart, customer)")
    assert keyword_candidate(store, "Bring the customer to the checkout.").actions == acts("guide(customer, checkout)")


def test_of_equal_totals_the_one_that_follows_the_command_s_order_of_naming_wins(home_domain):
    """"Vacuum the bedroom and the master bedroom": two candidates with the same steps in two orders score
    the same on every verifier of the bag of steps; the one that does them in the order the command
    names them wins, wherever it stands."""
    ev = evidence(home_domain, "Vacuum the bedroom and the master bedroom.", ["bedroom", "master_bedroom"])
    swapped = Candidate("model", acts("vacuum(master_bedroom)", "vacuum(bedroom)"))
    kept = Candidate("model@2", acts("vacuum(bedroom)", "vacuum(master_bedroom)"))
    for pair, want in (([swapped, kept], 1), ([kept, swapped], 0)):
        best, scored = choose(home_domain, ev, pair, {"consensus": 1.0, "speech": 1.0})
        assert scored[0].scores["total"] == scored[1].scores["total"] and best == want
    # only the same steps are compared by order: one that leaves the roommate out is no better ordered
    ev = evidence(home_domain, "My roommate has lost their keys; could you find them and return them?", ["roommate", "keys"])
    pair = [Candidate("model", acts("grab(keys)", "deliver(keys, roommate)")),
            Candidate("model@3", acts("grab(keys)", 'say("Here are the keys.")'))]
    best, scored = choose(home_domain, ev, pair, {"speech": 1.0})
    assert scored[0].scores["total"] == scored[1].scores["total"] and best == 0


def test_speech_that_says_back_a_silent_command_without_its_names_is_an_echo(home_domain):
    """"Get my roommate a glass of water" asks for no speech; `say("Get a glass of water.")` is the
    command said back with whom it is for left out. Where the command asks for speech, the names stay
    in the measure: "Tell the guests dinner is ready" may well be said as "Dinner is ready."."""
    weights = {"speech": 1.0}
    ev = command_evidence(home_domain, "Get my roommate a glass of water.", ["roommate", "water"])
    assert ev.silent
    assert score(home_domain, ev, Candidate("a", acts('say("Get a glass of water.")')), weights)["speech"] == 0.0
    assert score(home_domain, ev, Candidate("b", acts('say("Here is your water.")')), weights)["speech"] == 1.0
    told = command_evidence(home_domain, "Tell the guests the dinner is ready.", ["guest_1"])
    assert score(home_domain, told, Candidate("c", acts('say("The dinner is ready.")')), weights)["speech"] == 1.0


def test_what_a_say_clause_says_leaves_out_whom_it_is_said_to_at_its_end(home_domain):
    """"Say good morning to my roommate" says "good morning"; whom it is said to may have where they are
    after it ("to the guests in the living room"); what an infinitive reports keeps its own "to"."""
    def said(command):
        return [str(a) for a in keyword_candidate(home_domain, command).actions]

    assert said("Say good morning to my roommate.") == ['say("good morning")']
    assert said("Say hi to the guests in the living room.") == ["say(hi)"]
    assert said("Say goodbye to everyone.") == ["say(goodbye)"]
    assert said("Tell my roommate to go to the kitchen.") == ['say("go to the kitchen")']
    assert said("Greet my friend and say welcome to the party.")[-1] == 'say("welcome to the party")'


def test_but_cuts_a_command_into_clauses():
    """"Give the candy to my nephew but don't tell my roommate": what is forbidden is a clause of its own."""
    from cas.pipeline.candidates import clause_spans

    command = "Give the candy to my nephew but don't tell my roommate."
    assert [command[a:b] for a, b in clause_spans(command)] == ["Give the candy to my nephew", "don't tell my roommate"]
