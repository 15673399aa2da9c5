"""The step that gives a fetched thing to whom the command fetches it for (cas.pipeline.recipients,
`+recipients=`), on the example domains and the home, with the domain's own actions."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.errors import BadInputError
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.recipients import given
from cas.pipeline.resolve import resolver_for

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


@pytest.fixture(scope="module")
def lab():
    return load_domain(DOMAINS / "lab" / "lab.yaml")


def give(domain, command: str, program: str, limit: int = 8) -> tuple[str, list[str]]:
    actions, added, _ = given(domain, command, resolver_for(domain).mentions(command), parse_sequence(program), limit)
    return " ".join(map(str, actions)), [str(a) for a in added]


def test_the_thing_is_given_with_the_one_action_that_takes_both(lab):
    assert give(lab, "Fetch the notebook for the student.", "go_to(office) pick(notebook)") == (
        "go_to(office) pick(notebook) hand_over(notebook, student)", ["hand_over(notebook, student)"])
    # a place it is for: the restaurant serves at a table
    restaurant = load_domain(DOMAINS / "restaurant" / "restaurant.yaml")
    assert give(restaurant, "Fetch a coffee for the window table.", "go_to(bar) pick_up(coffee)")[0] == \
        "go_to(bar) pick_up(coffee) serve(coffee, window_table)"


def test_whom_a_fetch_verb_names_before_the_thing_is_whom_it_is_for(lab, home_domain):
    """"Fetch the student the notebook": the person right after the verb, the thing right after them; a
    verb that neither fetches nor gives ("show the student the notebook") says nothing of giving."""
    assert give(lab, "Fetch the student the notebook.", "go_to(office) pick(notebook)")[0] == \
        "go_to(office) pick(notebook) hand_over(notebook, student)"
    assert give(lab, "Show the student the notebook.", "go_to(office) pick(notebook)")[0] == \
        "go_to(office) pick(notebook)"
    assert give(lab, "Fetch the notebook and the student.", "go_to(office) pick(notebook)")[0] == \
        "go_to(office) pick(notebook)"  # joined by "and": two things to fetch, no one it is for


def test_nothing_is_left_back_where_the_command_says_it_comes_from(home_domain):
    """"Fetch my keys from the bedside table" is no `deliver(keys, bedside_table)`: after a verb that
    brings a thing back, it goes to the speaker ("me" names `user`); after another, the step goes; where
    the command names whom, to them ("get me a soda": the home's `grab` is its fetch step)."""
    assert give(home_domain, "Fetch my keys from the bedside table", "grab(keys) deliver(keys, bedside_table)") == \
        ("grab(keys) deliver(keys, user)", ["deliver(keys, user)"])
    assert give(home_domain, "Take the dishes from the table", "grab(clean_dishes) deliver(clean_dishes, table)") == \
        ("grab(clean_dishes)", [])
    assert give(home_domain, "Go get me a soda from the fridge",
                "grab(soda) open(refrigerator) deliver(soda, refrigerator)") == \
        ("grab(soda) open(refrigerator) deliver(soda, user)", ["deliver(soda, user)"])
    # a place named only after "to" is where the command sends it; a step leaving it where it comes
    # from goes where a later step leaves it elsewhere ("move the chips from the countertop to the
    # coffee table"), and stays where a later step only uses it again
    assert give(home_domain, "Take the keys from the desk to the table", "grab(keys) place(keys, table)")[0] == \
        "grab(keys) place(keys, table)"
    assert give(home_domain, "Get the soda from the fridge and put it on the table",
                "grab(soda) place(soda, refrigerator) place(soda, table)") == ("grab(soda) place(soda, table)", [])
    assert give(home_domain, "Move the chips from the countertop to the coffee table",
                "grab(chips) place(chips, countertop) place(chips, coffee_table)")[0] == \
        "grab(chips) place(chips, coffee_table)"
    assert give(home_domain, "Take the soda from the fridge and open it",
                "grab(soda) place(soda, refrigerator) open(soda)")[0] == \
        "grab(soda) place(soda, refrigerator) open(soda)"  # used again, left nowhere else: the editor's to mend
    _, _, taken = given(home_domain, "Take the dishes from the table", resolver_for(home_domain).mentions(
        "Take the dishes from the table"), parse_sequence("grab(clean_dishes) deliver(clean_dishes, table)"), 8)
    assert [str(a) for a in taken] == ["deliver(clean_dishes, table)"]


def test_a_thing_goes_where_the_command_sends_it_not_to_someone_it_never_names(home_domain):
    """"Take the apple and the banana to the kitchen" as `deliver(apple, roommate)`: the editor copied
    its neighbour's roommate; the command sends both to the kitchen. Given to one it names as well, the
    step to the unnamed one goes."""
    assert give(home_domain, "Take the apple and the banana to the kitchen",
                "grab(apple) grab(banana) deliver(apple, roommate) deliver(banana, roommate)") == \
        ("grab(apple) grab(banana) deliver(apple, kitchen) deliver(banana, kitchen)",
         ["deliver(apple, kitchen)", "deliver(banana, kitchen)"])
    assert give(home_domain, "Bring me the apple", "grab(apple) deliver(apple, roommate)")[0] == \
        "grab(apple) deliver(apple, user)"
    # where it comes from is passed over; a recipient the command names, and a thing sent "to" nothing
    # after it, stay
    assert give(home_domain, "Take the apple from the table to the kitchen", "grab(apple) place(apple, bedroom)")[0] == \
        "grab(apple) place(apple, kitchen)"
    assert give(home_domain, "Take the apple to my roommate", "grab(apple) deliver(apple, roommate)")[0] == \
        "grab(apple) deliver(apple, roommate)"
    assert give(home_domain, "Put the apple away", "grab(apple) place(apple, kitchen_cabinets)")[0] == \
        "grab(apple) place(apple, kitchen_cabinets)"


def test_of_two_actions_that_take_both_the_one_the_examples_use_with_such_a_place(home_domain):
    """"Take my keys to the car" as `grab(keys)`: `place` and `deliver` both take the keys and the car;
    the home's examples place things at three locations and deliver one to a room and one to a
    person, so a vehicle (a location) gets `place`. A person still gets `deliver`."""
    assert give(home_domain, "Take my keys to the car.", "grab(keys)") == ("grab(keys) place(keys, car)", ["place(keys, car)"])
    assert give(home_domain, "Take my keys to my roommate.", "grab(keys)") == \
        ("grab(keys) deliver(keys, roommate)", ["deliver(keys, roommate)"])


def test_an_object_pronoun_before_the_thing_is_whom_it_stands_for(lab):
    """"Find the student and fetch her the notebook": the pronoun is the latest one named before it
    whom the thing can be given to; no place ("go to the office and fetch it the notebook" gives
    nothing), and not after a verb that neither fetches nor gives."""
    assert give(lab, "Find the student and fetch her the notebook.", "find(student) go_to(office) pick(notebook)")[0] == \
        "find(student) go_to(office) pick(notebook) hand_over(notebook, student)"
    assert give(lab, "Go to the office and fetch them the notebook.", "go_to(office) pick(notebook)")[0] == \
        "go_to(office) pick(notebook)"
    assert give(lab, "Find the student and show her the notebook.", "find(student) go_to(office) pick(notebook)")[0] == \
        "find(student) go_to(office) pick(notebook)"
    # "her" before the thing itself is a possessive: the name before it is whom
    assert give(lab, "Get the professor her notebook.", "go_to(office) pick(notebook)")[0] == \
        "go_to(office) pick(notebook) hand_over(notebook, professor)"
    assert give(lab, "Find the student and get her notebook.", "find(student) go_to(office) pick(notebook)")[0] == \
        "find(student) go_to(office) pick(notebook)"


def test_to_a_person_is_whom_it_is_for_and_to_a_place_is_where_it_goes(lab, home_domain):
    # a step on the recipient alone is no giving: "take the plates to the incubator and start it"
    assert give(lab, "Take the plates to the incubator and start it.", "go_to(bench_room) pick(plates) start(incubator)")[0] == \
        "go_to(bench_room) pick(plates) put_in(plates, incubator) start(incubator)"
    assert give(lab, "Take the gloves to the professor.", "go_to(storage_room) pick(gloves)")[0] == \
        "go_to(storage_room) pick(gloves) hand_over(gloves, professor)"
    assert give(home_domain, "Take an apple to my friend.", "grab(apple)")[0] == "grab(apple) deliver(apple, friend)"
    # a place after "to" is where the robot takes it (the way to places reads it): nothing is given
    assert give(lab, "Take the gloves to the office.", "go_to(storage_room) pick(gloves)")[1] == []
    restaurant = load_domain(DOMAINS / "restaurant" / "restaurant.yaml")
    assert give(restaurant, "Take the wine to table one.", "go_to(bar) pick_up(wine)")[1] == []
    # "to" of another clause, and speech to a person, give nothing
    assert give(lab, "Fetch the notebook and then talk to the student.", "pick(notebook)")[1] == []
    assert give(lab, "Say hello to the professor.", 'tell("hello")')[1] == []


def test_a_pronoun_before_whom_it_is_for_stands_for_a_thing_an_earlier_clause_names(home_domain):
    lab = load_domain(DOMAINS / "lab" / "lab.yaml")
    assert give(lab, "Fetch the notebook and give it to the student.", "pick(notebook)")[0] == \
        "pick(notebook) hand_over(notebook, student)"
    assert give(home_domain, "Find my keys and bring them to me.", "grab(keys)")[0] == "grab(keys) deliver(keys, user)"
    # coordinated things before it are all given
    assert give(home_domain, "Find the chips and the soda and bring them to my friend.", "grab(chips) grab(soda)")[0] == \
        "grab(chips) grab(soda) deliver(chips, friend) deliver(soda, friend)"
    # no pronoun: a thing of another clause is not what is given
    assert give(home_domain, "Find my keys and then wave to me.", "grab(keys)")[1] == []


def test_coordinated_things_are_all_given_after_the_last_step_on_them(home_domain):
    assert give(home_domain, "Get some chips and a soda for my friend.", "grab(chips) grab(soda)")[0] == \
        "grab(chips) grab(soda) deliver(chips, friend) deliver(soda, friend)"
    # one of them given already: the other after it
    assert give(home_domain, "Get some chips and a soda for my friend.", "grab(chips) grab(soda) deliver(chips, friend)")[0] == \
        "grab(chips) grab(soda) deliver(chips, friend) deliver(soda, friend)"
    # within the step limit
    assert give(home_domain, "Get some chips and a soda for my friend.", "grab(chips) grab(soda)", limit=3)[0] == \
        "grab(chips) grab(soda) deliver(chips, friend)"


def test_nothing_is_added_without_a_thing_a_fit_or_a_recipient_left_out(lab, home_domain):
    ward = load_domain(DOMAINS / "ward" / "ward.yaml")
    for domain, command, program in (
            (ward, "Wait for the nurse.", "wait()"),                         # nothing fetched
            (ward, "Look for the doctor in the lab.", "navigate(lab) find(doctor)"),  # nothing before it
            (lab, "Fetch the notebook for the student.", "go_to(office)"),   # the program fetches nothing
            (lab, "Fetch the notebook for the student.",                     # already given
             "pick(notebook) hand_over(notebook, student)"),
            (lab, "Fetch the notebook and then wave to the student.", "pick(notebook)"),  # nothing stands for it
            (home_domain, "Start the vacuum for the kitchen.", "activate(vacuum)")):  # no action gives the one to the other
        assert give(domain, command, program)[1] == [], command


def test_the_pipeline_option_and_what_it_reports(lab):
    assert PipelineConfig().recipients is True
    answer = ["go_to(office)\npick(notebook)"]
    command = "Fetch the notebook for the student."
    on = Pipeline(lab, ScriptedLLM(answer), config_from_options({"arrive": "off"})).translate(command)
    off = Pipeline(lab, ScriptedLLM(answer), config_from_options({"arrive": "off", "recipients": "off"})).translate(command)
    assert [str(a) for a in on.given] == ["hand_over(notebook, student)"] and on.to_dict()["given"]
    # the repair of steps that cannot run then brings the robot to the student's room
    assert [str(a) for a in on.actions] == ["go_to(office)", "pick(notebook)", "go_to(bench_room)", "hand_over(notebook, student)"]
    assert [str(a) for a in off.actions] == ["go_to(office)", "pick(notebook)"] and off.given == []
    with pytest.raises(BadInputError, match="recipients"):
        config_from_options({"recipients": "maybe"})


@pytest.mark.model
def test_the_real_default_gives_what_it_fetches_for_someone(lab):
    """Through the real embedded model and planner, the lab's default fetches the tips and brings them to
    the professor's office."""
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(lab, "default", use_cache=False)
             .translate("Get the pipette tips for the professor.").actions]
    assert steps[:4] == ["go_to(storage_room)", "pick(pipette_tips)", "go_to(office)", "hand_over(pipette_tips, professor)"], steps


