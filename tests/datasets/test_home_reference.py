"""The maintainers' home reference set: shape, validity, provenance of the generated summaries."""

from collections import Counter

from cas.datasets import eup
from cas.datasets.home_reference import categories, load_home_reference, prompt_hash, read_generated, read_sequences, summary_prompt_for


def test_every_category_has_at_least_two_sequences_and_40_in_all():
    items = load_home_reference()
    per = Counter(i.title for i in items)
    assert len(categories()) == 18
    assert set(per) == set(categories()) and min(per.values()) >= 2
    assert len(items) >= 40


def test_two_hand_written_commands_and_one_generated_each():
    generated = read_generated()
    assert "GENERATED" in generated["about"]
    for item in load_home_reference():
        assert len(item.commands) == 3, item.id
        assert item.meta["command_sources"][:2] == ["maintainer", "maintainer"]
        assert item.meta["command_sources"][2].startswith("generated:")
        gen = item.meta["generated"]
        assert gen["generated"] is True and gen["temperature"] == 0.0 and gen["model"]
        assert "maintainers" in item.meta["authored_by"]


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
