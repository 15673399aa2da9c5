"""A worked example said the same way, with other entities: its program, adapted (the `template` generator).

A domain's people write worked examples for the commands they expect, and many commands are said just
as one of them with other things in it: "Bring an extra pillow to room 101" beside the example "Bring
fresh towels to room 102". The person's program for the example is then the best evidence there is of
what they would write for the command, steps the command does not name included (the way to where the
pillows are, the knock at the door, the hand-over to the guest), and a small model's answer is not.

Two commands are said the same way when their *shapes* are equal: the words outside the entity
mentions, lower-cased, determiners left out, with each mention as its entity's type, in order
("bring <item> to <room>"). Where no example has the command's shape, one that has it with each type
as its root type is taken ("take the markers to the conference room", a `room`, beside "take the
package to the reception", a `place`: a room is a place), still only where every adapted step is
admissible. Where a command has the shape of an example (the first such one in the pool's order), the
example's program is adapted:

- each entity the example mentions becomes the entity the command mentions in the same place (the
  same entity twice in the one must be one entity twice in the other);
- an entity the program uses and the example does not mention, that is where a mentioned thing is
  found (its `location`, or with PDDL its initial state's place; cas.pipeline.arrival), becomes where
  the command's thing is found: the way to the laundry for towels is the way to the front desk for a
  key. Where the command's thing is found nowhere, the example does not fit;
- free text says the command's words where it said the example's ("room 101 is ready" for "room 102
  is ready").

A command no example has the shape of is read again without where its things come from ("bring the
newspaper from the front desk to room 101" as "bring the newspaper to room 101"), the way then going
where the command says they are (`command_locations`) rather than where the file does.

Every adapted step must be admissible (types); else the example does not fit. When one fits, its
program is chosen with no model call, and the repairs after the choice run on it as on any other.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence

from cas.actions import Action
from cas.domain.model import Domain, Example
from cas.pipeline.arrival import command_locations, locations, places
from cas.pipeline.resolve import Mention, resolver_for
from cas.pipeline.wording import comes_from

_WORD = re.compile(r"[a-z0-9']+")
# left out of a shape: they change nothing of what a person writes ("bring a towel" is "bring the towel")
_DETERMINERS = frozenset({"the", "a", "an", "some", "this", "that", "these", "those", "please"})

Shape = tuple[str, ...]


def shape(domain: Domain, command: str, mentions: Sequence[Mention], general: bool = False) -> Shape:
    """The command's words outside its mentions (lower-cased, no determiners), each mention as the
    type of its entity (with `general`, that type's root), in order."""
    out: list[str] = []
    at = 0
    for mention in sorted(mentions, key=lambda m: m.start):
        out += [w for w in _WORD.findall(command[at:mention.start].lower()) if w not in _DETERMINERS]
        entity = domain.entity(mention.entity)  # a further instance (`plate_2`) has its entity's types
        kind = (domain.ancestors(entity.types[0])[-1] if general else entity.types[0]) if entity else mention.entity
        out.append(f"<{kind}>")
        at = mention.end
    out += [w for w in _WORD.findall(command[at:].lower()) if w not in _DETERMINERS]
    return tuple(out)


def _mentions(domain: Domain, command: str) -> list[Mention]:
    return sorted(resolver_for(domain).mentions(command), key=lambda m: m.start)


def _shapes(domain: Domain, examples: Sequence[Example], general: bool = False
            ) -> dict[Shape, list[tuple[Example, list[Mention]]]]:
    """The examples by shape (`general`: with root types), in their order, with their mentions; built
    once per pool."""
    def build() -> tuple[Sequence[Example], dict[Shape, list[tuple[Example, list[Mention]]]]]:
        out: dict[Shape, list[tuple[Example, list[Mention]]]] = {}
        for example in examples:
            theirs = _mentions(domain, example.command)
            out.setdefault(shape(domain, example.command, theirs, general), []).append((example, theirs))
        return examples, out

    # keyed by the pool's id, which a freed pool's successor may reuse: the pool kept is checked
    return domain.derived(("template-shapes", id(examples), general), build,
                          valid=lambda built: built[0] is examples)[1]


def template_program(domain: Domain, command: str, examples: Sequence[Example] | None = None
                     ) -> tuple[tuple[Action, ...], Example] | None:
    """The program of the first example of `examples` (default: the domain's own) said the same way as
    the command, adapted to the command's entities (module docstring), with that example; None where
    none fits."""
    mentions = _mentions(domain, command)
    if not mentions:
        return None  # nothing to adapt: the example's program is retrieval, not a template
    pool = domain.examples if examples is None else examples
    for text, ours, told in _readings(domain, command, mentions):
        for general in (False, True):  # the very types first, then the root types
            for example, theirs in _shapes(domain, pool, general).get(shape(domain, text, ours, general), []):
                adapted = _adapted(domain, example, theirs, ours, told)
                if adapted is not None:
                    return adapted, example
    return None


def _readings(domain: Domain, command: str, mentions: list[Mention]) -> Iterator[tuple[str, list[Mention], dict[str, str]]]:
    """The command as it is, then, where it says where its things come from, without that ("bring the
    newspaper from the front desk to room 101" as "bring the newspaper to room 101") with where it says
    they are: each with its mentions. The second is read only where the first fits no example."""
    yield command, mentions, {}
    sources = [m for m in mentions if comes_from(command, m)]
    if sources:
        text = _without(command, sources)
        yield text, _mentions(domain, text), command_locations(domain, command, mentions, places(domain))


def _without(command: str, sources: Sequence[Mention]) -> str:
    """The command without each "from <source>" (or "out of <source>") phrase."""
    text = command
    for m in sorted(sources, key=lambda m: -m.start):
        head = re.search(r"\b(?:from|out\s+of)\s+(?:(?:the|a|an|my|your|our|his|her|their)\s+)?$", text[:m.start], re.I)
        text = text[:head.start() if head else m.start].rstrip() + " " + text[m.end:].lstrip()
    return text.strip()


def _adapted(domain: Domain, example: Example, theirs: Sequence[Mention],
             ours: Sequence[Mention], told: dict[str, str] | None = None) -> tuple[Action, ...] | None:
    mapping: dict[str, str] = {}
    for old, new in zip(theirs, ours):
        if mapping.setdefault(old.entity, new.entity) != new.entity:
            return None  # one entity twice in the example, two in the command
    if len(set(mapping.values())) != len(mapping):
        return None  # two in the example, one twice in the command
    found = locations(domain)  # where the example's things are found: the file's
    here = {**found, **(told or {})}  # where the command's are: where it says, else the file's
    words = {old.text.lower(): new.text for old, new in zip(theirs, ours)}
    steps: list[Action] = []
    for step in example.actions:
        args: list[str] = []
        for arg in step.args:
            if arg in mapping:
                args.append(mapping[arg])
            elif arg in domain.entities:
                source = next((old for old in mapping if found.get(old) == arg), None)
                if source is None:
                    args.append(arg)
                elif here.get(mapping[source]) is None:
                    return None  # the way to where the example's thing was; the command's is found nowhere
                else:
                    args.append(here[mapping[source]])
            else:
                args.append(_said(arg, words))
        adapted = Action(step.name, tuple(args))
        if domain.check(adapted) is not None:
            return None
        steps.append(adapted)
    return tuple(steps)


def _said(text: str, words: dict[str, str]) -> str:
    """Free text with the example's mentions put as the command says them (all at once: no word put in
    is read again)."""
    if not words:
        return text
    pattern = "|".join(re.escape(old) for old in sorted(words, key=len, reverse=True))
    return re.sub(rf"\b(?:{pattern})\b", lambda m: words[m.group(0).lower()], text, flags=re.I)
