"""Rank agreement of final-state similarity with VirtualHome's simulator, over same-title pairs.

Why: `cas evaluate` scores a candidate program against a reference by running both from one start.
To know whether CAS's similarity ranks pairs as VirtualHome would, the simulator must run both programs
of a pair from one start too. Its recorded runs (cas.evaluate.simcheck) each start from their own scene
graph (EAI added each program's objects to the scene, in rooms and states of its own), so they cannot be
combined; an earlier version applied the candidate's recorded changes to the reference's start, and the
pairs that approximation got wrong were most of the rank disagreement (docs/evaluation.md). So this
module really runs the evolving-graph simulator that ships in `eai-eval` (its `ScriptExecutor`, pure
Python over numpy and scipy) on both programs from one start: the reference's initial graph with the
candidate's own objects added where the reference's graph has no such node.

One world: CAS knows an object by its name, so in `cas evaluate` two programs that both say `phone`
mean one phone. The shared start is the reference's graph, and each object the candidate names is the
node of the reference's graph that CAS would take for it (the one the reference calls so, else the
scene's node of that class), not the second phone EAI added elsewhere for the candidate's own run.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from cas.domain.model import Domain
from cas.domain.pddl import Fact
from cas.evaluate.simcheck import SimProgram, counted, node_refs_of, scene_state, sim_actions, start_facts

_NODE = re.compile(r"\((\d+)\.(\d+)\)")


def same_title_pairs(programs, per_title: int = 8) -> list[tuple[SimProgram, SimProgram]]:
    """Pairs of programs with the same (normalised) title, at most `per_title` a title, chosen by a
    hash ranking so the set is the same everywhere; the first of a pair (in key order) is the reference."""
    groups: dict[str, list[SimProgram]] = {}
    for p in programs:
        groups.setdefault(" ".join(p.title.lower().split()), []).append(p)
    out = []
    for title in sorted(groups):
        pairs = list(itertools.combinations(sorted(groups[title], key=lambda p: p.key), 2))
        pairs.sort(key=lambda ab: hashlib.sha256(f"simcheck|{ab[0].key}|{ab[1].key}".encode()).hexdigest())
        out.extend(pairs[:per_title])
    return out


@lru_cache(maxsize=1)
def _name_equivalence() -> dict:
    from virtualhome_eval.simulation.evolving_graph import utils  # the test dependency eai-eval

    return utils.load_name_equivalence(str(Path(utils.__file__).parents[2] / "resources" / "class_name_equivalence.json"))


def run_simulator(graph: dict, lines: list[str]) -> tuple[list[str], dict]:
    """VirtualHome's evolving-graph simulator on script lines (`[GRAB] <cup> (1.57)`) from a graph: the
    steps it refused (each skipped, as CAS skips an impossible step, and the rest run on), and the
    graph it ended in. The simulator plans nothing: from another program's start a step can find the
    agent seated (`find` refused) or a light already on (`switch_on` refused)."""
    from virtualhome_eval.simulation.evolving_graph.environment import EnvironmentGraph, EnvironmentState
    from virtualhome_eval.simulation.evolving_graph.execution import ScriptExecutor
    from virtualhome_eval.simulation.evolving_graph.scripts import read_script_from_list_string

    script = read_script_from_list_string([_NODE.sub(r"(\2)", line) for line in lines])
    executor = ScriptExecutor(EnvironmentGraph(copy.deepcopy(graph)), _name_equivalence())
    state = EnvironmentState(executor.graph, executor.name_equivalence, instance_selection=True)
    refused = []
    for i in range(len(script)):
        step = script.from_index(i)
        after = next(executor.call_action_method(step, state, executor.info, executor.char_index), None)
        if after is None:
            refused.append(lines[i])
        else:
            state = after
    return refused, state.to_dict()


def script_lines(prog: SimProgram, remap: dict[int, int] | None = None) -> list[str]:
    """The program's steps, with scene node ids renumbered by `remap`."""
    remap = remap or {}
    renumber = lambda m: f"({m.group(1)}.{remap.get(int(m.group(2)), int(m.group(2)))})"  # noqa: E731
    return [_NODE.sub(renumber, line.strip()) for line in prog.text.splitlines() if line.strip().startswith("[")]


def refs(lines: list[str]) -> dict[int, str]:
    """Node id -> the entity name the lines call it (`<light> (2.411)` -> 411: light_2)."""
    return node_refs_of("\n".join(lines))


@dataclass
class PairScene:
    """One start for both programs of a pair, and how each side names its nodes."""

    graph: dict  # the reference's initial graph plus the candidate's own objects
    ref_lines: list[str]
    cand_lines: list[str]
    names: dict[int, str]  # node -> CAS entity (the reference's name where the two programs differ)
    relevant: set[int]  # the programs' objects and what they stand on or in
    named: set[int]  # the programs' objects
    added: int  # nodes of the candidate added to the reference's graph


