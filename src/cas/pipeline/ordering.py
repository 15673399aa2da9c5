"""The program's own steps in an order the domain's PDDL model runs (`PipelineConfig.order`).

A small editor often writes the right steps in the wrong order: "Take the leftovers out of the fridge
and put them on the table" as `grab(leftovers) open(refrigerator) place(leftovers, table)`, the
fridge opened after the leftovers were taken out of it. A person writes the opening first. Where the
domain has a PDDL model, a step moved one place earlier is kept when the model then runs the program
better (fewer steps that cannot run, then fewer steps a planner fills in that are not the way to a
place), again until no such move helps. The way is not counted: "vacuum the bedroom and then the
hallway" stays in the command's order though the robot may stand nearer the hallway. Nothing is added
or taken out, and where the steps run as well in either order (two lamps, two rooms vacuumed) the
command's order stays. The steps moved are reported
(`PipelineResult.reordered`, with the parts' own reordering).

`auto` is on where the domain has a PDDL model and its people write key steps (the home): where they
write every step, the repair of steps that cannot run (`+runnable`) puts in and orders what is
missing already, and this reordering measured level there (VirtualHome's development split) or
closer in steps and farther in final state (the tabletop's); docs/pipeline-settings.md.
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.arrival import navigation_action
from cas.sim.state import check_program

ORDER = ("auto", "on", "off")  # auto: where the domain has PDDL and its people write key steps


def as_order(value: str) -> str:
    """`+order=auto|on|off` checked (one message for the library and the CLI)."""
    from cas.errors import BadInputError

    if value not in ORDER:
        raise BadInputError(f"+order={value}: use {', '.join(ORDER)}")
    return value


def _faults(domain: Domain, actions: Sequence[Action]) -> tuple[int, int]:
    """(the steps that cannot run, the steps a planner fills in before them that do not move the robot:
    an `open` missing before a `grab`, not a `move_to`)."""
    nav = navigation_action(domain)
    moving = {name for name, schema in domain.actions.items() if schema.role in ("navigation", "search")} \
        | ({nav.name} if nav is not None else set())
    steps = check_program(domain, actions)
    return (sum(1 for s in steps if s.status == "impossible"),
            sum(1 for s in steps for a in s.implied if a.name not in moving))


def runnable_order(domain: Domain, actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` with each step moved one place earlier while the PDDL model runs them better (module
    docstring), and the steps moved; as they are in a domain without PDDL or with fewer than two steps."""
    program = list(actions)
    if not domain.pddl or len(program) < 2:
        return program, []
    moved: list[Action] = []
    best = _faults(domain, program)
    for _ in range(len(program)):  # each pass moves one step; a step moves at most once a pass
        tries = []
        for at in range(1, len(program)):
            if program[at] == program[at - 1]:
                continue
            swapped = program[:at - 1] + [program[at], program[at - 1]] + program[at + 1:]
            tries.append((_faults(domain, swapped), at, swapped))
        better = min(tries, key=lambda t: (t[0], t[1]), default=None)
        if better is None or better[0] >= best:
            break
        best, at, program = better
        moved.append(program[at - 1])
    return program, moved


__all__ = ["ORDER", "as_order", "runnable_order"]
