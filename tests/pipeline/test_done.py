"""What a tell with nothing to tell says (cas.pipeline.done): the clause before, done."""

import pytest

from cas.pipeline.done import done_report, participle


@pytest.mark.parametrize("verb, done", [
    ("clear", "cleared"), ("put", "put"), ("take", "taken"), ("bring", "brought"), ("preheat", "preheated"),
    ("grab", "grabbed"), ("chop", "chopped"), ("open", "opened"), ("fry", "fried"), ("close", "closed"),
    ("turn", "turned"), ("fix", "fixed"), ("sweep", "swept"), ("play", "played"), ("Clean", "cleaned"),
])
def test_the_past_participle(verb, done):
    assert participle(verb) == done


def test_the_clause_done_is_told_to_the_listener():
    assert done_report("clear table 1".split()) == "I have cleared table 1"
    assert done_report("please put my keys back".split(), to_speaker=True) == "I have put your keys back"
    assert done_report("put my keys back".split()) == "I have put my keys back"
    assert done_report("and then".split()) == ""
