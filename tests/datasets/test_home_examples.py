"""The home example pool (`home-examples`): maintainer-written, broad, admissible, executable, and
kept apart from the evaluation data (the home reference set) and the domain's own worked examples."""

from collections import Counter

import pytest

from cas.datasets import eup, load_dataset
from cas.datasets.base import command_key
from cas.datasets.home_examples import AUTHORED_BY, load_home_examples, validate
from cas.datasets.home_reference import categories
from cas.errors import DatasetError

# Examples allowed an impossible step in the home PDDL model, each with the reason. Empty: none needs one.
IMPOSSIBLE_ALLOWED: dict[str, str] = {}


@pytest.fixture(scope="module")
def items():
    return load_home_examples()


def test_loads_as_home_items_written_by_the_maintainers(items):
    assert len(items) >= 140
    assert load_dataset("home-examples") == items
    for item in items:
        assert item.domain == "home" and len(item.commands) == 1 and item.command.strip()
        assert item.reference and 1 <= len(item.reference) <= 6, item.id
        assert item.meta["authored_by"] == AUTHORED_BY and "not crowdsourced" in AUTHORED_BY
        assert item.meta["category"] == item.title
    assert len({i.id for i in items}) == len(items)
    assert len({command_key(i.command) for i in items}) == len(items)


def test_every_category_and_every_action_several_times(items, home_domain):
    per_category = Counter(i.title for i in items)
    assert set(per_category) == set(categories()) and len(per_category) == 18
    assert min(per_category.values()) >= 5, per_category
    used = Counter(a.name for i in items for a in i.reference)
    assert set(used) == set(home_domain.actions), set(home_domain.actions) - set(used)
    assert min(used.values()) >= 3, used


def test_every_action_admissible_and_already_critical(items, home_domain):
    for item in items:
        assert all(home_domain.check(a) is None for a in item.reference), item.id
        assert eup.critical_actions(item.reference, home_domain) == list(item.reference), item.id


def test_speech_is_not_the_command_repeated(items):
    for item in items:
        for action in item.reference:
            if action.name in ("say", "ask"):
                assert command_key(action.args[0]) != command_key(item.command), item.id


def test_no_impossible_step_in_the_pddl_model(items, home_domain):
    from cas.sim.state import check_program

    impossible = {}
    for item in items:
        bad = [f"{s.action}: {s.reason}" for s in check_program(home_domain, list(item.reference)) if s.status == "impossible"]
        if bad:
            impossible[item.id] = bad
    assert set(impossible) == set(IMPOSSIBLE_ALLOWED), impossible


def test_no_command_of_the_reference_set_or_of_the_worked_examples(items, home_domain):
    reference = {command_key(c) for i in load_dataset("home-reference") for c in i.commands}
    worked = {command_key(e.command) for e in home_domain.examples}
    assert reference and worked
    clash = [i.id for i in items if command_key(i.command) in reference | worked]
    assert not clash, f"commands also in the home reference set or home.yaml's examples: {clash}"


def test_it_is_an_example_pool_without_splits():
    from cas.datasets.pools import example_pool

    pool = example_pool("home-examples")
    assert len(pool) == len(load_home_examples()) and all(ex.actions for ex in pool)
    with pytest.raises(DatasetError, match="no splits"):
        load_dataset("home-examples", split="train")


def test_the_pipeline_shows_examples_from_the_pool(home_domain):
    from cas.datasets.pools import example_pool
    from cas.llm.scripted import ScriptedLLM
    from cas.pipeline.pipeline import Pipeline, PipelineConfig

    pool = example_pool("home-examples")
    llm = ScriptedLLM(lambda p: "" if p.startswith("The set of entities") else "deactivate(vacuum)")
    Pipeline(home_domain, llm, PipelineConfig(shots=3), examples=pool).translate("Switch the hoover off")
    shown = [ex.command for ex in pool if f'Task: "{ex.command}"' in llm.prompts[-1]]
    assert len(shown) == 3
    assert not any(ex.command in llm.prompts[-1] for ex in home_domain.examples)


def test_cas_translate_takes_the_pool(monkeypatch):
    from typer.testing import CliRunner

    from cas.cli import app

    monkeypatch.setenv("CAS_OPENAI_BASE_URL", "http://127.0.0.1:9/v1")
    out = CliRunner().invoke(app, ["translate", "Vacuum the hallway", "--examples", "home-examples",
                                   "--model", "openai:m", "--no-cache"])
    assert out.exit_code == 3 and "CAS_OPENAI_BASE_URL" in out.output  # the pool loaded; the server is not there


def test_translate_examples_option_names_the_pool():
    from cas.datasets.pools import resolve_spec

    assert resolve_spec("home-examples") == "home-examples"
    assert resolve_spec("virtualhome-eup") == "virtualhome-eup@train"
    assert resolve_spec("virtualhome-eup", "validation") == "virtualhome-eup@validation"
    assert resolve_spec("virtualhome-eup@dev", "validation") == "virtualhome-eup@dev"


def test_cli_stats():
    from typer.testing import CliRunner

    from cas.cli import app

    out = CliRunner().invoke(app, ["data", "stats", "home-examples"])
    assert out.exit_code == 0, out.output
    assert "dataset: home-examples" in out.output and "vocabulary: 17 actions" in out.output


GOOD = {"id": "x-1", "category": "Vacuum", "command": "Hoover the garage.", "actions": "vacuum(garage)"}


@pytest.mark.parametrize("change, message", [
    ({"id": ""}, "unique id"),
    ({"category": "Cooking"}, "unknown category"),
    ({"command": " "}, "no command"),
    ({"actions": ""}, "no actions"),
    ({"actions": "vacuum(coffee_table)"}, "not a room"),
    ({"actions": "fly(kitchen)"}, "unknown action"),
    ({"actions": "grab(spaceship)"}, "unknown entity"),
    ({"actions": "grab(keys"}, "actions"),
])
def test_validation_names_the_example(change, message):
    with pytest.raises(DatasetError, match=message):
        validate({"examples": [{**GOOD, **change}]}, "t.yaml")


def test_validation_rejects_repeats():
    assert len(validate({"examples": [GOOD]})) == 1
    with pytest.raises(DatasetError, match="unique id"):
        validate({"examples": [GOOD, {**GOOD, "command": "Vacuum the garage floor."}]})
    with pytest.raises(DatasetError, match="already in the pool"):
        validate({"examples": [GOOD, {**GOOD, "id": "x-2", "command": "hoover  the GARAGE!"}]})
    with pytest.raises(DatasetError, match="no examples"):
        validate({})
