"""Looking for a person nobody says where to find, before dealing with them (cas.pipeline.search, part
of `+arrive`), on the ward example domain (its `find` is what "find" reads as) and domains written here."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.pipeline.reported import reported_speech
from cas.pipeline.resolve import resolver_for
from cas.pipeline.search import looked_for, search_action

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


@pytest.fixture(scope="module")
def ward():
    return load_domain(DOMAINS / "ward" / "ward.yaml")


def look(domain, command: str, program: str) -> str:
    mentions = resolver_for(domain).mentions(command)
    actions, _ = looked_for(domain, command, mentions, reported_speech(domain, command, mentions),
                            parse_sequence(program), 8)
    return " ".join(map(str, actions))


def test_the_search_action_is_read_from_the_keywords_or_the_role(ward, tmp_path):
    assert search_action(ward).name == "find"
    assert search_action(load_domain(DOMAINS / "restaurant" / "restaurant.yaml")) is None  # nothing finds
    path = tmp_path / "rover.yaml"
    path.write_text("""name: rover
types: {site: null, person: null}
entities: {site: [crater], person: [geologist]}
actions:
  drive: {params: [{name: site, types: [site]}], keywords: [drive to], role: navigation}
  scan_for: {params: [{name: who, types: [person]}], keywords: [scan for], role: search}
""")
    assert search_action(load_domain(path)).name == "scan_for"  # the declared role, with no "find" keyword


def test_a_person_nobody_says_where_to_find_is_looked_for_before_the_step_on_them(ward):
    assert look(ward, "Give the patient chart to the doctor.", "hand_over(chart, doctor)") == \
        "find(doctor) hand_over(chart, doctor)"
    assert look(ward, "Fetch the pills from the pharmacy and hand them to the nurse.",
                "navigate(pharmacy) pick(medicine) hand_over(medicine, nurse)") == \
        "navigate(pharmacy) pick(medicine) find(nurse) hand_over(medicine, nurse)"
    # the first person the command names, before its first speech step
    assert look(ward, "Let the nurse know that room 102 needs a blanket.", 'speak("room 102 needs a blanket")') == \
        'find(nurse) speak("room 102 needs a blanket")'


def test_no_search_where_the_command_says_where_or_the_program_has_one(ward):
    assert look(ward, "Remind the patient in room 102 to drink some water.", 'navigate(room_102) speak("drink some water")') == \
        'navigate(room_102) speak("drink some water")'
    assert look(ward, "Find the doctor and tell him the results are ready.", 'find(doctor) speak("the results are ready")') == \
        'find(doctor) speak("the results are ready")'
    # a person only inside what is said is not dealt with
    assert look(ward, "Announce that the doctor is coming.", 'speak("the doctor is coming")') == 'speak("the doctor is coming")'


@pytest.mark.model
def test_real_model_through_the_pipeline_looks_for_the_doctor(ward):
    """The ward's default through the real embedded model: "give the patient chart to the doctor" is
    the program a person writes, the search reported with the way to places."""
    from cas.datasets.pools import pipeline_from_spec

    result = pipeline_from_spec(ward, "default", use_cache=False).translate("Give the patient chart to the doctor.")
    assert [str(a) for a in result.actions] == ["find(doctor)", "hand_over(chart, doctor)"], result.actions
    assert "find(doctor)" in [str(a) for a in result.arrived]


def test_whoever_is_around_is_not_looked_for_before_an_announcement(tmp_path):
    """"Let everyone know ..." speaks to whoever is around: no search, where "the team" has one."""
    path = tmp_path / "floor.yaml"
    path.write_text("""name: floor
types: {place: null, person: null}
entities: {place: [kitchen], person: [{name: team, aliases: [everyone, everybody, staff]}]}
actions:
  go_to: {params: [{name: where, types: [place]}], keywords: [go], role: navigation}
  find: {params: [{name: who, types: [person]}], keywords: [find], role: search}
  tell: {params: [{name: who, types: [person]}, {name: what, types: [text]}], keywords: [tell, let know]}
examples:
  - {command: Go to the kitchen., actions: go_to(kitchen)}
""")
    floor = load_domain(path)
    assert look(floor, "Tell the team that lunch is served.", 'tell(team, "lunch is served")') == \
        'find(team) tell(team, "lunch is served")'
    for command in ("Let everyone know that lunch is served.", "Tell everybody that lunch is served."):
        assert look(floor, command, 'tell(team, "lunch is served")') == 'tell(team, "lunch is served")', command


def test_where_the_examples_only_look_for_people_they_are_looked_for_before_they_are_dealt_with(tmp_path):
    """A vet clinic whose worked examples never go anywhere but look for the owner before speaking to
    them (`find(owner) say(...)`): a person is looked for before the first step that deals with them,
    the welcome before the leading; the dog, which the examples lead without looking, is not."""
    from tests.user_domains import VET, write_domain

    vet = load_domain(write_domain(tmp_path, VET))
    assert look(vet, "Ask the owner whether the dog has eaten today.", 'ask("Has the dog eaten today?")') == \
        'find(owner) ask("Has the dog eaten today?")'
    assert look(vet, "Welcome Mrs Jones and take her to the exam room.", 'say("Welcome!") lead(owner, exam_room)') == \
        'find(owner) say("Welcome!") lead(owner, exam_room)'
    assert look(vet, "Weigh the puppy.", "weigh(dog)") == "weigh(dog)"
    assert look(vet, "Bring the leash to the owner in the waiting room.", "take(leash) hand(leash, owner)") == \
        "take(leash) hand(leash, owner)"  # the command says where they are
