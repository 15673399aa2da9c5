"""What the robot says, turned to whom it says it (cas.pipeline.listener)."""

import pytest

from cas.actions import Action
from cas.actions import parse_sequence as parse
from cas.domain.load import load_domain
from cas.pipeline.listener import question_actions, said_to_listener, speech_style, spoken
from cas.pipeline.pipeline import Pipeline, config_from_options
from cas.pipeline.reported import reported_speech
from cas.pipeline.resolve import resolver_for
from cas.pipeline.scripted import ScriptedLLM


@pytest.fixture(scope="module")
def home():
    return load_domain("home")


@pytest.mark.parametrize("report, before, question, said", [
    ("she has a package", "tell my roommate", False, "You have a package."),
    ("they have a phone call", "tell them", False, "You have a phone call."),
    ("her taxi is here", "tell my friend", False, "Your taxi is here."),
    ("their mother is on the phone", "let my roommate know", False, "Your mother is on the phone."),
    ("he is late for his appointment", "tell him that", False, "You are late for your appointment."),
    ("she goes to bed at nine", "remind her that", False, "You go to bed at nine."),
    ("they're leaving soon", "tell them that", False, "You're leaving soon."),
    ("dinner is ready", "tell the guests that", False, "Dinner is ready."),
    ("it's bath time", "tell him", False, "It's bath time."),
    ("Ben is waiting for her", "tell her that", False, "Ben is waiting for you."),
    ("table two wants their pasta without cheese", "tell the chef that", False,
     "Table two wants their pasta without cheese."),  # theirs: the subject is someone else
    ("they want their pasta", "tell them", False, "You want your pasta."),
    ("Mr Brown has taken his pills", "tell the nurse that", False, "Mr Brown has taken his pills."),
    ("it is time to brush his teeth", "tell my nephew", False, "It is time to brush your teeth."),
    ("Ben needs her help", "find the intern and tell her that", False, "Ben needs your help."),
    ("the patient is asking for her", "tell the nurse that", False, "The patient is asking for you."),
    # whether, and a statement asked: the question itself, whichever action says it
    ("whether she wants tea", "ask", True, "Do you want tea?"),
    ("whether she wants tea", "ask", False, "Do you want tea?"),
    ("whether she has seen my phone", "ask my roommate", True, "Have you seen my phone?"),
    ("whether she has a cold", "ask my roommate", True, "Do you have a cold?"),
    ("if she would like some popcorn", "ask my friend", True, "Would you like some popcorn?"),
    ("whether he is hungry", "ask my nephew", True, "Are you hungry?"),
    ("whether the car is ready", "ask my friend", True, "Is the car ready?"),
    # an infinitive: what to do, asked by a question action, or requested
    ("take out the trash", "remind my roommate to", False, "Don't forget to take out the trash."),
    ("take out the trash", "tell my roommate to", False, "Take out the trash."),
    ("clean his room", "tell my nephew to", False, "Clean your room."),
    ("come down", "ask him to", True, "Could you come down?"),
    ("come to reception", "ask the intern to", False, "Please come to reception."),
    # a listener named "her" or "him" is not "them", nor one named "them" "her"
    ("enjoy them", "tell her to", False, "Enjoy them."),
    ("put them away", "ask him to", True, "Could you put them away?"),
    ("they are in the fridge", "tell her", False, "They are in the fridge."),
    ("give her the keys", "tell them to", False, "Give her the keys."),
    # "not to": what not to do
    ("not to eat it all", "tell him", False, "Don't eat it all."),
    ("not to forget his keys", "remind my roommate", False, "Don't forget your keys."),
])
def test_a_report_is_said_to_the_listener(report, before, question, said):
    assert said_to_listener(report, before.split(), question) == said


def test_what_is_said_is_written_as_the_domains_examples_write_it():
    """An office file writes `tell(ben, "the meeting has been moved to three")`: no capital, no mark."""
    office = load_domain("examples/domains/office/office.yaml")
    assert speech_style(office) == (False, False) and speech_style(load_domain("home")) == (True, True)
    assert said_to_listener("that her visitor has arrived", ["tell", "anna"], False, (False, False)) == \
        "your visitor has arrived"
    assert said_to_listener("whether he needs anything", ["ask", "ben"], False, (False, False)) == \
        "do you need anything?"  # a question keeps its mark


