"""Two entities the other way round, put right by the domain's preposition-named parameters
(`PipelineConfig.roles`).

Where an action takes two entities of one type (the tabletop's `stack(block, onto)`), a small model
swaps them about as often as not: "Put the green block on the white block" gives `stack(white_block,
green_block)`. The command says which is which, with a preposition, and a domain can say which
parameter that preposition fills by naming the parameter after it (`onto`, `from`, `to`, `into`...).
So where the command has "<A> on <B>" (articles and a particle such as "down" or "back" may stand
between: "the green block down on the blue one"), a step whose `onto` holds A and whose first
argument is B becomes the step with the two exchanged, when the types fit and the program does not
already have that step.

Only parameters named after a preposition are read (`PREPOSITIONS`), so a domain without them (home,
VirtualHome: `object`, `destination`, `target`) is untouched.

**Put away, put back** (`put_away`): "put the rake away", "put back the atlas" with no place after
them send the thing where the domain file says it is kept (its `location`). A step that leaves that
thing at a place its clause does not name ("Mow the grass and then put the rake away" as
`put(rake, lawn)`) leaves it there instead. A domain whose things have no location is untouched.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.arrival import locations, places
from cas.pipeline.candidates import clause_spans
from cas.pipeline.resolve import Mention

# A parameter's name -> the words of the command that put an entity in it.
_ON = ("on", "onto", "on top of", "on to", "upon")
PREPOSITIONS: dict[str, tuple[str, ...]] = {
    "on": _ON, "onto": _ON, "upon": _ON,
    "from": ("from", "off", "off of", "out of"), "off": ("off", "off of", "from"),
    "to": ("to", "into", "onto", "towards", "toward"), "into": ("into", "in", "inside"), "in": ("in", "into", "inside"),
    "under": ("under", "beneath", "below", "underneath"), "at": ("at",), "with": ("with",),
}
_BETWEEN_SKIPPED = {"the", "a", "an", "my", "your", "this", "that", "its", "down", "back", "up", "over", "right",
                    "gently", "carefully"}
_WORD = re.compile(r"[a-z]+")


def _relations(command: str, mentions: Sequence[Mention]) -> list[tuple[str, str, str]]:
    """(A, the preposition, B) for each two neighbouring mentions with only a preposition (and skipped
    words) between them."""
    ordered = sorted(mentions, key=lambda m: m.start)
    out = []
    for a, b in zip(ordered, ordered[1:]):
        words = [w for w in _WORD.findall(command[a.end:b.start].lower()) if w not in _BETWEEN_SKIPPED]
        if words and a.entity != b.entity:
            out.append((a.entity, " ".join(words), b.entity))
    return out


def put_in_their_roles(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action]
                       ) -> tuple[list[Action], list[Action]]:
    """The program with each step whose two entities the command puts the other way round exchanged
    (module docstring), and the new steps."""
    relations = _relations(command, mentions)
    program: list[Action] = list(actions)
    swapped: list[Action] = []
    if not relations:
        return program, swapped
    for i, step in enumerate(actions):
        schema = domain.actions.get(step.name)
        if schema is None or not step.args:
            continue
        for k, param in enumerate(schema.params[1:len(step.args)], 1):
            words = PREPOSITIONS.get(param.name.lower())
            if not words:
                continue
            first, other = step.args[0], step.args[k]
            if not any(a == other and b == first and prep in words for a, prep, b in relations):
                continue
            args = list(step.args)
            args[0], args[k] = other, first
            turned = Action(step.name, tuple(args))
            if turned not in program and not domain.check(turned):
                program[i] = turned
                swapped.append(turned)
            break
    return program, swapped


_AWAY = frozenset({"away", "back"})
_AWAY_GAP = 4  # words between the thing and the particle after it ("put the rake right back away")


def _put_away(command: str, mentions: Sequence[Mention]) -> dict[str, set[str]]:
    """The entities the command puts away or back with no other mention after them in their clause
    ("put the rake away", "put back the atlas"; not "put the atlas back on the history shelf"), each
    with the entities its clause names."""
    lowered = command.lower()
    out: dict[str, set[str]] = {}
    for start, end in clause_spans(lowered):
        inside = sorted((m for m in mentions if start <= m.start and m.end <= end), key=lambda m: m.start)
        if not inside:
            continue
        last = inside[-1]
        before = _WORD.findall(lowered[start:last.start])[-2:]  # "put back the atlas", "put away my rake"
        after = _WORD.findall(lowered[last.end:end])[:_AWAY_GAP]
        if _AWAY & set(after) or _AWAY & set(before):
            out[last.entity] = {m.entity for m in inside}
    return out


def put_away(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action]
             ) -> tuple[list[Action], list[Action]]:
    """The program with each step that leaves a thing the command puts away or back at a place its
    clause does not name leaving it where the domain keeps it (module docstring), and the new steps."""
    kept = locations(domain)
    away = {e: named for e, named in _put_away(command, mentions).items() if e in kept}
    if not away:
        return list(actions), []
    where = places(domain)
    program, moved = list(actions), []
    for i, step in enumerate(actions):
        if len(step.args) < 2 or step.args[0] not in away:
            continue
        home, k = kept[step.args[0]], len(step.args) - 1
        if step.args[k] in where and step.args[k] not in away[step.args[0]] and step.args[k] != home:
            turned = Action(step.name, step.args[:k] + (home,))
            if turned not in program and not domain.check(turned):
                program[i] = turned
                moved.append(turned)
    return program, moved


__all__ = ["PREPOSITIONS", "put_away", "put_in_their_roles"]
