"""Replay check: CAS's simulation against VirtualHome's evolving-graph simulator.

Why: final-state similarity is only as good as the states `simulate` computes. The PyPI package
`eai-eval` (the Embodied Agent Interface benchmark, MIT) ships VirtualHome's evolving-graph simulator
with 518 ActivityPrograms made executable in its scene (TrimmedTestScene1) and, for each, the scene graph
before and after the simulator ran it. This module reads those files from the installed wheel (nothing
of it is copied into the repository), maps the graphs to CAS facts, replays each program with CAS's own
parser and `simulate`, and compares the changed facts kind by kind. tests/evaluate/test_simcheck.py
asserts the agreement; bench/bench_simcheck.py prints the full figures; cas.evaluate.simpairs runs the
simulator itself for the pair-level rank agreement.

Two starts: `"simulator"` gives CAS the simulator's initial graph (does CAS apply the same rules?);
`"dataset"` gives it the dataset's own initial state, as `cas evaluate` runs (does the data say enough?).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.util import find_spec
from pathlib import Path

from cas.domain.model import Domain
from cas.domain.pddl import Fact

SIM_DATA = "dataset/programs_processed_precond_nograb_morepreconds"
# What the measure counts (virtualhome.yaml `pddl.measure`), grouped into the kinds the check reports.
KINDS = {"agent_in": "agent room", "holding": "holding", "on": "placement", "inside": "placement",
         "is_open": "open", "is_on": "switched on", "plugged": "plugged", "sitting_on": "posture",
         "lying_on": "posture", "wearing": "wearing"}
_OBJ = re.compile(r"<([^<>]+)>\s*\(\s*(\d+)(?:\.(\d+))?\s*\)")


@dataclass(frozen=True)
class SimProgram:
    """One program of the simulator's set: its text and the scene graph before and after it ran."""

    key: str  # "<folder>/<file>", the same key as in the vendored archives
    title: str
    text: str
    init_graph: dict
    final_graph: dict

    def node_refs(self) -> dict[int, str]:
        """Scene node id -> the entity name the program calls it (`<light> (2.411)` -> 411: light_2)."""
        return node_refs_of(self.text)


def node_refs_of(script: str) -> dict[int, str]:
    """Scene node id -> the entity name a script's lines call it (`<light> (2.411)` -> 411: light_2)."""
    from cas.datasets.virtualhome import entity_name, snake

    return {int(node): entity_name(snake(name), inst) for name, inst, node in _OBJ.findall(script) if node}


def sim_data_dir() -> Path | None:
    """The simulator's program set inside the installed `eai-eval` wheel, or None when not installed."""
    spec = find_spec("virtualhome_eval")  # located, not imported: importing it needs its many dependencies
    if spec is None or not spec.submodule_search_locations:
        return None
    path = Path(next(iter(spec.submodule_search_locations))) / SIM_DATA
    return path if path.is_dir() else None


@lru_cache(maxsize=1)
def load_sim_programs() -> tuple[SimProgram, ...]:
    """Every program with both graphs, in key order (empty when eai-eval is not installed)."""
    root = sim_data_dir()
    if root is None:
        return ()
    out = []
    for path in sorted((root / "executable_programs").glob("*/*/*.txt")):
        graphs = root / "init_and_final_graphs" / path.relative_to(root / "executable_programs").with_suffix(".json")
        if not graphs.exists():
            continue
        data = json.loads(graphs.read_text(encoding="utf-8"))
        text = path.read_text(encoding="utf-8")
        key = f"{path.parent.name}/{path.stem}"
        out.append(SimProgram(key, text.splitlines()[0].strip(), text, data["init_graph"], data["final_graph"]))
    return tuple(out)


@dataclass
class SceneState:
    """A scene graph as CAS facts: the dynamic ones the measure counts, and where things are (static)."""

    facts: frozenset[Fact]
    location: frozenset[Fact]
    start_room: str | None

    def as_start(self) -> list[Fact]:
        """CAS's initial state from this graph: its facts, where things are, the agent in its room."""
        facts = set(self.facts | self.location)
        if self.start_room:
            facts.add(("robot_at", self.start_room))
        return sorted(facts)