def test_a_thing_taken_to_a_place_goes_to_whom_the_examples_give_things_there():
    """The hotel's worked example "Bring fresh towels to room 102" ends with `unload(towels, guest)`, a
    guest its command does not name: a thing taken to a room goes to the guest there."""
    from cas.pipeline.recipients import usual_recipients

    hotel = load_domain(DOMAINS / "hotel" / "hotel.yaml")
    assert usual_recipients(hotel) == {"room": ("unload", "guest")}
    # after the steps at the room, before the robot moves on
    assert give(hotel, "Pick up the newspaper and take it to room 102.", "load(newspaper) navigate(room_102) knock(room_102)")[0] == \
        "load(newspaper) navigate(room_102) knock(room_102) unload(newspaper, guest)"
    assert give(hotel, "Bring towels to room 101 and then return to the lobby.",
                "load(towels) navigate(room_101) navigate(front_desk)")[0] == \
        "load(towels) navigate(room_101) unload(towels, guest) navigate(front_desk)"
    # a program that never goes there gets the way, after its last step on the thing
    assert give(hotel, "Bring towels to room 101.", "navigate(laundry) load(towels)")[1] == \
        ["navigate(room_101)", "unload(towels, guest)"]
    # a thing left "in" a room by the giving action's own verb is taken there too; picked up "in" one, not
    assert give(hotel, "Drop off the towels in room 101.", "load(towels) navigate(room_101)")[1] == ["unload(towels, guest)"]
    assert give(hotel, "Pick up the towels in room 101.", "navigate(room_101) load(towels)")[1] == []
    # a thing fetched "for" such a place is for whom the examples give things there
    assert give(hotel, "Fetch a pillow for room 102.", "navigate(laundry) load(pillow) navigate(room_102) knock(room_102)")[1] == \
        ["unload(pillow, guest)"]
    # a recipient named is given to, not the usual one
    assert give(hotel, "Bring towels to the manager in room 101.", "load(towels) navigate(room_101)")[1] == \
        ["unload(towels, manager)"]
    # given already, a place not after "to", or a kind of place with no usual recipient: nothing
    for command, program in (("Bring towels to room 101.", "load(towels) navigate(room_101) unload(towels, guest)"),
                             ("Get the towels from room 101.", "navigate(room_101) load(towels)"),
                             ("Bring towels to the front desk.", "load(towels) navigate(front_desk)")):
        assert give(hotel, command, program)[1] == [], command
    # the examples of the other domains name whom they give to, or give nothing: none is learned
    for name in ("restaurant", "ward", "lab"):
        assert usual_recipients(load_domain(DOMAINS / name / f"{name}.yaml")) == {}, name


