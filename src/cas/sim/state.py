"""The state a program reaches: simulate it from the initial state, filling in and skipping.

For each action in turn: if it is applicable, apply it; if not, plan to its precondition and insert that
plan before it ("filled in", the implied steps an end-user program leaves out); if it cannot happen at
all (unknown action or entity, types that do not fit, a precondition no plan reaches: `grab(car)`),
skip it and record why. The editor calls `check_program` after every edit; the evaluation calls
`simulate` for both programs of every pair. Both reuse one grounded problem per domain and a plan cache
keyed by (state, action), so the planner runs once per distinct situation.

Planner: in-process A* over the grounded problem (default, `planner="search"`), or Fast Downward through
up-fast-downward (`planner="fast-downward"`, a process per plan; bench/bench_state.py compares both).
"""

from __future__ import annotations

import threading
import warnings
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.domain.pddl import Fact, PddlSemantics, normalize_fact, pddl_args, semantics
from cas.errors import BadInputError, DomainError
from cas.sim.grounding import GroundedProblem, Literal, PlanCache, SearchResult, literal_text

PLANNERS = ("search", "fast-downward")


@dataclass
class StepCheck:
    """The verdict on one action of a program."""

    index: int
    action: Action
    status: str  # "ok" | "needs_steps" | "impossible"
    implied: list[Action] = field(default_factory=list)  # steps a planner inserts before it (needs_steps)
    reason: str | None = None
    # The reason as data, for messages in other words (the editor's plain language): `cause` is
    # inadmissible, untracked, unfit, never, unreachable or needs; `literals` the facts it is about.
    cause: str | None = None
    literals: list[Literal] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"index": self.index, "action": str(self.action), "status": self.status,
                "implied": [str(a) for a in self.implied], "reason": self.reason}


@dataclass
class SimulationResult:
    initial: frozenset[Fact]  # dynamic facts true at the start
    final: frozenset[Fact]  # dynamic facts true at the end
    steps: list[StepCheck]
    executed: list[Action]  # the program as run: filled-in steps included, skipped ones left out
    ignored_facts: list[str] = field(default_factory=list)  # initial-state records the domain cannot read
    states: list[frozenset[Fact]] = field(default_factory=list)  # dynamic facts after each step (its implied ones included)

    @property
    def filled_in(self) -> list[dict]:
        return [{"index": s.index, "before": str(s.action), "actions": [str(a) for a in s.implied],
                 "reason": s.reason} for s in self.steps if s.status == "needs_steps"]

    @property
    def skipped(self) -> list[dict]:
        return [{"index": s.index, "action": str(s.action), "reason": s.reason}
                for s in self.steps if s.status == "impossible"]


