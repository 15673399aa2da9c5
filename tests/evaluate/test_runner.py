import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cas.datasets.registry import load_dataset
from cas.evaluate.runner import EvalConfig, run_evaluation
from cas.evaluate.store import RunStore

ROOT = Path(__file__).resolve().parents[2]


def _jsonl(tmp_path, n=None, extra=(), commands=None):
    from dataclasses import replace

    path = tmp_path / "items.jsonl"
    items = load_dataset("home-reference", limit=n)
    if commands is not None:
        items = [replace(i, commands=i.commands[:commands]) for i in items]
    lines = [json.dumps(i.to_dict()) for i in items] + [json.dumps(e) for e in extra]
    path.write_text("\n".join(lines) + "\n")
    return path, items


def test_bad_items_are_recorded_not_fatal(tmp_path):
    bad = {"id": "bad-1", "title": "Nothing", "domain": "home", "commands": ["do nothing"], "reference": []}
    path, items = _jsonl(tmp_path, 3, [bad])
    db = tmp_path / "e.db"
    cfg = EvalConfig(dataset=str(path), models=["anchor:retrieval", "anchor:human", "anchor:empty"], run="r", db_path=str(db))
    summary = run_evaluation(cfg, progress=False)
    rows = RunStore(db).results(RunStore(db).require_run("r").id)
    n_cmds = sum(len(i.commands) for i in items) + 1
    assert summary.total == len(rows) == 3 * n_cmds
    bad_rows = [r for r in rows if r["item_id"] == "bad-1"]
    assert all(r["error"] for r in bad_rows)
    assert any("empty reference" in r["error"] for r in bad_rows)
    ok = [r for r in rows if r["model"] == "anchor:empty" and not r["error"]]
    assert ok and all(r["levenshtein"] is not None for r in ok)
    # a second call resumes: nothing new, nothing duplicated
    again = run_evaluation(cfg, progress=False)
    assert again.added == 0 and again.done_before == again.total


def _count(db):
    try:
        with sqlite3.connect(db, timeout=5) as con:
            return con.execute("select count(*), count(distinct item_id||model||command_index) from eval_results").fetchone()
    except sqlite3.OperationalError:
        return (0, 0)


def _as_in_a_terminal() -> None:
    """The child takes Ctrl-C as a command run from a terminal does. A test suite started in the
    background (`nohup ... &`, some CI runners) begins with SIGINT ignored, every child inherits that,
    and Python then installs no KeyboardInterrupt handler: the run would finish instead of stopping."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_resume_after_sigint_and_sigkill(tmp_path):
    path, items = _jsonl(tmp_path)
    db = tmp_path / "kill.db"
    models = ["anchor:retrieval", "anchor:human", "anchor:empty"]
    total = len(models) * sum(len(i.commands) for i in items)
    cmd = [sys.executable, "-c", "from cas.cli import main; main()", "evaluate", "--dataset", str(path), "--run", "k", "--db", str(db), "--no-progress"]
    for m in models:
        cmd += ["--model", m]
    env = {**os.environ, "CAS_HOME": str(tmp_path / "home"), "PYTHONWARNINGS": "ignore"}
    for sig, threshold in ((signal.SIGINT, 5), (signal.SIGKILL, 40)):
        proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                preexec_fn=_as_in_a_terminal)
        deadline = time.time() + 120
        while _count(db)[0] < threshold and time.time() < deadline and proc.poll() is None:
            time.sleep(0.02)
        before = _count(db)[0]
        proc.send_signal(sig)
        proc.wait(timeout=60)
        assert before < total, "the run finished before it could be killed"
        assert proc.returncode != 0
    stopped = _count(db)
    assert 0 < stopped[0] < total
    done = subprocess.run(cmd + ["--json"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    final = _count(db)
    assert final == (total, total)
    assert summary["done_before"] + summary["added"] == total
    assert summary["done_before"] >= stopped[0] - 0  # everything stored before the kill was kept


@pytest.mark.model
def test_report_end_to_end_with_the_embedded_model(tmp_path):
    from cas.evaluate.report import write_report

    path, items = _jsonl(tmp_path, 2, commands=1)  # two model calls each: kept short on purpose
    db = str(tmp_path / "m.db")
    cfg = EvalConfig(dataset=str(path), models=["default", "anchor:retrieval", "anchor:empty"], run="m", db_path=db,
                     command_line="cas evaluate (test)")
    summary = run_evaluation(cfg, progress=False)
    assert summary.errors == 0
    rows = RunStore(db).results(RunStore(db).require_run("m").id)
    model_rows = [r for r in rows if r["model"] == "default"]
    assert len(model_rows) == sum(len(i.commands) for i in items)
    assert all(r["raw"].get("translation") is not None for r in model_rows)
    paths = write_report("m", tmp_path / "rep", db)
    md = paths["md"].read_text()
    for want in ("cas evaluate (test)", "code version", "sha256", "Friedman", "Levenshtein", "anchor:retrieval"):
        assert want in md
    info = json.loads(paths["json"].read_text())["info"]
    sha = [m for m in info["models"] if m["spec"] == "default"][0]["sha256"]
    assert sha and sha in md
    assert paths["figure"].stat().st_size > 10_000 and paths["figure"].read_bytes()[:4] == b"\x89PNG"
    assert "<table>" in paths["html"].read_text()
    lines = paths["csv"].read_text().splitlines()
    assert len(lines) == 1 + len(rows)


def test_concurrency_with_a_scripted_http_like_backend(tmp_path):
    import threading

    from cas.llm.scripted import ScriptedLLM

    state = {"now": 0, "max": 0}
    lock = threading.Lock()

    def answer(prompt):
        with lock:
            state["now"] += 1
            state["max"] = max(state["max"], state["now"])
        time.sleep(0.2)
        with lock:
            state["now"] -= 1
        return "move_to(kitchen)\ngrab(soda)\ndeliver(soda, user)\n"

    llm = ScriptedLLM(answer)
    llm.concurrent = True  # as an HTTP backend is
    path, items = _jsonl(tmp_path, 4)
    db = str(tmp_path / "c.db")
    cfg = EvalConfig(dataset=str(path), models=["scripted"], run="c", concurrency=4, db_path=db)
    summary = run_evaluation(cfg, progress=False, llms={"scripted": llm})
    rows = RunStore(db).results(RunStore(db).require_run("c").id)
    assert summary.added == len(rows) == sum(len(i.commands) for i in items)
    assert state["max"] >= 2  # calls overlapped
    assert all(not r["error"] for r in rows)
    assert all("translation" in r["raw"] for r in rows)
    assert all(r["levenshtein"] is not None for r in rows)


def test_one_run_compares_prompt_modes_per_model(tmp_path):
    """`SPEC+mode=finetuned` gives that model the fine-tuned prompt while the others keep the run's mode."""
    from cas.llm.scripted import ScriptedLLM

    path, _ = _jsonl(tmp_path, 1, commands=1)
    base, tuned = ScriptedLLM(["grab(apple)"]), ScriptedLLM(["grab(apple)"])
    cfg = EvalConfig(dataset=str(path), models=["s1", "s2+mode=finetuned"], run="modes", db_path=str(tmp_path / "m.db"))
    run_evaluation(cfg, progress=False, llms={"s1": base, "s2+mode=finetuned": tuned})
    assert "The actions available to you are" in base.prompts[-1]
    assert "The actions available to you are" not in tuned.prompts[-1]