def test_the_giving_replaces_a_step_that_leaves_the_thing_where_the_recipient_is():
    """"Bring a blanket to the patient in room 102": the blanket is handed to the patient, not also
    left in the room; a place the command names for its own sake keeps the step that leaves it there."""
    ward = load_domain(DOMAINS / "ward" / "ward.yaml")
    command = "Bring a blanket to the patient in room 102."
    mentions = resolver_for(ward).mentions(command)
    actions, added, replaced = given(ward, command, mentions,
                                     parse_sequence("pick(blanket) navigate(room_102) drop_off(blanket, room_102)"), 8)
    assert " ".join(map(str, actions)) == "pick(blanket) navigate(room_102) hand_over(blanket, patient)"
    assert [str(a) for a in replaced] == ["drop_off(blanket, room_102)"]
    kept = give(ward, "Leave the chart at the nurses station for the doctor.",
                "pick(chart) navigate(nurses_station) drop_off(chart, nurses_station)")[0]
    assert kept == "pick(chart) navigate(nurses_station) drop_off(chart, nurses_station) hand_over(chart, doctor)"
    # where the thing comes from is no place it is left, though the command names it
    fetched = "Bring the medication from the pharmacy to the nurse."
    assert give(ward, fetched, "navigate(pharmacy) pick(medicine) drop_off(medicine, pharmacy)")[0] == \
        "navigate(pharmacy) pick(medicine) hand_over(medicine, nurse)"
    # a clause of its own that gives what an earlier clause took to a place: it was carried there only
    took = "Take the medicine to room 101 and give it to the patient."
    actions, added, replaced = given(ward, took, resolver_for(ward).mentions(took),
                                     parse_sequence("drop_off(medicine, room_101) hand_over(medicine, patient)"), 8)
    assert [str(a) for a in actions] == ["pick(medicine)", "hand_over(medicine, patient)"]
    assert [str(a) for a in added] == ["pick(medicine)"] and [str(a) for a in replaced] == ["drop_off(medicine, room_101)"]
    assert give(ward, took, "pick(medicine) drop_off(medicine, room_101) hand_over(medicine, patient)")[0] == \
        "pick(medicine) hand_over(medicine, patient)"
    # through the pipeline, the replaced step is reported as removed, with why
    llm = ScriptedLLM(lambda p: "pick(blanket)\nnavigate(room_102)\ndrop_off(blanket, room_102)\n\n")
    result = Pipeline(ward, llm, PipelineConfig(generators=("model",), recipients=True)).translate(command)
    assert "drop_off(blanket, room_102)" not in [str(a) for a in result.actions]
    assert any(r.text == "drop_off(blanket, room_102)" and "gives it to someone" in r.reason for r in result.removed)