def test_a_wh_report_is_what_the_robot_answers_not_what_it_says():
    """A statement points the answer out, in the third person as it was ("how much he weighs" is the
    puppy's, not the nurse's) and the speaker's first turned; a question asks it directly, its clause
    turned and asked, and keeps the step's own words where that does not read."""
    assert said_to_listener("where the bathroom is", ["tell", "the", "guest"], False) == "Here is where the bathroom is."
    assert said_to_listener("how much he weighs", ["tell", "the", "nurse"], False) == "Here is how much he weighs."
    assert said_to_listener("where my keys were", ["let", "me", "know"], False, speaker=True) == "Here is where your keys were."
    assert said_to_listener("where the bathroom is", ["ask", "the", "guest"], True) == "Where is the bathroom?"
    # asked, by a statement action
    assert said_to_listener("what they would like to drink", ["ask"], False) == "What would you like to drink?"
    assert said_to_listener("which story he wants to hear", ["ask", "my", "nephew"], True) == \
        "Which story do you want to hear?"
    assert said_to_listener("where he wants the hay", ["ask", "the", "farmer"], False, (False, False)) == \
        "where do you want the hay?"
    assert said_to_listener("what time it is", ["ask", "my", "friend"], True) == "What time is it?"
    assert said_to_listener("how their day was", ["ask", "my", "roommate"], True) == "How was your day?"
    assert said_to_listener("who is at the door", ["ask", "my", "roommate"], True) is None  # the wh- word is the subject
    assert said_to_listener("", [], False) is None


def test_the_embedded_default_says_where_the_phone_was_in_words_of_its_own():
    """Through the embedded model: "let me know where it was" names the phone and points it out, where
    the small model wrote `say("phone was phone.")`."""
    from cas.datasets.pools import pipeline_from_spec

    home = load_domain("home")
    steps = [str(a) for a in pipeline_from_spec(home, "default", use_cache=False)
             .translate("Look for my phone and let me know where it was.").actions]
    assert 'say("Here is where your phone was.")' in steps


def test_the_question_action_is_read_from_the_domain(home):
    assert question_actions(home) == {"ask"}  # `ask(question: text)`; `say` is a statement
    office = load_domain("examples/domains/office/office.yaml")
    assert "ask" in office.actions["tell"].keywords and question_actions(office) == set()  # its one speech action


def test_only_a_speech_step_that_says_a_report_is_turned(home):
    command = "Tell my roommate she has a package and say goodbye"
    reports = reported_speech(home, command, resolver_for(home).mentions(command))
    steps = [Action("approach", ("roommate",)), Action("say", ("your package has a package.",)),
             Action("say", ("goodbye",))]
    out = spoken(home, command, steps, reports)
    assert out[:2] == [steps[0], Action("say", ("You have a package.",))] and out[2] == steps[2]
    assert spoken(home, "Say goodbye", steps, []) == steps  # nothing reported: nothing turned


def test_the_pipeline_says_the_report_to_the_listener_and_the_ablation_keeps_the_models_words(home):
    command = "Ask my roommate whether she has seen my phone"
    for reported, said in (("on", "Have you seen my phone?"), ("off", "has she seen your phone?")):
        llm = ScriptedLLM(['approach(roommate)\nask("has she seen your phone?")'])
        result = Pipeline(home, llm, config_from_options({"reported": reported})).translate(command)
        assert [str(a) for a in result.actions] == ["approach(roommate)", f'ask("{said}")']


