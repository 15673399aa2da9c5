"""Task Traces: the fixture (written in the interface's record format) through the paper's filters."""

import json
from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.datasets.registry import load_dataset
from cas.datasets.summarize import summary_prompt, task_for
from cas.datasets.task_traces import filter_file, read_task_traces
from cas.errors import DatasetError

FIXTURES = Path(__file__).parent / "fixtures"
SAMPLE = FIXTURES / "task_traces_sample.json"
EXCLUDE = FIXTURES / "task_traces_exclude.txt"


def test_reads_every_sequence_with_ids():
    traces = read_task_traces(SAMPLE)
    assert len(traces) == 7
    phone = next(t for t in traces if t.id == "worker_a/Phone/0")
    assert phone.steps[0].name == "find" and phone.steps[0].args == (("object", "Roommate"),)


def test_filters_with_counts_at_each_stage():
    report = filter_file(SAMPLE, EXCLUDE)
    assert report.stages == [("read", 7), ("maps onto the home domain", 6),
                             ("critical actions described", 5), ("not excluded", 3)]
    assert "unspecified" in report.dropped["worker_b/Greeting/0"]
    assert "without a description: step 1" in report.dropped["worker_a/Get Mail/1"]
    assert report.dropped["worker_b/Ask About Day/0"] == "excluded: purely social task"
    kept = {i.id: i for i in report.items}
    assert set(kept) == {"worker_a/Phone/0", "worker_a/Get Mail/0", "worker_b/Groceries/0"}
    # the undescribed move_to(mail) is implied by grab(mail), so it neither blocks nor stays
    assert list(kept["worker_a/Get Mail/0"].reference) == parse_sequence("grab(mail) place(mail, coffee_table)")
    # wait is extraneous; entity display names resolve onto the home domain
    assert list(kept["worker_b/Groceries/0"].reference) == parse_sequence(
        "grab(groceries) move_to(kitchen) place(groceries, countertop)")
    assert kept["worker_a/Phone/0"].meta["descriptions"][0] == "look for him"


def test_without_an_exclusion_list_the_judged_ones_stay():
    assert filter_file(SAMPLE).stages[-1] == ("not excluded", 5)


def test_as_a_dataset_name():
    items = load_dataset(f"tasktraces:{SAMPLE}?exclude={EXCLUDE}")
    assert len(items) == 3 and all(i.domain == "home" for i in items)


@pytest.mark.parametrize("content, message", [
    ("[]", "keyed by"),
    ('{"data/w": {"nothing": 1}}', "command_history"),
    ('{"data/w": {"command_history": {"Phone": [[{"description": "x"}]]}}}', "Phone[0][0]"),
    ("{oops", "not JSON"),
])
def test_malformed_files_are_dataset_errors(tmp_path, content, message):
    path = tmp_path / "t.json"
    path.write_text(content)
    with pytest.raises(DatasetError, match=message.replace("[", r"\[").replace("]", r"\]")):
        read_task_traces(path)


def test_the_summarization_prompt_is_the_papers():
    prompt = summary_prompt(task_for("Phone"), ["look for him", "inform him about the call",
                                                 "place the phone on the table and ask him to talk"])
    assert prompt == (
        "You are home and the phone rings. The person on the other end of the line asks to speak to your roommate. "
        "Please summarize the following steps as a short sentence. Skip or combine unimportant steps. "
        "Phrase it as a command to yourself in the second person.\n\n"
        "1. look for him\n2. inform him about the call\n3. place the phone on the table and ask him to talk\n")


def test_fixture_follows_the_vendored_record_format():
    vocab = json.loads((Path(__file__).resolve().parents[2] / "src/cas/datasets/data/task_traces/vocabulary.json").read_text())
    fmt = vocab["record_format"]["data/<workerId>"]
    sample = json.loads(SAMPLE.read_text())
    for key, record in sample.items():
        assert key.startswith("data/") and set(record) == set(fmt)
        for sequences in record["command_history"].values():
            for step in (s for seq in sequences for s in seq):
                assert set(step) <= {"name", "description", "args"}
                assert all(set(a) == {"argname", "argval"} for a in step["args"])


def test_summarize_adds_the_generated_command_with_the_papers_prompt():
    from cas.datasets.task_traces import summarize_items
    from cas.llm.scripted import ScriptedLLM

    llm = ScriptedLLM(["Find your roommate and tell them they have a phone call.\nextra line"])
    items = [i for i in filter_file(SAMPLE, EXCLUDE).items if i.id == "worker_a/Phone/0"]
    (item,) = summarize_items(items, llm)
    assert item.commands == ("Find your roommate and tell them they have a phone call.",)
    assert item.meta["generated"]["model"] == "scripted" and item.meta["generated"]["temperature"] == 0.0
    assert llm.params[0].temperature == 0.0
    assert llm.prompts[0].endswith("1. look for him\n2. inform him about the call\n"
                                   "3. place the phone on the table and ask him to talk\n")
    assert llm.prompts[0].startswith(task_for("Phone") + " Please summarize the following steps")
