"""tools/copy_probe.py: each item is shown its own program alone, and the table counts the copies."""

import json

from cas.datasets.registry import load_dataset
from tests.tools import load_tool


def test_an_editor_that_always_answers_one_program_copies_exactly_the_items_that_have_it(fixture_path, tmp_path):
    tool = load_tool("copy_probe")
    items = load_dataset(fixture_path, "validation")
    answer = list(items[0].reference)
    script = tmp_path / "one-program.json"
    script.write_text(json.dumps({"default": "\n".join(map(str, answer)) + "\n\n"}))
    out = tmp_path / "probe.md"
    assert tool.main(["--dataset", fixture_path, "--split", "validation", "--model", f"scripted:{script}+mode=edit",
                      "--out", str(out)]) == 0
    expected = sum(list(it.reference) == answer for it in items)
    assert 1 <= expected < len(items)
    text = out.read_text()
    assert text.startswith(f"`python tools/copy_probe.py --dataset {fixture_path} --split validation")
    assert f"| {len(items)} (0) | {expected} ({expected / len(items):.1%}) |" in text
