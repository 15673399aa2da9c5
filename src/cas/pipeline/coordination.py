"""Coordinated objects: "switch on the master bedroom lamp and the bedroom lamp", "welcome both guests".

A small model that edits a neighbour's program tends to do the verb once, for the first object, where a
person does it for each ("Switch on the master bedroom lamp and the bedroom lamp" gives one `activate`).
So when the command coordinates entities and the program acts on one of them but never names another,
the steps that act on the first are repeated for the other, right after them:

- **Coordinated** means two mentions of entities of one kind (they share a type, or the domain's
  actions take them in the very same parameters: `Domain.alike`), with nothing between them but
  "and", a comma and articles ("the lamp, the desk and the table"; past where the first comes from:
  "a soda from the fridge and some chips"), the second not a word that is
  also an action's keyword ("turn off the lamp and vacuum the living room"), or one mention
  read as several (`cas.pipeline.references`: "both guests", "the lamps in both bedrooms").
- **The steps that act on it**: the first step that names the entity, and the steps right after it that
  name no entity at all (what is said to a guest after approaching them), so "approach(guest_1)
  say("Welcome!")" becomes the same again for guest_2.
- **Pairs** ("put the elephant in the cabinet and the duck in the bathroom"): two mentions, a
  connective, and two more whose first shares a type with the first. When the program names the first
  pair and neither of the second, its steps on the first pair (from the first step that names the
  object to the last that names either, with nothing else named between) are repeated with the second.
  When a step acts on the second pair together and none on the first ("serve wine to table one and
  coffee to table two" as `pick_up(wine) serve(coffee, table_2)`), the second's steps are repeated
  with the first, before them.
- A step that crosses two pairs, naming one entity of each, is first done on the pair of its first
  entity (`uncrossed`: "give the apple to my nephew and the banana to my friend" as `deliver(apple,
  friend)` is `deliver(apple, nephew)`), and a step on the second pair alone goes where the program
  joins the first and not the second, so the first pair's steps are then repeated with the second.
- A step that takes two coordinated entities in two of its parameters of different types goes first
  (`across_parts`): they play one part ("bring me a water from the fridge and some crackers" is no `deliver(water,
  crackers)`).
- A copy is made only where the other entity fits every place the first one held (the domain's types),
  and only up to the step limit. With `statics`, a copied step that the static part of the PDDL
  preconditions rules out is left out of the copy ("put the elephant in the cabinet and the duck in the
  bathroom": the cabinet is opened and closed, the bathroom is not), and a copy left with nothing on
  the other entity is not made ("start the press and the lathe" starts no press that has no power).
  Nothing is repeated for an entity the program already names, with one exception: a step that acts
  on a coordinated entity (its first entity) alone, or joins it to another of another kind ("get me
  some water and a banana": `grab(water)`, `deliver(water, user)`), is done for each of the others the
  program names too, beside it, where the program has no such step for them (and, for a step on the
  entity alone, acts on the other alone nowhere).

Where the domain's people write every step and its PDDL model says the interleaved copies cannot run
(a robot that holds one thing: "get the gloves and the pipette tips and give them to the student"), the
pipeline also tries the copies one entity at a time, each after the steps on the one before it
(`one_at_a_time`), and keeps that layout where the PDDL model runs it, with the way to places, with
fewer faults.

Deterministic and model-free, like keyword post-processing. `PipelineConfig.coordination` turns it off
for the ablation (docs/pipeline-settings.md); the steps it added are in the result's `coordinated`.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.domain.statics import static_violations
from cas.pipeline.postprocess import postprocessor_for
from cas.pipeline.resolve import Mention
from cas.pipeline.wording import comes_from

CONNECTIVES = frozenset({"and", "the", "a", "an", "some", "my", "your", "our", "their", "his", "her", "both", "also"})
_TOKEN = re.compile(r"[a-z']+|,")


def coordinated_groups(domain: Domain, command: str, mentions: Sequence[Mention]) -> list[list[str]]:
    """Groups of entities the command coordinates, each in the command's order (see the module)."""
    lowered = command.lower()
    keywords = postprocessor_for(domain).by_keyword
    groups: list[list[str]] = []
    ordered = sorted(mentions, key=lambda m: (m.start, m.end))
    # where a thing comes from stands between it and the next ("a soda from the fridge and some chips")
    past_sources = [(a, c, True) for a, b, c in zip(ordered, ordered[1:], ordered[2:])
                    if comes_from(command, b) and not comes_from(command, a) and a.end <= b.start
                    and not domain.alike(a.entity, b.entity) and _connected(lowered, b, c)]
    for prev, mention, joined in [*((a, b, False) for a, b in zip(ordered, ordered[1:])), *past_sources]:
        if prev.entity == mention.entity or not domain.alike(prev.entity, mention.entity):
            continue
        if lowered[mention.start:mention.end] in keywords:  # "... and vacuum the living room": a verb
            continue
        if not joined and (prev.start, prev.end) != (mention.start, mention.end) and not _connected(lowered, prev, mention):
            continue
        group = next((g for g in groups if g[-1] == prev.entity), None)
        if group is None:
            groups.append([prev.entity, mention.entity])
        elif mention.entity not in group:
            group.append(mention.entity)
    return groups


