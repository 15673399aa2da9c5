"""Reported speech (cas.pipeline.reported) and the neighbours' other instances
(cas.pipeline.references.other_instances): on the shipped home, on the office domain written in the
tests, through the pipeline with a scripted model, and through the real embedded default."""

from pathlib import Path

import pytest

from cas.actions import Action
from cas.domain.load import load_domain
from cas.domain.model import Example
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.candidates import keyword_candidate
from cas.pipeline.entities import infer_entities
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.references import other_instances
from cas.pipeline.reported import reported_speech, speech_verbs, speech_words
from cas.pipeline.resolve import resolver_for
from cas.pipeline.verifiers import command_evidence
from tests.office_domain import write_office


def _reports(domain, command):
    return [r.text for r in reported_speech(domain, command, resolver_for(domain).mentions(command))]


@pytest.fixture(scope="module")
def home():
    return load_domain("home")


@pytest.mark.parametrize("command, reports", [
    ("Find your roommate and tell them they have a phone call", ["they have a phone call"]),
    ("Tell the guest where the bathroom is.", ["where the bathroom is"]),
    ("Tell everyone in the living room that dinner is served in the kitchen.", ["dinner is served in the kitchen"]),
    ("Pick up the telephone and tell them my roommate is out.", ["my roommate is out"]),
    ("Ask my second roommate if anything happened at work.", ["if anything happened at work"]),
    ("Someone's calling; ask them to hold and hand the phone to my friend.", ["hold"]),
    # the report without its "that": a noun phrase and a finite verb after the addressee
    ("Tell my roommate the pizza has arrived and bring me a soda.", ["the pizza has arrived"]),
    ("Tell the guest the bathroom is upstairs.", ["the bathroom is upstairs"]),
    ("Tell my roommate the bus leaves at noon.", ["the bus leaves at noon"]),
    ("Tell the guests the movie starts in the living room at eight.", ["the movie starts in the living room at eight"]),
    # a plural subject's present: "look", not only "looks"
    ("Tell my roommate the groceries look fresh.", ["the groceries look fresh"]),
    ("Tell my friend the guests need more chips.", ["the guests need more chips"]),
    ("Tell my nephew the keys don't fit.", ["the keys don't fit"]),
    # "that" right after the verb opens the report, though an entity follows ("that the kitchen ...")
    ("Say that the kitchen is closed.", ["the kitchen is closed"]),
    ("Tell them that the bathroom is free.", ["the bathroom is free"]),
    # "let ... know", with the addressee between
    ("Let my roommate know their mother is on the phone.", ["their mother is on the phone"]),
    ("Let both of my roommates know that dinner is ready.", ["dinner is ready"]),
    ("Find my keys and let me know where they were.", ["where they were"]),
    # where the addressee is, read past ("the patient in room 101")
    ("Ask the guest in the living room to sit down.", ["sit down"]),
    ("Tell my roommate in the bedroom that dinner is ready.", ["dinner is ready"]),
    ("Tell my roommate in the kitchen.", []),
    ("Let my friend in at the front door.", []),  # no "know": no speech
    ("Find my nephew and let him know.", []),  # nothing after "know"
    # no report: what follows the verb is its object, an addressee and a story, a time, or a place
    ("Tell my nephew the story of the three little pigs.", []),
    ("Tell the story to the guest.", []),  # no addressee before the noun phrase: its object
    ("Answer the door, take the package, and leave it on the side table.", []),
    ("Say goodbye to the guests and open the front door for them.", []),
    ("Greet the guests when they knock on the door.", []),
    ("Call my roommate to the kitchen.", []),
    ("Vacuum the living room.", []),
    # an addressee the domain has no entity for, before what opens the report
    ("Ask my husband whether he wants tea.", ["whether he wants tea"]),
    ("Tell my son that dinner is ready and then turn off the lamp.", ["dinner is ready"]),
    ("Tell the new plumber where the leak is.", ["where the leak is"]),
    # after an addressee, "when" opens what is said, but for a question
    ("Boil the carrots and let me know when they are soft.", ["they are soft"]),
    ("Tell my roommate when the cake is ready.", ["the cake is ready"]),
    ("Ask my roommate when the cake is ready.", []),
    # what stands for the step done is nothing to say ("report it")
    ("Vacuum the hallway and tell my roommate so.", []),
    # "not to": what not to do
    ("Give my nephew some candy and tell him not to eat it all.", ["not to eat it all"]),
    ("Remind my roommate not to forget the keys.", ["not to forget the keys"]),
])
def test_what_a_speech_verb_reports(home, command, reports):
    assert _reports(home, command) == reports


