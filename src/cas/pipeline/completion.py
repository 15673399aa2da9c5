"""Completion from the neighbours: the steps most people's programs for similar commands share, and
that reach what they reach, added to the chosen program where it lacks them.

A small editor tends to drop steps of the program it edits (on VirtualHome its answers are two or
three steps shorter than people's), and what is dropped is often where things end up: the plate put
back on the dish rack, the light switched on. The retrieved neighbours (the voters of
cas.pipeline.verifiers, their entities swapped for the command's) are several people's programs for
the most similar commands, and what a majority of them do is evidence of what one more person would
write. A step is added when all of these hold:

- a majority of the voters have it (after the swap, free text equal);
- the chosen program does not, and it uses no entity the edits may not (what the command names only
  as something to say: cas.pipeline.reported);
- it is not an action the command's verbs rule out (`activate` for "turn off": the `verbs` verifier's
  opposites) nor the opposite of a step the program has (`activate(lamp)` beside `deactivate(lamp)`):
  neighbours for "turn on the lamp" must not undo "turn off the lamp";
- in the nearest neighbour it makes a fact true (of those the final-state measure counts) that a
  majority of the voters' programs make true and the chosen program does not. Steps that change
  nothing the neighbours agree on (a `walk` on the way, a `look_at`) are not added, so the program
  grows only where its end state falls short.

Each added step goes where the nearest neighbour has it: after the last step of the program that comes
before it there. Nothing is added past the step limit, and a domain without PDDL semantics gets
nothing (there is no state to compare). `PipelineConfig.completion` (`+complete=on`) turns it on; it
was chosen on a development split (docs/pipeline-settings.md).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence

from cas.actions import Action
from cas.domain.model import Domain, erase_text
from cas.errors import CasError
from cas.pipeline.pairs import opposite


def completed(domain: Domain, actions: Sequence[Action], voters: Sequence[Sequence[Action]],
              max_steps: int, excluded: Sequence[str] = (), opposed: Iterable[str] = ()) -> tuple[list[Action], list[Action]]:
    """(the program with the neighbours' missing steps added, the steps added); `voters` nearest first.
    No step with an `excluded` entity is added (what the command names only as something to say), no
    step of an `opposed` action (one the command's verbs rule out: `activate` for "turn off"), and no
    step that is the opposite of one the program has (`activate(lamp)` beside `deactivate(lamp)`)."""
    from cas.sim.measure import measured, simulate_together

    program = list(actions)
    if not voters or not voters[0] or len(program) >= max_steps:
        return program, []
    need = len(voters) // 2 + 1
    share = Counter(key for voter in voters for key in {erase_text(domain, a) for a in voter})
    try:
        runs = simulate_together(domain, [program, *voters])
    except CasError:  # no PDDL semantics: no state to compare
        return program, []
    initial = measured(domain, runs[0].initial)
    reached = Counter(fact for run in runs[1:] for fact in measured(domain, run.final) - initial)
    missing = {fact for fact, n in reached.items() if n >= need} - measured(domain, runs[0].final)
    if not missing:
        return program, []
    nearest, run = list(voters[0]), runs[1]
    useful = set()
    before = measured(domain, run.initial)
    for check, after in zip(run.steps, run.states):
        now = measured(domain, after)
        if (now - before) & missing:
            useful.add(erase_text(domain, check.action))
        before = now
    have = Counter(erase_text(domain, a) for a in program)
    opposed = set(opposed)
    against = {(other, a.args) for a in program for other in domain.actions if other != a.name and opposite(domain, a.name, other)}
    added: list[Action] = []
    for index, action in enumerate(nearest):
        key = erase_text(domain, action)
        if len(program) >= max_steps:
            break
        if share[key] < need or have[key] or key not in useful or any(arg in excluded for arg in action.args) \
                or action.name in opposed or (action.name, action.args) in against:
            continue
        earlier = {erase_text(domain, a) for a in nearest[:index]}
        at = max((i + 1 for i, a in enumerate(program) if erase_text(domain, a) in earlier), default=0)
        program.insert(at, action)
        have[key] += 1
        added.append(action)
    return program, added


__all__ = ["completed"]
