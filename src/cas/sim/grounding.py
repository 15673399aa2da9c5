"""The grounded planning problem of a domain, and the in-process search over it.

Why our own grounding: the editor checks a program after every edit and the evaluation simulates
thousands of programs; a planner process per check (~0.15 s) is too slow. The unified-planning problem
(parsed from the domain's PDDL) is grounded once: every formula becomes a disjunction of clauses over
bit masks (static predicates are evaluated away), so checking an action is a few integer operations.

A state is a Python int: bit i set = dynamic atom i true. A formula is a DNF: a tuple of clauses
`(pos, neg)`; it holds in `s` when some clause has `s & pos == pos` and `s & neg == 0`.
"""

from __future__ import annotations

import heapq
import itertools
import warnings
from dataclasses import dataclass, field
from typing import Iterable

from cas.domain.pddl import Fact, PddlSemantics, precondition_ir
from cas.domain.pddl import condition_ir as _ir

DNF = tuple[tuple[int, int], ...]
Literal = tuple[bool, Fact]  # (True, fact): the fact holds; (False, fact): it does not


def literal_text(lit: Literal) -> str:
    """A literal in PDDL notation: `(robot_at garage)`, `(not (is_open fridge))`."""
    text = f"({' '.join(lit[1])})"
    return text if lit[0] else f"(not {text})"

TRUE: DNF = ((0, 0),)
FALSE: DNF = ()
MAX_CLAUSES = 4096


@dataclass
class GroundAction:
    name: str
    args: tuple[str, ...]
    pre: DNF
    effects: tuple[tuple[DNF, int, int], ...]  # (condition, add mask, delete mask)
    eff_mask: int = 0  # every atom it may change
    req_mask: int = 0  # every atom its precondition or effect conditions read


@dataclass
class SearchResult:
    plan: tuple[int, ...] | None  # ground action indices, None when no plan
    reason: str | None = None
    expanded: int = 0


def _holds(dnf: DNF, s: int) -> bool:
    for pos, neg in dnf:
        if s & pos == pos and not s & neg:
            return True
    return False


def _and(a: DNF, b: DNF) -> DNF:
    out = []
    for p1, n1 in a:
        for p2, n2 in b:
            p, n = p1 | p2, n1 | n2
            if not p & n:
                out.append((p, n))
    return _simplify(out)


def _simplify(clauses: Iterable[tuple[int, int]]) -> DNF:
    uniq = list(dict.fromkeys(clauses))
    if len(uniq) > MAX_CLAUSES:
        raise ValueError(f"formula too large to ground ({len(uniq)} clauses)")
    if (0, 0) in uniq:
        return TRUE
    return tuple(uniq)


def _term(t: tuple[str, str], env: dict[str, str]) -> str:
    return env[t[1]] if t[0] == "v" else t[1]


def _bind(atom_ir, env) -> Fact:
    return (atom_ir[1], *(env[n] if k == "v" else n for k, n in atom_ir[2]))


def _effect_ir(eff) -> tuple:
    variables = [(v.name, v.type) for v in eff.forall] if eff.is_forall() else []
    cond = _ir(eff.condition) if eff.is_conditional() else None
    return variables, cond, _ir(eff.fluent), eff.value.is_true()


