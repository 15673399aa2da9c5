"""tools/readings_digest.py: what the pipeline reads from each command alone, for every evaluation and
development set, and which commands read differently between two digests."""

from tests.tools import load_tool


def test_the_digest_covers_every_set_and_the_comparison_names_what_changed():
    tool = load_tool("readings_digest")
    digest = tool.readings()
    sets = {key.split("|")[0] for key in digest}
    assert {"virtualhome-eup", "home-reference", "examples/domains/hotel/reference.jsonl"} <= sets
    assert len([k for k in digest if k.startswith("virtualhome-eup|validation|")]) == 564
    assert tool.compare(digest, digest) == []
    # each command's parts, with what each asks for and where its steps come
    before = next(v for k, v in digest.items() if k.endswith("|Switch off the living room light before you go to bed."))
    assert [(text, rank) for text, _, rank in before["parts"]] == [
        ("Switch off the living room light", 0), ("before you go to bed", 1)]
    assert "deactivate" in before["parts"][0][1]
    key = next(k for k, v in digest.items() if v["reports"])  # a command that reports speech
    changed = {**digest, key: {**digest[key], "reports": []}}
    del changed[next(k for k in digest if k != key)]
    lines = tool.compare(digest, changed)
    assert len(lines) == 2 and any(line == f"{key}: reports" for line in lines)