def node_names(prog: SimProgram, domain: Domain) -> dict[int, str]:
    """Node id -> entity name for the nodes a replay can talk about.

    The program's own objects by its instance numbers; every other node by its class when the domain
    knows the class and the program does not already use that name (several unnamed lights are one
    `light`: nothing acts on them, so they never change).
    """
    refs = prog.node_refs()
    taken = set(refs.values())
    names = dict(refs)
    for graph in (prog.init_graph, prog.final_graph):
        for node in graph["nodes"]:
            cls = node["class_name"]
            if node["id"] not in names and cls not in taken and domain.entity(cls) is not None:
                names[node["id"]] = cls
    return {i: n for i, n in names.items() if domain.entity(n) is not None}


def scene_state(graph: dict, names: dict[int, str], relevant: set[int] | None = None) -> SceneState:
    """The graph's facts over named nodes (and, when given, only nodes in `relevant`)."""
    nodes = {n["id"]: n for n in graph["nodes"]}
    rooms = {i for i, n in nodes.items() if n["category"] == "Rooms"}
    char = next(i for i, n in nodes.items() if n["class_name"] == "character")
    keep = lambda i: i in names and (relevant is None or i in relevant or i in rooms)  # noqa: E731
    facts: set[Fact] = set()
    location: set[Fact] = set()
    for i, node in nodes.items():
        if not keep(i):
            continue
        states = set(node["states"])
        for state, pred in (("OPEN", "is_open"), ("ON", "is_on"), ("PLUGGED_IN", "plugged")):
            if state in states:
                facts.add((pred, names[i]))
    posture = {"SITTING": "sitting_on", "LYING": "lying_on"}
    char_states = [posture[s] for s in nodes[char]["states"] if s in posture]
    start_room = None
    for e in graph["edges"]:
        a, rel, b = e["from_id"], e["relation_type"], e["to_id"]
        if a == char:
            if rel in ("HOLDS_RH", "HOLDS_LH") and keep(b):
                facts.add(("holding", names[b]))
            elif rel == "INSIDE" and b in rooms and b in names:
                facts.add(("agent_in", names[b]))
                start_room = names[b]
            elif rel == "ON" and keep(b):
                facts.update((pred, names[b]) for pred in char_states)
        elif b == char and rel == "ON" and keep(a):
            facts.add(("wearing", names[a]))
        elif rel in ("ON", "INSIDE") and keep(a) and keep(b) and b not in rooms:
            facts.add((rel.lower(), names[a], names[b]))
        elif rel == "INSIDE" and b in rooms and keep(a) and b in names:
            location.add(("location", names[a], names[b]))
    return SceneState(frozenset(facts), frozenset(location), start_room)


def relevant_nodes(prog: SimProgram) -> set[int]:
    """The program's objects and what they stand on or in, before or after: nothing else can change."""
    refs = set(prog.node_refs())
    out = set(refs)
    for graph in (prog.init_graph, prog.final_graph):
        for e in graph["edges"]:
            if e["from_id"] in refs and e["relation_type"] in ("ON", "INSIDE"):
                out.add(e["to_id"])
    return out


@dataclass
class Replay:
    """One program replayed: the simulator's states and CAS's, as counted facts."""

    key: str
    title: str
    ref_initial: frozenset[Fact]
    ref_final: frozenset[Fact]
    cas_initial: frozenset[Fact]
    cas_final: frozenset[Fact]
    skipped: list[dict] = field(default_factory=list)

    def changes(self, which: str) -> set[tuple[str, Fact]]:
        init, final = (self.ref_initial, self.ref_final) if which == "ref" else (self.cas_initial, self.cas_final)
        return {("+", f) for f in final - init} | {("-", f) for f in init - final}


def counted(facts, domain: Domain) -> frozenset[Fact]:
    """The facts the measure counts (`pddl.measure` of the domain)."""
    from cas.evaluate.metrics import measured

    return measured(domain, facts)


