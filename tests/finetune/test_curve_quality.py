"""tools/curve_quality.py: the curve's points, and its table computed from a real run's stored rows."""

import json

from cas.datasets.registry import load_dataset
from cas.evaluate.runner import EvalConfig, run_evaluation
from cas.evaluate.stats import recall_and_exact
from cas.evaluate.store import RunStore
from cas.llm.scripted import ScriptedLLM
from tests.tools import load_tool


def _tool():
    return load_tool("curve_quality")


def test_curve_points_are_the_snapshots_then_the_final_adapter(tmp_path):
    tool = _tool()
    (tmp_path / "manifest.json").write_text(json.dumps({"steps": 150, "losses": {}}))
    for step in (100, 50):
        (tmp_path / "curve" / f"step-{step:06d}").mkdir(parents=True)
    (tmp_path / "curve" / "notes.txt").write_text("not a snapshot")
    points = tool.curve_points(tmp_path)
    assert [s for s, _ in points] == [50, 100, 150]
    assert points[-1][1] == tmp_path and points[0][1].name == "step-000050"


def test_quality_table_is_computed_from_the_stored_rows(tmp_path):
    tool = _tool()
    items = load_dataset("home-reference", limit=3)
    data = tmp_path / "items.jsonl"
    data.write_text("".join(json.dumps(i.to_dict()) + "\n" for i in items))
    db = str(tmp_path / "q.db")
    good, bad = "scripted+mode=finetuned+shots=1", "scripted+mode=finetuned+shots=2"
    llms = {good: ScriptedLLM(lambda p: "approach(roommate)\n"), bad: ScriptedLLM(lambda p: "vacuum(garage)\n")}
    run_evaluation(EvalConfig(dataset=str(data), models=[good, bad], run="curve", db_path=db), progress=False,
                   llms=llms)
    table = tool.quality_rows("curve", {50: bad, 100: good}, db)
    rows = RunStore(db).results(RunStore(db).require_run("curve").id)
    expected = recall_and_exact(rows)
    assert [r["step"] for r in table] == [50, 100] and all(r["items"] == 3 for r in table)
    assert table[1]["recall"] == expected[good][0] and table[0]["recall"] == expected[bad][0]
    assert table[1]["recall"] > table[0]["recall"] == 0  # the roommate is in the references, the garage is not
    text = tool.quality_table(table, {50: 0.5, 100: 0.25}, "python tools/curve_quality.py X")
    assert text.startswith("Made with `python tools/curve_quality.py X`.")
    assert "| 100 | 0.250 | 3 |" in text
    tool.quality_figure(table, {50: 0.5, 100: 0.25}, "t", tmp_path / "q.png")
    assert (tmp_path / "q.png").stat().st_size > 10_000
