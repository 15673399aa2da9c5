"""The maintainers' home reference set: shape, validity, three hand-written commands, the optional generated summaries."""

from collections import Counter

import pytest
import yaml

from cas.datasets import eup, home_reference
from cas.datasets.home_reference import categories, load_home_reference, prompt_hash, read_generated, read_sequences, same_command_key, summary_prompt_for
from cas.datasets.registry import load
from cas.errors import DatasetError


def test_every_category_has_at_least_two_sequences_and_40_in_all():
    items = load_home_reference()
    per = Counter(i.title for i in items)
    assert len(categories()) == 18
    assert set(per) == set(categories()) and min(per.values()) >= 2
    assert len(items) >= 40


def test_three_distinct_maintainer_written_commands_each(home_domain):
    items = load_home_reference()
    assert len(items) == 48
    owner: dict[str, str] = {}
    examples = {same_command_key(e.command) for e in home_domain.examples}
    for item in items:
        assert len(item.commands) == 3 and all(c.strip() for c in item.commands), item.id
        keys = [same_command_key(c) for c in item.commands]
        assert len(set(keys)) == 3, item.id
        for key in keys:
            assert owner.setdefault(key, item.id) == item.id, f"{item.id} shares a command with {owner[key]}"
            assert key not in examples, f"{item.id}: a worked example of home.yaml"
        assert item.meta["command_sources"] == ["maintainer"] * 3
        assert "generated" not in item.meta
        assert "maintainers" in item.meta["authored_by"] and "hand-written" in item.meta["authored_by"]
        assert "all three commands hand-written" in item.meta["commands_by"]


def test_dataset_notes_say_the_commands_are_maintainer_written():
    loaded = load("home-reference")
    assert "all three commands hand-written, none model-generated" in loaded.notes["commands_by"]
    assert [i.to_dict() for i in loaded.items] == [i.to_dict() for i in load_home_reference()]


def _read_with(monkeypatch, tmp_path, commands):
    path = home_reference.data_path("home_reference.yaml")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data["sequences"][0]["commands"] = commands
    fake = tmp_path / "data"
    fake.mkdir(exist_ok=True)
    (fake / "home_reference.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    real = home_reference.data_path
    monkeypatch.setattr(home_reference, "data_path", lambda name: fake / name if name == "home_reference.yaml" else real(name))
    home_reference.read_sequences.cache_clear()
    try:
        return home_reference.read_sequences()
    finally:
        home_reference.read_sequences.cache_clear()


@pytest.mark.parametrize("commands, message", [
    (["Turn off the alarm.", "Silence the alarm."], "exactly 3"),
    (["Turn off the alarm.", "Silence the alarm.", "Wake my roommate.", "One more."], "exactly 3"),
    (["Turn off the alarm.", "Silence the alarm.", " "], "exactly 3"),
    (["Turn off the alarm.", "Silence the alarm.", "turn off  the alarm!"], "differ"),
])
def test_the_loader_wants_three_distinct_commands(monkeypatch, tmp_path, commands, message):
    with pytest.raises(DatasetError, match=message):
        _read_with(monkeypatch, tmp_path, commands)


def test_generated_summaries_are_optional_and_labelled():
    generated = read_generated()
    assert "GENERATED" in generated["about"] and "not part of the home-reference dataset" in generated["about"]
    for plain, item in zip(load_home_reference(), load_home_reference(include_generated=True)):
        assert item.commands[:3] == plain.commands, item.id
        assert len(item.commands) == 4 and item.meta["command_sources"][:3] == ["maintainer"] * 3
        assert item.meta["command_sources"][3].startswith("generated:")
        gen = item.meta["generated"]
        assert gen["generated"] is True and gen["temperature"] == 0.0 and gen["model"]


def test_generated_summaries_are_not_stale():
    stored = read_generated()["summaries"]
    for seq in read_sequences():
        assert stored[seq["id"]]["prompt_sha256"] == prompt_hash(summary_prompt_for(seq)), seq["id"]


def test_references_are_already_critical_actions(home_domain):
    for item in load_home_reference():
        assert eup.critical_actions(item.reference, home_domain) == list(item.reference), item.id
        assert all(home_domain.check(a) is None for a in item.reference)


def test_no_worked_example_of_the_domain_is_reused(home_domain):
    commands = {c.lower().strip(" .") for i in load_home_reference() for c in i.commands}
    references = {tuple(i.reference) for i in load_home_reference()}
    for example in home_domain.examples:
        assert example.command.lower().strip(" .") not in commands
        assert tuple(example.actions) not in references
