"""A domain's PDDL semantics: the domain file (hand-written, data/<name>.pddl) plus a problem generated
from the domain (objects = entities, init = `pddl.init` of the domain file plus a program's own facts),
parsed with unified-planning.

Why generated objects: the entity list lives in one place (the YAML domain); the PDDL file only says
what actions do. `semantics(domain)` checks that the two agree (every PDDL action is a domain action with
the same entity parameters; every entity type is a PDDL type; every initial fact uses a PDDL predicate)
and raises one DomainError listing every place where they do not (`cas domain` runs it).

An entity of several types (a cup that is an `item` and a `container`) is one PDDL object, and a PDDL
object has one type: the one of its types that the PDDL file declares below all its others (write
`container - item` there). Where none is, the domain is rejected with that advice.

Facts are written `(pred a b)` or `pred a b` or as tuples `("pred", "a", "b")`; VirtualHome initial-state
records (`{"is_off": ["computer", "1"]}`) are read through the `pddl.fact_map` of the domain (see
`normalize_fact`).
"""

from __future__ import annotations

import re
import threading
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Iterable

from cas.domain.load import read_text
from cas.domain.model import Domain, type_chain
from cas.errors import DomainError

Fact = tuple[str, ...]  # ("item_at", "phone", "coffee_table")


@dataclass
class PddlSemantics:
    """The parsed PDDL of one domain: the unified-planning problem and what maps it to the domain."""

    domain: Domain
    problem: Any  # unified_planning.model.Problem (initial state = the domain's default init)
    init: frozenset[Fact]  # the domain's default initial facts (true atoms)
    pddl_text: str
    param_map: dict[str, list[int]] = field(default_factory=dict)  # action -> indices of entity args
    predicates: dict[str, int] = field(default_factory=dict)  # predicate -> arity
    fact_map: dict = field(default_factory=dict)

    def has_action(self, name: str) -> bool:
        return name in self.param_map

    @cached_property
    def dynamic_predicates(self) -> frozenset[str]:
        """The predicates some action's effect changes; every other one is static, decided by the initial
        facts alone (the grounding evaluates them away; the static preconditions read them)."""
        return frozenset(eff.fluent.fluent().name for action in self.problem.actions for eff in action.effects)

    @property
    def static_predicates(self) -> frozenset[str]:
        """The predicates no action changes."""
        return frozenset(self.predicates) - self.dynamic_predicates


_FACT_TOKEN = re.compile(r"[A-Za-z0-9_\-]+")


def parse_fact(raw: Any) -> Fact:
    """`(pred a b)`, `pred a b`, `pred(a, b)` or a sequence -> ("pred", "a", "b"), lower-cased."""
    if isinstance(raw, str):
        tokens = _FACT_TOKEN.findall(raw)
    elif isinstance(raw, (list, tuple)):
        tokens = [str(t) for t in raw]
    else:
        raise DomainError(f"cannot read a fact from {raw!r}")
    if not tokens:
        raise DomainError(f"empty fact {raw!r}")
    return tuple(t.strip().lower().replace("-", "_").replace(" ", "_") for t in tokens)