def _connected(lowered: str, before: Mention, after: Mention) -> bool:
    """Whether only connectives and articles, with an "and" or a comma, stand between two mentions ("or"
    offers a choice, "sit on the couch or the chair": one of them, not each)."""
    between = _TOKEN.findall(lowered[before.end:after.start])
    return bool(between) and bool({"and", ","} & set(between)) and set(between) <= CONNECTIVES | {","}


def coordinated_pairs(domain: Domain, command: str, mentions: Sequence[Mention]) -> list[dict[str, str]]:
    """(a, b) and (c, d) joined by a connective, a and c of a shared type: each as {a: c, b: d}."""
    lowered = command.lower()
    ordered = sorted(mentions, key=lambda m: (m.start, m.end))
    out = []
    for i in range(2, len(ordered) - 1):
        a, b, c, d = ordered[i - 2], ordered[i - 1], ordered[i], ordered[i + 1]
        if len({a.entity, b.entity, c.entity, d.entity}) < 4 or (a.start, a.end) == (b.start, b.end) or \
                (c.start, c.end) == (d.start, d.end) or domain.share_type(a.entity, b.entity):
            continue
        if domain.share_type(a.entity, c.entity) and _connected(lowered, b, c):
            out.append({a.entity: c.entity, b.entity: d.entity})
    return out


def _pair_block(domain: Domain, actions: list[Action], keys: dict[str, str]) -> tuple[int, list[Action]] | None:
    """Where the steps on a pair begin, and those steps (module docstring), or None."""
    first = next(iter(keys))
    start = next((i for i, a in enumerate(actions) if first in a.args), None)
    if start is None:
        return None
    end = start
    for j in range(start + 1, len(actions)):
        named = {arg for arg in actions[j].args if domain.entity(arg) is not None}
        if named - set(keys):
            break
        if named:
            end = j
    block = actions[start:end + 1]
    if not all(any(k in a.args for a in block) for k in keys):
        return None
    return start, block + _block(domain, actions, end)[1:]


def _block(domain: Domain, actions: list[Action], start: int) -> list[Action]:
    """The step at `start` and the entity-free steps right after it."""
    block = [actions[start]]
    for action in actions[start + 1:]:
        if any(domain.entity(arg) is not None for arg in action.args):
            break
        block.append(action)
    return block


def _fitted(domain: Domain, copies: list[Action], others: set[str], statics: bool) -> list[Action] | None:
    """The copy as it is made (with `statics`, without the steps no state allows), or None when a step is
    one the domain rejects or no step is left that names one of the `others`."""
    if any(domain.check(c) is not None for c in copies):
        return None
    if statics:
        impossible = set(static_violations(domain, copies))
        copies = [c for k, c in enumerate(copies) if k not in impossible]
    return copies if any(others & set(c.args) for c in copies) else None


