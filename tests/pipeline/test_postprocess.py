from cas.actions import Action, Removal
from cas.pipeline.parse import parse_output
from cas.pipeline.postprocess import ground, verb_forms
from cas.pipeline.resolve import resolver_for

PAPER_RAW = ('Walk(roommate), Find(phone), Grab(phone), TurnTo(roommate), LookAt(roommate), PointAt(phone), '
             'Talk("I found my phone!"), PutObjBack(phone)')


def test_verb_forms():
    assert verb_forms("PutObjBack") == ["put obj back", "putobjback"]
    assert verb_forms("move_to") == ["move to", "moveto"]


def test_the_longest_keyword_at_a_word_is_read_with_every_form_it_has(home_domain):
    from cas.pipeline.postprocess import postprocessor_for

    post = postprocessor_for(home_domain)
    words = "please turn off the lamp then pick it up".split()
    found = {i: post.keywords_at(words, i) for i in range(len(words))}
    length, forms = found[1]
    assert length == 2 and "turn off" in forms  # "turn off", not "turn" alone
    assert all(post.by_keyword[f] for f in forms)
    assert found[0] == (0, []) and found[3] == (0, [])  # "please", "the": no keyword
    assert found[6][0] == 1 and found[6][1]  # "pick" alone: "pick up" is not contiguous here
    assert post.keywords_at(words, len(words)) == (0, [])


def test_an_ing_form_after_a_word_that_takes_one_is_its_verb(home_domain):
    """"after wiping the table" asks for `wipe`; an -ing word elsewhere, or one that begins an entity's
    name, is no verb ("the washing machine", "the living room")."""
    from cas.domain.load import load_domain
    from cas.pipeline.postprocess import postprocessor_for

    post = postprocessor_for(home_domain)

    def verb(text: str, at: int) -> list[str]:
        return post.keywords_at(text.split(), at)[1]

    assert verb("after wiping the table", 1) == ["wipe"]
    assert verb("finish vacuuming the hallway", 1) == ["vacuum"]
    assert "turn off" in verb("before turning off the lamp", 1)  # a keyword of several words
    assert verb("wiping the table", 0) == [] and verb("the wiping", 1) == []  # after no such word
    vh = postprocessor_for(load_domain("virtualhome"))
    words = "start washing machine".split()
    assert "washing" in vh.named_ing and vh.heads(words, 1) == ["washing"]
    assert vh.heads("after putting it away".split(), 1) == ["putting", "put"]  # the doubled consonant
    assert post.split_keywords("after turning the lamp off".split(), 3)[0][2] == "turn off"


def test_paper_worked_example_into_home(home_domain):
    actions, removed = ground(home_domain, parse_output(PAPER_RAW))
    assert actions == [
        Action("approach", ("roommate",)),  # Walk to a person: the narrowest fitting action
        Action("find", ("phone",)),
        Action("grab", ("phone",)),
        Action("say", ("I found my phone!",)),
    ]
    reasons = {r.text: r.reason for r in removed}
    assert set(reasons) == {"TurnTo(roommate)", "LookAt(roommate)", "PointAt(phone)", "PutObjBack(phone)"}
    assert reasons["TurnTo(roommate)"] == "no action of this domain matches 'TurnTo'"
    assert "needs its destination" in reasons["PutObjBack(phone)"]


def test_removal_reasons(home_domain):
    raw = "grab(apple)\ngrab(apple)\nwait()\ngrab(unicorn)\nfly(kitchen)\ngrab(car)\nsay(roommate)"
    actions, removed = ground(home_domain, parse_output(raw))
    assert actions == [Action("grab", ("apple",))]
    reasons = [r.reason for r in removed]
    assert reasons[0] == "duplicate of the previous action"
    assert reasons[1].startswith("extraneous")
    assert "unknown entity 'unicorn'" in reasons[2]
    assert "no action of this domain matches 'fly'" in reasons[3]
    assert "is not a item" in reasons[4]
    assert "words to say" in reasons[5]