def test_a_thing_is_not_left_twice_where_the_step_before_left_it(home_domain):
    """"Bring the mail in and leave it on the coffee table" as `place(mail, coffee_table)
    deliver(mail, coffee_table)`: two readings of one verb; the second goes. Two identical steps or a
    thing taken up again between are not this."""
    assert give(home_domain, "Bring the mail in and leave it on the coffee table",
                "grab(mail) place(mail, coffee_table) deliver(mail, coffee_table)")[0] == \
        "grab(mail) place(mail, coffee_table)"
    assert give(home_domain, "Put the mail on the coffee table, then take it and give it to my roommate",
                "place(mail, coffee_table) grab(mail) deliver(mail, roommate)")[0] == \
        "place(mail, coffee_table) grab(mail) deliver(mail, roommate)"


def test_a_place_the_speaker_says_the_thing_is_at_is_no_place_to_bring_it(home_domain):
    """"Can you bring my keys? I left them on the bedside table": the pipeline's sources include where
    the speaker says things are; brought to the speaker instead."""
    command = "Can you bring my keys? I left them on the bedside table"
    mentions = resolver_for(home_domain).mentions(command)
    program = parse_sequence("grab(keys) deliver(keys, bedside_table)")
    assert [str(a) for a in given(home_domain, command, mentions, program, 8)[0]] == \
        ["grab(keys)", "deliver(keys, bedside_table)"]  # by default only "from" says where
    assert [str(a) for a in given(home_domain, command, mentions, program, 8, ["bedside_table"])[0]] == \
        ["grab(keys)", "deliver(keys, user)"]
    result = Pipeline(home_domain, ScriptedLLM(["grab(keys)\ndeliver(keys, bedside_table)"] * 3),
                      config_from_options({"recipients": "on"})).translate(command)
    assert [str(a) for a in result.actions][-1] == "deliver(keys, user)"


