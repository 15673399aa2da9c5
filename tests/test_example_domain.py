"""The example domain written only as files (examples/domains/tabletop: a blocks-stacking tabletop
manipulator): the YAML and its PDDL load and agree, every pool and reference record is valid in the domain
and executable step by step in its PDDL model from the shipped scene, the reference set is kept apart from
the pool and the worked examples, and the commands docs/examples.md gives work through the real CLI (each
its own `python -m cas` process, a scripted model in place of the real one)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.datasets.base import command_key
from cas.pipeline.scripted import ENTITY_PROMPT_MARKER

ROOT = Path(__file__).resolve().parents[1]
FOLDER = "examples/domains/tabletop"
DOMAIN = f"{FOLDER}/tabletop.yaml"
POOL = f"{FOLDER}/examples.jsonl"
REFERENCE = f"{FOLDER}/reference.jsonl"


@pytest.fixture(scope="module")
def domain():
    from cas.domain.load import load_domain

    return load_domain(ROOT / DOMAIN)


def _items(path: str):
    from cas.datasets.jsonl import read_items

    return read_items(ROOT / path)


def _cas(*args: str, env: dict) -> subprocess.CompletedProcess:
    done = subprocess.run([sys.executable, "-m", "cas", *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    return done


@pytest.fixture
def env(tmp_path):
    return {**os.environ, "CAS_HOME": str(tmp_path / "home"), "CAS_DB": str(tmp_path / "cas.db"),
            "PYTHONWARNINGS": "ignore"}


def test_domain_and_pddl_load_and_agree(domain):
    from cas.domain.pddl import semantics

    assert domain.name == "tabletop" and set(domain.actions) == {"pick_up", "put_down", "stack", "unstack"}
    sem = semantics(domain)
    assert all(sem.has_action(a) for a in domain.actions)
    assert ("on", "red_block", "blue_block") in sem.init and ("handempty",) in sem.init


def test_cas_domain_checks_it(env):
    out = _cas("domain", DOMAIN, env=env).stdout
    assert "tabletop: 5 entities, 4 actions" in out and "PDDL tabletop.pddl checked" in out


def test_records_are_maintainer_written_and_name_the_domain_file():
    for path, least in ((POOL, 40), (REFERENCE, 20)):
        items = _items(path)
        assert len(items) >= least, path
        for item in items:
            assert item.domain == str(ROOT / DOMAIN) and len(item.commands) == 1 and item.reference  # read from the file's folder
            assert item.meta["source"] == "maintainer", item.id
        assert len({command_key(i.command) for i in items}) == len(items), f"a command twice in {path}"


def test_every_action_is_used_by_pool_and_reference(domain):
    for path in (POOL, REFERENCE):
        assert {a.name for i in _items(path) for a in i.reference} == set(domain.actions), path


def test_every_step_is_executable_in_the_pddl_model(domain):
    from cas.sim.state import check_program

    not_ok = {}
    for path in (POOL, REFERENCE):
        for item in _items(path):
            steps = [f"{s.action}: {s.status} {s.reason}" for s in check_program(domain, list(item.reference))
                     if s.status != "ok"]
            if steps:
                not_ok[item.id] = steps
    assert not not_ok, not_ok
    for example in domain.examples:
        assert all(s.status == "ok" for s in check_program(domain, list(example.actions))), example.command


def test_the_model_check_can_fail(domain):
    """The blue block has the red one on it in the scene: picking it up first is not executable."""
    from cas.sim.state import check_program

    steps = check_program(domain, parse_sequence("pick_up(blue_block)"))
    assert [s.status for s in steps] != ["ok"]


def test_reference_commands_are_neither_in_the_pool_nor_worked_examples(domain):
    pool = {command_key(i.command) for i in _items(POOL)} | {command_key(e.command) for e in domain.examples}
    clash = [i.id for i in _items(REFERENCE) if command_key(i.command) in pool]
    assert not clash, clash


def test_translate_and_evaluate_through_the_cli(tmp_path, env):
    example = _items(POOL)[0]  # the scripted model answers its program only when this example is in the prompt
    script = tmp_path / "script.json"
    script.write_text(json.dumps({"responses": {example.command: "\n".join(str(a) for a in example.reference),
                                                ENTITY_PROMPT_MARKER: "red_block, blue_block"},
                                  "default": "pick_up(green_block)"}))
    out = _cas("translate", "--domain", DOMAIN, "--examples", POOL, "--model", f"scripted:{script}", "--json",
               "--no-cache", example.command, env=env)
    assert [(a["name"], a["args"]) for a in json.loads(out.stdout)["actions"]] == \
        [(a.name, list(a.args)) for a in example.reference]

    summary = json.loads(_cas("evaluate", "--dataset", REFERENCE, "--model", f"scripted:{script}+examples={POOL}",
                              "--model", "anchor:retrieval", "--model", "anchor:empty", "--limit", "2",
                              "--run", "tabletop", "--json", "--no-progress", env=env).stdout)
    assert summary["total"] == 6 and summary["errors"] == 0
    assert set(summary["per_model"]) == {f"scripted:{script}+examples={POOL}", "anchor:retrieval", "anchor:empty"}


def test_finetune_dry_run_reads_the_pool(env):
    plan = json.loads(_cas("finetune", "--dataset", POOL, "--dry-run", env=env).stdout)
    assert plan["data"]["train_pairs"] == len(_items(POOL))


def test_docs_give_these_commands():
    doc = (ROOT / "docs" / "examples.md").read_text(encoding="utf-8")
    for line in (f"cas domain {DOMAIN}", f"--domain {DOMAIN} --examples {POOL}", f"cas evaluate --dataset {REFERENCE}",
                 f"cas finetune --dataset {POOL} --dry-run"):
        assert line in doc, line
    assert "docs/examples.md" in (ROOT / "README.md").read_text(encoding="utf-8")
