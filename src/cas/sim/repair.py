"""Make a program runnable step by step, the way people write it in a domain where they write every step.

In some domains people write the whole plan (a tabletop arm: `unstack(red_block, blue_block)
put_down(red_block)` and never `put_down(red_block)` alone); in others they leave the obvious steps out
(a household robot: `grab(soda)` without opening the fridge, which the simulator fills in). In the first
kind a small model's typical slip is a step that cannot run where it stands: the operator of the right
intent on the wrong situation (`pick_up(red_block)` while the red block stands on the blue one, where
`unstack` is the way to hold it), or a step whose preconditions nothing before it made true.

`made_runnable` walks the program from the initial state. A step that runs stays. A step that cannot
run where it stands, but could after other steps, is replaced by the shortest of:

- the step itself after the steps a planner finds for its precondition (the simulator's filling-in);
- another action on the same entity (the same first argument) that brings about what the step was for,
  after the steps its own precondition needs. What a step is for: the facts it makes true that are about
  that entity and are not true yet (`holding red_block` for `pick_up(red_block)`).

Ties go to the step itself, then to the earlier action in the domain's order. A step that cannot run
at all (no plan reaches its precondition: `stack(red_block, red_block)`, `grab(car)`, unknown names) is
left out, as the simulator skips it: what it was for is no guide. A step that cannot run where it
stands and whose every sure effect holds already (`pick(notebook)` while holding the notebook: a
repeat) is left out too, where filling in its precondition would undo what it is for and do it again.

Then detours go (`without_detours`): a run of up to `DETOUR_STEPS` steps whose removal leaves every step
runnable and the same final state (`pick_up(green_block) put_down(green_block)` before picking the same
block up again), the shortest first and, of those, the latest, until none is left: where a step
repeats an earlier one that still holds (`go_to(store) pick(gloves) go_to(store)`), the repeat goes and
the order the program gave stays. A person writing every step writes
the shortest way; a program that ends where it began is left as it is (a round trip asked for). A run
with a step the PDDL does not track (an action without PDDL semantics, such as speech in a domain whose
PDDL leaves it out, or a step without its optional arguments) is no detour: that it changes no state says
nothing about whether the command asked for it. Nor is a run with a step that changes nothing where it
stands and is the first of its kind (`stop(incubator)` where the file's initial state has it off): the
command asked for it.

Whether a domain is of the first kind (`writes_every_step`): its file says (`plan_style: every_step`
or `key_steps`), or, where it says nothing, every one of its worked examples runs with no step filled in
or skipped, and some example writes a step that a later one needs.

The walk uses the simulator's own step, planner and plan cache (`Simulator._step`, `_plan`), so a step
counts as runnable here exactly when the evaluation's simulator runs it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from cas.actions import Action
from cas.domain.model import Domain
from cas.domain.pddl import pddl_args
from cas.sim.grounding import TRUE, GroundedProblem, PlanCache
from cas.sim.state import Simulator, simulator_for

DETOUR_STEPS = 4  # the longest run of steps `without_detours` tries to take out
EXAMPLES_READ = 100  # `writes_every_step` reads at most this many of a domain's worked examples


@dataclass
class RunnableProgram:
    actions: list[Action]
    changes: list[dict] = field(default_factory=list)  # per changed step: index, was, now (the steps put in its place), why


def made_runnable(domain: Domain, actions: Sequence[Action], initial_state=(), detours: bool = False,
                  moved: Mapping[str, str] | None = None) -> RunnableProgram:
    """The program with every step runnable where it stands and (unless `detours`) without detours
    (module docstring); unchanged where it is already so. `moved` (thing -> place) is where the command
    says things are, which beats the file's guess ("get the rack from the cold room": it is fetched there)."""
    sim = simulator_for(domain)
    actions = list(actions)
    facts, _ = sim.initial_facts(initial_state, moved)
    out: list[Action] = []
    changes: list[dict] = []
    with sim._lock:  # the grounded problem learns atoms as it meets them: one program at a time
        g, cache = sim.grounded(facts, sim.scope_for(actions, facts))
        s = g.state_of(facts)
        for index, action in enumerate(actions):
            check, t, run = sim._step(g, cache, index, action, s)
            if check.status == "needs_steps" and _done_already(sim, g, action, s):
                changes.append({"index": index, "was": str(action), "now": [],
                                "why": "done already: what it makes true holds"})
                continue
            if check.status == "needs_steps":
                better = _for_the_same_end(sim, g, cache, action, s)
                if better is not None and len(better[1]) < len(run):
                    t, run = better
            if run != [action]:
                changes.append({"index": index, "was": str(action), "now": [str(a) for a in run],
                                "why": check.reason or check.status})
            out.extend(run)
            s = t
    shorter = out if detours else without_detours(domain, out, initial_state, moved)
    if len(shorter) < len(out):
        changes.append({"index": None, "was": " ".join(map(str, out)), "now": [str(a) for a in shorter],
                        "why": "a detour: the same final state without these steps"})
    return RunnableProgram(shorter, changes)


def without_detours(domain: Domain, actions: Sequence[Action], initial_state=(),
                    moved: Mapping[str, str] | None = None) -> list[Action]:
    """The program without runs of steps that change nothing in the end (module docstring)."""
    sim = simulator_for(domain)
    program = list(actions)
    run = sim.simulate(program, initial_state, moved=moved)
    if run.final == run.initial or any(step.status != "ok" for step in run.steps):
        return program
    while (shorter := _one_detour_out(sim, program, run.final, initial_state, moved)) is not None:
        program = shorter
    return program


