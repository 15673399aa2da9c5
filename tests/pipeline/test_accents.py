"""Accented letters in a command (cas.pipeline.accents): "café" names the entity `cafe`, and what the
robot says keeps the command's accents."""

import pytest

from cas.actions import Action
from cas.domain.load import parse_domain
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.accents import accented_words, plain, restore, restore_program
from cas.pipeline.pipeline import Pipeline, PipelineConfig

CAFE = """\
name: cafe_robot
types: {place: null, person: null, item: null}
entities:
  place: [cafe, kitchen]
  person: [{name: zoe}, {name: chef}]
  item: [menu]
actions:
  go_to: {description: go to a place, params: [{name: place, types: [place]}], keywords: [go to, go]}
  pick_up: {description: pick up a thing, params: [{name: thing, types: [item]}], keywords: [get, pick up]}
  put_down:
    description: put the thing down in a place
    params: [{name: thing, types: [item]}, {name: place, types: [place]}]
    keywords: [put, bring]
  tell:
    description: say something to a person
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, let know]
"""


def test_plain_keeps_every_offset_and_turns_only_letters_with_one_plain_form():
    assert plain("Bring it to the café, Zoë.") == "Bring it to the cafe, Zoe."
    assert plain("naïve façade") == "naive facade"
    for text in ("Straße", "ﬁsh", "日本", "café"):
        assert len(plain(text)) == len(text)
    assert plain("Straße") == "Straße"  # no one-letter plain form: kept
    assert plain("plain text") == "plain text"


def test_the_command_words_get_their_accents_back_in_free_text():
    words = accented_words("Tell Zoë the café opens at noon.")
    assert words == {"zoe": "Zoë", "cafe": "café"}
    assert restore("The cafe opens at noon, zoe.", words) == "The café opens at noon, Zoë."  # as the command wrote it
    assert restore("Cafe time.", words) == "Café time."  # a capital stays a capital
    assert restore("cafeteria", words) == "cafeteria"  # whole words only


def test_only_text_parameters_are_restored():
    domain = parse_domain(CAFE)
    program = [Action("go_to", ("cafe",)), Action("tell", ("chef", "The cafe is open."))]
    assert restore_program(domain, program, {"cafe": "café"}) == [
        Action("go_to", ("cafe",)), Action("tell", ("chef", "The café is open."))]


def test_an_accented_place_is_the_entity_and_the_speech_keeps_its_accent():
    """Before, "café" named no entity (the program had nowhere to put the menu) and speech was cut at the
    accent ("caf é")."""
    domain = parse_domain(CAFE)
    llm = ScriptedLLM(["menu, cafe", "pick_up(menu)\nput_down(menu, cafe)"])
    result = Pipeline(domain, llm, PipelineConfig(entities="both")).translate("Bring the menu to the café.")
    assert "cafe" in result.entities and result.command == "Bring the menu to the café."
    assert [str(a) for a in result.actions] == ["pick_up(menu)", "put_down(menu, cafe)"]
    assert all("é" not in p for p in llm.prompts)  # the model reads the plain letters, as entity names are written

    said = Pipeline(domain, ScriptedLLM(["chef", 'tell(chef, "The cafe is closed today.")']),
                    PipelineConfig(entities="both")).translate("Tell the chef the café is closed today.")
    assert [str(a) for a in said.actions] == ['tell(chef, "The café is closed today.")']
    assert said.reported_speech == ["the café is closed today"]


@pytest.mark.model
def test_the_real_default_reads_an_accented_place_and_says_it_back():
    """Through the real embedded model: the café is the entity, and the speech writes it as the command did."""
    from cas.datasets.pools import pipeline_from_spec

    domain = parse_domain(CAFE)
    pipe = pipeline_from_spec(domain, "default", use_cache=False)
    brought = pipe.translate("Bring the menu to the café.")
    assert "cafe" in brought.entities
    said = pipe.translate("Let Zoë know the café is closed today.")
    speech = [a.args[-1] for a in said.actions if a.name == "tell"]
    assert speech and all("café" in s.lower() or "cafe" not in s.lower() for s in speech), said.actions
    assert not any("caf é" in s for s in speech)
