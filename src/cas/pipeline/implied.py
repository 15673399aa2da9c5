"""Entities a command implies: those the domain says an action on a named entity needs.

"Bring me a soda" names the soda and the user; a person's plan goes to the kitchen and opens the
fridge, because that is where the soda is. The domain says so, in data: `grab`'s precondition needs
the item to lie at a location (`item_at ?i ?l`) that is the robot's or in the robot's room
(`in_room ?l ?r`), and the initial state says the soda lies in the refrigerator, which is in the
kitchen. So the entities a plan may use can grow by what the domain's PDDL links to the named ones,
without a word of Python about sodas or fridges:

- For each entity the command names and each action with a parameter it fits, the action's
  precondition is joined with the domain's initial facts: a variable that shares a positive atom with
  a bound one is bound to what the facts give (soda -> refrigerator -> kitchen). Only positive atoms
  count (`(not (holding ?i))` binds nothing), and a variable bound once stays as it is.
- An entity the precondition names outright (`(holding rag)`) is implied by that action.
- By type: a quantified variable that no atom relates to anything else (a tool the action needs:
  `(exists (?t - duster) (holding ?t))`) is bound to the entities of its type that its static unary
  atoms allow, when there are at most `BY_TYPE_LIMIT` of them; a type of many (rooms, persons) is
  never opened that way.

Bounded on purpose: one hop (nothing is followed from an implied entity; the chain soda ->
refrigerator -> kitchen is one precondition's join), only what an action of the domain could use
with a named entity (the fridge's other contents are not implied by the soda, since no precondition on
the soda mentions them), and at most `limit` in all, taken in turn from each named entity. A domain
without PDDL semantics implies nothing.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from cas.domain.model import Domain, Parameter
from cas.domain.pddl import Fact, semantics

MAX_IMPLIED = 6  # entities implied for one command, at most
BY_TYPE_LIMIT = 2  # a type with more entities than this is never implied by type


@dataclass
class _Pattern:
    """One action's precondition as joins: its parameters, its positive atoms over term ids
    (`p0`, a parameter; `l#1`, a quantified variable; `=rag`, an object) and each variable's type."""

    action: str
    params: list[Parameter | None] = field(default_factory=list)  # the domain parameter of each PDDL one
    atoms: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)
    var_types: dict[str, str] = field(default_factory=dict)


def _patterns(domain: Domain) -> list[_Pattern]:
    from cas.domain.pddl import precondition_ir

    sem = semantics(domain)
    out = []
    for action in sem.problem.actions:
        schema = domain.actions.get(action.name)
        if schema is None:
            continue
        pattern = _Pattern(action.name)
        idx = sem.param_map.get(action.name, [])
        scope = {}
        for j, param in enumerate(action.parameters):
            scope[param.name] = f"p{j}"
            pattern.params.append(schema.params[idx[j]] if j < len(idx) else None)
        _walk(precondition_ir(action), scope, True, pattern)
        out.append(pattern)
    return out


def _walk(node: tuple, scope: dict[str, str], positive: bool, pattern: _Pattern) -> None:
    kind = node[0]
    if kind == "atom":
        if positive:
            terms = tuple(scope.get(name, f"={name}") if k == "v" else f"={name}" for k, name in node[2])
            pattern.atoms.append((node[1], terms))
    elif kind == "not":
        _walk(node[1], scope, not positive, pattern)
    elif kind in ("and", "or"):
        for child in node[1]:
            _walk(child, scope, positive, pattern)
    elif kind == "imp":
        _walk(node[1], scope, not positive, pattern)
        _walk(node[2], scope, positive, pattern)
    elif kind in ("exists", "forall"):
        inner = dict(scope)
        for name, type_ in node[1]:
            term = f"{name}#{len(pattern.var_types)}"
            inner[name] = term
            pattern.var_types[term] = str(getattr(type_, "name", type_))
        _walk(node[2], inner, positive, pattern)


@dataclass(frozen=True)
class _Facts:
    by_predicate: dict[str, list[Fact]]
    static: frozenset[str]  # predicates no action changes
    init: frozenset[Fact]