class GroundedProblem:
    """All ground actions of a domain for one set of static facts; reused across programs."""

    def __init__(self, sem: PddlSemantics, static_facts: frozenset[Fact] | None = None,
                 scope: frozenset[str] | None = None):
        self.sem = sem
        self.scope = scope  # ground over these objects only (large domains: what a program mentions)
        problem = sem.problem
        self.dynamic = sem.dynamic_predicates
        init = sem.init if static_facts is None else static_facts
        self.static_true = frozenset(f for f in init if f[0] not in self.dynamic)
        self.atoms: list[Fact] = []
        self.atom_id: dict[Fact, int] = {}
        self._objects: dict[str, list[str]] = {}
        self.actions: list[GroundAction] = []
        self.index: dict[tuple[str, tuple[str, ...]], int] = {}
        self._pre_ir: dict[str, tuple] = {}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self._ground(problem)
        self._relevance: dict[DNF, list[int]] = {}

    # --- atoms ---------------------------------------------------------------------------
    def atom(self, fact: Fact) -> int:
        i = self.atom_id.get(fact)
        if i is None:
            i = self.atom_id[fact] = len(self.atoms)
            self.atoms.append(fact)
        return i

    def state_of(self, facts: Iterable[Fact]) -> int:
        s = 0
        for f in facts:
            if f[0] in self.dynamic:
                s |= 1 << self.atom(f)
        return s

    def facts_of(self, s: int) -> frozenset[Fact]:
        out = []
        i = 0
        while s:
            if s & 1:
                out.append(self.atoms[i])
            s >>= 1
            i += 1
        return frozenset(out)

    def literals(self, pos: int, neg: int) -> list[Literal]:
        """The facts of two bit masks as (true?, fact) pairs, in atom order."""
        out: list[Literal] = []
        for i, fact in enumerate(self.atoms):
            bit = 1 << i
            if pos & bit:
                out.append((True, fact))
            elif neg & bit:
                out.append((False, fact))
        return out

    def describe(self, pos: int, neg: int) -> list[str]:
        return [literal_text(lit) for lit in self.literals(pos, neg)]

    # --- grounding -----------------------------------------------------------------------
    def objects(self, type_) -> list[str]:
        key = type_.name
        if key not in self._objects:
            self._objects[key] = [o.name for o in self.sem.problem.objects(type_)
                                  if self.scope is None or o.name in self.scope]
        return self._objects[key]

    def _ground(self, problem) -> None:
        for action in problem.actions:
            params = [(p.name, p.type) for p in action.parameters]
            pre_ir = precondition_ir(action)
            self._pre_ir[action.name] = (params, pre_ir)
            eff_ir = [_effect_ir(e) for e in action.effects]
            pools = [self.objects(t) for _, t in params]
            for combo in itertools.product(*pools):
                env = {name: o for (name, _), o in zip(params, combo)}
                pre = self.formula(pre_ir, env, True)
                effects = self._effects(eff_ir, env)
                ga = GroundAction(action.name, tuple(combo), pre, effects)
                for _, add, dele in effects:
                    ga.eff_mask |= add | dele
                req = 0
                for p, n in pre:
                    req |= p | n
                for cond, _, _ in effects:
                    for p, n in cond:
                        req |= p | n
                ga.req_mask = req
                self.index[(action.name, tuple(combo))] = len(self.actions)
                self.actions.append(ga)

    def _effects(self, effects, env: dict[str, str]) -> tuple[tuple[DNF, int, int], ...]:
        uncond_add = uncond_del = 0
        cond_effects: dict[DNF, list[int]] = {}
        for variables, cond_ir, fact_ir, is_add in effects:
            pools = [self.objects(t) for _, t in variables]
            for combo in itertools.product(*pools):
                local = env
                if variables:
                    local = dict(env)
                    local.update({name: o for (name, _), o in zip(variables, combo)})
                cond = self.formula(cond_ir, local, True) if cond_ir is not None else TRUE
                if not cond:
                    continue
                bit = 1 << self.atom(_bind(fact_ir, local))
                if cond == TRUE:
                    if is_add:
                        uncond_add |= bit
                    else:
                        uncond_del |= bit
                else:
                    entry = cond_effects.setdefault(cond, [0, 0])
                    entry[0 if is_add else 1] |= bit
        out = []
        if uncond_add or uncond_del:
            out.append((TRUE, uncond_add, uncond_del))
        out.extend((c, a, d) for c, (a, d) in cond_effects.items())
        return tuple(out)

    def formula(self, ir, env: dict[str, str], positive: bool) -> DNF:
        """A condition (in the IR of `_ir`) under a binding, as a DNF over dynamic atoms."""
        kind = ir[0]
        if kind == "atom":
            fact = _bind(ir, env)
            if fact[0] not in self.dynamic:
                return TRUE if (fact in self.static_true) == positive else FALSE
            bit = 1 << self.atom(fact)
            return ((bit, 0),) if positive else ((0, bit),)
        if kind == "const":
            return TRUE if ir[1] == positive else FALSE
        if kind == "not":
            return self.formula(ir[1], env, not positive)
        if kind == "eq":
            same = _term(ir[1], env) == _term(ir[2], env)
            return TRUE if same == positive else FALSE
        if kind in ("and", "or"):
            return self._combine([(a, True, env) for a in ir[1]], positive, kind == "and")
        if kind == "imp":
            return self._combine([(ir[1], False, env), (ir[2], True, env)], positive, False)
        if kind in ("exists", "forall"):
            variables, body = ir[1], ir[2]
            pools = [self.objects(t) for _, t in variables]
            parts = []
            for combo in itertools.product(*pools):
                local = dict(env)
                local.update({name: o for (name, _), o in zip(variables, combo)})
                parts.append((body, True, local))
            return self._combine(parts, positive, kind == "forall")
        raise ValueError(f"unsupported condition {ir!r}")

    def _combine(self, parts, positive, conjunctive) -> DNF:
        # De Morgan: a negated conjunction is a disjunction of negations, and vice versa.
        if conjunctive == positive:
            out = TRUE
            for node, pol, env in parts:
                out = _and(out, self.formula(node, env, pol == positive))
                if not out:
                    return FALSE
            return out
        clauses: list[tuple[int, int]] = []
        for node, pol, env in parts:
            sub = self.formula(node, env, pol == positive)
            if sub == TRUE:
                return TRUE
            clauses.extend(sub)
        return _simplify(clauses)

    def static_failures(self, i: int) -> list[Literal]:
        """The static literals a ground action's precondition requires but that never hold (for messages)."""
        ga = self.actions[i]
        params, pre_ir = self._pre_ir[ga.name]
        env = {name: o for (name, _), o in zip(params, ga.args)}
        out: list[Literal] = []

        def walk(ir, positive):
            if ir[0] == "and" and positive:
                for a in ir[1]:
                    walk(a, positive)
            elif ir[0] == "not":
                walk(ir[1], not positive)
            elif ir[0] == "atom":
                fact = _bind(ir, env)
                if fact[0] not in self.dynamic and (fact in self.static_true) != positive:
                    out.append((positive, fact))

        walk(pre_ir, True)
        return out

    # --- semantics -----------------------------------------------------------------------
    def applicable(self, i: int, s: int) -> bool:
        return _holds(self.actions[i].pre, s)

    def apply(self, i: int, s: int) -> int:
        add = dele = 0
        for cond, a, d in self.actions[i].effects:
            if cond is TRUE or _holds(cond, s):
                add |= a
                dele |= d
        return (s & ~dele) | add

    def unmet(self, dnf: DNF, s: int) -> list[Literal]:
        """The literals the easiest clause still lacks (for messages; none when no clause can hold)."""
        if not dnf:
            return []
        best = min(dnf, key=lambda c: (c[0] & ~s).bit_count() + (c[1] & s).bit_count())
        return self.literals(best[0] & ~s, best[1] & s)

    # --- search --------------------------------------------------------------------------
    def relevant(self, goal: DNF) -> list[int]:
        """Actions that can matter for reaching `goal` (backward relevance, to a fixpoint)."""
        cached = self._relevance.get(goal)
        if cached is not None:
            return cached
        mask = 0
        for p, n in goal:
            mask |= p | n
        chosen = [False] * len(self.actions)
        changed = True
        while changed:
            changed = False
            for i, ga in enumerate(self.actions):
                if not chosen[i] and ga.pre and ga.eff_mask & mask:
                    chosen[i] = True
                    if ga.req_mask & ~mask:
                        mask |= ga.req_mask
                        changed = True
        out = [i for i, c in enumerate(chosen) if c]
        self._relevance[goal] = out
        return out

    def relaxed_reachable(self, goal: DNF, s: int, actions: list[int]) -> bool:
        """Delete-relaxed reachability over literals: False proves that no plan exists."""
        full = (1 << len(self.atoms)) - 1
        pos, neg = s, full & ~s

        def ok(dnf):
            return any(p & pos == p and n & neg == n for p, n in dnf)

        changed = True
        while changed:
            if ok(goal):
                return True
            changed = False
            for i in actions:
                ga = self.actions[i]
                if not ok(ga.pre):
                    continue
                for cond, a, d in ga.effects:
                    if (a & ~pos or d & ~neg) and ok(cond):
                        pos |= a
                        neg |= d
                        changed = True
        return ok(goal)

    def search(self, goal: DNF, s0: int, max_expansions: int = 5000) -> SearchResult:
        """A shortest-first plan from `s0` to a state where `goal` holds.

        A* with the number of unmet literals of the nearest clause as the estimate; ties go to the
        state nearer the goal, then to the earlier action in domain order, so the result is deterministic. Measured against Fast
        Downward's optimal planner in bench/bench_state.py.
        """
        if _holds(goal, s0):
            return SearchResult(())
        if not goal:
            return SearchResult(None, "its precondition can never hold")
        actions = self.relevant(goal)
        if not self.relaxed_reachable(goal, s0, actions):
            return SearchResult(None, "no plan reaches its precondition")

        def h(s):
            return min((p & ~s).bit_count() + (n & s).bit_count() for p, n in goal)

        counter = itertools.count()
        frontier = [(h(s0), h(s0), next(counter), 0, s0)]
        parent: dict[int, tuple[int | None, int | None]] = {s0: (None, None)}
        best_g = {s0: 0}
        expanded = 0
        while frontier:
            _, _, _, g, s = heapq.heappop(frontier)
            if g > best_g.get(s, g):
                continue
            if _holds(goal, s):
                plan: list[int] = []
                while True:
                    prev, act = parent[s]
                    if prev is None or act is None:
                        break
                    plan.append(act)
                    s = prev
                return SearchResult(tuple(reversed(plan)), None, expanded)
            expanded += 1
            if expanded > max_expansions:
                return SearchResult(None, f"planner gave up after {max_expansions} states", expanded)
            for i in actions:
                ga = self.actions[i]
                if not _holds(ga.pre, s):
                    continue
                t = self.apply(i, s)
                if t == s:
                    continue
                if g + 1 < best_g.get(t, 1 << 30):
                    best_g[t] = g + 1
                    parent[t] = (s, i)
                    ht = h(t)
                    heapq.heappush(frontier, (g + 1 + ht, ht, next(counter), g + 1, t))
        return SearchResult(None, "no plan reaches its precondition", expanded)


@dataclass
class PlanCache:
    """Plans by (state, goal action): programs share prefixes, and datasets repeat programs."""

    plans: dict[tuple[int, int], SearchResult] = field(default_factory=dict)
    hits: int = 0
    misses: int = 0

    def get(self, key):
        hit = self.plans.get(key)
        if hit is None:
            self.misses += 1
        else:
            self.hits += 1
        return hit
