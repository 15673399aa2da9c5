"""Critical-action reduction: keep only the actions people write in an end-user program (EUP).

The paper (section IV-C) calls an action *not critical* when a later action implies it: in
`move_to(broom) grab(broom)` the move is implied by the grab. People writing EUP programs leave such
steps to a planner; VirtualHome programs spell them out. This module turns a full program into its
critical actions with a documented rule set derived from domain data:

- Roles come from the domain: an action with `role: navigation` in its domain file (VirtualHome: walk,
  run, find, turn_to, look_at, generated into virtualhome.yaml; home: move_to, approach, find).
- Rule `same-target`: a navigation action on X is implied when a later action (of any kind) has X among
  its arguments (`walk(broom) find(broom) grab(broom)` -> `grab(broom)`).
- Rule `place`: a navigation action on a place P is implied when a later action has an argument located
  at P according to the initial state (`location(cup, kitchen)`: `walk(kitchen) grab(cup)` -> `grab(cup)`).
- Everything else is critical, including a final navigation nothing later uses (`walk(bedroom)` alone).

The rules look at the whole rest of the sequence (implied by *a* future action, as in the paper), not
only at the next step.

`method="planner"` bases "implied" on the domain's PDDL semantics instead (`cas.sim.state
.check_program`): action i is not critical when, with i removed, a later step that was applicable becomes
one the planner must fill in (`needs_steps`) and none becomes impossible; i.e. a planner would restore
what i did because a later action needs it. `method="both"` drops an action either way. The rules stay
the default: they need no PDDL, are instant on 2821 programs, and the planner's verdict depends on how
much the PDDL models (an action whose effect no later precondition mentions stays critical).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

from cas.actions import Action
from cas.domain.model import Domain
from cas.errors import CasError, DatasetError
from cas.sim.state import check_program

NAVIGATION = "navigation"


def action_roles(domain: Domain) -> dict[str, str]:
    """Action name -> role, from the `role:` keys of the domain file."""
    return {name: schema.role for name, schema in domain.actions.items() if schema.role}


@dataclass(frozen=True)
class Judgement:
    """Whether one action is critical, and if not, which later step implies it by which rule."""

    index: int
    action: Action
    critical: bool
    rule: str | None = None
    implied_by: int | None = None

    def to_dict(self) -> dict:
        return {"index": self.index, "action": str(self.action), "critical": self.critical,
                "rule": self.rule, "implied_by": self.implied_by}


def locations(initial_state) -> dict[str, set[str]]:
    """Place -> things located there, from `("location", thing, place)` facts."""
    places: dict[str, set[str]] = {}
    for fact in initial_state or ():
        if len(fact) == 3 and fact[0] == "location":
            places.setdefault(fact[2], set()).add(fact[1])
    return places


Method = Literal["rules", "planner", "both"]
METHODS: tuple[str, ...] = get_args(Method)


def judge(actions, domain: Domain, initial_state=(), method: Method = "rules") -> list[Judgement]:
    """One judgement per action, in order (see the module docstring for the rules and methods)."""
    if method not in METHODS:
        raise DatasetError(f"unknown reduction method '{method}': use {', '.join(METHODS)}")
    actions = list(actions)
    if method == "rules":
        return _judge_rules(actions, domain, initial_state)
    planned = _judge_planner(actions, domain, initial_state)
    if method == "planner":
        return planned
    return [r if not r.critical else p for r, p in zip(_judge_rules(actions, domain, initial_state), planned)]


def _judge_planner(actions: list[Action], domain: Domain, initial_state) -> list[Judgement]:
    try:
        base = check_program(domain, actions, initial_state)
        out = []
        for i, action in enumerate(actions):
            without = check_program(domain, actions[:i] + actions[i + 1:], initial_state)
            verdict = Judgement(i, action, True)
            later = list(zip(base[i + 1:], without[i:]))
            if not any(w.status == "impossible" and b.status != "impossible" for b, w in later):
                for b, w in later:
                    if b.status == "ok" and w.status == "needs_steps":
                        verdict = Judgement(i, action, False, "planner", b.index)
                        break
            out.append(verdict)
        return out
    except CasError as exc:
        raise DatasetError(f"planner-based reduction in domain '{domain.name}': {exc}") from exc


def _judge_rules(actions: list[Action], domain: Domain, initial_state) -> list[Judgement]:
    roles = action_roles(domain)
    places = locations(initial_state)
    out = []
    for i, action in enumerate(actions):
        verdict = Judgement(i, action, True)
        if roles.get(action.name) == NAVIGATION and action.args:
            target = action.args[0]
            inside = places.get(target, set())
            for j in range(i + 1, len(actions)):
                later = actions[j].args
                if target in later:
                    verdict = Judgement(i, action, False, "same-target", j)
                    break
                if inside and any(a in inside for a in later):
                    verdict = Judgement(i, action, False, "place", j)
                    break
        out.append(verdict)
    return out


def critical_actions(actions, domain: Domain, initial_state=(), method: Method = "rules") -> list[Action]:
    """The critical actions of a sequence, in order."""
    return [j.action for j in judge(actions, domain, initial_state, method) if j.critical]


def reduce_item(item, domain: Domain, method: Method = "rules"):
    """A dataset item with its reference reduced to critical actions (meta records what was dropped)."""
    from dataclasses import replace

    judgements = judge(item.reference, domain, item.initial_state, method)
    kept = tuple(j.action for j in judgements if j.critical)
    meta = dict(item.meta)
    meta["full_length"] = len(item.reference)
    meta["reduction"] = method
    meta["implied"] = [j.to_dict() for j in judgements if not j.critical]
    return replace(item, reference=kept, meta=meta)