def test_a_thing_brought_to_no_one_and_nowhere_goes_to_the_speaker(home_domain):
    """"Bring the cake" as `deliver(cake, living_room)` (a place the command never names) and "go to the
    kitchen and bring the cake" as `deliver(cake, kitchen)` (where it only sends the robot): brought to
    the speaker. A place it is brought to, someone it is brought for, or a verb that brings nothing
    back leaves the step as it is."""
    def give(command, program):
        mentions = resolver_for(home_domain).mentions(command)
        return [str(a) for a in given(home_domain, command, mentions, parse_sequence(program), 8)[0]]

    assert give("Bring the cake.", "grab(cake) deliver(cake, living_room)") == ["grab(cake)", "deliver(cake, user)"]
    assert give("Go to the kitchen and bring back the cake.", "grab(cake) deliver(cake, kitchen)") == \
        ["grab(cake)", "deliver(cake, user)"]
    assert give("Bring the cake to the living room.", "grab(cake) deliver(cake, living_room)")[-1] == "deliver(cake, living_room)"
    assert give("Go to the kitchen and bring my roommate the cake.", "grab(cake) deliver(cake, kitchen)")[-1] != \
        "deliver(cake, user)"
    assert give("Go to the kitchen and put down the cake.", "grab(cake) deliver(cake, kitchen)")[-1] == "deliver(cake, kitchen)"


def test_the_embedded_default_brings_the_cake_to_the_speaker(home_domain):
    """Through the embedded model: "go to the kitchen and bring back the cake" gives it to the speaker,
    not to the kitchen."""
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(home_domain, "default", use_cache=False)
             .translate("Go to the kitchen and bring back the cake.").actions]
    assert "deliver(cake, user)" in steps and "deliver(cake, kitchen)" not in steps


