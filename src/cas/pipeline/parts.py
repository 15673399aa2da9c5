"""The parts of a command and what each asks for: one reading, shared by the editor's flags
(cas.web.flags: "nothing does 'vacuum the living room'") and the pipeline's repairs of a program
(cas.pipeline.coverage, cas.pipeline.opposites), so what the editor calls wrong is what the pipeline mends.

- A command's **parts** are its clauses (`cas.pipeline.candidates.clauses`: punctuation, "and", "then"...).
- What a part **asks for** is the verifiers' evidence (`command_evidence`) read from the part with the
  words that name entities blanked, unless they stand where a verb does ("turn off the light": `light`
  is the lamp here, not the keyword of turning something on; but "vacuum the hallway"), and with the
  domain's multi-word keywords found with words between their parts ("turn the lamp off").
- A part with a pronoun ("take them", "bring them to me") also names what the last part before it that
  named anything named.
- Words of **reported speech** (cas.pipeline.reported), when given, ask for nothing: "tell my roommate
  to switch off the lamp" asks for speech, not `deactivate`.
- **Kindred actions** do what an asked one does, as far as the domain file says: the same `role`
  (moving to a room, approaching a person and finding something all navigate) and, for speech, any
  action with a text parameter ("ask how you can help" is often a `say`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from cas.domain.model import Domain
from cas.domain.names import ARTICLES
from cas.pipeline.candidates import PRONOUNS, clause_order, clause_spans
from cas.pipeline.postprocess import postprocessor_for
from cas.pipeline.resolve import Mention, blanked, resolver_for
from cas.pipeline.verifiers import Evidence, command_evidence

_WORD = re.compile(r"[a-z']+")
_GAP = 3  # words a particle verb may have between its parts ("turn the lamp off")
_PEOPLE = frozenset({"everyone", "everybody", "someone", "somebody", "me", "us", "you"})  # "call everyone to dinner"


@dataclass(frozen=True)
class Part:
    """One part of a command: where it is, its words, and what it asks for and names."""

    start: int
    end: int
    text: str
    evidence: Evidence  # its asked actions (`verb_actions`), their opposites, the entities it names
    antecedents: tuple[str, ...] = ()  # what its pronoun names: the entities of the last part that named any
    rank: int = 0  # where its steps come among the parts' (`clause_order`: "... after you rinse it" first)
    says: bool = False  # reported speech begins in it ("tell them the car is in the garage")


def _split_keywords(domain: Domain, words: list[str]) -> list[str]:
    """The domain's multi-word keywords that occur with words between their parts ("turn ... off",
    "take ... from"), which the verifiers' contiguous reading misses."""
    return [keyword for _, _, keyword in postprocessor_for(domain).split_keywords(words, _GAP)]


def _part_evidence(domain: Domain, part: str, mentions: Sequence[Mention] | None = None) -> Evidence:
    """The verifiers' evidence for one part of a command, with the words that name entities blanked
    (unless they stand where a verb does) and particle verbs closed up. `mentions`: the part's own, at
    offsets in `part` (by default the resolver's reading of the part alone)."""
    if mentions is None:
        mentions = resolver_for(domain).mentions(part)
    text = part.lower()
    for m in reversed(mentions):
        if not _verb_position(text, m.start, m.end):
            text = text[:m.start] + " " * (m.end - m.start) + text[m.end:]
    extra = _split_keywords(domain, _WORD.findall(text))
    return command_evidence(domain, "; ".join([text, *extra]), list(dict.fromkeys(m.entity for m in mentions)),
                            every_reading=True)


def _verb_position(text: str, start: int, end: int) -> bool:
    """Whether a word that names an entity stands where a verb would: no article before it, and an
    article, a pronoun, whom it is done to or nothing after it ("vacuum the hallway", "light the
    candles", "call everyone to dinner"; not "the light")."""
    before = _WORD.findall(text[:start])[-1:]
    after = _WORD.findall(text[end:])[:1]
    return not (before and before[0] in ARTICLES) and (not after or after[0] in ARTICLES | PRONOUNS | _PEOPLE)


def command_parts(domain: Domain, command: str, reported: Sequence[tuple[int, int]] = (),
                  mentions: Sequence[Mention] | None = None) -> list[Part]:
    """The command's parts with their evidence (module docstring); `reported`: the character spans of
    reported speech, whose words ask for nothing; `mentions`: the command's mentions as the pipeline
    read them (with the whole command's context: "the lamp" of "go to the bedroom, ... turn the lamp
    off" is the bedroom's), else each part is read alone."""
    read = blanked(command, reported)
    out: list[Part] = []
    recent: list[str] = []
    spans = clause_spans(command)
    rank = {k: at for at, k in enumerate(clause_order(command, spans))}
    for index, (a, b) in enumerate(spans):
        own_mentions = None if mentions is None else [
            replace(m, start=m.start - a, end=m.end - a) for m in mentions if a <= m.start and m.end <= b]
        ev = _part_evidence(domain, read[a:b], own_mentions)
        own = list(ev.entities)
        antecedents: tuple[str, ...] = ()
        if set(_WORD.findall(command[a:b].lower())) & PRONOUNS and recent:
            antecedents = tuple(e for e in recent if e not in own)
            named = tuple(own) + antecedents
            ev = replace(ev, entities=named, allowed=ev.allowed | frozenset(named))
        out.append(Part(a, b, command[a:b], ev, antecedents, rank[index], any(a <= r < b for r, _ in reported)))
        recent = own or recent
    return out


def asked(domain: Domain, part: Part) -> set[str]:
    """The actions a part asks for that are steps of a program (extraneous actions, `wait`, left out)."""
    return {name for name in part.evidence.verb_actions if not domain.actions[name].extraneous}


def asked_by_any(domain: Domain, parts: Sequence[Part]) -> set[str]:
    """The actions any of the parts asks for (`asked`)."""
    return set().union(*(asked(domain, p) for p in parts))


def kin(domain: Domain, names: frozenset[str] | set[str]) -> set[str]:
    """The actions that do what these do, as far as the domain file says (module docstring)."""
    def kind(name: str) -> set[str]:
        schema = domain.actions[name]
        return ({"speech"} if any(p.is_text for p in schema.params) else set()) | ({schema.role} if schema.role else set())

    wanted = set().union(*(kind(n) for n in names)) if names else set()
    return set(names) | {n for n in domain.actions if kind(n) & wanted}


def stem(entity: str) -> str:
    """An entity without its instance number: `guest_3` and `guest_1` are both guests."""
    return re.sub(r"_\d+$", "", entity)


__all__ = ["Part", "asked", "command_parts", "kin", "stem"]
