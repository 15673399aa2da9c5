"""Read the vendored VirtualHome ActivityPrograms archives (in place, with `tarfile`) into typed programs.

Each program file is: line 1 title, line 2 description, blank line(s), then one step a line,
`[Action] <object> (instance)` with 0-2 objects. Its initial state is a JSON list of facts in
`initstate/`. Malformed lines are collected with their file and line number and reported (a
`DatasetError` by default), never silently dropped.

Names are normalised to the `virtualhome` domain (src/cas/domain/data/virtualhome.yaml, generated from
these archives): objects lower_snake (`HOME OFFICE` -> `home_office`), actions by the domain's keywords
(`PutObjBack` -> `put_obj_back`), so no action list is repeated here. Instance numbers are kept where
they tell objects apart: `<plate> (1)` is `plate`, `<plate> (2)` is `plate_2` (two plates, two objects
in the simulation; the domain lists these under `instances`). Programs written for VirtualHome's simulator
number objects `instance.node` (`<light> (2.411)`): the instance is the part before the dot.
"""

from __future__ import annotations

import json
import re
import tarfile
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path

from cas.actions import Action
from cas.datasets.base import DatasetItem
from cas.errors import DatasetError

DOMAIN = "virtualhome"
VARIANTS = {
    "withdoor": "programs_processed_precond_nograb_withdoor.tar.gz",
    "morepreconds": "programs_processed_precond_nograb_morepreconds.tar.gz",
}
DEFAULT_VARIANT = "withdoor"

_STEP = re.compile(r"^\[\s*(\w+)\s*\]((?:\s*<[^<>]+>\s*\(\s*[\d.]+\s*\))*)\s*$")
_OBJ = re.compile(r"<([^<>]+)>\s*\(\s*([\d.]+)\s*\)")


def snake(name: str) -> str:
    """`HOME OFFICE` -> `home_office` (the generator of virtualhome.yaml uses the same rule)."""
    return re.sub(r"[^a-z0-9]+", "_", name.strip().lower()).strip("_")


@dataclass(frozen=True)
class Step:
    """One program line: the raw action (`PutObjBack`) and its objects as (name, instance)."""

    action: str
    objects: tuple[tuple[str, str], ...]
    line: int


@dataclass(frozen=True)
class Program:
    key: str  # "<folder>/<file>", the same in both variants
    variant: str
    title: str
    description: str
    steps: tuple[Step, ...]
    initstate: tuple[tuple[str, ...], ...] = ()  # facts with instances: ("location", "chair", "1", "home_office", "1")

    @property
    def id(self) -> str:
        return f"{self.variant}/{self.key}"


@dataclass(frozen=True)
class Problem:
    """A malformed line or file: where it is and what is wrong."""

    file: str
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.message}"


@dataclass
class ReadResult:
    programs: list[Program] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)


def archive_path(variant: str) -> Path:
    if variant not in VARIANTS:
        raise DatasetError(f"unknown VirtualHome variant '{variant}': use {' or '.join(VARIANTS)}")
    return Path(str(resources.files("cas.datasets") / "data" / "virtualhome" / VARIANTS[variant]))


def read_archive(path: str | Path, variant: str) -> ReadResult:
    """Every program of an archive, in sorted key order, with the problems met on the way."""
    result = ReadResult()
    path = Path(path)
    try:
        tar = tarfile.open(path)
    except (OSError, tarfile.TarError) as exc:
        raise DatasetError(f"cannot read VirtualHome archive {path}: {exc}") from exc
    with tar:
        texts: dict[str, tuple[str, str]] = {}
        states: dict[str, tuple[str, str]] = {}
        for member in tar.getmembers():
            if not member.isfile():
                continue
            parts = member.name.split("/")
            if len(parts) < 4 or parts[1] not in ("withoutconds", "initstate"):
                continue
            key = "/".join(parts[2:]).rsplit(".", 1)[0]
            handle = tar.extractfile(member)
            if handle is None:  # not a regular file
                continue
            raw = handle.read()
            try:
                text = raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                result.problems.append(Problem(member.name, 0, f"not UTF-8: {exc}"))
                continue
            (texts if parts[1] == "withoutconds" else states)[key] = (member.name, text)
    for key in sorted(texts):
        name, text = texts[key]
        state_name, state_text = states.get(key, (None, None))
        initstate: tuple = ()
        if state_text is None:
            result.problems.append(Problem(name, 0, "no initstate file for this program"))
        else:
            initstate = _parse_initstate(state_name or name, state_text, result.problems)
        program = _parse_program(key, variant, name, text, initstate, result.problems)
        if program is not None:
            result.programs.append(program)
    return result


def _parse_program(key, variant, name, text, initstate, problems) -> Program | None:
    lines = text.splitlines()
    if len(lines) < 2 or not lines[0].strip():
        problems.append(Problem(name, 1, "a program needs a title line and a description line"))
        return None
    steps = []
    for number, line in enumerate(lines[2:], start=3):
        if not line.strip():
            continue
        m = _STEP.match(line.strip())
        if not m:
            problems.append(Problem(name, number, f"not a step '[Action] <object> (n)': {line.strip()[:80]!r}"))
            continue
        objects = tuple((snake(o), n) for o, n in _OBJ.findall(m.group(2)))
        steps.append(Step(m.group(1), objects, number))
    return Program(key, variant, lines[0].strip(), lines[1].strip(), tuple(steps), initstate)