def test_the_real_default_says_the_report_to_the_listener(home):
    """Through the real embedded model and the home's default: the roommate hears "you"."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Tell my roommate she has a package").actions]
    assert steps[-1] == 'say("You have a package.")' and "approach(roommate)" in steps


def test_a_pronoun_subject_is_someone_else_named_before_of_the_listeners_kind():
    """"Escort the visitor to office b and tell Ben he is here": "he" is the visitor, not Ben."""
    assert said_to_listener("he is here", ["tell", "ben"], False, (False, False), other=True) == "he is here"
    assert said_to_listener("he is here", ["tell", "ben"], False, (False, False)) == "you are here"
    # whether, of someone else: asked about them
    assert said_to_listener("whether she is ready", ["ask", "ben"], False, other=True) == "Is she ready?"


def test_someone_else_is_read_from_the_commands_mentions_not_the_speaker():
    office = load_domain("examples/domains/office/office.yaml")
    for command, said in (("Escort the visitor to office b and tell Ben he is here", "he is here"),
                          ("Tell Ben he is late", "you are late"),
                          ("Give me the badge and tell Ben he is late", "you are late")):  # "me": the speaker
        mentions = resolver_for(office).mentions(command)
        reports = reported_speech(office, command, mentions)
        out = spoken(office, command, [Action("tell", ("ben", "he is"))], reports, mentions)
        assert out == [Action("tell", ("ben", said))], command


def test_speech_that_names_only_the_kind_of_speech_says_what_the_examples_say_for_it(home):
    """"Greet the guest" as `say("greet!")`: the example that greets says "Hello, welcome!"; words of
    its own ("goodbye") stay, and so does a keyword no example has."""
    from cas.domain.model import Example
    from cas.pipeline.phrases import phrased

    examples = [Example("Open the door for the visitors and greet them.",
                        tuple(parse('open(front_door) approach(guest_1) say("Hello, welcome!")'))),
                Example("Say hello to my friend.", tuple(parse('approach(friend) say("Hello!")')))]
    command = "Open the front door and greet the guest"
    mentions = resolver_for(home).mentions(command)
    for text in ("greet!", "greet the guest.", "Greet them"):
        out = phrased(home, command, [Action("approach", ("guest_1",)), Action("say", (text,))], mentions, examples)
        assert out[1] == Action("say", ("Hello, welcome!",)), text
    for text in ("goodbye", "Hello there, nice to see you"):
        assert phrased(home, command, [Action("say", (text,))], mentions, examples) == [Action("say", (text,))]
    # "shout" is a speech keyword no example has
    assert phrased(home, "Shout for my roommate", [Action("say", ("shout!",))], [], examples) == [Action("say", ("shout!",))]


def test_a_greeting_no_example_shows_says_hello(tmp_path):
    """"Greet the customer" as `say(customer)` in a domain none of whose examples greets: the step
    names no kind of speech, so it takes the command's keyword, and a greeting says "Hello!"."""
    from cas.domain.load import load_domain
    from cas.pipeline.phrases import STOCK_PHRASES, phrased
    from tests.user_domains import BAR, write_domain

    bar = load_domain(write_domain(tmp_path, BAR))
    for command, text, said in (("Greet the customer.", "customer", STOCK_PHRASES["greet"]),
                                ("Thank the gentleman.", "the gentleman!", STOCK_PHRASES["thank"]),
                                ("Greet the customer.", "Good evening, what can I get you?", "Good evening, what can I get you?"),
                                ("Serve the customer.", "customer", "customer")):
        mentions = resolver_for(bar).mentions(command)
        assert phrased(bar, command, [Action("say", (text,))], mentions, bar.examples) == [Action("say", (said,))], command


def test_speech_of_names_alone_goes_where_the_command_asks_for_no_speech(tmp_path):
    """"Don't disturb the principal" as `speak("the principal")`: it says nothing, and nothing asks for
    speech; "greet the principal", where the school's speech keywords have no "greet", says hello."""
    from cas.domain.load import load_domain
    from cas.pipeline.phrases import STOCK_PHRASES, phrased, said_nothing
    from tests.user_domains import SCHOOL, write_domain

    school = load_domain(write_domain(tmp_path, SCHOOL))
    steps = [Action("go_to", ("office",)), Action("speak", ("the principal",))]
    assert said_nothing(school, "Don't disturb the principal.", steps) == (steps[:1], steps[1:])
    # a command that asks for speech, or reports something, keeps it (for the phrases to mend)
    for command in ("Tell the principal.", "Greet the principal."):
        assert said_nothing(school, command, steps) == (steps, []), command
    greet = "Greet the principal."
    assert phrased(school, greet, steps, resolver_for(school).mentions(greet), school.examples)[1] == \
        Action("speak", (STOCK_PHRASES["greet"],))


