"""Things a command names that the domain has no entity for (cas.pipeline.unknown), read from the
command's shape and the domain's words, on the shipped home and the example domains."""

from pathlib import Path

import pytest

from cas.domain.load import load_domain
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.entities import infer_entities
from cas.pipeline.pipeline import Pipeline, PipelineConfig
from cas.pipeline.unknown import unknown_warning, unknown_words

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


def unknown(domain, command: str) -> list[str]:
    inference = infer_entities(domain, command, None, source="command")
    return unknown_words(domain, command, inference.mentions, inference.reports)


@pytest.mark.parametrize("command, expected", [
    ("Water the plants.", ["plants"]),
    ("Take out the trash, then feed the cat.", ["trash", "cat"]),
    ("Wash the dirty towels in the bathroom and the towels again.", ["towels"]),  # the head of the run, once
    ("Bring me a soda from the kitchen.", []),
    ("Find your roommate and tell them they have a phone call.", []),  # "a phone call" names the phone
    ("Tell my roommate that the plants need water.", []),  # only what is to be said
    ("Turn on the lamp in a minute.", []),  # a word of time
    ("Put the apple on the other one.", []),  # a vague word
    ("asdkjh qwe zzz", ["asdkjh", "qwe", "zzz"]),  # no word the domain knows: every word
    ("Refuel the spaceship.", ["spaceship"]),
    ("Vacuum", []),
])
def test_the_heads_no_entity_names_are_found(home_domain, command, expected):
    assert unknown(home_domain, command) == expected


def test_the_words_of_the_actions_count_as_known():
    # the tabletop's actions put blocks down "on the table"; the restaurant takes "the order"
    assert unknown(load_domain(DOMAINS / "tabletop" / "tabletop.yaml"), "Put the red block on the table.") == []
    assert unknown(load_domain(DOMAINS / "restaurant" / "restaurant.yaml"), "Take the order at the window table.") == []
    assert unknown(load_domain(DOMAINS / "lab" / "lab.yaml"), "Bring the microscope to the professor.") == ["microscope"]


def test_the_pipeline_reports_them_and_leaves_the_program_as_it_is(home_domain):
    answers = ["", "grab(soda)\ndeliver(soda, user)"]
    config = PipelineConfig()
    plain = Pipeline(home_domain, ScriptedLLM(answers), config).translate("Bring me a soda.")
    flagged = Pipeline(home_domain, ScriptedLLM(answers), config).translate("Bring me a soda and the newspaper.")
    assert plain.unknown_words == [] and flagged.unknown_words == ["newspaper"]
    assert flagged.to_dict()["unknown_words"] == ["newspaper"]
    assert [str(a) for a in flagged.actions] == [str(a) for a in plain.actions]
    assert unknown_warning("home", ["newspaper", "cat"]) == (
        "the home domain has no entity for 'newspaper', 'cat'; the program may not do what was asked "
        "(add the entity to the domain file, or say it with the domain's names)")


@pytest.mark.model
def test_the_embedded_model_answers_and_the_warning_says_what_the_home_lacks(home_domain):
    """Through the real embedded default, a command about plants gets the home's nearest program and the
    word the home has no entity for."""
    from cas.datasets.pools import pipeline_from_spec

    result = pipeline_from_spec(home_domain, "default", use_cache=False).translate("Water the plants in the living room.")
    assert result.unknown_words == ["plants"]
    assert all(home_domain.check(a) is None for a in result.actions)