class Simulator:
    """One domain's grounded problem(s) and plan cache; build once, use for many programs."""

    def __init__(self, domain: Domain, planner: str = "search", cache: bool = True, max_expansions: int = 5000):
        if planner not in PLANNERS:
            raise BadInputError(f"unknown planner '{planner}': use {' or '.join(PLANNERS)}")
        self.domain = domain
        self.sem: PddlSemantics = semantics(domain)
        self.planner = planner
        self.use_cache = cache
        self.max_expansions = max_expansions
        self._grounded: dict[tuple, GroundedProblem] = {}
        self._caches: dict[tuple, PlanCache] = {}
        self.max_grounded = 256
        self._lock = threading.RLock()
        self.dynamic = self.sem.dynamic_predicates

    # --- initial state -------------------------------------------------------------------
    def initial_facts(self, initial_state: Iterable[Any] = (),
                      moved: Mapping[str, str] | None = None) -> tuple[frozenset[Fact], list[str]]:
        """The domain's default facts plus a program's own, and the records that could not be used;
        with `moved` (thing -> place), each thing where a command says it is (`relocated`)."""
        facts = set(self.relocated(self.sem.init, moved or {}))
        ignored: list[str] = []
        if isinstance(initial_state, (str, dict)):
            initial_state = [initial_state]
        for raw in initial_state or ():
            try:
                found = normalize_fact(raw, self.sem.fact_map)
            except DomainError as exc:
                ignored.append(str(exc))
                continue
            for fact in found:
                why = self._fact_problem(fact)
                if why:
                    ignored.append(f"({' '.join(fact)}): {why}")
                else:
                    facts.add(fact)
        return frozenset(facts), ignored

    def relocated(self, facts: Iterable[Fact], moved: Mapping[str, str]) -> frozenset[Fact]:
        """`facts` with each thing of `moved` at its new place: the one fact that ties the thing to an
        entity of the place's type (`item_in sample_rack bench_room`) names the new place instead
        ("get the sample rack from the cold room"). A thing with no such fact, or two, is left as it is."""
        out = set(facts)
        for thing, place in moved.items():
            new = self.domain.entity(place)
            ties = [f for f in out if len(f) == 3 and f[1] == thing and f[2] != place
                    and (old := self.domain.entity(f[2])) is not None and new is not None
                    and set(old.types) & set(new.types)]
            if len(ties) == 1:
                out.discard(ties[0])
                out.add((ties[0][0], thing, place))
        return frozenset(out)

    def _fact_problem(self, fact: Fact) -> str | None:
        arity = self.sem.predicates.get(fact[0])
        if arity is None:
            return f"no predicate '{fact[0]}' in the domain's PDDL"
        if arity != len(fact) - 1:
            return f"'{fact[0]}' takes {arity} argument(s)"
        for arg in fact[1:]:
            if self.domain.entity(arg) is None:
                return f"unknown entity '{arg}'"
        return None

    def scope_for(self, actions: Sequence[Action], facts: Iterable[Fact], extra: Iterable[str] = ()) -> frozenset | None:
        """Objects to ground over: all (default), or for `scope: mentioned` domains (VirtualHome: 310
        objects) those the programs and facts name plus every entity of the `always` types (rooms)."""
        if (self.sem.domain.pddl or {}).get("scope") != "mentioned":
            return None
        always = set((self.sem.domain.pddl or {}).get("always", ["room"]))
        names = {e.name for e in self.domain.entities.values() if always & set(e.types)}
        names.update(a for act in actions for a in act.args if self.domain.entity(a) is not None)
        names.update(a for f in facts for a in f[1:])
        names.update(a for a in extra if self.domain.entity(a) is not None)
        return frozenset(names)

    def grounded(self, facts: frozenset[Fact], scope: frozenset | None = None) -> tuple[GroundedProblem, PlanCache]:
        """The grounded problem for these static facts and objects (grounded once, then reused)."""
        key = (frozenset(f for f in facts if f[0] not in self.dynamic), scope)
        with self._lock:
            g = self._grounded.get(key)
            if g is None:
                if len(self._grounded) >= self.max_grounded:
                    oldest = next(iter(self._grounded))
                    del self._grounded[oldest], self._caches[oldest]
                g = self._grounded[key] = GroundedProblem(self.sem, key[0], scope)
                self._caches[key] = PlanCache()
            return g, self._caches[key]

    # --- one program ---------------------------------------------------------------------
    def simulate(self, actions: Sequence[Action], initial_state: Iterable[Any] = (),
                 scope_objects: Iterable[str] = (), moved: Mapping[str, str] | None = None) -> SimulationResult:
        """Run a program; `scope_objects` widens a mentioned-objects grounding (both programs of a pair);
        `moved` puts things where a command says they are (`initial_facts`)."""
        actions = list(actions)
        facts, ignored = self.initial_facts(initial_state, moved)
        with self._lock:  # one program at a time: the grounded problem learns new atoms as it meets them
            return self._simulate(actions, facts, ignored, scope_objects)

    def _simulate(self, actions, facts, ignored, scope_objects) -> SimulationResult:
        g, cache = self.grounded(facts, self.scope_for(actions, facts, scope_objects))
        s = g.state_of(facts)
        s_init = s
        steps: list[StepCheck] = []
        executed: list[Action] = []
        states: list[frozenset[Fact]] = []
        for index, action in enumerate(actions):
            check, s, run = self._step(g, cache, index, action, s)
            steps.append(check)
            executed.extend(run)
            states.append(g.facts_of(s))
        return SimulationResult(initial=g.facts_of(s_init), final=g.facts_of(s), steps=steps,
                                executed=executed, ignored_facts=ignored, states=states)

    def _step(self, g: GroundedProblem, cache: PlanCache, index: int, action: Action, s: int):
        problem = self.domain.check(action)
        if problem:
            return StepCheck(index, action, "impossible", reason=problem, cause="inadmissible"), s, []
        if not self.sem.has_action(action.name):
            return (StepCheck(index, action, "ok", reason="no PDDL semantics: changes nothing", cause="untracked"),
                    s, [action])
        args = pddl_args(self.sem, action)
        if args is None:
            return (StepCheck(index, action, "ok", reason="without its optional arguments: changes nothing",
                              cause="untracked"), s, [action])
        i = g.index.get((action.name, args))
        if i is None:
            return (StepCheck(index, action, "impossible", cause="unfit",
                              reason=f"the arguments do not fit {action.name}'s PDDL parameters"), s, [])
        ga = g.actions[i]
        if not ga.pre:
            missing = g.static_failures(i)
            why = (f"can never happen: {', '.join(map(literal_text, missing))} is false" if missing
                   else "its precondition can never hold")
            return StepCheck(index, action, "impossible", reason=why, cause="never", literals=missing), s, []
        if g.applicable(i, s):
            return StepCheck(index, action, "ok"), g.apply(i, s), [action]
        result = self._plan(g, cache, i, s)
        if result.plan is None:
            unmet = g.unmet(ga.pre, s)
            needs = ", ".join(map(literal_text, unmet)) or "a condition that can never hold"
            return (StepCheck(index, action, "impossible", reason=f"{result.reason} (needs {needs})",
                              cause="unreachable", literals=unmet), s, [])
        t = s
        for j in result.plan:
            t = g.apply(j, t)
        needed = _achieved(g, ga.pre, s, t)
        implied = [self._to_action(g, j) for j in result.plan]
        check = StepCheck(index, action, "needs_steps", implied, reason=f"needs {', '.join(map(literal_text, needed))}",
                          cause="needs", literals=needed)
        return check, g.apply(i, t), implied + [action]

    def _plan(self, g: GroundedProblem, cache: PlanCache, i: int, s: int) -> SearchResult:
        key = (s, i)
        if self.use_cache:
            with self._lock:
                hit = cache.get(key)
            if hit is not None:
                return hit
        goal = g.actions[i].pre
        if self.planner == "search":
            result = g.search(goal, s, self.max_expansions)
        else:
            result = fast_downward_plan(self.sem, g, goal, s)
        if self.use_cache:
            with self._lock:
                cache.plans[key] = result
        return result

    def _to_action(self, g: GroundedProblem, j: int) -> Action:
        """A ground PDDL action as a domain action (free-text parameters get a placeholder)."""
        ga = g.actions[j]
        schema = self.domain.actions[ga.name]
        idx = self.sem.param_map[ga.name]
        args: list[str] = []
        pddl_values = dict(zip(idx, ga.args))
        for k, param in enumerate(schema.params):
            if k in pddl_values:
                args.append(pddl_values[k])
            elif param.is_text:
                args.append("...")
            elif not param.optional:
                args.append("?")
        return Action(ga.name, tuple(args))

    def cache_stats(self) -> dict:
        hits = sum(c.hits for c in self._caches.values())
        misses = sum(c.misses for c in self._caches.values())
        return {"hits": hits, "misses": misses, "plans": sum(len(c.plans) for c in self._caches.values())}