def _snake(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", str(name).strip().lower()).strip("_")


def normalize_fact(raw: Any, fact_map: dict | None = None) -> list[Fact]:
    """Facts one initial-state record stands for (none when the domain gives the record no meaning).

    A VirtualHome record `{"is_off": ["COMPUTER", "1"]}` or `{"inside": [["x","1"],["y","1"]]}` becomes
    `("is_off", "computer")` / `("inside", "x", "y")` (instance numbers dropped), then goes through
    `fact_map` (`{is_off: null}` drops it, `{closed: "not is_open"}` negates... see docs/evaluation.md):
    a value `pred` renames, a value null drops the record.
    """
    if isinstance(raw, dict) and len(raw) == 1:
        (pred, value), = raw.items()
        args: list[str] = []
        if isinstance(value, (list, tuple)) and value and all(isinstance(v, (list, tuple)) for v in value):
            args = [_snake(v[0]) for v in value if v]
        elif isinstance(value, (list, tuple)) and value:
            args = [_snake(value[0])]
        elif isinstance(value, str):
            args = [_snake(value)]
        fact: Fact = (_snake(pred), *args)
    else:
        fact = parse_fact(raw)
    if fact_map and fact[0] in fact_map:
        target = fact_map[fact[0]]
        if target is None:
            return []
        fact = (str(target), *fact[1:])
    return [fact]


def pddl_types(text: str) -> dict[str, str | None]:
    """The type tree a PDDL domain declares (`(:types room furniture - location ...)`): type -> parent."""
    body = re.search(r"\(\s*:types\b([^()]*)\)", re.sub(r";[^\n]*", "", text), re.IGNORECASE)
    tree: dict[str, str | None] = {"object": None}
    pending: list[str] = []
    tokens = body.group(1).lower().split() if body else []
    i = 0
    while i < len(tokens):
        if tokens[i] == "-" and i + 1 < len(tokens):
            tree.update({t: tokens[i + 1] for t in pending})
            tree.setdefault(tokens[i + 1], "object" if tokens[i + 1] != "object" else None)
            pending, i = [], i + 2
        else:
            pending.append(tokens[i])
            i += 1
    tree.update({t: "object" for t in pending if t != "object"})
    return tree


def pddl_predicates(text: str) -> dict[str, int] | None:
    """The predicates a PDDL domain declares, with their arity (None when it has no `:predicates`)."""
    clean = re.sub(r";[^\n]*", "", text)
    start = clean.lower().find("(:predicates")
    if start < 0:
        return None
    depth, end = 0, len(clean)
    for i in range(start, len(clean)):
        depth += {"(": 1, ")": -1}.get(clean[i], 0)
        if depth == 0:
            end = i
            break
    block = clean[start + len("(:predicates"):end]
    return {m.group(1).lower(): m.group(2).count("?") for m in re.finditer(r"\(\s*([A-Za-z][\w\-]*)([^()]*)\)", block)}


def _phrase_problems(domain: Domain, predicates: dict[str, int] | None) -> list[str]:
    """Fact phrases (`phrases.facts`) must name predicates of the PDDL and only arguments they have."""
    where = f"{domain.source or domain.name}: phrases.facts"
    problems: list[str] = []
    for name, text in (domain.phrases.get("facts") or {}).items():
        if predicates is not None and name not in predicates:
            problems.append(f"{where}.{name}: no predicate '{name}' in the PDDL")
            continue
        arity = (predicates or {}).get(name)
        for slot in re.findall(r"\{(\w*)\}", text):
            if not slot.isdigit() or int(slot) < 1 or (arity is not None and int(slot) > arity):
                problems.append(f"{where}.{name}: '{{{slot}}}' is not an argument of {name} "
                                f"(use {{1}}..{{{arity}}})" if arity else f"{where}.{name}: {name} has no arguments")
    return problems


def _init_problems(domain: Domain, init: set[Fact], predicates: dict[str, int] | None) -> list[str]:
    """What is wrong with the initial facts (the wrong ones are taken out of `init`), found before
    unified-planning would stop at the first of them with a message about the generated problem."""
    where = f"{domain.source or domain.name}: pddl.init"
    problems: list[str] = []
    for fact in sorted(init):
        before = len(problems)
        if predicates is not None and fact[0] not in predicates:
            problems.append(f"{where}: fact ({' '.join(fact)}) uses unknown predicate '{fact[0]}'")
        elif predicates is not None and predicates[fact[0]] != len(fact) - 1:
            problems.append(f"{where}: fact ({' '.join(fact)}): '{fact[0]}' takes {predicates[fact[0]]} argument(s)")
        for arg in fact[1:]:
            if domain.entity(arg) is None:
                problems.append(f"{where}: fact ({' '.join(fact)}) names unknown entity '{arg}'")
        if len(problems) > before:
            init.discard(fact)
    return problems


def object_types(domain: Domain, tree: dict[str, str | None], where: str) -> tuple[dict[str, str], list[str]]:
    """Each entity's PDDL object type (see the module docstring), and the problems where there is none."""
    out: dict[str, str] = {}
    problems: list[str] = []
    for ent in [*domain.entities.values(), *domain.instances.values()]:
        missing = [t for t in ent.types if t not in tree]
        if missing:
            if ent.name in domain.entities:  # an instance repeats its entity's problem
                problems.append(f"{where}: entity '{ent.name}' has type '{missing[0]}', which the PDDL file does not declare")
            continue
        best = next((t for t in ent.types if all(o in type_chain(tree, t) for o in ent.types)), None)
        if best is None:
            if ent.name in domain.entities:
                problems.append(f"{where}: entity '{ent.name}' has types {' and '.join(ent.types)}, and the PDDL file "
                                f"declares none of them below the others; a PDDL object has one type, so declare one "
                                f"under another there (e.g. `{ent.types[1]} - {ent.types[0]}`)")
            continue
        out[ent.name] = best
    return out, problems


def _problem_text(domain: Domain, init: Iterable[Fact], pddl_domain_name: str, types: dict[str, str]) -> str:
    by_type: dict[str, list[str]] = {}
    for name, type_name in types.items():
        by_type.setdefault(type_name, []).append(name)
    objects = "\n    ".join(f"{' '.join(names)} - {t}" for t, names in by_type.items())
    facts = "\n    ".join(f"({' '.join(f)})" for f in sorted(set(init)))
    return (f"(define (problem {domain.name}-init) (:domain {pddl_domain_name})\n"
            f"  (:objects\n    {objects})\n  (:init\n    {facts})\n  (:goal (and)))\n")


def _domain_text(domain: Domain) -> tuple[str, Path | None]:
    spec = domain.pddl or {}
    if "text" in spec:
        return str(spec["text"]), None
    path = spec.get("domain_path")
    if path is None and "domain" in spec:
        path = Path(spec["domain"])
        if domain.source is not None and not path.is_absolute():
            path = domain.source.parent / path
    if path is None:
        raise DomainError(f"domain '{domain.name}' has no PDDL semantics: add `pddl: FILE.pddl` to its domain file")
    path = Path(path)
    if not path.exists():
        raise DomainError(f"domain '{domain.name}': PDDL file {path} not found")
    return read_text(path, "PDDL file"), path


def init_facts(domain: Domain) -> tuple[set[Fact], list[str]]:
    """The domain file's initial facts (`pddl.init`) and a problem line for each one that is no fact.
    Read without the planner's problem, so what needs only the facts does not pay for parsing the PDDL."""
    facts: set[Fact] = set()
    problems: list[str] = []
    for raw in (domain.pddl or {}).get("init") or []:
        try:
            facts.update(normalize_fact(raw, None))
        except DomainError as exc:
            problems.append(f"{domain.source or domain.name}: pddl.init: {exc}")
    return facts, problems


def semantics(domain: Domain) -> PddlSemantics:
    """The parsed PDDL semantics of a domain (parsed once per Domain object).

    Under a lock: unified-planning's reader works in its global environment, and two threads parsing
    at once (`cas translate --file --concurrency K` building grammars) break each other's parse."""
    with _BUILD_LOCK:
        cached = _CACHE.get(id(domain))
        if cached is not None and cached.domain is domain:
            return cached
        sem = _build(domain)
        _CACHE[id(domain)] = sem
        return sem


_CACHE: dict[int, PddlSemantics] = {}
_BUILD_LOCK = threading.RLock()


def _build(domain: Domain) -> PddlSemantics:
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import get_environment

    # Entity and action names may coincide (`vacuum`), which UP forbids by default. The global
    # environment it is: UP 1.3's reader builds forall-effect variables in the global one regardless.
    env = get_environment()
    env.error_used_name = False
    env.credits_stream = None
    text, path = _domain_text(domain)
    where = str(path or f"domain '{domain.name}' (inline PDDL)")
    spec = domain.pddl or {}
    fact_map = dict(spec.get("fact_map") or {})
    init, problems = init_facts(domain)
    m = re.search(r"\(\s*domain\s+([A-Za-z0-9_\-]+)\s*\)", text)
    if not m:
        raise DomainError(f"{where}: not a PDDL domain (no `(domain NAME)`)")
    types, type_problems = object_types(domain, pddl_types(text), where)
    if type_problems:
        _raise(problems + type_problems)
    problems += _init_problems(domain, init, pddl_predicates(text))
    problems += _phrase_problems(domain, pddl_predicates(text))
    problem_text = _problem_text(domain, init, m.group(1), types)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "Name vacuum already defined": allowed above, on purpose
            problem = PDDLReader(environment=env).parse_problem_string(text, problem_text)
    except Exception as exc:  # unified-planning raises many kinds; all mean "this PDDL is wrong"
        message = str(exc).splitlines()[0] if str(exc) else ""
        raise DomainError(f"{where}{_located(text, message)}: PDDL does not parse with the domain's entities: "
                          f"{type(exc).__name__}: {message}") from exc
    sem = PddlSemantics(domain=domain, problem=problem, init=frozenset(init), pddl_text=text, fact_map=fact_map)
    for fluent in problem.fluents:
        sem.predicates[fluent.name] = fluent.arity
    for action in problem.actions:
        schema = domain.actions.get(action.name)
        if schema is None:
            problems.append(f"{where}: PDDL action '{action.name}' is not an action of domain '{domain.name}'")
            continue
        entity_idx = [i for i, p in enumerate(schema.params) if not p.is_text]
        if len(action.parameters) > len(entity_idx):
            problems.append(f"{where}: PDDL action '{action.name}' has {len(action.parameters)} parameters; "
                            f"the domain action has {len(entity_idx)} entity parameter(s)")
        sem.param_map[action.name] = entity_idx[: len(action.parameters)]
    if problems:
        _raise(problems)
    return sem


def _located(text: str, message: str) -> str:
    """`:LINE: action 'NAME'` for the expression a unified-planning error names (`'item_at(x, l)' is
    not well-formed`), found in the PDDL text, so a type error points at its line as the YAML checks do;
    empty where the message names no expression or it is not found."""
    m = re.search(r"'([A-Za-z][\w\-]*)\(([^()']*)\)'", message)
    if not m:
        return ""
    args = [a.strip() for a in m.group(2).split(",") if a.strip()]
    pattern = r"\(\s*" + re.escape(m.group(1)) + "".join(r"\s+\??" + re.escape(a) for a in args) + r"\s*\)"
    found = re.search(pattern, text, flags=re.IGNORECASE)
    if not found:
        return ""
    line = text.count("\n", 0, found.start()) + 1
    actions = list(re.finditer(r"\(\s*:action\s+([A-Za-z][\w\-]*)", text[:found.start()], flags=re.IGNORECASE))
    return f":{line}" + (f": action '{actions[-1].group(1)}'" if actions else "")


def _raise(problems: list[str]) -> None:
    if len(problems) == 1:
        raise DomainError(problems[0], tuple(problems))
    raise DomainError(f"{len(problems)} problems in the PDDL semantics:\n" + "\n".join(f"  {p}" for p in problems),
                      tuple(problems))


# --- conditions as plain tuples (the simulator's grounding, the implied entities and the static
# preconditions read them) ---------------------------------------------------------------------------
def term_ir(node) -> tuple[str, str]:
    """A UP term as a plain tuple: `("v", name)` for a parameter or variable, `("o", name)` for an object."""
    if node.is_parameter_exp():
        return ("v", node.parameter().name)
    if node.is_variable_exp():
        return ("v", node.variable().name)
    if node.is_object_exp():
        return ("o", node.object().name)
    raise ValueError(f"unsupported PDDL term {node}")


def condition_ir(node) -> tuple:
    """A UP condition as plain tuples: walking UP's FNodes per grounding is what made grounding slow."""
    if node.is_bool_constant():
        return ("const", node.is_true())
    if node.is_fluent_exp():
        return ("atom", node.fluent().name, tuple(term_ir(a) for a in node.args))
    if node.is_not():
        return ("not", condition_ir(node.arg(0)))
    if node.is_equals():
        return ("eq", term_ir(node.arg(0)), term_ir(node.arg(1)))
    if node.is_and():
        return ("and", [condition_ir(a) for a in node.args])
    if node.is_or():
        return ("or", [condition_ir(a) for a in node.args])
    if node.is_implies():
        return ("imp", condition_ir(node.arg(0)), condition_ir(node.arg(1)))
    if node.is_exists() or node.is_forall():
        return ("exists" if node.is_exists() else "forall",
                [(v.name, v.type) for v in node.variables()], condition_ir(node.arg(0)))
    raise ValueError(f"unsupported PDDL condition {node}")


def precondition_ir(action) -> tuple:
    """An action's whole precondition as plain tuples (`condition_ir`'s form): `("and", [...])`. Parameters and
    quantified variables are both `("v", name)`; a quantifier lists its `(name, type)` pairs."""
    return ("and", [condition_ir(c) for c in action.preconditions])


def pddl_args(sem: PddlSemantics, action) -> tuple[str, ...] | None:
    """The PDDL arguments of a domain action (text args dropped), or None when too few are given."""
    idx = sem.param_map.get(action.name)
    if idx is None:
        return None
    if any(i >= len(action.args) for i in idx):
        return None
    return tuple(action.args[i] for i in idx)
