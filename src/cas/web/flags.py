"""Program-level flags: does the program do what the command asks, beyond each step being possible?

Every step of `activate(living_room_lamp)` can run, yet for "turn off the lamp and vacuum the living
room" the program is wrong twice. The pipeline's verifiers already read a command for this when they
choose among candidates (`cas.pipeline.verifiers`); the editor reuses the same evidence, per part of
the command (`cas.pipeline.candidates.clauses`), to say in words what is wrong:

- `uncovered`: a part of the command that asks for an action (one of the domain file's `keywords`)
  that no step does. Steps the checker would add (implied steps) count: the robot would do them. So do
  kindred actions, as the domain file says: the same `role` (moving to a room, approaching a person and
  finding something all navigate), any action with a text parameter for a part that asks for speech
  ("ask how you can help" is often a `say`), and a step on what the part names (`open(front_door)` does
  "answer the door"; a pronoun names what the parts before it named). Deliberately lenient: a flag is a
  claim that the program is wrong, and a part without an action keyword ("the guests have arrived") is
  context, never flagged.
- `opposite`: a part's action is not done, but a step does its opposite (`activate` for "turn off"; the
  opposites come from the actions' descriptions, `verifiers.opposite`) on what the part names.
- `echo`: a say/ask step that merely repeats the command (`verifiers.score_speech`).

Words that name an entity are not read as keywords ("turn off the light": `light` is the lamp here,
not the keyword of turning something on) unless they stand where a verb does ("vacuum the hallway"), and a keyword of several words is found with words between
its parts too ("turn the lamp off", "take the keys from your roommate").
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from cas.actions import Action
from cas.domain.model import Domain
from cas.domain.names import ARTICLES
from cas.pipeline.candidates import PRONOUNS, Candidate, clauses, entity_args
from cas.pipeline.postprocess import postprocessor_for
from cas.pipeline.resolve import resolver_for
from cas.pipeline.verifiers import Evidence, command_evidence, score_entities, score_speech

KINDS = ("uncovered", "opposite", "echo")
_WORD = re.compile(r"[a-z']+")


_GAP = 3  # words a particle verb may have between its parts ("turn the lamp off")


def _split_keywords(domain: Domain, words: list[str]) -> list[str]:
    """The domain's multi-word keywords that occur with words between their parts ("turn ... off",
    "take ... from"), which the verifiers' contiguous reading misses."""
    found = []
    for keyword in postprocessor_for(domain).by_keyword:
        parts = keyword.split()
        if len(parts) < 2:
            continue
        for start, word in enumerate(words):
            if word != parts[0]:
                continue
            at, ok = start, True
            for piece in parts[1:]:
                window = words[at + 1:at + 2 + _GAP]
                if piece not in window:
                    ok = False
                    break
                at += 1 + window.index(piece)
            if ok and at - start >= len(parts):  # not contiguous: the verifiers read those already
                found.append(keyword)
                break
    return found


def _part_evidence(domain: Domain, part: str) -> Evidence:
    """The verifiers' evidence for one part of a command, with the words that name entities blanked
    (unless they stand where a verb does) and particle verbs closed up."""
    mentions = resolver_for(domain).mentions(part)
    text = part.lower()
    for m in reversed(mentions):
        if not _verb_position(text, m.start, m.end):
            text = text[:m.start] + " " * (m.end - m.start) + text[m.end:]
    extra = _split_keywords(domain, _WORD.findall(text))
    return command_evidence(domain, "; ".join([text, *extra]), list(dict.fromkeys(m.entity for m in mentions)))


def _verb_position(text: str, start: int, end: int) -> bool:
    """Whether a word that names an entity stands where a verb would: no article before it, and an
    article, a pronoun or nothing after it ("vacuum the hallway", "light the candles"; not "the light")."""
    before = _WORD.findall(text[:start])[-1:]
    after = _WORD.findall(text[end:])[:1]
    return not (before and before[0] in ARTICLES) and (not after or after[0] in ARTICLES | PRONOUNS)


def _parts(domain: Domain, command: str) -> list[tuple[str, Evidence]]:
    """The command's parts with their evidence; a part that names nothing but a pronoun ("take them")
    names what the parts before it named."""
    out: list[tuple[str, Evidence]] = []
    recent: list[str] = []
    for part in clauses(command):
        ev = _part_evidence(domain, part)
        if not ev.entities and set(_WORD.findall(part.lower())) & PRONOUNS and recent:
            ev = replace(ev, entities=tuple(recent), allowed=frozenset(recent))
        out.append((part, ev))
        recent = list(ev.entities) or recent
    return out


def _kin(domain: Domain, names: frozenset[str]) -> set[str]:
    """Actions that do what these do, as far as the domain file says: the same `role` (navigation), or,
    for speech, any action with a text parameter ("ask how you can help" is often a say)."""
    def kind(name: str) -> set[str]:
        schema = domain.actions[name]
        return ({"speech"} if any(p.is_text for p in schema.params) else set()) | ({schema.role} if schema.role else set())

    wanted = set().union(*(kind(n) for n in names)) if names else set()
    return set(names) | {n for n in domain.actions if kind(n) & wanted}


def _stem(entity: str) -> str:
    """An entity without its instance number: `guest_3` and `guest_1` are both guests."""
    return re.sub(r"_\d+$", "", entity)


def _names_any(domain: Domain, ev: Evidence, actions: Sequence[Action]) -> bool:
    """Whether the actions use an entity the part names (trivially so when it names none)."""
    return not ev.entities or score_entities(domain, ev, Candidate("editor", tuple(actions))) > 0


def program_flags(domain: Domain, command: str, actions: Sequence[Action],
                  executed: Sequence[Sequence[Action]] | None = None) -> list[dict]:
    """The flags of a program against its command: `[{kind, index, part, text}]` (`index` the step a
    flag is about, or None). `executed[i]`: what step i would run (its implied steps, then itself; empty
    for an impossible step); by default the step itself."""
    if not command.strip():
        return []
    actions = list(actions)
    runs = [list(r) for r in executed] if executed is not None else [[a] for a in actions]
    done = [a for run in runs for a in run]
    flags: list[dict] = []
    parts = _parts(domain, command)
    done_names = {a.name for a in done}
    used = {_stem(e) for e in entity_args(domain, done)}
    for part, ev in parts:
        if not ev.verb_actions:
            continue  # no action asked ("the guests have arrived"): context, not a task
        if ev.verb_actions & done_names:
            continue
        opposed = [i for i, a in enumerate(actions) if a.name in ev.opposed and _names_any(domain, ev, [a])]
        for i in opposed:
            wanted = sorted(ev.verb_actions, key=list(domain.actions).index)
            asks = " or ".join(domain.actions[n].description for n in wanted)
            does = domain.actions[actions[i].name].description
            flags.append({"kind": "opposite", "index": i, "part": part,
                          "text": f"step {i + 1} would {does}, but '{part}' asks to {asks}"})
        if not opposed and not (_kin(domain, ev.verb_actions) & done_names or {_stem(e) for e in ev.entities} & used):
            flags.append({"kind": "uncovered", "index": None, "part": part, "text": f"nothing does '{part}'"})
    whole = command_evidence(domain, command, [])
    for i, action in enumerate(actions):
        if score_speech(domain, whole, Candidate("editor", (action,))) == 0.0:
            flags.append({"kind": "echo", "index": i, "part": command,
                          "text": f"step {i + 1} only repeats the command instead of saying something of its own"})
    return flags
