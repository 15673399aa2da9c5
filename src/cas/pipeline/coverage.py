"""Clauses the program leaves out, and the steps that do them (`PipelineConfig.clauses`).

A small editor often does the first part of a command and drops the rest: "Turn on the lamp in the
master bedroom and open the door" gives `activate(master_bedroom_lamp)` alone, because the neighbour it
edits has one step. The command itself says what is missing, clause by clause:

- The command is cut into clauses as the `keywords` generator cuts it (punctuation, "and", "then"...).
- A clause **asks for an action** when a keyword of a domain action that is not extraneous occurs in it,
  outside the entities it names ("open", "put", "vacuum"; not `wait`'s "wait", not the "clean" of
  "the clean dishes"). A clause without one ("the back door" of "close the
  front door and the back door", "it's probably in the kitchen") asks for nothing: coordination and the
  entities cover those.
- It is **left out** when the program has none of the actions it asks for and uses none of the
  entities it names (a pronoun names what the clause before named last: "find them" after "my
  roommate's keys" is done by `grab(keys)`). A clause that asks only for navigation (actions of `role: navigation`) is not
  left out when a later clause asks for something else: "walk to the kitchen, open the fridge" is the
  way to the fridge, and people leave it out of their programs of key actions. Both must fail, so a clause the program does in other words (`place` for "put
  them away", or its entity moved by another action) stays covered. The words of reported speech ask
  for nothing ("tell my roommate to switch off the lamp" asks for speech, not `deactivate`), and a
  clause that goes on from the one before ("... and to come down") is never left out: it is no step of
  its own.

A left-out clause is translated on its own, by the same pipeline with this setting off, after its
pronouns ("them", "it") are replaced by what the clause before named last ("bring them to me" after
"grab my keys" becomes "bring keys to me"). Of its steps, those that do what the clause asks (an
action it asks for on entities it names, and the first step on each entity it names: `doing`) and that
the program does not have already go in
before the first step that belongs to a later clause (an entity first named after it), so the program
keeps the command's order. The steps added are reported (`PipelineResult.clauses_added`) and the
program keeps the step limit.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.candidates import clause_spans, entity_args, keyword_actions
from cas.pipeline.resolve import Mention, resolver_for

_WORD = re.compile(r"[A-Za-z']+")
OBJECT_PRONOUNS = frozenset({"it", "them", "him", "her"})  # what stands for an entity named before


@dataclass(frozen=True)
class Clause:
    """One clause of the command: its span, its text, the entities it names and its words outside their
    mentions and outside reported speech (where its verbs are: "clean" in "the clean dishes" is no
    verb, nor "switch off" in "tell my roommate to switch off the lamp")."""

    start: int
    end: int
    text: str
    entities: tuple[str, ...]
    verbs_text: str
    antecedent: Mention | None = None  # what its pronoun stands for: the last mention before it


def command_clauses(command: str, mentions: Sequence[Mention], reported: Sequence[tuple[int, int]] = ()) -> list[Clause]:
    """The command's clauses, each with the entities of the mentions inside it; `reported`: the spans
    of reported speech (cas.pipeline.reported)."""
    blanked = list(command)
    for a, b in [(m.start, m.end) for m in mentions] + list(reported):
        blanked[a:b] = " " * (b - a)
    plain = "".join(blanked)
    out = []
    for a, b in clause_spans(command):
        before = [m for m in mentions if m.end <= a]
        pronoun = any(w.lower() in OBJECT_PRONOUNS for w in _WORD.findall(plain[a:b]))
        out.append(Clause(a, b, command[a:b], tuple(dict.fromkeys(m.entity for m in mentions if a <= m.start < b)),
                          plain[a:b], before[-1] if pronoun and before else None))
    return out


def asked_actions(domain: Domain, text: str) -> set[str]:
    """The actions a clause asks for: those of its keywords, extraneous actions left out."""
    return {name for name in keyword_actions(domain, text) if not domain.actions[name].extraneous}


def left_out(domain: Domain, clauses: Sequence[Clause], actions: Sequence[Action]) -> list[int]:
    """The indexes of the clauses (of two or more) the program leaves out (module docstring)."""
    if len(clauses) < 2:
        return []
    names = {a.name for a in actions}
    used = set(entity_args(domain, actions))
    asked = [asked_actions(domain, clause.verbs_text) for clause in clauses]
    out = []
    for i, clause in enumerate(clauses):
        words = _WORD.findall(clause.text.lower())
        named = set(clause.entities) | ({clause.antecedent.entity} if clause.antecedent else set())
        if not words or words[0] == "to" or not asked[i] or asked[i] & names or used & named:
            continue
        if all(_navigation(domain, a) for a in asked[i]) and any(
                not _navigation(domain, a) for later in asked[i + 1:] for a in later):
            continue  # "walk to the kitchen, open the fridge": the way to what is done there
        out.append(i)
    return out


def _navigation(domain: Domain, name: str) -> bool:
    return domain.actions[name].role == "navigation"


def doing(domain: Domain, steps: Sequence[Action], verbs_text: str, entities: Sequence[str]) -> list[Action]:
    """The steps of a clause's own translation that do what it asks: an action it asks for (a keyword
    of `verbs_text`) on entities it names (or none), and the first step on each entity it names (the
    fridge opened for "put the dishes in the fridge"). The rest is the small model's guess, not the
    clause: a lamp switched on for "walk to the kitchen", a phone grabbed for "take the parcel" (a word
    the domain does not know), the door closed again after "get the door"."""
    asked = asked_actions(domain, verbs_text)
    named = set(entities)
    kept, touched = [], set()
    for step in steps:
        args = set(entity_args(domain, [step]))
        if (step.name in asked and args <= named) or (args & named) - touched:
            kept.append(step)
            touched |= args & named
    return kept


def standalone(clause: Clause) -> str:
    """A clause as a command of its own: each object pronoun replaced by the words of its antecedent
    (kept as it is when there is none)."""
    if clause.antecedent is None:
        return clause.text
    words = clause.antecedent.text
    return _WORD.sub(lambda w: words if w.group().lower() in OBJECT_PRONOUNS else w.group(), clause.text)


def insert_at(domain: Domain, actions: Sequence[Action], clauses: Sequence[Clause], i: int) -> int:
    """Where clause `i`'s steps go: before the first step whose entities are all first named in a later
    clause (the steps of a later part of the command), else at the end."""
    first: dict[str, int] = {}
    for k, clause in enumerate(clauses):
        for e in clause.entities:
            first.setdefault(e, k)
    for at, action in enumerate(actions):
        args = entity_args(domain, [action])
        if args and all(first.get(a, -1) > i for a in args):
            return at
    return len(actions)


def cover_clauses(domain: Domain, command: str, mentions: Sequence[Mention], actions: list[Action], limit: int,
                  translate: Callable[[str], Sequence[Action]], reported: Sequence[tuple[int, int]] = ()
                  ) -> tuple[list[Action], list[Action], list[str]]:
    """The program with the steps of every left-out clause put in (`translate` turns a clause into
    steps), the steps added, and the clauses translated as they were sent."""
    clauses = command_clauses(command, mentions, reported)
    missing = left_out(domain, clauses, actions)
    program, added, sent = list(actions), [], []
    for i in missing:
        text = standalone(clauses[i])
        sent.append(text)
        found = resolver_for(domain).mentions(text)
        verbs = " ".join(c.verbs_text for c in command_clauses(text, found))
        steps = [s for s in doing(domain, translate(text), verbs, [m.entity for m in found]) if s not in program]
        room = max(0, limit - len(program))
        steps = steps[:room]
        if not steps:
            continue
        at = insert_at(domain, program, clauses, i)
        program[at:at] = steps
        added.extend(steps)
    return program, added, sent


__all__ = ["Clause", "asked_actions", "command_clauses", "cover_clauses", "doing", "insert_at", "left_out", "standalone"]