def test_the_embedded_model_greets_with_a_greeting(tmp_path):
    """Through the embedded model: "greet the customer" said the customer's name."""
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain
    from tests.user_domains import BAR, write_domain

    bar = load_domain(write_domain(tmp_path, BAR))
    steps = pipeline_from_spec(bar, "default", use_cache=False).translate("Greet the customer.").actions
    assert [a.name for a in steps] == ["say"] and steps[0].args[0] not in {"customer", "Customer."}


def test_speech_leaves_out_whom_the_command_says_it_to(home):
    """"Say good morning to everyone" as `say("good morning to everyone!")`: the robot says it to them."""
    from cas.pipeline.phrases import without_addressee

    for command, text, said in (("Say good morning to everyone.", "good morning to everyone!", "good morning!"),
                                ("Say goodnight to the kids.", "goodnight to the kids.", "goodnight."),
                                ("Say goodnight to my nephew.", "Goodnight to my nephew", "Goodnight"),
                                ("Say welcome to the guests in the living room.", "welcome to the guests in the living room!", "welcome!"),
                                # speech with no such end, and an end the command does not say it to, stay
                                ("Say good morning to everyone.", "Good morning, everyone!", "Good morning, everyone!"),
                                ("Say hello to my friend.", "Welcome to the party!", "Welcome to the party!"),
                                # a place the command calls them to is no one to say it to
                                ("Call everyone to the kitchen for dinner.", "Come to the kitchen for dinner!",
                                 "Come to the kitchen for dinner!")):
        mentions = resolver_for(home).mentions(command)
        assert without_addressee(home, command, [Action("say", (text,))], mentions) == [Action("say", (said,))], command
    # what the command reports is said as it is: "to the kitchen" is where to go
    command = "Tell my roommate to go to the kitchen."
    mentions = resolver_for(home).mentions(command)
    reports = reported_speech(home, command, mentions)
    steps = [Action("say", ("Go to the kitchen.",))]
    assert without_addressee(home, command, steps, mentions, reports) == steps


def test_the_embedded_default_says_good_morning_to_everyone(home):
    """Through the embedded model and the home's default."""
    from cas.datasets.pools import pipeline_from_spec

    steps = pipeline_from_spec(home, "default", use_cache=False).translate("Say good morning to everyone.").actions
    said = [a.args[0].lower() for a in steps if a.name == "say"]
    assert said and all("morning" in s and "everyone" not in s for s in said)


def test_the_real_default_greets_in_the_examples_words(home):
    """Through the real embedded model and the home's default: a greeting, not the verb said."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home, "default", use_cache=False)
    steps = pipeline.translate("Open the front door and greet the guest").actions
    said = [a.args[0] for a in steps if a.name == "say"]
    assert said and not any("greet" in s.lower() for s in said)



def test_a_report_to_the_speaker_names_its_pronoun_subject(home):
    """"Let me know when they are ready": they are what was heated, not the one told, so the speaker
    hears them named as the command named them ("The leftovers are ready.", "my keys" as "your keys");
    a report to my roommate about "they" is said to the roommate ("You ...")."""
    for command, said in [("Heat up the leftovers and let me know when they are ready.", 'say("The leftovers are ready.")'),
                          ("Vacuum the hallway and let me know when it is clean.", 'say("The hallway is clean.")'),
                          ("Find my keys and tell me when they are found.", 'say("Your keys are found.")'),
                          ("Let my roommate know they have a package.", 'say("You have a package.")')]:
        mentions = resolver_for(home).mentions(command)
        reports = reported_speech(home, command, mentions)
        assert [str(a) for a in spoken(home, command, parse(f'say("{reports[0].text}")'), reports, mentions)] == [said]


@pytest.mark.parametrize("report, said", [
    ("you are done", "I am done."),
    ("that you found their keys", "I found your keys."),
    ("the package is for you", "The package is for me."),
    ("you're on your way", "I'm on my way."),
])
def test_the_commands_you_is_the_robot_saying_it_of_itself(report, said):
    """"Tell the gardener when you are done": the robot says "I am done.", not "You are done."."""
    assert said_to_listener(report, ["tell"], False) == said


@pytest.mark.parametrize("command, model_said, said", [
    ("Thank my roommate for cooking dinner.", "Thank my roommate for cooking dinner.", "Thank you for cooking dinner!"),
    ("Congratulate my nephew on his new job.", "new job", "Congratulations on your new job!"),
    ("Apologize to my roommate for the noise.", "noise.", "I am sorry for the noise."),
    ("Welcome the guests to our home.", "Welcome!", "Welcome to our home!"),
    # the speech names only the thanked: it says the thanks all the same
    ("Thank my friend for the flowers.", "Thank my friend!", "Thank you for the flowers!"),
])
def test_courtesy_is_said_in_its_own_words_to_the_listener(home, command, model_said, said):
    """A small model says thanks back as the command ("Thank my roommate for ..."), or a piece of what
    they are for ("noise."); a person writes what is said to the thanked."""
    mentions = resolver_for(home).mentions(command)
    reports = reported_speech(home, command, mentions)
    steps = spoken(home, command, [Action("approach", ("roommate",)), Action("say", (model_said,))], reports, mentions)
    assert [str(a) for a in steps] == ["approach(roommate)", f'say("{said}")']


def test_as_many_speech_steps_as_reports_say_one_each(home):
    """"Tell my roommate I will be home late and ask if they need anything": a small model's question
    said the first report again (`ask("will I be home late")`); with one speech step per report each
    says its own, in the command's order where the words do not tell."""
    command = "Tell my roommate I will be home late and ask if they need anything."
    mentions = resolver_for(home).mentions(command)
    reports = reported_speech(home, command, mentions)
    steps = spoken(home, command, parse('approach(roommate) say("I will be home late.") ask("will I be home late")'),
                   reports, mentions)
    assert [str(a) for a in steps] == ["approach(roommate)", 'say("I will be home late.")', 'ask("Do you need anything?")']
    # the other way round in the program, each still says the report its words share
    swapped = spoken(home, command, parse('ask("need anything") say("I will be home late")'), reports, mentions)
    assert [str(a) for a in swapped] == ['ask("Do you need anything?")', 'say("I will be home late.")']