def test_entities_named_only_in_what_is_said_are_not_the_commands(home):
    phone_call = infer_entities(home, "Find your roommate and tell them they have a phone call", None, source="command")
    assert phone_call.entities == ["roommate"] and phone_call.reported_only == ["phone"]
    kept = infer_entities(home, "Take the phone to my roommate and tell them the phone is for them", None, source="command")
    assert "phone" in kept.entities and kept.reported_only == []  # named outside the report too
    off = infer_entities(home, "Find your roommate and tell them they have a phone call", None, source="command",
                         reported=False)
    assert off.entities == ["roommate", "phone"] and off.reports == []
    assert speech_words(phone_call.reports) == ["they", "have", "a", "phone", "call", "you", "your"]
    assert speech_words([]) is None


def test_the_reading_comes_from_the_domains_speech_actions(tmp_path: Path):
    office = write_office(tmp_path)
    assert ("tell",) in speech_verbs(office) and ("bring",) not in speech_verbs(office)
    assert _reports(office, "Tell the visitor that the stapler is on the table") == ["the stapler is on the table"]
    inference = infer_entities(office, "Tell the visitor that the stapler is on the table", None, source="command")
    assert inference.entities == ["visitor_1"] and inference.reported_only == ["stapler", "table"]
    assert other_instances(office, ["visitor_1"]) == ["visitor_2", "visitor_3"]
    assert other_instances(office, ["stapler"]) == []
    assert speech_verbs(load_domain("virtualhome")) == []  # no action takes free text: nothing is ever reported


def test_the_edits_grammar_offers_neither_the_reported_nor_a_neighbours_other_instance(home):
    """The neighbour fetches a phone for roommate_2; the command's roommate is `roommate` and its phone is
    only talked about: no grammar offers either, and what is said is made of the report's words."""
    pool = [Example("Take the phone to my second roommate", (Action("grab", ("phone",)),
                                                              Action("deliver", ("phone", "roommate_2"))))]
    command = "Find your roommate and tell them they have a phone call"
    for reported, offered in ((True, False), (False, True)):
        llm = ScriptedLLM(['approach(roommate)\nsay("you have a phone call")'])
        config = config_from_options({"mode": "edit", "reported": "on" if reported else "off"})
        result = Pipeline(home, llm, config, examples=pool).translate(command)
        grammar = llm.params[0].grammar
        entity_rules = "\n".join(line for line in grammar.splitlines() if line.startswith("ent-"))
        # said to the listener where the report is read (cas.pipeline.listener), as the model said it where not
        said = "You have a phone call." if reported else "you have a phone call"
        assert [str(a) for a in result.actions] == ['approach(roommate)', f'say("{said}")']
        assert ('"phone"' in entity_rules) is offered
        assert '"roommate_2"' not in entity_rules  # the command named `roommate`: references keep the neighbour's out
        assert ('"Find"' in grammar) is not reported  # the speech words: the report's, or all the command's
        assert result.to_dict()["reported_speech"] == (["they have a phone call"] if reported else [])
        assert result.to_dict()["reported_entities"] == (["phone"] if reported else [])
    llm = ScriptedLLM(['approach(roommate)'])
    Pipeline(home, llm, PipelineConfig(mode="edit", references=False), examples=pool).translate(command)
    assert '"roommate_2"' in llm.params[0].grammar