def _achieved(g: GroundedProblem, pre, s: int, t: int) -> list[Literal]:
    """The literals of the clause the plan satisfied that were not true before it."""
    for pos, neg in pre:
        if t & pos == pos and not t & neg:
            return g.literals(pos & ~s, neg & s)
    return g.unmet(pre, s)


def fast_downward_plan(sem: PddlSemantics, g: GroundedProblem, goal, s: int) -> SearchResult:
    """Plan with Fast Downward (optimal configuration) on the problem with `s` as its initial state."""
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.shortcuts import OneshotPlanner

    problem = sem.problem.clone()
    em = problem.environment.expression_manager
    acting = [a for a in problem.actions if a.effects]  # FD's parser rejects an action without effects
    problem.clear_actions()
    problem.add_actions(acting)
    # Shortest first, and among plans of one length the earlier actions in domain order (move_to before
    # find), which is how the in-process search breaks ties: cost 1000 + position.
    from unified_planning.model.metrics import MinimizeActionCosts

    order = {name: i for i, name in enumerate(sem.domain.actions)}
    problem.add_quality_metric(MinimizeActionCosts({a: em.Int(1000 + order.get(a.name, 999)) for a in acting}))

    def atom(i):
        fact = g.atoms[i]
        return problem.fluent(fact[0])(*[problem.object(a) for a in fact[1:]])

    for i in range(len(g.atoms)):
        problem.set_initial_value(atom(i), bool(s >> i & 1))
    clauses = []
    for pos, neg in goal:
        lits = [atom(i) for i in range(len(g.atoms)) if pos >> i & 1]
        lits += [em.Not(atom(i)) for i in range(len(g.atoms)) if neg >> i & 1]
        clauses.append(em.And(*lits) if lits else em.TRUE())
    problem.clear_goals()
    problem.add_goal(em.Or(*clauses) if clauses else em.FALSE())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with OneshotPlanner(name="fast-downward-opt") as planner:
            result = planner.solve(problem, output_stream=None)
    if result.status not in (PlanGenerationResultStatus.SOLVED_SATISFICING, PlanGenerationResultStatus.SOLVED_OPTIMALLY):
        return SearchResult(None, f"Fast Downward: {result.status.name.lower()}")
    plan = []
    for ai in result.plan.actions:
        key = (ai.action.name, tuple(p.object().name for p in ai.actual_parameters))
        plan.append(g.index[key])
    return SearchResult(tuple(plan))