def _one_detour_out(sim: Simulator, program: list[Action], final, initial_state,
                    moved: Mapping[str, str] | None) -> list[Action] | None:
    """The program without its latest shortest detour (every step still runnable, `final` still
    reached), or None when it has none. The latest first: where a step repeats an earlier one
    (`go_to(store) pick(gloves) go_to(store)`), the repeat is the detour, and the order stays."""
    kept = _asked_for(sim, program, initial_state, moved)
    for size in range(1, DETOUR_STEPS + 1):
        for start in reversed(range(len(program) - size + 1)):
            shorter = program[:start] + program[start + size:]
            if not shorter or any(kept[start:start + size]):
                continue
            other = sim.simulate(shorter, initial_state, moved=moved)
            if other.final == final and all(step.status == "ok" for step in other.steps):
                return shorter
    return None


def _asked_for(sim: Simulator, program: Sequence[Action], initial_state, moved: Mapping[str, str] | None) -> list[bool]:
    """Per step, whether no detour may take it out: a step the state does not follow (`_tracked`), or
    the first of its kind that changes nothing where it stands (`stop(incubator)` where nothing said it
    ran: the command asked for it, and the initial state is the file's guess). A repeat that changes
    nothing (`go_to(store)` where the robot is) may go."""
    run = sim.simulate(list(program), initial_state, moved=moved)
    before = [run.initial, *run.states[:-1]]
    return [not _tracked(sim, action) or (after == was and action not in program[:i])
            for i, (action, was, after) in enumerate(zip(program, before, run.states))]


def _tracked(sim: Simulator, action: Action) -> bool:
    """Whether the state follows the step: its action has PDDL semantics and it has the arguments they take."""
    return sim.sem.has_action(action.name) and pddl_args(sim.sem, action) is not None


def _done_already(sim: Simulator, g: GroundedProblem, action: Action, s: int) -> bool:
    """Whether a step that cannot run where it stands is for nothing: every fact it surely makes true
    holds already (`pick(notebook)` while holding it). Filling in steps to run it would undo and redo."""
    args = pddl_args(sim.sem, action)
    i = g.index.get((action.name, args)) if args else None
    if i is None:
        return False
    adds = _sure_adds(g, i)
    return adds != 0 and adds & ~s == 0


def _sure_adds(g: GroundedProblem, i: int) -> int:
    """The facts (a bit set over `g.atoms`) that grounded action `i` makes true whatever the state."""
    adds = 0
    for cond, add, _ in g.actions[i].effects:
        if cond is TRUE:
            adds |= add
    return adds


def _for_the_same_end(sim: Simulator, g: GroundedProblem, cache: PlanCache, action: Action,
                      s: int) -> tuple[int, list[Action]] | None:
    """(the state after, the steps) of the shortest way another action on the step's first entity brings
    about what the step was for; None when there is no such action or the step is for nothing new."""
    args = pddl_args(sim.sem, action)
    i = g.index.get((action.name, args)) if args else None
    if i is None or args is None:
        return None
    entity = args[0]
    adds = _sure_adds(g, i)
    wanted = sum(1 << k for k, fact in enumerate(g.atoms) if adds >> k & 1 and entity in fact[1:]) & ~s
    if not wanted:
        return None
    best: tuple[int, list[Action]] | None = None
    for j, other in enumerate(g.actions):
        if j == i or not other.args or other.args[0] != entity:
            continue
        if not any(cond is TRUE and add & wanted == wanted for cond, add, _ in other.effects):
            continue
        plan = () if g.applicable(j, s) else sim._plan(g, cache, j, s).plan
        if plan is None or (best is not None and len(plan) + 1 >= len(best[1])):
            continue
        steps = [sim._to_action(g, k) for k in (*plan, j)]
        if any(a in ("?", "...") for step in steps for a in step.args):
            continue
        t = s
        for k in (*plan, j):
            t = g.apply(k, t)
        best = (t, steps)
    return best


def writes_every_step(domain: Domain) -> bool:
    """Whether the domain's people write every step: its `plan_style` says so (`every_step`) or not
    (`key_steps`); where it says nothing, its worked examples (the first `EXAMPLES_READ`) each run from the initial state with no step filled in or
    skipped, and at least one of them writes a step that another needs (a step that, run alone from the
    initial state, would need steps filled in). Examples of one step each say nothing either way, so they
    do not count as evidence. False for a domain without PDDL. It reads the domain file only, not a run's
    example pool, so a domain means one thing whatever pool it is given (a pool of one item, as
    tools/copy_probe.py gives, would decide by that item alone)."""
    if not domain.pddl:
        return False
    if domain.plan_style is not None:
        return domain.plan_style == "every_step"
    return domain.derived("writes_every_step", lambda: _examples_write_every_step(domain))  # read once


def _examples_write_every_step(domain: Domain) -> bool:
    pool = list(domain.examples)[:EXAMPLES_READ]
    sim = simulator_for(domain)
    prepared = False
    for example in pool:
        steps = sim.simulate(list(example.actions)).steps
        if any(step.status != "ok" for step in steps):
            return False
        prepared = prepared or any(sim.simulate([step.action]).steps[0].status == "needs_steps" for step in steps[1:])
    return prepared
