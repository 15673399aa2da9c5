"""Which facts of a simulated state count, and final-state similarity of two states.

They sit with the simulator rather than the evaluation because the pipeline's `states` verifier
scores candidates by the same measure the evaluation reports (cas.pipeline.verifiers), and the
pipeline sits below the evaluation (docs/architecture.md).
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain


def measured(domain: Domain, facts) -> frozenset:
    """The facts final-state similarity counts: the domain's `pddl.measure` predicates (all when absent).

    Why a list: some facts are bookkeeping (VirtualHome's `used`, `facing`, object-level `robot_at`) that
    VirtualHome's own simulator does not have or has differently; the measure counts what the simulator
    agrees on (docs/evaluation.md, "What counts as state").
    """
    keep = (domain.pddl or {}).get("measure")
    if not keep:
        return frozenset(facts)
    keep = set(keep)
    return frozenset(f for f in facts if f[0] in keep)


def state_similarity(initial: frozenset, reference: frozenset, candidate: frozenset,
                     symmetric: bool = False) -> float | None:
    """`1 - |F_h - F_l| / |F_h - I|` (or with symmetric differences)."""
    if symmetric:
        num, den = len(reference ^ candidate), len(reference ^ initial)
    else:
        num, den = len(reference - candidate), len(reference - initial)
    if den == 0:
        return None
    return 1.0 - num / den


def simulate_together(domain: Domain, programs: Sequence[Sequence[Action]], initial_state=()) -> list:
    """Each program's `SimulationResult`, all from one initial state and grounded over the objects any
    of them names, so that their states compare fact for fact: the evaluation's pairs, the state vote
    and the completion. Raises what `simulate` raises (DomainError for a domain without PDDL semantics)."""
    from cas.sim.state import simulate

    scope = {arg for program in programs for action in program for arg in action.args}
    return [simulate(domain, program, initial_state, scope) for program in programs]