def test_each_removal_says_where_it_was_among_the_kept_actions(home_domain):
    """The editor's Restore puts a removed action back there: `at` counts the kept actions before it."""
    raw = "wait()\nmove_to(kitchen)\nmove_to(kitchen)\ngrab(soda)\nwait()\nfly(kitchen)\ndeliver(soda, user)\nwait()"
    actions, removed = ground(home_domain, parse_output(raw))
    assert [str(a) for a in actions] == ["move_to(kitchen)", "grab(soda)", "deliver(soda, user)"]
    assert [(r.text, r.at) for r in removed] == [("wait()", 0), ("move_to(kitchen)", 1), ("wait()", 2),
                                                 ("fly(kitchen)", 2), ("wait()", 3)]
    assert removed[1].to_dict()["at"] == 1 and "at" not in Removal("x", "not an action").to_dict()


def test_virtualhome_lines_and_aliases(home_domain):
    raw = "[Walk] <KITCHEN> (1)\n[Open] <FRIDGE> (1)\n[Grab] <Carrot> (1)\n[SwitchOn] <living room lamp> (1)"
    actions, _ = ground(home_domain, parse_output(raw))
    assert actions == [Action("move_to", ("kitchen",)), Action("open", ("refrigerator",)),
                       Action("grab", ("carrots",)), Action("activate", ("living_room_lamp",))]


def test_free_form_steps(home_domain):
    actions, _ = ground(home_domain, parse_output("1. Pick up the phone\n2. Walk to the bedroom\n3. Bring the phone to my roommate"))
    assert actions == [Action("grab", ("phone",)), Action("move_to", ("bedroom",)), Action("deliver", ("phone", "roommate"))]


def test_resolver_variants_and_fuzzy(home_domain):
    r = resolver_for(home_domain)
    assert r.resolve("Living Room") == "living_room"
    assert r.resolve("the fridge") == "refrigerator"
    assert r.resolve("roommates") == "roommate"
    assert r.resolve("Refridgerator") == "refrigerator"
    assert r.resolve("livng room") == "living_room"  # fuzzy
    assert r.resolve("spaceship") is None
    assert [m.entity for m in r.mentions("Put the groceries in the kitchen cabinets")] == ["groceries", "kitchen_cabinets"]


def test_speech_loses_a_stutter_but_keeps_its_words_and_punctuation(home_domain):
    from cas.pipeline.postprocess import without_stutter

    assert without_stutter("it is is is is is") == "it is"
    assert without_stutter("the time the time the time.") == "the time."
    assert without_stutter("Dinner is ready ready!") == "Dinner is ready!"
    assert without_stutter("you have a phone call.") == "you have a phone call."
    assert without_stutter("is it it that it") == "is it that it"  # only back-to-back copies go
    actions, _ = ground(home_domain, parse_output('approach(friend)\nsay("it is is is is")'))
    assert [str(a) for a in actions] == ["approach(friend)", 'say("it is")']


def test_speech_loses_the_words_at_its_end_that_need_a_word_after_them(home_domain):
    """What a grammar that lets the model say only some words leaves where the name after them was not
    allowed ("goodnight to my nephew" said as "goodnight to!")."""
    from cas.pipeline.postprocess import without_dangling

    assert without_dangling("goodnight to!") == "goodnight!"
    assert without_dangling("say hi to my") == "say hi"
    assert without_dangling("Who is this for?") == "Who is this for?"  # a preposition may end a question
    assert without_dangling("Dinner is ready.") == "Dinner is ready."
    actions, _ = ground(home_domain, parse_output('approach(nephew)\nsay("goodnight to!")'))
    assert [str(a) for a in actions] == ["approach(nephew)", 'say("goodnight!")']


def test_speech_of_articles_and_prepositions_alone_says_nothing_and_goes(home_domain):
    actions, removed = ground(home_domain, parse_output('approach(friend)\nsay("the the the")\nsay("to the")\nsay("no thanks")'))
    assert [str(a) for a in actions] == ["approach(friend)", 'say("no thanks")']  # a short answer is speech
    assert [r.reason for r in removed] == ["say: 'the' says nothing", "say: 'to the' says nothing"]


