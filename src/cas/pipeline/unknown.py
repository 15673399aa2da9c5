"""Things a command names that the domain has no entity for: "water the plants" in a home without
plants, "take out the trash" where nothing is trash.

The pipeline always answers with the domain's actions over the domain's entities, so such a command
gets a program about something else (a neighbour's program, a lamp switched on), and nothing says
so. This reading finds the words, so the result can say it (`PipelineResult.unknown_words`, a warning
line from `cas translate`). It reads no parts of speech, only the command's shape: the head of a noun
phrase is the last word of the run of words right after a determiner ("the", "a", "my"...), up to a
preposition, a conjunction, a pronoun, an auxiliary, a particle or a punctuation mark ("the dirty
dishes in the sink": `dishes`). A head is unknown when it and its singular are no word of any
entity's name or alias or of any action's keywords or description, and the run holds no mention of an
entity ("a phone call" names the phone).
What is only to be said (reported speech) is not looked at, and neither are words of time and measure
("in a minute", "the rest") or vague ones ("the thing", "the other one").

A command with no word the domain knows at all, nor any mention ("asdkjh qwe zzz", a command for
another robot), has each of its words unknown.

It reads the command only; what the program does is unchanged.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.domain.model import Domain
from cas.domain.names import singular_word
from cas.pipeline.references import COUNTS, ORDINALS
from cas.pipeline.reported import DETERMINERS, FINITE_VERBS, Report
from cas.pipeline.resolve import Mention

# "that" is left out: after a verb it opens a clause ("tell him that the door is open")
_DETERMINERS = DETERMINERS - {"that"} | {"any", "every", "each", "another", "both", "all"}
_CLOSED = frozenset({
    # prepositions and particles
    "to", "into", "in", "on", "onto", "at", "from", "for", "with", "without", "of", "off", "up", "down",
    "out", "over", "under", "near", "by", "behind", "beside", "next", "inside", "outside", "around",
    "away", "back", "through", "across", "about", "after", "before", "until", "upstairs", "downstairs",
    "there", "here", "again", "too", "also", "now", "then", "please", "first", "later", "soon",
    # conjunctions and pronouns
    "and", "or", "but", "so", "if", "when", "while", "because", "that", "which", "who", "where",
    "it", "them", "him", "her", "me", "us", "you", "they", "he", "she", "we", "i", "its", "their",
    # auxiliaries and the commonest finite verbs (FINITE_VERBS)
    "be", "been", "being", "do", "get", "got",
}) | FINITE_VERBS
# heads that name no thing of a home or a robot's world
_NOT_THINGS = frozenset({
    "way", "time", "times", "minute", "minutes", "moment", "second", "seconds", "hour", "hours", "day",
    "days", "night", "morning", "afternoon", "evening", "week", "end", "rest", "same", "other", "others",
    "one", "ones", "thing", "things", "stuff", "bit", "lot", "while", "few", "little", "kind", "sort",
    "side", "top", "bottom", "middle", "front", "back", "left", "right", "next", "last", "place",
    "home", "house",
}) | frozenset(ORDINALS) | frozenset(COUNTS)
_MAX_RUN = 4  # words read after a determiner
_TOKEN = re.compile(r"[a-z0-9']+|[^\sa-z0-9']")


def known_words(domain: Domain) -> frozenset[str]:
    """Every word of every entity's name, aliases and plurals, and of every action's keywords and
    description ("take the order" is an action; the tabletop's actions put blocks "on the table"),
    with their singulars."""
    def build() -> frozenset[str]:
        texts = [text for entity in domain.entities.values() for text in (entity.name, *entity.aliases, *entity.plurals)]
        texts += [text for schema in domain.actions.values() for text in (*schema.keywords, schema.description or "")]
        words: set[str] = set()
        for text in texts:
            for word in re.findall(r"[a-z0-9']+", text.lower().replace("_", " ")):
                words.update((word, singular_word(word), word.removesuffix("'s")))
        return frozenset(words)

    return domain.derived("known_words", build)


def unknown_words(domain: Domain, command: str, mentions: Sequence[Mention],
                  reports: Sequence[Report] = ()) -> list[str]:
    """The heads of the command's noun phrases that no entity of the domain names (module docstring),
    in the command's order, each once."""
    known = known_words(domain)
    tokens = [(m.group(), m.start()) for m in _TOKEN.finditer(command.lower())]
    out: list[str] = []
    for i, (word, _) in enumerate(tokens):
        if word not in _DETERMINERS:
            continue
        run: list[tuple[str, int]] = []
        for token, start in tokens[i + 1:i + 1 + _MAX_RUN]:
            if not re.fullmatch(r"[a-z']+", token) or token in _CLOSED or token in _DETERMINERS:
                break
            run.append((token, start))
        if not run:
            continue
        first, last = run[0][1], run[-1][1] + len(run[-1][0])
        if any(m.start < last and first < m.end for m in mentions):
            continue
        if any(r.start <= first < r.end for r in reports):
            continue
        head = run[-1][0].removesuffix("'s")
        if head in _NOT_THINGS or head in known or singular_word(head) in known or head in out:
            continue
        out.append(head)
    if not out and not mentions:
        # a command with no word the domain knows at all ("asdkjh qwe"): every word of it is unknown
        words = [w for w, _ in tokens if re.fullmatch(r"[a-z']+", w) and w not in _CLOSED and w not in _DETERMINERS
                 and w not in _NOT_THINGS]
        if words and not any(w in known or singular_word(w) in known for w in words):
            out = list(dict.fromkeys(words))
    return out


def unknown_warning(domain: str, words: Sequence[str]) -> str:
    """The one line, for `cas translate` and the editor, that says a command names things the domain
    has no entity for."""
    listed = ", ".join(f"'{w}'" for w in words)
    return (f"the {domain} domain has no entity for {listed}; the program may not do what was asked "
            "(add the entity to the domain file, or say it with the domain's names)")
