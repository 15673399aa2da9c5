import pytest

from cas.actions import Action, format_sequence, parse_sequence
from cas.errors import BadInputError


def test_round_trip_with_text_and_commas():
    seq = [Action("move_to", ("bedroom",)), Action("say", ("you have a call, come",)), Action("place", ("mail", "table"))]
    text = format_sequence(seq, sep=" ")
    assert text == 'move_to(bedroom) say("you have a call, come") place(mail, table)'
    assert parse_sequence(text) == seq


def test_parse_accepts_lines_and_commas_between_actions():
    assert parse_sequence("a(x),\nb(y, z); c()") == [Action("a", ("x",)), Action("b", ("y", "z")), Action("c")]


@pytest.mark.parametrize("bad", ["move_to(", "hello world", "a(x) )"])
def test_parse_rejects_malformed(bad):
    with pytest.raises(BadInputError):
        parse_sequence(bad)


def test_dict_round_trip():
    a = Action("deliver", ("soda", "user"))
    assert Action.from_dict(a.to_dict()) == a
    with pytest.raises(BadInputError):
        Action.from_dict({"args": []})