def test_a_block_of_steps_written_again_right_after_itself_is_said_once(home_domain):
    """A model in a loop writes a block again; the later copy goes, and is reported where it was."""
    from cas.actions import parse_sequence
    from cas.llm.scripted import ScriptedLLM
    from cas.pipeline.pipeline import Pipeline, config_from_options
    from cas.pipeline.postprocess import without_loops

    looped = parse_sequence("grab(soda) deliver(soda, user) grab(soda) deliver(soda, user) grab(soda) deliver(soda, user) wipe(table)")
    kept, removed = without_loops(looped)
    assert [str(a) for a in kept] == ["grab(soda)", "deliver(soda, user)", "wipe(table)"]
    assert [r.text for r in removed] == ["grab(soda)", "deliver(soda, user)"] * 2
    assert {r.reason for r in removed} == {"repeats the steps right before it"} and {r.at for r in removed} == {2}
    # the same speech to two people is no loop, nor a block that comes back later
    for program in ('approach(guest_1) say("Welcome!") approach(guest_2) say("Welcome!")',
                    "grab(soda) deliver(soda, user) wipe(table) grab(soda) deliver(soda, user)"):
        assert without_loops(parse_sequence(program)) == (list(parse_sequence(program)), [])
    answer = ["grab(soda)\ndeliver(soda, user)\ngrab(soda)\ndeliver(soda, user)"]
    on = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({})).translate("Bring me a soda.")
    assert [str(a) for a in on.actions] == ["grab(soda)", "deliver(soda, user)"]
    assert any(r.reason == "repeats the steps right before it" for r in on.removed)
    # with the setting off, the chosen program still starts over (`+restarts`), unless that is off too
    off = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"loops": "off", "restarts": "off"})).translate("Bring me a soda.")
    assert [str(a) for a in off.actions] == ["grab(soda)", "deliver(soda, user)", "grab(soda)", "deliver(soda, user)"]
    restart = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"loops": "off"})).translate("Bring me a soda.")
    assert [str(a) for a in restart.actions] == ["grab(soda)", "deliver(soda, user)"]


def test_a_step_that_names_one_entity_twice_goes(home_domain):
    """`deliver(toy_elephant, toy_elephant)`: nothing is given to itself."""
    actions, removed = ground(home_domain, parse_output("grab(toy_elephant)\ndeliver(toy_elephant, toy_elephant)"))
    assert actions == [Action("grab", ("toy_elephant",))]
    assert removed[0].reason == "deliver names 'toy_elephant' twice"


def test_the_named_action_gives_way_to_a_narrower_one_of_its_role_that_shares_a_keyword(home_domain):
    """`move_to(friend)`: "go to my friend" is `approach(friend)` too, which takes only people; `find`
    shares the role but no keyword, and a room is no person."""
    actions, _ = ground(home_domain, parse_output("move_to(friend)\nmove_to(kitchen)\nfind(friend)"))
    assert actions == [Action("approach", ("friend",)), Action("move_to", ("kitchen",)), Action("find", ("friend",))]