def _with_shared_steps(domain: Domain, program: list[Action], group: list[str], added: list[Action],
                       max_steps: int, statics: bool) -> list[Action]:
    """"Get me some water and a banana" as `grab(water) grab(banana) deliver(water, user)`: a step that
    joins one coordinated entity to another (`deliver(water, user)`), or acts on it alone (`grab(water)`,
    for another that no step acts on alone), is done for each of the others the program names too, beside
    it in the command's order, where it has no such step for them (the extensions to `added`); a
    joining step's copy goes after a later step that acts on the other alone (it is given once taken)."""
    used = {arg for action in program for arg in action.args}
    acted_on_alone = {arg for action in program for arg in action.args if arg in group
                      and [a for a in action.args if domain.entity(a) is not None] == [arg]}
    i = 0
    while i < len(program):
        step = program[i]
        # the coordinated entity is what the step acts on, its first entity ("place(rag, desk)" for "the
        # bedside table and the desk" puts the rag on one: no reason to put it on the other)
        first = next((a for a in step.args if domain.entity(a) is not None), None)
        members = [first] if first in group else []
        # what it is joined to is of another kind: "the green block on the white one and the red block on
        # the green one" joins blocks to blocks, and is no "X and Y" done to one thing
        others = [a for a in step.args if a not in group and domain.entity(a) is not None]
        if any(domain.share_type(o, g) for o in others for g in group):
            others = []
        # or it acts on that entity alone ("get me an apple and a banana": `grab(apple)` for the banana
        # too), where the program acts on the other one alone nowhere (it has its own steps: "apply soap
        # and water ... rinse the water out" is not every step on each)
        alone = [a for a in step.args if domain.entity(a) is not None] == members
        before: list[Action] = []
        after: list[Action] = []
        if len(members) == 1 and (others or alone):
            for other in (e for e in group if e != members[0] and e in used and (others or e not in acted_on_alone)):
                copy = Action(step.name, tuple(other if arg == members[0] else arg for arg in step.args))
                if copy not in program and len(program) + len(before) + len(after) < max_steps:
                    fitted = _fitted(domain, [copy], {other}, statics) or []
                    # a joining step goes after a later step on the other alone ("bring me a soda and
                    # some chips" as `grab(soda) deliver(soda, user) grab(chips)`: the chips are given
                    # once taken)
                    later = next((j for j in range(i + 1, len(program))
                                  if [a for a in program[j].args if domain.entity(a) is not None] == [other]),
                                 None) if others else None
                    if later is not None and fitted:
                        program[later + 1:later + 1] = fitted
                        added.extend(fitted)
                    else:
                        (before if group.index(other) < group.index(members[0]) else after).extend(fitted)
        program[i + 1:i + 1] = after
        program[i:i] = before
        added.extend(before + after)
        i += 1 + len(before) + len(after)
    return program


def expand_coordination(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action],
                        max_steps: int, statics: bool = True) -> tuple[list[Action], list[Action]]:
    """(the program with the coordinated entities it leaves out done like the ones it has, the steps added)."""
    program = list(actions)
    added: list[Action] = []
    for group in coordinated_groups(domain, command, mentions):
        used = {arg for action in program for arg in action.args}
        anchor = next((e for e in group if e in used), None)
        if anchor is None:
            continue
        for missing in (e for e in group if e not in used):
            start = next(i for i, a in enumerate(program) if anchor in a.args)
            block = _block(domain, program, start)
            copies = _fitted(domain, [Action(a.name, tuple(missing if arg == anchor else arg for arg in a.args))
                                      for a in block], {missing}, statics)
            if copies is None or len(program) + len(copies) > max_steps:
                continue
            at = start + len(block)
            # after the copies made for this group so far, so "X, Y and Z" stays in that order
            while at < len(program) and program[at] in added:
                at += 1
            program[at:at] = copies
            added.extend(copies)
    pairs = coordinated_pairs(domain, command, mentions)
    for group in coordinated_groups(domain, command, mentions) if not pairs else []:  # "A on B and C on D" pairs
        program = _with_shared_steps(domain, program, group, added, max_steps, statics)
    for keys in pairs:
        used = {arg for action in program for arg in action.args}
        backward = False
        if not set(keys) <= used or set(keys.values()) & used:
            # the second pair done and the first not ("serve wine to table one and coffee to table two"
            # as `pick_up(wine) serve(coffee, table_2)`): the second's steps, for the first, before them
            if not _joined(program, keys.values()) or _joined(program, keys):
                continue
            keys, backward = {second: first for first, second in keys.items()}, True
        found = _pair_block(domain, program, keys)
        if found is None:
            continue
        start, block = found
        copies = _fitted(domain, [Action(a.name, tuple(keys.get(arg, arg) for arg in a.args)) for a in block],
                         set(keys.values()), statics)
        copies = [c for c in copies if c not in program] if backward and copies else copies  # taken already
        if not copies or len(program) + len(copies) > max_steps:
            continue
        at = start if backward else start + len(block)
        program[at:at] = copies
        added.extend(copies)
    return program, added