# --- the library entry points ----------------------------------------------------------------
_simulators: dict[tuple[int, str], Simulator] = {}
_sim_lock = threading.Lock()


def simulator_for(domain: Domain, planner: str = "search") -> Simulator:
    """The process-wide simulator of a domain (grounded once, cache shared by every caller)."""
    with _sim_lock:
        sim = _simulators.get((id(domain), planner))
        if sim is None or sim.domain is not domain:
            sim = _simulators[(id(domain), planner)] = Simulator(domain, planner)
        return sim


def simulate(domain: Domain, actions: Sequence[Action], initial_state=(), scope_objects=()) -> SimulationResult:
    """Run a program from the initial state, filling in implied steps and skipping impossible ones."""
    return simulator_for(domain).simulate(list(actions), initial_state, scope_objects)


def check_program(domain: Domain, actions: Sequence[Action], initial_state=()) -> list[StepCheck]:
    """One verdict per action: ok, needs_steps (with the implied steps) or impossible (with why)."""
    return simulate(domain, actions, initial_state).steps


def faults(domain: Domain, actions: Sequence[Action]) -> tuple[int, int]:
    """(the steps of a program that cannot run, the steps a planner fills in before the others): which
    of two layouts of the same steps the domain's PDDL model runs better, compared in that order."""
    steps = check_program(domain, actions)
    return sum(1 for s in steps if s.status == "impossible"), sum(len(s.implied) for s in steps)


def prepare(domain: Domain) -> Simulator:
    """Parse and ground a domain now (a server's start-up), so the first check is as fast as the rest."""
    sim = simulator_for(domain)
    facts, _ = sim.initial_facts()
    sim.grounded(facts, sim.scope_for([], facts))
    return sim
