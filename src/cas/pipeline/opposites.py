"""The opposite verb, put right (`PipelineConfig.opposites`).

A small editor copies its neighbour's verb: "Lock the front door, then turn off the lamps" edited from a
neighbour that turns lamps on gives `activate(living_room_lamp)`. The command says which of the two it
wants, so where it is plain the step is turned round:

- The command **asks for** the actions its parts ask for, read as the editor's flags read them
  (`cas.pipeline.parts`: keywords outside the entities it names and outside reported speech, so
  "light" in "the living room light" is no verb). An action is **ruled out** when its opposite
  (cas.pipeline.pairs.opposite: the same parameters, descriptions that differ by on/off,
  open/close...) is asked for and it is not.
- A step of a ruled-out action becomes its asked opposite, on the same arguments, only when (1) the
  program has no step of that opposite on the same arguments (so "turn off every lamp" as
  `deactivate(bedroom_lamp) activate(living_room_lamp)` turns the second round), (2) the command
  names the step's entity, and not only in parts that ask for other things ("put the phone on the
  bedside table and turn off the lamp" turns no phone off), and (3) it is the program's last step on
  that entity. So
  `open(refrigerator)` before `place(groceries, refrigerator)` for "put the groceries in the fridge
  and close it" stays: it is the way in, not the end.
- A step the step right next to it undoes or is undone by (`undone_at_once`), where the command asks
  for that neighbour and not for this one ("close the front door" as `open(front_door)
  close(front_door)`, "open the front door for the guest" as the same two), is taken out.
- A step the command **forbids** is taken out (`forbidden_steps`): an action of a keyword after a
  negation in a part ("vacuum the hallway, but don't open the front door"), on entities that part
  names, where no part asks for that action, and with it the domain's fetch of a thing only that
  step used; so is a step on what only such a part names ("... but don't tell my roommate"). So is
  a step that undoes what a part says to leave as it is ("turn the lights off but leave the projector
  running": no `turn_off(projector)`, whatever other part asks for turning off). The pipeline
  reports them among the removals, with why.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.arrival import going_actions
from cas.pipeline.candidates import entity_args
from cas.pipeline.fetching import fetch_reading
from cas.pipeline.pairs import opposite, undoing
from cas.pipeline.parts import Part, asked, asked_by_any
from cas.pipeline.postprocess import kept_state
from cas.pipeline.resolve import Mention

_WORD = re.compile(r"[a-z']+")


def turned_round(domain: Domain, parts: Sequence[Part], mentions: Sequence[Mention], actions: Sequence[Action]
                 ) -> tuple[list[Action], list[Action]]:
    """The program with each plainly opposite step turned round (module docstring), and the new steps.
    `parts`: the command's (`command_parts`, with reported speech); `mentions`: the entities it names."""
    wanted = asked_by_any(domain, parts)
    named = {m.entity for m in mentions}
    program, turned = list(actions), []
    for i, step in enumerate(actions):
        if step.name in wanted:
            continue
        args = entity_args(domain, [step])
        # (1): no step of the opposite on the same arguments, nor are they named only by parts that ask for
        # other things ("put the phone on the bedside table and turn off the lamp" turns no phone off;
        # "... turn off the living room lamp and the bedroom lamp" names the second in a part of no verb)
        turn = [a for a in wanted if Action(a, step.args) not in actions and opposite(domain, a, step.name)
                and _named_for(domain, parts, args, a)]
        if len(turn) != 1 or not args or not set(args) <= named:
            continue
        if any(set(entity_args(domain, [later])) & set(args) for later in actions[i + 1:]):
            continue  # not its last step on the entity: the way to something else
        program[i] = Action(turn[0], step.args)
        turned.append(program[i])
    return program, turned


def _named_for(domain: Domain, parts: Sequence[Part], args: Sequence[str], action: str) -> bool:
    """Whether the parts that name all of `args` are not all parts that ask for other things than
    `action` (a part of no verb asks for nothing: "... and the bedroom lamp"; nor does one that only
    goes to it: "walk to the lamp. ... click the switch off")."""
    going = going_actions(domain, ("navigation", "search"))
    naming = [p for p in parts if set(args) <= set(p.evidence.entities) | set(p.antecedents)]
    return not naming or any(action in asked(domain, p) or not asked(domain, p) - going for p in naming)


def kept_as_they_are(domain: Domain, parts: Sequence[Part]) -> list[tuple[frozenset[str], frozenset[str]]]:
    """Per part that asks for a state to be kept ("leave the projector running", "keep the door
    closed"), (the entities it names, the actions that would undo that state: `turn_off` for
    "running", `open` for "closed"), read from the domain's opposite pairs."""
    out = []
    for part in parts:
        kept = kept_state(_WORD.findall(part.text.lower()))
        named = frozenset(part.evidence.entities) | frozenset(part.antecedents)
        if kept and named:
            undo = undoing(domain, kept[1])
            if undo:
                out.append((named, undo))
    return out


def forbidden_steps(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without the steps the command forbids (module docstring), and those steps."""
    wanted = asked_by_any(domain, parts)
    keep = kept_as_they_are(domain, parts)
    program, out = [], []
    for step in actions:
        args = set(entity_args(domain, [step]))
        if args and any(step.name in undo and args <= named for named, undo in keep):
            out.append(step)  # the state the command says to leave as it is, undone
        elif step.name not in wanted and any(step.name in p.evidence.forbidden and args and args <= set(p.evidence.entities)
                                             for p in parts):
            out.append(step)
        else:
            program.append(step)
    # what only a part that forbids and asks for nothing names is dealt with by no step ("give the candy
    # to my nephew but don't tell my roommate" as `deliver(candy, roommate)`; "don't pour any more gin"
    # as `pick(gin)`), and the fetch of a thing a forbidden step took goes with it where nothing else
    # uses the thing and nothing asks for the fetch
    asks = [bool(asked_by_any(domain, [p])) for p in parts]
    spared = {e for p, a in zip(parts, asks) if p.evidence.forbidden and not a for e in p.evidence.entities} \
        - {e for p, a in zip(parts, asks) if a for e in p.evidence.entities}
    fetch, _ = fetch_reading(domain)
    taken = {e for step in out for e in entity_args(domain, [step])} if fetch is not None and fetch not in wanted else set()

    def unwanted(step: Action) -> bool:
        args = set(entity_args(domain, [step]))
        return bool(args & spared) or (step.name == fetch and bool(args) and args <= taken and not any(
            other is not step and args & set(entity_args(domain, [other])) for other in program))
    out += [step for step in program if unwanted(step)]
    program = [step for step in program if not unwanted(step)]
    return program, out


def undone_at_once(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without each step that the step right next to it undoes or is undone by, where the
    command asks for that neighbour and not for this one ("close the front door" as `open(front_door)
    close(front_door)`; "open the front door for the guest" as `open(front_door) close(front_door)`),
    and those steps. A step the command asks for too stays ("open the door, then close it")."""
    wanted = asked_by_any(domain, parts)

    def undone_by(step: Action, other: Action | None) -> bool:
        return other is not None and other.args == step.args and other.name in wanted and step.name not in wanted \
            and bool(entity_args(domain, [step])) and opposite(domain, other.name, step.name)

    program: list[Action] = []
    out: list[Action] = []
    for i, step in enumerate(actions):
        after = actions[i + 1] if i + 1 < len(actions) else None
        if undone_by(step, after) or (program and undone_by(step, program[-1])):
            out.append(step)
        else:
            program.append(step)
    return program, out


__all__ = ["forbidden_steps", "kept_as_they_are", "turned_round", "undone_at_once"]
