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


__all__ = ["SKIPPED", "comes_from", "ends_with", "only_after", "preposition_before", "words_before"]
