"""The words right before a mention, the one reading of them that the pipeline's readings share.

Where a thing goes ("to the kitchen"), where it comes from ("from room 101", "out of the freezer"), whom
it is for ("for the student") and what a speech verb says ("announce room service") are all read from
the word before the mention, with the determiners and the particles that say nothing of its role
("bring back the towels") skipped.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.pipeline.reported import DETERMINERS
from cas.pipeline.resolve import Mention

SKIPPED = DETERMINERS | frozenset({"back", "over"})
_WORD = re.compile(r"[a-z']+")


def words_before(text: str, mention: Mention) -> list[str]:
    """The words of `text` before a mention, those of `SKIPPED` right before it left out."""
    words = _WORD.findall(text[:mention.start].lower())
    while words and words[-1] in SKIPPED:
        words.pop()
    return words


def ends_with(words: Sequence[str], phrase: str) -> bool:
    """Whether `words` end with the words of `phrase`: a keyword right before a mention ("please pick
    up" ends with `pick up`)."""
    parts = phrase.split()
    return list(words[-len(parts):]) == parts


def preposition_before(text: str, mention: Mention) -> str:
    """The word before a mention, determiners and particles skipped ("from the kitchen": `from`)."""
    words = words_before(text, mention)
    return words[-1] if words else ""


def comes_from(text: str, mention: Mention) -> bool:
    """Whether a mention is where something comes from: after "from" or "out of" ("take the rack out of
    the freezer")."""
    words = words_before(text, mention)
    return words[-1:] == ["from"] or words[-2:] == ["out", "of"]


def only_after(command: str, mentions: Sequence[Mention], preposition: str) -> list[str]:
    """The entities every mention of which comes right after `preposition` ("from the kitchen"; "out
    of" for `from`: "take the rack out of the freezer")."""
    seen: dict[str, bool] = {}
    for mention in mentions:
        here = comes_from(command, mention) if preposition == "from" else preposition_before(command, mention) == preposition
        seen[mention.entity] = seen.get(mention.entity, True) and here
    return [entity for entity, only in seen.items() if only]


# a clause that says where something is, not what to do: "I left them on the bedside table", "it's
# probably in the kitchen", "I think they're on the desk"; not a first-person account of doing
# ("I sit down on the toilet", VirtualHome's descriptions) nor a request ("I'd like you to put it on
# the desk")
_STATEMENT_OPENERS = frozenset({"i", "i've", "i'm", "it", "it's", "they're", "i'd"})
_BEING_SOMEWHERE = frozenset({"left", "forgot", "saw", "kept", "is", "are", "was", "were", "be", "it's",
                              "they're", "that's"})
_AT_A_PLACE = frozenset({"on", "in", "at", "inside", "under", "by", "near"})
_CLAUSE_BREAK = re.compile(r"[.;!?,]|\b(?:and|but|then|so|because)\b", re.IGNORECASE)


def where_it_is(text: str, mention: Mention) -> bool:
    """Whether a mention is where the speaker says something is: after "on", "in", "at"... in a clause
    that opens with "I" or "it" and says something is or was left there, with no "you" in it ("I left
    them on the bedside table"; not "put them on the table", "I sit down on the toilet" or "I need you
    to put it on the desk")."""
    clause = _CLAUSE_BREAK.split(text[:mention.start])[-1]
    words = _WORD.findall(clause.lower())
    return bool(words) and words[0] in _STATEMENT_OPENERS and bool(set(words) & _BEING_SOMEWHERE) \
        and "you" not in words and preposition_before(text, mention) in _AT_A_PLACE


def only_where_things_are(text: str, mentions: Sequence[Mention]) -> list[str]:
    """The entities every mention of which is where the speaker says something is (`where_it_is`)."""
    seen: dict[str, bool] = {}
    for mention in mentions:
        seen[mention.entity] = seen.get(mention.entity, True) and where_it_is(text, mention)
    return [entity for entity, only in seen.items() if only]


__all__ = ["SKIPPED", "comes_from", "ends_with", "only_after", "only_where_things_are", "preposition_before",
           "where_it_is", "words_before"]
