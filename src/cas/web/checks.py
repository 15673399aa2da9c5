"""Live checking of the program being edited: one function, whatever checker the project has.

The editor marks each block fine, needing implied steps, or impossible. The real judgement comes from
the domain's PDDL semantics (`cas.sim.state.check_program`, the simulator). Where that cannot handle
the domain (no PDDL for it) or is switched off (`_pddl_checker` returns None), the page still works: every step is checked
for admissibility alone with `Domain.check` (known action, arity, argument types), which can say
"impossible" but never "needs steps". The answer says which checker ran (`engine`).
"""

from __future__ import annotations

from collections.abc import Callable

from cas.actions import Action
from cas.domain.model import Domain
from cas.errors import CasError

STATUSES = ("ok", "needs_steps", "impossible")


def _pddl_checker() -> Callable | None:
    """The PDDL checker (`cas.sim.state.check_program`); a seam the tests replace with a scripted one
    or with None (no PDDL checking)."""
    from cas.sim.state import check_program

    return check_program


def check_actions(domain: Domain, actions: list[Action], initial_state=()) -> dict:
    """Check a program step by step: `{"engine": "pddl"|"domain", "note": str, "steps": [...]}`.

    Each step is `{"index", "action", "status", "implied", "reason"}` with `status` one of STATUSES and
    `implied` the actions that would have to come first (dict form).
    """
    checker = _pddl_checker()
    note = ""
    if checker is not None:
        try:
            steps = [_step_dict(s) for s in checker(domain, list(actions), initial_state=initial_state)]
            return {"engine": "pddl", "note": "", "steps": steps}
        except CasError as exc:  # e.g. a domain without PDDL semantics: fall back, and say why
            note = f"PDDL check unavailable ({exc}); checked admissibility only"
    else:
        note = "PDDL checking is not installed; checked admissibility only"
    return {"engine": "domain", "note": note, "steps": domain_checks(domain, actions)}


def domain_checks(domain: Domain, actions: list[Action]) -> list[dict]:
    """The fallback: each step is admissible (ok) or impossible with `Domain.check`'s reason."""
    out = []
    for i, action in enumerate(actions):
        reason = domain.check(action)
        out.append({"index": i, "action": action.to_dict(), "status": "impossible" if reason else "ok",
                    "implied": [], "reason": reason or ""})
    return out


def _step_dict(step) -> dict:
    """A StepCheck (dataclass or dict) in the API's form."""
    get = step.get if isinstance(step, dict) else lambda k, d=None: getattr(step, k, d)
    action = get("action")
    status = str(get("status", "ok"))
    return {
        "index": int(get("index", 0)),
        "action": action.to_dict() if isinstance(action, Action) else dict(action or {}),
        "status": status if status in STATUSES else "impossible",
        "implied": [a.to_dict() if isinstance(a, Action) else dict(a) for a in (get("implied") or [])],
        "reason": str(get("reason") or ""),
    }