@pytest.mark.model
def test_the_home_default_tells_the_roommate_and_fetches_no_phone(home):
    """The README's second example through the real embedded default."""
    from cas.datasets.pools import pipeline_from_spec

    command = "Find your roommate and tell them they have a phone call"
    result = pipeline_from_spec(home, "default", use_cache=False).translate(command)
    names = [str(a) for a in result.actions]
    assert "approach(roommate)" in names and not any("phone" in a.args for a in result.actions), result.raw
    assert result.actions[-1].name == "say", result.raw
    off = pipeline_from_spec(home, "default+reported=off", use_cache=False).translate(command)
    assert "grab(phone)" in [str(a) for a in off.actions], off.raw


# a domain whose speech action also takes whom it is said to, as many robots' do
NOTIFY = """\
name: front_office
types: {location: null, person: null, object: null}
entities:
  location: [kitchen, mailroom, {name: reception, aliases: [front desk]}]
  person: [{name: manager, aliases: [boss]}, alice, visitor]
  object: [{name: package, aliases: [parcel]}, coffee]
actions:
  goto: {params: [{name: where, types: [location]}], keywords: [go to]}
  grasp: {params: [{name: what, types: [object]}], keywords: [pick up, collect, get]}
  deliver: {params: [{name: what, types: [object]}, {name: who, types: [person]}], keywords: [give, bring]}
  notify: {params: [{name: who, types: [person]}, {name: message, types: [text]}], keywords: [tell, remind, inform, let know]}
  seek: {params: [{name: who, types: [person]}], keywords: [find]}
examples:
  - {command: Bring the parcel to Alice., actions: 'grasp(package) deliver(package, alice)'}
"""


@pytest.fixture(scope="module")
def front_office(tmp_path_factory):
    path = tmp_path_factory.mktemp("notify") / "front_office.yaml"
    path.write_text(NOTIFY, encoding="utf-8")
    return load_domain(path)


@pytest.mark.parametrize("command, reports", [
    ("Tell the boss that the visitor has arrived.", ["the visitor has arrived"]),
    ("Remind Alice to collect her package from the mailroom.", ["collect her package from the mailroom"]),
    ("Find the visitor and let them know the meeting starts in five minutes.", ["the meeting starts in five minutes"]),
    ("Give the parcel to Alice.", []),
    # addressees joined by "and" or a comma are one addressee
    ("Tell Alice and the boss that the visitor has arrived.", ["the visitor has arrived"]),
    ("Tell Alice, the visitor and the boss that lunch is ready.", ["lunch is ready"]),
    ("Tell Alice and give the parcel to the boss.", []),
    # an "and" before the report's verb joins its subjects; one after it ends the report
    ("Tell the boss that Alice and the visitor are waiting.", ["Alice and the visitor are waiting"]),
    ("Tell the boss the parcel and the letter have arrived.", ["the parcel and the letter have arrived"]),
    ("Tell the boss that the visitor has arrived and give the parcel to Alice.", ["the visitor has arrived"]),
    # a name or a count with no determiner, and its finite verb, after the addressee: the report
    ("Tell the boss Alice is waiting in the kitchen.", ["Alice is waiting in the kitchen"]),
    ("Let the boss know reception needs coffee.", ["reception needs coffee"]),
    ("Tell Alice two visitors are here.", ["two visitors are here"]),
    ("Tell the boss Alice.", []),  # no verb: nothing is reported
])
def test_a_speech_action_that_also_takes_the_addressee_reports(front_office, command, reports):
    """`notify(who, message)` speaks as `say(text)` does: its keywords are speech verbs."""
    assert ("remind",) in speech_verbs(front_office)
    assert _reports(front_office, command) == reports


def test_a_report_says_whom_it_is_said_to(front_office):
    """The entities between the speech verb and the report, every one joined by "and"."""
    def whom(command: str) -> list[tuple[str, ...]]:
        return [r.addressed for r in reported_speech(front_office, command, resolver_for(front_office).mentions(command))]

    assert whom("Tell Alice and the boss that the visitor has arrived.") == [("alice", "manager")]
    assert whom("Let the visitor know the meeting starts in five minutes.") == [("visitor",)]
    assert whom("Remind Alice to collect her package from the mailroom.") == [("alice",)]  # not the mailroom