def across_parts(domain: Domain, command: str, mentions: Sequence[Mention],
                 actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without each step that takes two entities the command coordinates, one in each of
    two parameters of different types, and those steps: coordinated things play one part ("bring me a
    water from the fridge and some crackers" is no `deliver(water, crackers)`, where `deliver` takes an
    item and anything), unless the action joins things of one kind to each other (a block stacked on a
    block: "clear the top of the yellow block and the blue block" may stack one on the other). Run
    before `expand_coordination`, which then does for the other what is done for the first."""
    groups = coordinated_groups(domain, command, mentions)

    def across(step: Action) -> bool:
        schema = domain.actions.get(step.name)
        if schema is None or len(schema.params) != len(step.args):
            return False
        return any(a in group and b in group and a != b and schema.params[i].types != schema.params[j].types
                   for group in groups for i, a in enumerate(step.args) for j, b in enumerate(step.args) if i < j)

    kept: list[Action] = []
    taken: list[Action] = []
    for step in actions:
        (taken if across(step) else kept).append(step)
    return kept, taken


def uncrossed(domain: Domain, command: str, mentions: Sequence[Mention],
              actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program with each step that crosses two pairs put right, and the steps as they were. A step
    that names one entity of each pair ("give the apple to my nephew and the banana to my friend" as
    `deliver(apple, friend)`) is done on the pair of its first entity (`deliver(apple, nephew)`); where
    the program joins the first pair and not the second, a step on the second's entities alone
    (`grab(banana)`) goes. `expand_coordination`, run next, then does the other pair as this one."""
    program = list(actions)
    crossed: list[Action] = []
    for keys in coordinated_pairs(domain, command, mentions):
        back = {second: first for first, second in keys.items()}
        second = set(back)
        mended: list[Action] = []
        for step in program:
            named = [a for a in step.args if domain.entity(a) is not None]
            if named and set(named) & set(keys) and set(named) & second:
                to = keys if named[0] in back else back  # the pair of its first entity
                fixed = Action(step.name, tuple(to.get(a, a) for a in step.args))
                crossed.append(step)
                if fixed not in mended and domain.check(fixed) is None:
                    mended.append(fixed)
                continue
            mended.append(step)
        if _joined(mended, keys) and not _joined(mended, second):
            alone = [step for step in mended if (things := {a for a in step.args if domain.entity(a) is not None})
                     and things <= second]
            crossed += alone
            mended = [step for step in mended if step not in alone]
        program = mended
    return program, crossed


def _joined(program: Sequence[Action], pair) -> bool:
    """Whether a step of the program acts on both entities of a pair together."""
    return any(set(pair) <= set(step.args) for step in program)


def one_at_a_time(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action]) -> list[Action]:
    """The program with each coordinated entity's steps moved to right after the last step on the one
    before it in its group: "get the gloves and the pipette tips and give them to the student" as
    `pick(gloves) hand_over(gloves, student) pick(pipette_tips) hand_over(pipette_tips, student)`, for a
    robot that holds one thing at a time (the pipeline keeps it only where the domain's PDDL runs it with
    fewer faults). A step on two members of a group leaves the program as it is, and so does a member
    whose steps all come after the one before's already: "give each guest a slice of pie" as
    `grab(pie) deliver(pie, guest_1) open(refrigerator) grab(pie) deliver(pie, guest_2)` fetches the
    second slice between, which moving the second delivery up would leave at the end."""
    program = list(actions)
    for group in coordinated_groups(domain, command, mentions):
        if any(len(set(group) & set(a.args)) > 1 for a in program):
            return list(actions)
        for before, member in zip(group, group[1:]):
            own = [a for a in program if member in a.args]
            rest = [a for a in program if member not in a.args]
            last = max((i for i, a in enumerate(rest) if before in a.args), default=None)
            if not own or last is None:
                continue
            if program.index(own[0]) > max(i for i, a in enumerate(program) if before in a.args and member not in a.args):
                continue  # already after the one before: what comes between is this one's (its own fetch)
            program = rest[:last + 1] + own + rest[last + 1:]
    return program
