"""A user's corrections round-trip through the real CLI, each step its own `python -m cas` process:
programs saved in the editor's store (real SQLite) -> `cas data export edits` -> `cas finetune --dataset
FILE --dry-run` (the data a run would train on; no training) -> `cas evaluate --dataset FILE` with the
retrieval anchor and a scripted model that retrieves from the same file (`+examples=FILE`) ->
`cas translate --examples FILE`, whose scripted model answers only when the user's example is in the
prompt. The commands are the ones docs/data.md gives."""

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

from cas.actions import Action
from cas.pipeline.scripted import ENTITY_PROMPT_MARKER
from cas.web.store import create_program

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = "Please run the vacuum over the hallway rug"  # a command only the user's file holds


def _cas(*args, env):
    done = subprocess.run([sys.executable, "-m", "cas", *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    return done


def test_corrections_export_finetune_evaluate_and_translate(tmp_path):
    db = tmp_path / "cas.db"
    env = {**os.environ, "CAS_HOME": str(tmp_path / "home"), "CAS_DB": str(db), "PYTHONWARNINGS": "ignore"}
    create_program("Bring me a soda", "home", [Action("grab", ("soda",))],
                   [Action("grab", ("soda",)), Action("deliver", ("soda", "user"))], db_path=db,
                   edits=[{"kind": "add", "actions": [{"name": "grab", "args": ["soda"]}]}])
    create_program(EXAMPLE, "home", [Action("say", ("vacuum",))], [Action("vacuum", ("hallway",))], db_path=db)
    create_program("Turn off the bedroom lamp", "home", [Action("deactivate", ("bedroom_lamp",))],
                   [Action("deactivate", ("bedroom_lamp",))], db_path=db)

    corrections = tmp_path / "corrections.jsonl"
    done = _cas("data", "export", "edits", "--out", str(corrections), env=env)
    assert done.stderr.strip() == f"wrote 3 items to {corrections}"
    records = [json.loads(line) for line in corrections.read_text().splitlines()]
    assert [r["reference"] for r in records] == [["grab(soda)", "deliver(soda, user)"], ["vacuum(hallway)"],
                                                 ["deactivate(bedroom_lamp)"]]
    assert {r["format"] for r in records} == {"cas-items/1"} and {r["source"] for r in records} == {"editor"}

    plan = json.loads(_cas("finetune", "--dataset", str(corrections), "--dry-run", env=env).stdout)
    assert plan["data"]["train_pairs"] == 3 and plan["data"]["validation_pairs"] == 0
    assert plan["data"]["dataset_sha256"] == hashlib.sha256(corrections.read_bytes()).hexdigest()  # in the manifest too
    first = plan["data"]["first_example"]
    assert first["target"] == "grab(soda)\ndeliver(soda, user)\n\n" and "Bring me a soda" in first["prompt"]

    script = tmp_path / "script.json"
    script.write_text(json.dumps({"responses": {EXAMPLE: "vacuum(hallway)", ENTITY_PROMPT_MARKER: "hallway"},
                                  "default": "grab(soda)"}))
    summary = json.loads(_cas("evaluate", "--dataset", str(corrections), "--model", "anchor:retrieval",
                              "--model", f"scripted:{script}", "--run", "mine",
                              "--db", str(tmp_path / "eval.db"), "--json", "--no-progress", env=env).stdout)
    assert summary["total"] == 6 and summary["errors"] == 0 and summary["added"] == 6
    assert {m: v["items"] for m, v in summary["per_model"].items()} == {"anchor:retrieval": 3, f"scripted:{script}": 3}
    # the file as its own pool would hand each command its own answer: refused, with the way out
    refused = subprocess.run([sys.executable, "-m", "cas", "evaluate", "--dataset", str(corrections), "--model",
                              f"scripted:{script}+examples={corrections}", "--run", "self", "--db", str(tmp_path / "eval.db"),
                              "--no-progress"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert refused.returncode == 2 and "holds 3 of the 3 items" in refused.stderr and "Traceback" not in refused.stderr

    def translate(*options):
        out = _cas("translate", "Vacuum the hallway rug", "--model", f"scripted:{script}", "--json", "--no-cache",
                   *options, env=env)
        return [a["name"] for a in json.loads(out.stdout)["actions"]]

    assert translate("--examples", str(corrections)) == ["vacuum"]  # the user's example was in the prompt
    assert translate() == ["grab"]  # the domain's own examples: it was not


def test_docs_give_these_commands():
    docs = (ROOT / "docs" / "data.md").read_text(encoding="utf-8")
    for line in ("cas data export edits --out corrections.jsonl", "cas finetune --dataset corrections.jsonl --dry-run",
                 "cas evaluate --dataset corrections.jsonl --model anchor:retrieval --model default --run mine",
                 'cas translate --examples corrections.jsonl "Vacuum the hallway rug"', '"format": "cas-items/1"'):
        assert line in docs, line