@pytest.mark.parametrize("command, program", [
    ("Tell the boss that the visitor has arrived.", 'notify(manager, "the visitor has arrived")'),
    ("Remind Alice to collect her package from the mailroom.", 'notify(alice, "collect her package from the mailroom")'),
    # no keyword before the report: the pronoun between is whom it is said to
    ("Find the visitor and let them know the meeting starts in five minutes.",
     'seek(visitor) notify(visitor, "the meeting starts in five minutes")'),
    # what a report says is not read again as a clause of its own ("... | and the visitor are waiting")
    ("Tell the boss that Alice and the visitor are waiting.", 'notify(manager, "alice and the visitor are waiting")'),
    # each addressee is told, the first too though the report is after the second
    ("Tell Alice and the boss that the visitor has arrived.",
     'notify(alice, "the visitor has arrived") notify(manager, "the visitor has arrived")'),
    # a report whose subject is a name: said, not acted on
    ("Tell the boss Alice is waiting in the kitchen.", 'notify(manager, "alice is waiting in the kitchen")'),
])
def test_the_keyword_reading_fills_the_addressee_and_the_report(front_office, command, program):
    assert " ".join(map(str, keyword_candidate(front_office, command).actions)) == program


def test_what_is_reported_asks_for_no_action_of_its_own(front_office):
    """The verbs inside a report are what is to be said ("collect" in "remind Alice to collect her
    package"), not steps: a model that fetches the package loses to the reminder."""
    command = "Remind Alice to collect her package from the mailroom."
    llm = ScriptedLLM(["goto(mailroom)\ngrasp(package)\ndeliver(package, alice)"])
    config = config_from_options({"generators": "model,keywords"})
    result = Pipeline(front_office, llm, config).translate(command)
    # the keyword reading's report, said to Alice (cas.pipeline.listener)
    assert [str(a) for a in result.actions] == ['notify(alice, "Don\'t forget to collect your package from the mailroom.")'], result.to_dict()["candidates"]
    assert result.to_dict()["reported_entities"] == ["package", "mailroom"]
    mentions = resolver_for(front_office).mentions(command)
    spans = [(r.start, r.end) for r in reported_speech(front_office, command, mentions)]
    assert command_evidence(front_office, command, ["alice"], said=spans).verb_actions == {"notify"}
    assert command_evidence(front_office, command, ["alice"]).verb_actions == {"notify", "grasp"}


@pytest.mark.model
def test_the_real_model_reminds_rather_than_fetches(front_office):
    """The domain's default through the real embedded model: the reminder, with whom it is for."""
    from cas.datasets.pools import pipeline_from_spec

    result = pipeline_from_spec(front_office, "default", use_cache=False).translate(
        "Remind Alice to collect her package from the mailroom.")
    assert [a.name for a in result.actions] == ["notify"] and result.actions[0].args[0] == "alice", result.raw


def test_the_plain_verbs_of_speech_are_heard_in_a_domain_whose_speech_action_lacks_them():
    """The lab's one speech action `tell` lists no "ask": "ask the professor whether ..." still reports."""
    lab = load_domain("examples/domains/lab/lab.yaml")
    assert "ask" not in lab.actions["tell"].keywords and ("ask",) in speech_verbs(lab)
    command = "Ask the professor whether she needs the notebook"
    reports = reported_speech(lab, command, resolver_for(lab).mentions(command))
    assert [r.text for r in reports] == ["whether she needs the notebook"] and reports[0].addressed == ("professor",)


def test_after_say_comes_what_is_said_not_whom(home_domain):
    """"Say my roommate is out": the roommate is what is said about, not whom it is said to, as after
    "tell"."""
    from cas.pipeline.reported import reported_speech as reports_of
    from cas.pipeline.resolve import resolver_for as resolver

    def read(command):
        return [(r.text, r.addressed) for r in reports_of(home_domain, command, resolver(home_domain).mentions(command))]

    assert read("Pick up the phone, say my roommate is out, and leave it on the table.") == [("my roommate is out", ())]
    assert read("Tell my roommate the car is in the garage.") == [("the car is in the garage", ("roommate",))]
    assert read("Say hello to my friend.") == []
    assert read("Say to my roommate that dinner is ready.") == [("dinner is ready", ("roommate",))]  # whom, after "to"