def pair_scene(a: SimProgram, b: SimProgram, domain: Domain) -> PairScene:
    """One world for both programs, as `cas evaluate` has: the reference `a`'s initial graph, where
    each object the candidate `b` names is the node `a` calls by that name, else the node of b's id when
    it is of the same class, else `a`'s graph's first node of that class (the scene's one phone, not the
    phone EAI added elsewhere for b's run), and only when `a`'s graph has no such object, b's own node
    (under a fresh id, with its edges to what both graphs have)."""
    graph = copy.deepcopy(a.init_graph)
    nodes = {n["id"]: n for n in graph["nodes"]}
    b_nodes = {n["id"]: n for n in b.init_graph["nodes"]}
    a_refs = refs(script_lines(a))
    by_name = {name: node for node, name in sorted(a_refs.items(), reverse=True)}
    by_class: dict[str, int] = {}
    for node in sorted(nodes, reverse=True):
        by_class[nodes[node]["class_name"]] = node
    remap: dict[int, int] = {}
    fresh = max(nodes) + 1
    added = []
    for node, name in sorted(refs(script_lines(b)).items()):
        cls = b_nodes[node]["class_name"]
        if name in by_name and nodes[by_name[name]]["class_name"] == cls:
            remap[node] = by_name[name]
        elif node in nodes and nodes[node]["class_name"] == cls:
            remap[node] = node
        elif cls in by_class:
            remap[node] = by_class[cls]
        else:
            remap[node], fresh = fresh, fresh + 1
            added.append(node)
    char = {n["id"] for n in b.init_graph["nodes"] if n["class_name"] == "character"}
    for old in added:
        graph["nodes"].append({**copy.deepcopy(b_nodes[old]), "id": remap[old]})
    same = lambda i: i in nodes and nodes[i]["class_name"] == b_nodes[i]["class_name"]  # noqa: E731
    for e in b.init_graph["edges"]:
        x, y = e["from_id"], e["to_id"]
        if (x in added or y in added) and not {x, y} & char and all(i in remap or same(i) for i in (x, y)):
            graph["edges"].append({**e, "from_id": remap.get(x, x), "to_id": remap.get(y, y)})
    ref_lines, cand_lines = script_lines(a), script_lines(b, remap)
    names: dict[int, str] = {}
    for node, name in [*refs(ref_lines).items(), *refs(cand_lines).items()]:
        names.setdefault(node, name)
    named = set(names)
    taken = set(names.values())
    for n in graph["nodes"]:  # every other node by its class, as simcheck.node_names does
        if n["id"] not in names and n["class_name"] not in taken and domain.entity(n["class_name"]) is not None:
            names[n["id"]] = n["class_name"]
    names = {i: n for i, n in names.items() if domain.entity(n) is not None}
    relevant = set(named) | {e["to_id"] for e in graph["edges"]
                             if e["from_id"] in named and e["relation_type"] in ("ON", "INSIDE")}
    return PairScene(graph, ref_lines, cand_lines, names, relevant, named, len(added))


States = tuple[frozenset[Fact], frozenset[Fact], frozenset[Fact]]  # I, F_h, F_l


@dataclass
class PairScore:
    """Final-state similarity of a candidate against a reference, CAS's and the simulator's."""

    ref_key: str
    cand_key: str
    title: str
    cas: float | None
    sim: float | None
    refused: list[str]  # the steps of either program the simulator refused from the shared start
    cas_states: States  # I, F_h, F_l as the measure counts them
    sim_states: States
    cas_all: States  # CAS's states with every fact (for trying other definitions of what counts)


_SIMULATED: dict[tuple[str, str], tuple[PairScene, list[str], States]] = {}


def _simulated(a: SimProgram, b: SimProgram, domain: Domain) -> tuple[PairScene, list[str], States]:
    """The pair's shared start and the simulator's three states (kept: both CAS starts use them)."""
    if (a.key, b.key) in _SIMULATED:
        return _SIMULATED[a.key, b.key]
    scene = pair_scene(a, b, domain)
    ok_a, final_a = run_simulator(scene.graph, scene.ref_lines)
    ok_b, final_b = run_simulator(scene.graph, scene.cand_lines)
    about = {scene.names[i] for i in scene.named if i in scene.names}
    keep = lambda g: frozenset(f for f in counted(scene_state(g, scene.names, scene.relevant).facts, domain)  # noqa: E731
                               if f[0] == "agent_in" or f[1] in about)
    out = _SIMULATED[a.key, b.key] = (scene, ok_a + ok_b, (keep(scene.graph), keep(final_a), keep(final_b)))
    return out


def pair_similarity(a: SimProgram, b: SimProgram, domain: Domain, start: str) -> PairScore:
    """Final-state similarity of b against reference a, both run from one start by CAS (from the shared
    scene graph, `start="simulator"`, or from a's dataset initial state, `"dataset"`, as `cas evaluate`
    runs) and by VirtualHome's simulator (from the shared scene graph)."""
    from cas.sim.measure import simulate_together, state_similarity

    scene, refused, sim_states = _simulated(a, b, domain)
    # the simulator's start is the pair's shared graph; any other is the reference's own (start_facts)
    init = scene_state(scene.graph, scene.names, scene.relevant).as_start() if start == "simulator" \
        else start_facts(a, domain, start)
    acts_a, acts_b = sim_actions(a), sim_actions(b)
    ref, cand = simulate_together(domain, [acts_a, acts_b], init)
    i, fh, fl = (counted(x, domain) for x in (ref.initial, ref.final, cand.final))
    si, sfh, sfl = sim_states
    return PairScore(a.key, b.key, a.title, state_similarity(i, fh, fl), state_similarity(si, sfh, sfl),
                     refused, (i, fh, fl), sim_states, (ref.initial, ref.final, cand.final))


def disagreement(score: PairScore) -> dict[str, set[str]]:
    """Where CAS's and the simulator's similarity of a pair part: the fact kinds (simcheck.KINDS) on
    which they differ in what the reference changed (`reference`: F_h - I, the denominator) and in what
    the candidate missed of it (`candidate`: F_h - F_l, the numerator)."""
    from cas.evaluate.simcheck import KINDS

    (i, fh, fl), (si, sfh, sfl) = score.cas_states, score.sim_states
    kinds = lambda facts: {KINDS.get(f[0], f[0]) for f in facts}  # noqa: E731
    return {"reference": kinds((fh - i) ^ (sfh - si)), "candidate": kinds((fh - fl) ^ (sfh - sfl))}