def test_one_report_said_by_two_steps_in_a_row_is_said_once_by_the_verbs_action(home):
    """"Give my roommate the leftovers and tell her to enjoy them" as `say(...) ask(...)` of the one
    report: the step of the action "tell" names says it, once; with no step the verb names, the first;
    two reports keep their two steps, and steps apart each keep theirs."""
    def said(command, program):
        mentions = resolver_for(home).mentions(command)
        return [str(a) for a in spoken(home, command, parse(program), reported_speech(home, command, mentions), mentions)]

    command = "Please give my roommate the leftovers and tell her to enjoy them."
    assert said(command, 'approach(roommate) ask("you enjoy them?") say("you enjoy them?")') == \
        ["approach(roommate)", 'say("Enjoy them.")']
    assert said(command, 'say("you enjoy them?") ask("you enjoy them?")') == ['say("Enjoy them.")']
    assert said("Let my friend know the car is ready.", 'ask("car is ready") say("car is ready")') == \
        ['ask("Is the car ready?")']
    assert said(command, 'say("enjoy them") approach(roommate) ask("enjoy them")') == \
        ['say("Enjoy them.")', "approach(roommate)", 'ask("Could you enjoy them?")']
    assert len(said("Tell my roommate I will be home late and ask if they need anything.",
                    'say("I will be home late.") ask("need anything")')) == 2


