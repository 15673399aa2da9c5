"""What an action's arguments must be in every state: the static part of its precondition.

A predicate that no action's effect changes (`openable`, `switchable` in the home domain) is static:
when the domain's initial facts do not make `(openable bathroom)` true, no plan ever will, so
`open(bathroom)` is impossible whatever happened before. Types cannot say this (a room and a cabinet
are both locations; only some locations open), the PDDL model does, in data.

`static_requirements` reads, for each action, the static unary literals its precondition requires of
each parameter: only literals every satisfying state needs (reached through `and` and `exists`, never
through `or`, `imply` or `forall`), positive (`(openable ?x)`) or negative (`(not (fixed ?x))`).
`StaticRequirements.check` is the test for one parameter; the grammar filters each parameter's
candidate entities with it, so a model cannot write an argument that could never work.
`statically_admissible` applies it to a list of names, and `static_violations` names the steps of a
program that break one. A domain without PDDL has no requirements, and every entity stays admissible.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from cas.domain.model import Domain

Literal = tuple[str, bool]  # (static predicate, required truth)


@dataclass(frozen=True)
class StaticCheck:
    """What one parameter of one action needs in every state; called on an entity name."""

    literals: tuple[Literal, ...]
    true_facts: frozenset[tuple[str, str]]

    def __call__(self, entity: str) -> bool:
        return all(((pred, entity) in self.true_facts) == truth for pred, truth in self.literals)

    @property
    def key(self) -> str:
        """A short name for what it needs (`openable`, `not-fixed`), for grammar rule names."""
        return "-".join(("" if truth else "not-") + pred for pred, truth in self.literals)


@dataclass(frozen=True)
class StaticRequirements:
    """Per action, the static unary literals each of its domain parameters needs (by domain param index),
    and the initial facts that decide them."""

    by_action: dict[str, dict[int, tuple[Literal, ...]]]
    true_facts: frozenset[tuple[str, str]]  # (predicate, entity) true initially, static predicates only

    def check(self, action: str, index: int) -> StaticCheck | None:
        """The check for domain parameter `index` of `action`, or None when it needs nothing static."""
        literals = self.by_action.get(action, {}).get(index)
        return StaticCheck(literals, self.true_facts) if literals else None

    def allows(self, action: str, index: int, entity: str) -> bool:
        """Whether `entity` may fill domain parameter `index` of `action` in some state."""
        check = self.check(action, index)
        return check is None or check(entity)


def _collect(node: tuple, params: dict[str, int], out: dict[int, list[Literal]], static: frozenset[str],
             positive: bool = True) -> None:
    """Add the literals that `node` (required to be `positive`) needs of single parameters."""
    kind = node[0]
    if kind == "atom":
        predicate, terms = node[1], node[2]
        if predicate in static and len(terms) == 1 and terms[0][0] == "v" and terms[0][1] in params:
            out.setdefault(params[terms[0][1]], []).append((predicate, positive))
    elif kind == "not":
        if node[1][0] == "atom":
            _collect(node[1], params, out, static, not positive)
    elif kind == "and" and positive:
        for child in node[1]:
            _collect(child, params, out, static, positive)
    elif kind == "exists" and positive:
        shadowed = {name for name, _ in node[1]}
        _collect(node[2], {k: v for k, v in params.items() if k not in shadowed}, out, static, positive)


def _build(domain: Domain) -> StaticRequirements:
    from cas.domain.pddl import precondition_ir, semantics  # unified-planning: loaded only when needed

    sem = semantics(domain)
    static = sem.static_predicates
    by_action: dict[str, dict[int, tuple[Literal, ...]]] = {}
    for action in sem.problem.actions:
        index = sem.param_map.get(action.name, [])
        params = {p.name: index[j] for j, p in enumerate(action.parameters) if j < len(index)}
        found: dict[int, list[Literal]] = {}
        _collect(precondition_ir(action), params, found, static)
        if found:
            by_action[action.name] = {i: tuple(dict.fromkeys(lits)) for i, lits in found.items()}
    true_facts = frozenset((f[0], f[1]) for f in sem.init if len(f) == 2 and f[0] in static)
    return StaticRequirements(by_action, true_facts)


def static_requirements(domain: Domain) -> StaticRequirements | None:
    """The domain's static argument requirements (built once per domain), or None without PDDL."""
    if not domain.pddl:
        return None
    return domain.derived("static-requirements", lambda: _build(domain))


def statically_admissible(domain: Domain, action: str, index: int, names: Iterable[str]) -> list[str]:
    """The `names` that may fill domain parameter `index` of `action` in some state, in their order."""
    req = static_requirements(domain)
    if req is None:
        return list(names)
    return [n for n in names if req.allows(action, index, n)]


def static_violations(domain: Domain, actions: Sequence) -> list[int]:
    """The indices of the steps whose arguments no state allows (`open(bathroom)`)."""
    req = static_requirements(domain)
    if req is None:
        return []
    # a text argument, or one past the action's parameters, has no requirement: `allows` admits it
    return [k for k, step in enumerate(actions)
            if any(not req.allows(step.name, i, arg) for i, arg in enumerate(step.args))]


__all__ = ["StaticCheck", "StaticRequirements", "static_requirements", "static_violations", "statically_admissible"]
