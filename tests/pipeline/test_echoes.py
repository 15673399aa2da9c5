"""Speech that says a part of the command back instead of doing it (cas.pipeline.echoes)."""

from cas.actions import parse_sequence
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.echoes import fragments, said_back
from cas.pipeline.parts import command_parts
from cas.pipeline.pipeline import Pipeline, config_from_options
from cas.pipeline.reported import reported_speech
from cas.pipeline.resolve import resolver_for


def parts_of(domain, command):
    mentions = resolver_for(domain).mentions(command)
    said = [(r.start, r.end) for r in reported_speech(domain, command, mentions)]
    return command_parts(domain, command, said, mentions)


def test_speech_that_says_a_part_asking_for_no_speech_back_goes(home_domain):
    command = "Give the toy elephant to my nephew and tell him a story"
    program = list(parse_sequence('approach(nephew) say("Give the toy elephant to my nephew!")'))
    kept, gone, said = said_back(home_domain, parts_of(home_domain, command), program)
    assert [str(a) for a in kept] == ["approach(nephew)"] and [str(a) for a in gone] == [str(program[1])] and said == {0}


def test_speech_a_part_asks_for_or_reports_is_kept(home_domain):
    for command, program in (("Greet the guest at the front door", 'approach(guest_1) say("Greet the guest at the front door")'),
                             ("Tell my roommate dinner is ready", 'approach(roommate) say("dinner is ready")'),
                             ("Give the toy elephant to my nephew", 'approach(nephew) say("Here is your toy elephant.")')):
        steps = list(parse_sequence(program))
        assert said_back(home_domain, parts_of(home_domain, command), steps) == (steps, [], set()), command


def test_the_pipeline_does_the_part_instead_of_saying_it_and_keeps_speech_where_nothing_else_is_left(home_domain):
    """The part is translated on its own (the second scripted answer); where the echo is the whole
    program, it stays: something said beats an empty program."""
    command = "Give the toy elephant to my nephew and tell him a story"
    llm = ScriptedLLM(['approach(nephew)\nsay("Give the toy elephant to my nephew.")',
                       "grab(toy_elephant)\ndeliver(toy_elephant, nephew)",
                       "approach(nephew)\ntell(paddington)"])
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(command)
    steps = [str(a) for a in result.actions]
    assert "tell(paddington)" in steps and not any(s.startswith("say(") for s in steps)
    assert "deliver(toy_elephant, nephew)" in steps
    assert any("says a part of the command back" in r.reason for r in result.removed)
    alone = Pipeline(home_domain, ScriptedLLM(['say("Read a bedtime story to my nephew")'] * 3),
                     config_from_options({"clauses": "on"})).translate("Read a bedtime story to my nephew, maybe Paddington.")
    assert [str(a) for a in alone.actions] == ['say("Read a bedtime story to my nephew")']
    # where the rest does the part said back, the speech may stand for another part ("wake ... up" asks
    # for speech in words the home's keywords lack): it stays, unless it has no word of its own
    alarm = Pipeline(home_domain, ScriptedLLM(['deactivate(clock)\napproach(roommate)\nsay("Turn off the alarm, it is late!")'] * 3),
                     config_from_options({"clauses": "on"})).translate("Turn off the alarm and wake my roommate up.")
    assert [str(a) for a in alarm.actions][-1] == 'say("Turn off the alarm, it is late!")'
    bare = Pipeline(home_domain, ScriptedLLM(['deactivate(clock)\napproach(roommate)\nsay("Turn off the alarm!")'] * 3),
                    config_from_options({"clauses": "on"})).translate("Turn off the alarm and wake my roommate up.")
    assert [str(a) for a in bare.actions][-1] == 'say("Turn off the alarm!")'
    # a part with the objects the clauses cut from it ("Fetch the keys | the phone"), said back where
    # the rest does every part and each asks for steps the keywords read: it stands for nothing, and goes
    command_keys = "Fetch the keys and the phone and give them to my friend."
    steps = list(parse_sequence('grab(keys) deliver(keys, friend) say("Fetch the keys and the phone.")'))
    assert said_back(home_domain, parts_of(home_domain, command_keys), steps)[2] == {0, 1}
    keys = Pipeline(home_domain, ScriptedLLM(['grab(keys)\ndeliver(keys, friend)\nsay("Fetch the keys and the phone.")'] * 3),
                    config_from_options({"clauses": "on"})).translate(command_keys)
    assert not any(str(a).startswith("say(") for a in keys.actions)
    assert any("says a part of the command back" in r.reason for r in keys.removed)
    # ... but not where another part may be what the speech stands for: one of no keyword the clauses
    # did not cut from its verb ("cheer my nephew up"), or one asking for speech ("tell me when ...")
    for command_other, program in (("Turn on the lamp and cheer my nephew up.",
                                    'activate(living_room_lamp)\napproach(nephew)\nsay("Turn on the lamp and cheer my nephew up.")'),
                                   ("Wipe the table and tell me when you are finished.",
                                    'wipe(table)\napproach(user)\nsay("Wipe the table.")')):
        kept = Pipeline(home_domain, ScriptedLLM([program] * 3), config_from_options({"clauses": "on"})).translate(command_other)
        assert any(str(a).startswith("say(") for a in kept.actions), command_other
    off = Pipeline(home_domain, ScriptedLLM(['approach(nephew)\nsay("Give the toy elephant to my nephew.")']),
                   config_from_options({"clauses": "off"})).translate(command)
    assert any(str(a).startswith("say(") for a in off.actions)  # the setting off: as the model said