def _facts(domain: Domain) -> _Facts:
    sem = semantics(domain)
    by_predicate: dict[str, list[Fact]] = {}
    for fact in sorted(sem.init):
        by_predicate.setdefault(fact[0], []).append(fact)
    return _Facts(by_predicate, sem.static_predicates, sem.init)


def _fits(domain: Domain, entity: str, pattern: _Pattern, term: str) -> bool:
    if term.startswith("p"):
        param = pattern.params[int(term[1:])]
        return param is not None and domain.fits(entity, param)
    type_name = pattern.var_types.get(term)
    if type_name in domain.types:
        return domain.is_a(entity, type_name)
    return domain.entity(entity) is not None  # `object`, or a type only the PDDL file declares


def _needs(domain: Domain, pattern: _Pattern, start: str, entity: str, facts: _Facts) -> dict[str, str]:
    """What `pattern`'s action needs when `entity` fills parameter `start`: entity -> why."""
    bound: dict[str, set[str]] = {start: {entity}}
    found: dict[str, str] = {}
    for _, terms in pattern.atoms:
        for term in terms:
            if term.startswith("="):
                bound.setdefault(term, {term[1:]})
                if domain.entity(term[1:]) is not None:
                    found.setdefault(term[1:], f"{pattern.action} names it")
    changed = True
    while changed:
        changed = False
        for pred, terms in pattern.atoms:
            known = [(k, t) for k, t in enumerate(terms) if t in bound]
            free = [(k, t) for k, t in enumerate(terms) if t not in bound]
            if not known or not free:
                continue
            for fact in facts.by_predicate.get(pred, ()):
                if len(fact) != len(terms) + 1 or any(fact[k + 1] not in bound[t] for k, t in known):
                    continue
                for k, t in free:
                    if _fits(domain, fact[k + 1], pattern, t):
                        bound.setdefault(t, set()).add(fact[k + 1])
                        found.setdefault(fact[k + 1], f"{pattern.action} needs ({' '.join(fact)})")
            changed = changed or any(t in bound for _, t in free)
    for term, type_name in pattern.var_types.items():
        if term in bound:
            continue
        atoms = [(pred, terms) for pred, terms in pattern.atoms if term in terms]
        if not atoms or any(len(terms) != 1 for _, terms in atoms):
            continue  # related to something unbound: not a free-standing need
        names = [n for n in domain.entities if _fits(domain, n, pattern, term)
                 and all((pred, n) in facts.init for pred, _ in atoms if pred in facts.static)]
        if 0 < len(names) <= BY_TYPE_LIMIT:
            for name in names:
                found.setdefault(name, f"{pattern.action} needs a {type_name}")
    found.pop(entity, None)
    return found


def implied_entities(domain: Domain, named: Sequence[str], limit: int = MAX_IMPLIED) -> dict[str, str]:
    """The entities the domain implies for these named ones, each with why (`"soda: grab needs (item_at
    soda refrigerator)"`), in turn from each named entity, at most `limit`, none of the named ones and
    no further instance (`plate_2`: grammars offer entities only)."""
    if not domain.pddl or limit < 1:
        return {}
    patterns = domain.derived("implied-patterns", lambda: _patterns(domain))
    facts = domain.derived("implied-facts", lambda: _facts(domain))
    per_entity: list[list[tuple[str, str]]] = []
    for entity in dict.fromkeys(named):
        needs: dict[str, str] = {}
        for pattern in patterns:
            for j in range(len(pattern.params)):
                term = f"p{j}"
                if _fits(domain, entity, pattern, term):
                    for other, why in _needs(domain, pattern, term, entity, facts).items():
                        needs.setdefault(other, f"{entity}: {why}")
        per_entity.append([(e, why) for e, why in needs.items() if e not in named and e in domain.entities])
    out: dict[str, str] = {}
    for rank in range(max((len(p) for p in per_entity), default=0)):
        for needs_of_one in per_entity:
            if rank < len(needs_of_one) and len(out) < limit:
                out.setdefault(*needs_of_one[rank])
    return out


__all__ = ["BY_TYPE_LIMIT", "MAX_IMPLIED", "implied_entities"]