@pytest.mark.model
def test_the_real_default_says_a_request_once_and_leaves_someone_elses_pronoun(home):
    """Through the real embedded model and the home's default: "enjoy them" is not said by two steps in
    a row, and "them" (the leftovers) is not the roommate whom the command calls "her". Which steps
    the editor writes besides depends on what it computed before (llama.cpp's prompt cache), so only
    that is asserted."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Please give my roommate the leftovers and tell her to enjoy them.").actions]
    saying = [("enjoy" in s.lower()) and s.startswith(("say(", "ask(")) for s in steps]
    assert any(saying) and not any(a and b for a, b in zip(saying, saying[1:]))
    assert all("enjoy them" in s.lower() for s, says in zip(steps, saying) if says)


def test_thanks_said_back_in_a_domain_without_the_verb_say_thanks(tmp_path):
    """"Thank the principal" as `speak("Thank the principal!")` where the school's speech keywords have
    no "thank": the words are the kind of speech and names, so the step says what anyone says."""
    from cas.domain.load import load_domain
    from cas.pipeline.phrases import STOCK_PHRASES, phrased
    from tests.user_domains import SCHOOL, write_domain

    school = load_domain(write_domain(tmp_path, SCHOOL))
    assert "thank" not in {k for a in school.actions.values() for k in a.keywords}
    command = "Thank the principal."
    steps = [Action("speak", ("Thank the principal!",))]
    assert phrased(school, command, steps, resolver_for(school).mentions(command), school.examples) == \
        [Action("speak", (STOCK_PHRASES["thank"],))]


def test_the_embedded_default_thanks_the_visitors_in_a_domain_of_ones_own(tmp_path):
    """Through the embedded model, in a museum written from the docs alone: "thank the visitors for
    coming" said "for coming", a piece of what the thanks were for."""
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain
    from tests.user_domains import MUSEUM, write_domain

    museum = load_domain(write_domain(tmp_path, MUSEUM))
    pipeline = pipeline_from_spec(museum, "default", use_cache=False)
    said = [a.args[0] for a in pipeline.translate("Thank the visitors for coming and say goodbye.").actions if a.name == "say"]
    assert said[0] == "Thank you for coming!"


def test_a_command_that_gives_the_words_to_say_has_them_said(home_domain):
    """"Go say hi to my friend in the living room" as `say("Go say hi!")`: the command gives the very
    words, so the robot says "Hi!"; "say goodnight to the kids" says "Goodnight!". Words that are no
    words to say ("say something nice"), that name something, or that open a report stay as they were."""
    from cas.pipeline.phrases import interjected, words_to_say

    def said(command, text):
        mentions = resolver_for(home_domain).mentions(command)
        reports = reported_speech(home_domain, command, mentions)
        return [a.args[0] for a in interjected(home_domain, command, [Action("say", (text,))], mentions, reports)]

    assert said("Go say hi to my friend in the living room.", "Go say hi!") == ["Hi!"]
    assert said("Say goodnight to the kids.", "goodnight to the kids.") == ["Goodnight!"]
    assert said("Say good morning to everyone.", "good morning to everyone!") == ["Good morning!"]
    assert said("Wish my friend a happy birthday.", "a happy birthday") == ["Happy birthday!"]
    assert said("Wish them good luck.", "good luck") == ["Good luck!"]
    assert said("Say something nice to my friend.", "Say something nice!") == ["Say something nice!"]
    assert said("Say welcome to each of the two guests.", "Say welcome to each of the two guests!") == ["Welcome!"]
    # "to" before no one is part of the words, here too many to be a greeting
    assert said("Say nice to meet you to the other guest.", "Say nice to meet you!") == ["Say nice to meet you!"]
    assert said("Say that dinner is ready.", "Dinner is ready.") == ["Dinner is ready."]
    assert said("Say hi to my friend.", "Welcome home!") == ["Welcome home!"]  # speech without the words stays
    assert words_to_say(home_domain, "Say Hamlet to my nephew.", resolver_for(home_domain).mentions("Say Hamlet to my nephew."), []) is None
    pipeline = Pipeline(home_domain, ScriptedLLM(['approach(friend)\nsay("Go say hi to my friend!")'] * 4),
                        config_from_options({"clauses": "on"}))
    assert [str(a) for a in pipeline.translate("Go say hi to my friend in the living room.").actions][-1] == 'say("Hi!")'


def test_speech_names_the_commands_entity_where_it_names_another_of_its_type(home_domain):
    """A neighbour's "Would you like some leftovers?" for "offer them some chips" asks about the chips;
    a pronoun, an entity the command names, and speech with two candidates or none stay."""
    from cas.pipeline.phrases import renamed

    def said(command, text):
        return renamed(home_domain, command, [Action("ask", (text,))])[0].args[0]

    assert said("Welcome our guests and offer them some chips.", "Would you like some leftovers?") == \
        "Would you like some chips?"
    assert said("Offer my friend some chips.", "Can I help you?") == "Can I help you?"
    assert said("Ask the guests if they want popcorn.", "Do you want popcorn or chips?") == "Do you want popcorn or chips?"
    assert said("Offer my friend some chips or popcorn.", "Would you like some leftovers?") == "Would you like some leftovers?"
    assert said("Greet my friend.", "Would you like some leftovers?") == "Would you like some leftovers?"