def dataset_state(prog: SimProgram, domain: Domain) -> tuple[tuple[str, ...], ...]:
    """The vendored dataset's initial state for this program, in the simulator program's names.

    336 of the 518 programs were adapted to the simulator's scene (`kitchen` -> `dining_room`,
    `lighting` -> `light`): where the dataset's program has the same steps, the renaming is read off the
    aligned steps and applied to its initstate; otherwise the initstate is used as it is.
    """
    from cas.datasets.virtualhome import completed_state, plain_state, read_programs, step_action

    own = {p.key: p for p in read_programs("morepreconds")}.get(prog.key)
    if own is None:
        return ()
    rename: dict[str, str] = {}
    theirs = sim_actions(prog)
    mine = [step_action(s) for s in own.steps]
    if len(mine) == len(theirs) and all(a.name == b.name for a, b in zip(mine, theirs)):
        pairs = {(x, y) for a, b in zip(mine, theirs) for x, y in zip(a.args, b.args)}
        for x in {x for x, _ in pairs}:
            targets = {y for x2, y in pairs if x2 == x}
            if len(targets) == 1:
                rename[x] = targets.pop()
    return completed_state(tuple((f[0], *(rename.get(a, a) for a in f[1:])) for f in plain_state(own)))


def sim_actions(prog: SimProgram) -> list:
    """The program as CAS actions, read by CAS's own VirtualHome parser."""
    from cas.datasets.virtualhome import parse_program, step_action

    return [step_action(s) for s in parse_program(prog.key, "eai", prog.text).steps]


def simulator_start(prog: SimProgram, domain: Domain) -> tuple[SceneState, SceneState, dict[int, str]]:
    """The simulator's initial and final state (relevant nodes only) and the node names used."""
    names = node_names(prog, domain)
    relevant = relevant_nodes(prog)
    return scene_state(prog.init_graph, names, relevant), scene_state(prog.final_graph, names, relevant), names


def replay(prog: SimProgram, domain: Domain, start: str = "simulator") -> Replay:
    """Run the program with CAS from the simulator's initial graph or from the dataset's initial state."""
    from cas.sim.state import simulate

    init, final, _ = simulator_start(prog, domain)
    result = simulate(domain, sim_actions(prog), start_facts(prog, domain, start))
    return Replay(prog.key, prog.title, counted(init.facts, domain), counted(final.facts, domain),
                  counted(result.initial, domain), counted(result.final, domain), result.skipped)


@dataclass
class KindAgreement:
    """Changed facts of one kind: CAS's and the simulator's, and how many both have."""

    both: int = 0
    cas: int = 0
    ref: int = 0

    @property
    def precision(self) -> float:
        return self.both / self.cas if self.cas else 1.0

    @property
    def recall(self) -> float:
        return self.both / self.ref if self.ref else 1.0


def agreement(replays: list[Replay], signs: str = "+-") -> dict[str, KindAgreement]:
    """Per kind (and `all`): changed facts (added `+` or removed `-`) CAS and the simulator agree on."""
    out: dict[str, KindAgreement] = {}
    for r in replays:
        ref, cas = r.changes("ref"), r.changes("cas")
        for sign_fact in ref | cas:
            if sign_fact[0] not in signs:
                continue
            for kind in (KINDS.get(sign_fact[1][0], sign_fact[1][0]), "all"):
                k = out.setdefault(kind, KindAgreement())
                k.both += sign_fact in ref and sign_fact in cas
                k.cas += sign_fact in cas
                k.ref += sign_fact in ref
    return out


def start_facts(prog: SimProgram, domain: Domain, start: str) -> list[Fact]:
    """CAS's initial state for a program: the simulator's initial graph (the program's objects and what
    they stand on or in, the agent in its start room) or the dataset's initial state."""
    if start == "dataset":
        return sorted(set(dataset_state(prog, domain)))
    if start != "simulator":
        raise ValueError(f"unknown start '{start}': simulator or dataset")
    return scene_state(prog.init_graph, node_names(prog, domain), relevant_nodes(prog)).as_start()
