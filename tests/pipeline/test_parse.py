from cas.pipeline.parse import parse_output


def verbs(text):
    return [(a.verb, a.args) for a in parse_output(text).actions]


def test_predicate_lines_several_per_line_and_quotes():
    assert verbs('Walk(roommate), Find(phone)\nTalk("I found my phone!")') == [
        ("Walk", ("roommate",)), ("Find", ("phone",)), ("Talk", ("I found my phone!",))]


def test_a_quoted_argument_after_a_comma_loses_its_quotes():
    """`tell(ben, "lunch is ready")`: the text is what the quotes hold, with a comma inside kept."""
    assert verbs('tell(ben, "lunch is ready")\nnotify(anna , \'the room, at last, is free\')') == [
        ("tell", ("ben", "lunch is ready")), ("notify", ("anna", "the room, at last, is free"))]


def test_virtualhome_lines_with_two_objects():
    assert verbs("[Walk] <HOME OFFICE> (1)\n[PutBack] <plate> (1) <table> (2)\n[StandUp]") == [
        ("Walk", ("HOME OFFICE",)), ("PutBack", ("plate", "table")), ("StandUp", ())]


def test_numbered_and_bulleted_lists():
    assert verbs("1. move_to(kitchen)\n2) grab(apple)\n- deliver(apple, user)") == [
        ("move_to", ("kitchen",)), ("grab", ("apple",)), ("deliver", ("apple", "user"))]


def test_json_forms():
    assert verbs('[{"name": "grab", "args": ["apple"]}]') == [("grab", ("apple",))]
    assert verbs('```json\n{"actions": [{"action": "say", "arguments": {"speech": "hi"}}]}\n```') == [("say", ("hi",))]


def test_free_form_and_garbage():
    out = parse_output("1. Walk to the kitchen\n@@@ ??? ###\n")
    assert out.actions[0].free_form and out.actions[0].verb == "Walk to the kitchen"
    assert out.unparsed == ["@@@ ??? ###"]
    assert parse_output("").actions == []