@pytest.mark.parametrize("command, reports, courtesy", [
    ("Thank my roommate for cooking dinner.", ["cooking dinner"], ["thank"]),
    # whom it is said to may be someone the domain has no entity for
    ("Thank the janitor for cleaning the kitchen.", ["cleaning the kitchen"], ["thank"]),
    ("Congratulate my nephew on his new job.", ["his new job"], ["congratulate"]),
    ("Apologize to my roommate for the noise and close the door.", ["the noise"], ["apologize"]),
    ("Welcome the guests to our home.", ["our home"], ["welcome"]),
    # without its own word there is nothing it is for: the stock phrase (cas.pipeline.phrases) says it
    ("Thank my friend and put the flowers in the vase.", [], []),
    ("Say thank you to the guest.", [], []),
    # with no one welcomed before it, "to" says whom: "say welcome to each of the two guests"
    ("Say welcome to each of the two guests.", [], []),
    ("Welcome everyone to the party.", ["the party"], ["welcome"]),
])
def test_a_verb_of_courtesy_reports_what_it_is_for(home, command, reports, courtesy):
    """"Thank the janitor for cleaning the kitchen" asks for thanks, not for the kitchen to be cleaned:
    what the courtesy is for is reported, with the verb it is said with."""
    found = reported_speech(home, command, resolver_for(home).mentions(command))
    assert [r.text for r in found] == reports and [r.courtesy for r in found] == courtesy
    if courtesy == ["thank"]:  # what is said is the report's words and the thanks' own
        assert {"thank", "you", "for"} <= set(speech_words(found))


def test_what_thanks_are_for_is_no_entity_of_the_command(home):
    janitor = infer_entities(home, "Thank the janitor for cleaning the kitchen.", None, source="command")
    assert janitor.entities == [] and janitor.reported_only == ["kitchen"]
    # unless a pronoun after the thanks may stand for it: the groceries are put away
    groceries = infer_entities(home, "Thank my roommate for the groceries and put them in the fridge.", None, source="command")
    assert groceries.entities == ["roommate", "groceries", "refrigerator"] and groceries.reported_only == []
    # a doing thanked for is no thing the pronoun stands for: "them" is the roommate
    dishes = infer_entities(home, "Thank my roommate for doing the dishes and ask them to take out the trash.", None,
                            source="command")
    assert "clean_dishes" not in dishes.entities


def test_the_embedded_default_puts_away_what_it_thanks_for(home):
    """Through the embedded model: the thanks are said and the groceries, referred to as "them", put in
    the fridge (the grammar offered no groceries while they were only what the thanks are for)."""
    from cas.datasets.pools import pipeline_from_spec

    steps = [str(a) for a in pipeline_from_spec(home, "default", use_cache=False)
             .translate("Thank my roommate for the groceries and put them in the fridge.").actions]
    assert 'say("Thank you for the groceries!")' in steps and "place(groceries, refrigerator)" in steps


def test_courtesy_is_reported_only_in_a_domain_that_speaks(tmp_path):
    from tests.user_domains import write_domain

    silent = load_domain(write_domain(tmp_path, """\
name: mute
types: {place: null, person: null}
entities: {place: [kitchen], person: [janitor]}
actions:
  go_to: {params: [{name: place, types: [place]}], keywords: [go]}
"""))
    assert reported_speech(silent, "Thank the janitor for cleaning the kitchen.", []) == []


def test_a_bare_noun_before_its_verb_opens_a_report_after_an_addressee(home):
    """"Tell everyone dessert is ready": no determiner, no name, but the noun's finite verb follows."""
    assert _reports(home, "Bring the cake to the table and tell everyone dessert is ready.") == ["dessert is ready"]
    assert _reports(home, "Tell my roommate mom called.") == ["mom called"]
    assert _reports(home, "Tell my nephew stories.") == []