def test_a_model_whose_example_pool_holds_the_evaluated_items_is_refused(tmp_path, caplog):
    """Evaluating a split the model's pool contains (dev inside train) scores copying the answer: refused
    before any model loads, with the way out; a few items in both (duplicates in the data) only warn."""
    from cas.errors import BadInputError
    from cas.llm.scripted import ScriptedLLM

    path, items = _jsonl(tmp_path, 6)
    db = str(tmp_path / "e.db")
    spec = f"smollm2+examples={path}"
    with pytest.raises(BadInputError, match=r"holds 6 of the 6 items.*copying the answer.*train-fit"):
        run_evaluation(EvalConfig(dataset=str(path), models=[spec], run="r", db_path=db), progress=False,
                       llms={spec: ScriptedLLM(lambda prompt: "move_to(kitchen)\n")})
    assert RunStore(db).get_run("r") is None  # nothing stored

    pool = tmp_path / "pool.jsonl"  # one evaluated item among other programs
    other = load_dataset("virtualhome-home", split="train", limit=5)
    pool.write_text("\n".join(json.dumps(i.to_dict()) for i in [*other, items[0]]) + "\n")
    spec = f"smollm2+examples={pool}"
    with caplog.at_level("WARNING", logger="cas.evaluate.runner"):
        summary = run_evaluation(EvalConfig(dataset=str(path), models=[spec], run="ok", db_path=db, limit=2),
                                 progress=False, llms={spec: ScriptedLLM(lambda prompt: "move_to(kitchen)\n")})
    assert summary.added > 0
    assert "1 of the 2 items are also in the example pool" in caplog.text


def test_a_stored_answer_says_which_steps_the_repairs_put_in(tmp_path):
    """"Tell my roommate she has a package and open the door" answered with the speech alone: the
    left-out part's steps are put in by `+clauses`, and the stored row says they were, by repair."""
    item = {"id": "t-1", "title": "Package", "domain": "home", "commands": ["Tell my roommate she has a package and open the front door"],
            "reference": ["approach(roommate)", 'say("You have a package.")', "open(front_door)"]}
    path = tmp_path / "items.jsonl"
    path.write_text(json.dumps(item) + "\n")
    script = tmp_path / "script.json"
    # the whole command's prompt gets the speech alone; the left-out part's own prompt, the opening
    script.write_text(json.dumps({"responses": {"a package and open": 'approach(roommate)\nsay("you have a package")'},
                                  "default": "open(front_door)"}))
    db = tmp_path / "e.db"
    run_evaluation(EvalConfig(dataset=str(path), models=[f"scripted:{script}+clauses=on"], run="r", db_path=str(db)),
                   progress=False)
    row = RunStore(db).results(RunStore(db).require_run("r").id)[0]
    assert "open(front_door)" in row["actions"]
    assert row["details"]["added"]["clauses_added"] == ["open(front_door)"]
    assert "completed" not in row["details"]["added"]  # only the repairs that put something in