def test_the_real_default_tells_the_story_instead_of_saying_the_first_part_back(home_domain):
    """Through the real embedded model and the home's default."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Give the toy elephant to my nephew and tell him a story").actions]
    assert "deliver(toy_elephant, nephew)" in steps and any(s.startswith("tell(") for s in steps)
    assert not any("toy elephant" in s for s in steps if s.startswith("say("))


def test_an_echo_goes_where_other_speech_is_left_for_the_part_that_asks_for_speech(home_domain):
    """"Go to the entrance and greet the guest" as `approach(guest_1) say("Hi!") say("Go to the
    entrance!")`: the greeting may be the first speech; the second says the way back and goes. With
    no other speech, the echo may be the greeting and stays. Speech with no word of its own ("Go!",
    "Go to the entrance!") is no greeting: the greeting part is translated on its own."""
    config = config_from_options({"clauses": "on"})
    command = "Go to the entrance and greet the guest."
    two = Pipeline(home_domain, ScriptedLLM(['approach(guest_1)\nsay("Hi!")\nsay("Go to the entrance!")']), config)
    assert [str(a) for a in two.translate(command).actions] == ["approach(guest_1)", 'say("Hi!")']
    bare = Pipeline(home_domain, ScriptedLLM(['approach(guest_1)\nsay("Go!")\nsay("Go to the entrance!")',
                                              'approach(guest_1)\nsay("Welcome!")']), config)
    assert [str(a) for a in bare.translate(command).actions] == ["approach(guest_1)", 'say("Welcome!")']
    one = Pipeline(home_domain, ScriptedLLM(['approach(guest_1)\nsay("Go to the entrance, welcome!")']), config)
    assert 'say("Go to the entrance, welcome!")' in [str(a) for a in one.translate(command).actions]


def test_speech_of_nothing_but_a_silent_parts_instruction_words_goes(home_domain):
    """"Go!" for "go to the hallway", "roommate in bedroom." for "check on my roommate in the bedroom":
    the part's keywords and names with articles and prepositions, too few words for the Jaccard
    measure, and nothing of their own to say."""
    for command, program, kept in (
            ("Go to the hallway and wait for the guests.", 'approach(guest_1) say("Go!")', ["approach(guest_1)"]),
            ("Check on my roommate in the bedroom.", 'move_to(bedroom) approach(roommate) say("roommate in bedroom.")',
             ["move_to(bedroom)", "approach(roommate)"])):
        steps = list(parse_sequence(program))
        left, gone = fragments(home_domain, parts_of(home_domain, command), steps)
        assert [str(a) for a in left] == kept and gone == steps[len(kept):], command
    # a part's other words may be what to say; speech a part asks for or reports is its own; speech may
    # stand for a part the keywords cannot read; and where nothing else is left, the speech stays
    for command, program in (("Smile and give a warm hello.", 'say("With a warm hello!")'),
                             ("Open the door and welcome our guests.", 'open(front_door) say("Open the door!")'),
                             ("Greet the guest at the front door", 'approach(guest_1) say("Greet the guest!")'),
                             ("Tell my roommate to go to the kitchen", 'approach(roommate) say("Go to the kitchen.")'),
                             ("Go to the hallway.", 'say("Go!")')):
        steps = list(parse_sequence(program))
        assert fragments(home_domain, parts_of(home_domain, command), steps) == (steps, []), command


def test_the_embedded_default_says_no_fragment_of_the_way(home_domain):
    """Through the embedded model: "go to the hallway and wait for the guests" had the robot say "Go!"."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    result = pipeline.translate("Go to the hallway and wait for the guests.")
    parts = parts_of(home_domain, result.command)
    assert result.actions and fragments(home_domain, parts, result.actions)[1] == []


def test_speech_that_says_a_condition_back_goes(home_domain):
    """"When my friend arrives, let them in" as `approach(friend) say("When my friend arrives.")`: a
    condition tells when to act, not what to say."""
    command = "When my friend arrives, let them in through the back door."
    steps = list(parse_sequence('approach(friend) say("When my friend arrives.")'))
    assert fragments(home_domain, parts_of(home_domain, command), steps) == (steps[:1], steps[1:])
    # speech with words of its own stays
    kept = list(parse_sequence('approach(friend) say("Welcome, come in!")'))
    assert fragments(home_domain, parts_of(home_domain, command), kept) == (kept, [])


def test_speech_that_says_a_state_to_keep_back_goes(home_domain):
    """"Keep the TV on and bring me a soda" as `grab(soda) deliver(soda, user) ask("Keep the TV on.")`
    (round 23): a state to keep asks for no step, and is not what to say either."""
    command = "Keep the TV on and bring me a soda."
    steps = list(parse_sequence('grab(soda) deliver(soda, user) ask("Keep the TV on.")'))
    assert fragments(home_domain, parts_of(home_domain, command), steps) == (steps[:2], steps[2:])
    asked = list(parse_sequence('grab(soda) deliver(soda, user) ask("Do you want ice?")'))
    assert fragments(home_domain, parts_of(home_domain, command), asked) == (asked, [])


def test_speech_that_says_a_silent_part_back_without_its_names_goes(home_domain):
    """"Bring my roommate a glass of water and some crackers" with `say("Bring my water and some
    crackers.")`: the names and articles it leaves out are no words of its own."""
    command = "Bring my roommate a glass of water and some crackers."
    program = list(parse_sequence('grab(water) deliver(water, roommate) say("Bring my water and some crackers.")'))
    kept, gone, said = said_back(home_domain, parts_of(home_domain, command), program)
    assert [str(a) for a in gone] == ['say("Bring my water and some crackers.")'] and said == {0, 1}  # with its objects