def test_the_way_to_where_a_thing_comes_from_goes_before_taking_it(home_domain, lab):
    """"Grab the broom from the garage" as `grab(broom) move_to(garage)`: the broom is taken in the
    garage, so the way there goes first; not where the way is to somewhere else, where the program went
    there before, or where the thing was used before."""
    command = "Grab the broom from the garage and sweep the hallway"
    assert give(home_domain, command, "grab(broom) move_to(garage) vacuum(hallway)")[0] == \
        "move_to(garage) grab(broom) vacuum(hallway)"
    assert give(home_domain, command, "grab(broom) move_to(hallway) vacuum(hallway)")[0] == \
        "grab(broom) move_to(hallway) vacuum(hallway)"
    assert give(home_domain, command, "move_to(garage) grab(broom) move_to(garage) vacuum(hallway)")[0] == \
        "move_to(garage) grab(broom) move_to(garage) vacuum(hallway)"
    assert give(home_domain, "Grab the broom and sweep the garage", "grab(broom) move_to(garage) vacuum(garage)")[0] == \
        "grab(broom) move_to(garage) vacuum(garage)"  # the garage is no source here
    assert give(home_domain, "Bring the chips from the kitchen to my roommate",
                "approach(roommate) move_to(kitchen) grab(chips) deliver(chips, roommate)")[0] == \
        "approach(roommate) move_to(kitchen) grab(chips) deliver(chips, roommate)"  # only the fetch step ('grab')
    # a domain's own navigation action
    assert give(lab, "Take the gloves from the storage room", "pick(gloves) go_to(storage_room)")[0] == \
        "go_to(storage_room) pick(gloves)"


def test_a_thing_taken_where_the_command_sends_it_is_left_there():
    """"Bring the package from the mail room to Anna's office" as `go_to(mail_room) pick_up(package)
    go_to(office_a)`: the package is left there (the one action that takes a thing and a place); not
    where a step gives it already, where the program never goes there, or where the place is where it
    comes from."""
    office = load_domain(DOMAINS / "office" / "office.yaml")
    command = "Bring the package from the mail room to Anna's office"
    assert give(office, command, "go_to(mail_room) pick_up(package) go_to(office_a)") == (
        "go_to(mail_room) pick_up(package) go_to(office_a) drop_off(package, office_a)", ["drop_off(package, office_a)"])
    assert give(office, command, "go_to(mail_room) pick_up(package) go_to(office_a) give(package, anna)")[1] == []
    assert give(office, command, "go_to(mail_room) pick_up(package)")[1] == []
    assert give(office, "Bring the package from the mail room", "pick_up(package) go_to(mail_room)")[1] == []
    assert give(office, command, "go_to(mail_room) pick_up(package) go_to(office_a)", limit=3)[1] == []


def test_a_thing_left_where_no_recipient_could_be_given_it_is_given_instead(home_domain):
    """"Get the candy from the kitchen and bring it to my nephew" as `grab(candy) open(kitchen_cabinets)
    place(candy, kitchen_cabinets) close(kitchen_cabinets) deliver(candy, kitchen)`: the home's way to
    places takes anything, so it has no places to read, but `place` takes no person: the candy was left
    somewhere, and is given to the nephew instead; the cabinets opened and closed only for it go too.
    A pair the program had together, or on what the command names, stays."""
    command = "Get the candy from the kitchen and bring it to my nephew"
    program = "grab(candy) open(kitchen_cabinets) place(candy, kitchen_cabinets) close(kitchen_cabinets) deliver(candy, kitchen)"
    assert give(home_domain, command, program) == ("grab(candy) deliver(candy, nephew)", ["deliver(candy, nephew)"])
    _, _, taken = given(home_domain, command, resolver_for(home_domain).mentions(command), parse_sequence(program), 8)
    assert sorted(map(str, taken)) == ["close(kitchen_cabinets)", "deliver(candy, kitchen)", "open(kitchen_cabinets)",
                                       "place(candy, kitchen_cabinets)"]
    assert give(home_domain, command, "open(kitchen_cabinets) close(kitchen_cabinets) grab(candy)")[0] == \
        "open(kitchen_cabinets) close(kitchen_cabinets) grab(candy) deliver(candy, nephew)"
    named = "Get the candy from the kitchen cabinets and bring it to my nephew"
    assert give(home_domain, named, "grab(candy) open(kitchen_cabinets) place(candy, kitchen_cabinets) "
                "close(kitchen_cabinets)")[0] == "grab(candy) open(kitchen_cabinets) deliver(candy, nephew) close(kitchen_cabinets)"
    # a place the command names for its own sake keeps the leaving
    assert give(home_domain, "Put the candy on the table for my nephew", "grab(candy) place(candy, table)")[0] == \
        "grab(candy) place(candy, table) deliver(candy, nephew)"
