"""The program's own steps in an order the domain's PDDL model runs (`PipelineConfig.order`).

A small editor often writes the right steps in the wrong order: "Take the leftovers out of the fridge
and put them on the table" as `grab(leftovers) open(refrigerator) place(leftovers, table)`, the
fridge opened after the leftovers were taken out of it. A person writes the opening first. Where the
domain has a PDDL model, a step moved one place earlier is kept when the model then runs the program
better (fewer steps that cannot run, then fewer steps a planner fills in that are not the way to a
place), again until no such move helps. The way is not counted: "vacuum the bedroom and then the
hallway" stays in the command's order though the robot may stand nearer the hallway. Nothing is added
or taken out, and where the steps run as well in either order (two lamps, two rooms vacuumed) the
command's order stays. The steps moved are reported (`PipelineResult.reordered`, with the parts' own
reordering). The planner is asked only where a step may enable the one right before it (`enablers`),
so a program the reordering cannot help costs no grounding.

`auto` is on where the domain has a PDDL model and its people write key steps (the home, the
warehouse): where they write every step, the repair of steps that cannot run (`+runnable`) puts in
and orders what is missing already, and this reordering was closer in steps and farther in final
state on the tabletop's development set. VirtualHome's people write key steps, but its default says
`+order=off` (its editor's doubled steps were only shuffled); docs/pipeline-settings.md. With
`+clauses`, the same setting also keeps the command's parts' steps in the order of their words
(`cas.pipeline.coverage.in_order`: "put the cake on the table and call everyone to dinner" says it
last).
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.arrival import going_actions
from cas.sim.state import check_program

ORDER = ("auto", "on", "off")  # auto: where the domain has PDDL and its people write key steps


def as_order(value: str) -> str:
    """`+order=auto|on|off` checked (one message for the library and the CLI)."""
    from cas.errors import checked_option

    return checked_option("order", value, ORDER)


def _moving(domain: Domain) -> frozenset[str]:
    """The actions that take the robot somewhere: `role: navigation` or `search`, or the navigation
    action the keywords read."""
    return going_actions(domain, ("navigation", "search"))


def _faults(domain: Domain, actions: Sequence[Action]) -> tuple[int, int]:
    """(the steps that cannot run, the steps a planner fills in before them that do not move the robot:
    an `open` missing before a `grab`, not a `move_to`)."""
    moving = _moving(domain)
    steps = check_program(domain, actions)
    return (sum(1 for s in steps if s.status == "impossible"),
            sum(1 for s in steps for a in s.implied if a.name not in moving))


def _literals(node: tuple, positive: bool = True) -> set[tuple[str, bool]]:
    """The (predicate, truth) pairs a precondition (`precondition_ir`'s form) tests anywhere in it."""
    kind = node[0]
    if kind == "atom":
        return {(node[1], positive)}
    if kind == "not":
        return _literals(node[1], not positive)
    if kind in ("and", "or"):
        return set().union(*(_literals(n, positive) for n in node[1]))
    if kind == "imp":
        return _literals(node[1], not positive) | _literals(node[2], positive)
    if kind in ("exists", "forall"):
        return _literals(node[2], positive)
    return set()


def enablers(domain: Domain) -> dict[str, frozenset[str]]:
    """For each action, the actions whose effects make true something its precondition asks to be
    true (`open` for `grab`: `is_open`; `grab` for `place`: `holding`), read once from the PDDL model:
    only a step that may enable the step right before it is worth moving before it. The way to a
    place is left out, as `_faults` leaves it out."""
    def build() -> dict[str, frozenset[str]]:
        from cas.domain.pddl import precondition_ir, semantics

        problem = semantics(domain).problem
        moving = _moving(domain)
        makes = {a.name: {(e.fluent.fluent().name, True) for e in a.effects if e.value.is_true()}
                 for a in problem.actions if a.name not in moving}
        tests = {a.name: _literals(precondition_ir(a)) for a in problem.actions}
        return {a: frozenset(b for b, made in makes.items() if made & tests[a]) for a in tests}

    return domain.derived("order-enablers", build)


def runnable_order(domain: Domain, actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` with each step moved one place earlier while the PDDL model runs them better (module
    docstring), and the steps moved; as they are in a domain without PDDL or with fewer than two steps.
    Only a step whose action can make true what the step right before it asks for (`enablers`), where
    that step's action cannot do the same for it (`grab` and `deliver` each make what the other asks
    for: their order is the editor's), is tried there, so most programs cost no planner call."""
    program = list(actions)
    if not domain.pddl or len(program) < 2:
        return program, []
    enabling = enablers(domain)

    def worth(at: int) -> bool:  # the step may enable the one before it, and not the other way round
        before, step = program[at - 1].name, program[at].name
        return program[at] != program[at - 1] and step in enabling.get(before, ()) \
            and before not in enabling.get(step, ())

    if not any(worth(at) for at in range(1, len(program))):
        return program, []
    moved: list[Action] = []
    best = _faults(domain, program)
    for _ in range(len(program)):  # each pass moves one step; a step moves at most once a pass
        tries = []
        for at in range(1, len(program)):
            if not worth(at):
                continue
            swapped = program[:at - 1] + [program[at], program[at - 1]] + program[at + 1:]
            tries.append((_faults(domain, swapped), at, swapped))
        better = min(tries, key=lambda t: (t[0], t[1]), default=None)
        if better is None or better[0] >= best:
            break
        best, at, program = better
        moved.append(program[at - 1])
    return program, moved


__all__ = ["ORDER", "as_order", "enablers", "runnable_order"]
