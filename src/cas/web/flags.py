"""Program-level flags: does the program do what the command asks, beyond each step being possible?

Every step of `activate(living_room_lamp)` can run, yet for "turn off the lamp and vacuum the living
room" the program is wrong twice. The pipeline reads a command for this, part by part
(`cas.pipeline.parts`: what each part asks for and names, and which actions are kindred), when it
mends a program (`cas.pipeline.coverage`, `cas.pipeline.opposites`); the editor reuses that reading to
say in words what is wrong:

- `uncovered`: a part of the command that asks for an action (one of the domain file's `keywords`)
  that no step does. Steps the checker would add (implied steps) count: the robot would do them. So do
  kindred actions (`cas.pipeline.parts.kin`: the same `role`, or any speech action for a part that asks
  for speech), and a step on what the part names (`open(front_door)` does
  "answer the door"; a pronoun names what the parts before it named). Deliberately lenient: a flag is a
  claim that the program is wrong, and a part without an action keyword ("the guests have arrived") is
  context, never flagged.
- `opposite`: a part's action is not done, but a step does its opposite (`activate` for "turn off"; the
  opposites come from the actions' descriptions, `cas.pipeline.pairs.opposite`) on what the part names.
- `echo`: a say/ask step that merely repeats the command (`verifiers.score_speech`).

Words that name an entity are not read as keywords unless they stand where a verb does, and a keyword
of several words is found with words between its parts too (`cas.pipeline.parts`).
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.candidates import Candidate, entity_args
from cas.pipeline.parts import command_parts, kin, stem
from cas.pipeline.verifiers import Evidence, command_evidence, score_entities, score_speech

KINDS = ("uncovered", "opposite", "echo")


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
    done_names = {a.name for a in done}
    used = {stem(e) for e in entity_args(domain, done)}
    for part, ev in ((p.text, p.evidence) for p in command_parts(domain, command)):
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
        if not opposed and not (kin(domain, ev.verb_actions) & done_names or {stem(e) for e in ev.entities} & used):
            flags.append({"kind": "uncovered", "index": None, "part": part, "text": f"nothing does '{part}'"})
    whole = command_evidence(domain, command, [])
    for i, action in enumerate(actions):
        if score_speech(domain, whole, Candidate("editor", (action,))) == 0.0:
            flags.append({"kind": "echo", "index": i, "part": command,
                          "text": f"step {i + 1} only repeats the command instead of saying something of its own"})
    return flags