def test_a_step_the_repairs_bring_next_to_its_copy_goes(home_domain):
    """`place(apple, refrigerator) open(refrigerator) place(apple, refrigerator)` with the opening put
    first has the place twice back to back: the second goes, reported; apart, both stay."""
    from cas.actions import parse_sequence
    from cas.pipeline.postprocess import without_repeats

    kept, removed = without_repeats(parse_sequence("grab(apple) open(refrigerator) place(apple, refrigerator) "
                                                   "place(apple, refrigerator) close(refrigerator)"))
    assert " ".join(map(str, kept)) == "grab(apple) open(refrigerator) place(apple, refrigerator) close(refrigerator)"
    assert [(r.text, r.at) for r in removed] == [("place(apple, refrigerator)", 3)]
    apart = parse_sequence("grab(apple) place(apple, table) grab(apple)")
    assert without_repeats(apart) == (apart, [])
    assert without_repeats(apart, home_domain) == (apart, [])  # the placing named the apple between
    # given the domain: a step again where nothing since named what it acts on is done already; speech
    # is said again (to each guest)
    again = parse_sequence("grab(cake) place(cake, table) open(refrigerator) place(cake, table)")
    assert " ".join(map(str, without_repeats(again, home_domain)[0])) == "grab(cake) place(cake, table) open(refrigerator)"
    assert without_repeats(again)[1] == []
    welcome = parse_sequence('approach(guest_1) say("Welcome!") approach(guest_2) say("Welcome!")')
    assert without_repeats(welcome, home_domain) == (welcome, [])
    # the way elsewhere, or a step of no entities, between may undo it
    back = parse_sequence("move_to(kitchen) grab(soda) move_to(bedroom) move_to(kitchen)")
    assert without_repeats(back, home_domain) == (back, [])
    from cas.domain.load import load_domain

    vh = load_domain("virtualhome")
    sat = parse_sequence("sit(chair) stand_up() sit(chair)")
    assert without_repeats(sat, vh) == (sat, [])
    from cas.datasets.pools import pipeline_from_spec

    steps = pipeline_from_spec(home_domain, "default", use_cache=False).translate("Put the apple in the bowl.").actions
    assert all(a != b for a, b in zip(steps, steps[1:])), steps


def test_a_program_that_starts_over_is_cut_where_it_starts_again(home_domain):
    """A small model that has done the command writes it again from the start until it runs out of
    tokens: the copy of the first steps goes (`+restarts`)."""
    from cas.actions import parse_sequence
    from cas.llm.scripted import ScriptedLLM
    from cas.pipeline.pipeline import Pipeline, config_from_options
    from cas.pipeline.postprocess import STARTED_OVER, started_over

    program = parse_sequence("grab(soda) deliver(soda, user) wipe(table) grab(soda) deliver(soda, user)")
    kept, removed = started_over("Bring me a soda and wipe the table.", program)
    assert [str(a) for a in kept] == ["grab(soda)", "deliver(soda, user)", "wipe(table)"]
    assert [r.text for r in removed] == ["grab(soda)", "deliver(soda, user)"] and {r.reason for r in removed} == {STARTED_OVER}
    assert {r.at for r in removed} == {3}
    # a tail of the first steps with some left out starts over too
    assert started_over("Bring me a soda and wipe the table.", parse_sequence(
        "grab(soda) deliver(soda, user) wipe(table) grab(soda) wipe(table)"))[0] == list(program[:3])
    # a command that asks for it again, one step again, a copy of a run that is not the start, and a
    # tail with a step of its own stay
    for command, text in (("Bring me a soda, wipe the table, then bring me a soda again.", " ".join(map(str, program))),
                          ("Wipe the table.", "wipe(table) vacuum(kitchen) wipe(table)"),
                          ("Wipe the table.", "vacuum(kitchen) grab(soda) deliver(soda, user) grab(soda) deliver(soda, user)"),
                          ("Wipe the table.", "grab(rag) wipe(table) grab(rag) wipe(countertop)")):
        steps = parse_sequence(text)
        assert started_over(command, steps) == (list(steps), []), text
    answer = ["grab(soda)\ndeliver(soda, user)\nwipe(table)\ngrab(soda)\ndeliver(soda, user)"]
    on = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({})).translate("Bring me a soda and wipe the table.")
    assert [str(a) for a in on.actions] == ["grab(soda)", "deliver(soda, user)", "wipe(table)"]
    off = Pipeline(home_domain, ScriptedLLM(answer), config_from_options({"restarts": "off"})).translate("Bring me a soda and wipe the table.")
    assert len(off.actions) == 5


def test_the_embedded_model_does_not_start_the_cocktail_over(tmp_path):
    """Through the embedded model, in a domain written as a new user would: the model mixed the drink,
    shook it, and began again (`pick(ice) pick(gin)` after `shake()`)."""
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain
    from tests.user_domains import BAR, write_domain

    bar = load_domain(write_domain(tmp_path, BAR))
    steps = [str(a) for a in pipeline_from_spec(bar, "default", use_cache=False)
             .translate("Put some ice in the shaker, add the gin and shake it.").actions]
    assert steps[-1] == "shake()" and steps[0] == "pick(ice)"
