"""The words right before a mention (cas.pipeline.wording), read the one way every reading shares."""

from cas.pipeline.resolve import Mention
from cas.pipeline.wording import comes_from, preposition_before, words_before


def mention_of(text: str, words: str) -> Mention:
    start = text.index(words)
    return Mention(words.replace(" ", "_"), start, start + len(words), words)


def test_determiners_and_role_free_particles_are_skipped():
    text = "Bring back these towels from the laundry to my room."
    assert preposition_before(text, mention_of(text, "towels")) == "bring"
    assert preposition_before(text, mention_of(text, "laundry")) == "from"
    assert preposition_before(text, mention_of(text, "room")) == "to"
    assert words_before(text, mention_of(text, "towels")) == ["bring"]
    assert preposition_before("towels", Mention("towels", 0, 6, "towels")) == ""


def test_a_source_is_after_from_or_out_of():
    text = "Take the rack out of the freezer and the tubes from some box to the bench."
    assert comes_from(text, mention_of(text, "freezer")) and comes_from(text, mention_of(text, "box"))
    assert not comes_from(text, mention_of(text, "rack")) and not comes_from(text, mention_of(text, "bench"))


def test_where_the_speaker_says_a_thing_is_is_read_from_a_statement_not_an_order():
    from cas.pipeline.wording import only_where_things_are, where_it_is

    text = "Can you bring my keys? I left them on the bedside table"
    assert where_it_is(text, mention_of(text, "bedside table"))
    assert not where_it_is("Put them on the bedside table", mention_of("Put them on the bedside table", "bedside table"))
    # a first-person account of doing, or a request, says nothing of where a thing is
    for text in ("I sit down on the bedside table", "I need you to put the keys on the bedside table"):
        assert not where_it_is(text, mention_of(text, "bedside table")), text
    said = "Find my phone, it's probably in the kitchen, and put it on the desk"
    assert only_where_things_are(said, [mention_of(said, "phone"), mention_of(said, "kitchen"), mention_of(said, "desk")]) == ["kitchen"]