def _parse_initstate(name: str, text: str, problems: list[Problem]) -> tuple[tuple[str, ...], ...]:
    try:
        data = json.loads(text)
    except ValueError as exc:
        problems.append(Problem(name, getattr(exc, "lineno", 0), f"not JSON: {exc}"))
        return ()
    facts = []
    for i, fact in enumerate(data if isinstance(data, list) else [data]):
        if not isinstance(fact, dict):
            problems.append(Problem(name, 1, f"fact {i + 1} is not an object"))
            continue
        for pred, args in fact.items():
            pairs = args if args and isinstance(args[0], list) else [args]
            if not all(isinstance(p, list) and len(p) == 2 for p in pairs):
                problems.append(Problem(name, 1, f"fact {i + 1} ({pred}) is not [name, instance] pairs"))
                continue
            facts.append((str(pred),) + tuple(x for p in pairs for x in (snake(str(p[0])), str(p[1]))))
    return tuple(facts)


@lru_cache(maxsize=4)
def read_programs(variant: str = DEFAULT_VARIANT) -> tuple[Program, ...]:
    """The programs of a vendored variant; raises DatasetError naming each malformed line."""
    result = read_archive(archive_path(variant), variant)
    if result.problems:
        shown = "; ".join(str(p) for p in result.problems[:5])
        more = f" (and {len(result.problems) - 5} more)" if len(result.problems) > 5 else ""
        raise DatasetError(f"{len(result.problems)} malformed line(s) in the {variant} archive: {shown}{more}")
    return tuple(result.programs)


@lru_cache(maxsize=1)
def _verb_index() -> dict[str, str]:
    """Raw VirtualHome verb (lowercase) -> action name, from the domain's keywords."""
    from cas.domain.load import load_domain

    domain = load_domain(DOMAIN)
    index: dict[str, str] = {}
    for schema in domain.actions.values():
        for keyword in schema.keywords:
            index.setdefault(keyword.replace(" ", ""), schema.name)
    return index


def entity_name(name: str, instance: str) -> str:
    """`("plate", "1")` -> `plate`; `("plate", "2")` or `("plate", "2.411")` -> `plate_2`."""
    head = instance.split(".")[0]
    n = int(head) if head.isdigit() else 1
    return name if n <= 1 else f"{name}_{n}"


def parse_program(key: str, variant: str, text: str, initstate: tuple = (), name: str | None = None) -> Program:
    """One program's text in the archives' format (also the format of VirtualHome simulator programs);
    raises DatasetError naming the first malformed line."""
    problems: list[Problem] = []
    program = _parse_program(key, variant, name or key, text, initstate, problems)
    if problems or program is None:
        raise DatasetError(str(problems[0]))
    return program


def step_action(step: Step) -> Action:
    """A step as a `virtualhome`-domain action (`[PutBack] <cup> (1) <table> (1)` -> put_back(cup, table))."""
    name = _verb_index().get(step.action.lower())
    if name is None:
        raise DatasetError(f"action '{step.action}' is not in the virtualhome domain: run tools/gen_virtualhome_domain.py")
    return Action(name, tuple(entity_name(o, n) for o, n in step.objects))


def plain_state(program: Program) -> tuple[tuple[str, ...], ...]:
    """Initial-state facts with entity names: ("location", "chair", "home_office"), ("inside", "plate_2", "sink")."""
    return tuple((fact[0],) + tuple(entity_name(o, n) for o, n in zip(fact[1::2], fact[2::2]))
                 for fact in program.initstate)


def completed_state(facts: tuple[tuple[str, ...], ...]) -> tuple[tuple[str, ...], ...]:
    """The initial state with the rooms it implies: what is inside (`inside`, `in`) or on something
    located in a room, or within reach of it (`atreach`), is in that room too.

    Why: an initstate locates the furniture (`location cabinet kitchen`) but often not what is in it; the
    simulation needs an object's room to know where walking to it takes the agent.
    """
    rooms: dict[str, str] = {}
    for f in facts:
        if f[0] == "location" and len(f) == 3:
            rooms.setdefault(f[1], f[2])
    links = [(f[1], f[2]) for f in facts if f[0] in ("inside", "in", "on") and len(f) == 3]
    reach = [(f[1], f[2]) for f in facts if f[0] == "atreach" and len(f) == 3]
    links += reach + [(b, a) for a, b in reach]
    derived: list[tuple[str, ...]] = []
    changed = True
    while changed:  # a chain (cup in box in cabinet) needs as many passes as it is long
        changed = False
        for x, y in links:
            if x not in rooms and y in rooms and x != y:
                rooms[x] = rooms[y]
                derived.append(("location", x, rooms[y]))
                changed = True
    return tuple(facts) + tuple(derived)


def to_item(program: Program) -> DatasetItem:
    return DatasetItem(
        id=program.id,
        title=program.title,
        commands=(program.description,),
        reference=tuple(step_action(s) for s in program.steps),
        domain=DOMAIN,
        initial_state=completed_state(plain_state(program)),
        meta={
            "key": program.key,
            "variant": program.variant,
            "source": "VirtualHome ActivityPrograms (Puig et al. 2018), MIT",
            "instances": [[f"{o}.{n}" for o, n in s.objects] for s in program.steps],
        },
    )


def programs_as_items(variant: str = DEFAULT_VARIANT) -> list[DatasetItem]:
    return [to_item(p) for p in read_programs(variant)]
