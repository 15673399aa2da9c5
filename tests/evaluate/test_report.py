"""`cas report`: labels, figure, statistics beside every p, examples, HTML, the start of a resumed run.

The run is real (anchors over real home-reference items, a real SQLite file); the figure is checked
through matplotlib's own texts before saving and through the written PNG."""

import json
import re
from html.parser import HTMLParser

import numpy as np
import pytest

from cas.datasets.registry import load_dataset
from cas.errors import BadInputError
from cas.evaluate.labels import derive, model_labels, parse_labels
from cas.evaluate.report import _bracket_levels, build_figure, read_csv_rows, write_report
from cas.evaluate.runner import EvalConfig, run_evaluation
from cas.evaluate.stats import analyse
from cas.evaluate.store import RunStore
from cas.llm.scripted import ScriptedLLM
from tests.tools import load_tool

ANCHORS = ["anchor:human", "anchor:retrieval", "anchor:empty"]
SCRIPTED = "scripted+mode=finetuned"  # a scripted stand-in beside the anchors: the summary tests it against them


def test_labels_derived_from_specs():
    ft = "smollm2+adapter=smollm2-virtualhome+mode=finetuned"
    assert derive(["smollm2", ft, "anchor:retrieval"]) == {
        "smollm2": "smollm2", ft: "smollm2 +adapter=smollm2-virtualhome +mode=finetuned", "anchor:retrieval": "retrieval"}
    path = "smollm2+adapter=/x/curve/step-000300/adapter.gguf+mode=edit+examples=virtualhome-eup@train-fit"
    other = path.replace("step-000300", "step-000500")
    got = derive([path, path + "+generators=model,retrieval", other, "anchor:empty"])
    # options every model shares drop out, a generic adapter file is named by its folder
    assert got == {path: "smollm2 +adapter=step-000300", path + "+generators=model,retrieval":
                   "smollm2 +adapter=step-000300 +generators=model,retrieval", other: "smollm2 +adapter=step-000500",
                   "anchor:empty": "empty"}
    same = derive(["smollm2", "smollm2+examples=home", "smollm2+examples=home+generators=keywords"])
    assert len(set(same.values())) == 3 and same["smollm2+examples=home"] == "smollm2 +examples=home"
    assert all(len(line) <= 40 for v in derive(["m+examples=" + "x" * 80]).values() for line in v.split(" "))


def test_given_labels_override_and_are_checked():
    assert parse_labels(["smollm2+mode=finetuned=fine-tuned"]) == {"smollm2+mode=finetuned": "fine-tuned"}
    assert model_labels(["smollm2", "anchor:empty"], {"smollm2": "base"}) == {"smollm2": "base", "anchor:empty": "empty"}
    with pytest.raises(BadInputError):
        parse_labels(["no-equals-sign"])
    with pytest.raises(BadInputError, match="not in the run"):
        model_labels(["smollm2"], {"gemma": "g"})


def test_brackets_share_levels_only_when_they_do_not_touch():
    models = ["a", "b", "c", "d"]
    pairs = [{"a": x, "b": y, "p_bonferroni": 0.01} for x, y in (("a", "b"), ("c", "d"), ("b", "c"), ("a", "d"))]
    pairs.append({"a": "a", "b": "c", "p_bonferroni": 0.5})  # not drawn
    levels = _bracket_levels(pairs, models)
    assert ("a", "c") not in levels
    assert levels[("a", "b")] == levels[("c", "d")] == 0  # disjoint: one level
    assert levels[("b", "c")] == 1  # touches both at b and c
    assert levels[("a", "d")] == 2


def _rows(means: dict[str, float], n: int) -> list[dict]:
    rng = np.random.default_rng(1)
    rows = []
    for model, mean in means.items():
        for i in range(n):
            v = mean + rng.normal(0, 0.3)
            rows.append({"model": model, "item_id": f"i{i}", "plan_difference": v, "levenshtein": v,
                         "length_discrepancy": v, "final_state_similarity": v / 10})
    return rows


def _texts(fig) -> list[str]:
    out = [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_xlabel()] + [t.get_text() for t in ax.get_xticklabels()] + [t.get_text() for t in ax.texts]
    for legend in fig.legends:
        out += [t.get_text() for t in legend.get_texts()]
    return out


def test_figure_labels_legend_points_and_brackets_above_the_axis():
    models = ["smollm2", "smollm2+adapter=smollm2-virtualhome+mode=finetuned", "anchor:empty"]
    rows = _rows(dict(zip(models, (2.0, 5.0, 9.0))), 12)
    analysis = analyse(rows, models)
    fig = build_figure(rows, models, analysis)
    texts = _texts(fig)
    assert "Plan difference (lower is better)" in texts and "Final state similarity (higher is better)" in texts
    assert "smollm2\n+adapter=smollm2-virtualhome\n+mode=finetuned" in texts and "empty" in texts
    assert not any("anchor:" in t or len(max(t.splitlines() or [""], key=len)) > 30 for t in texts if "\n+" in t)
    assert {"mean", "median", "one item"} <= set(texts)
    assert texts.count("**") >= 3 * 4  # three pairs apart on every measure, ** each
    data_axes = [ax for ax in fig.axes if ax.axison]
    assert len(data_axes) == 4
    for ax in data_axes:
        assert ax.collections, "12 items: each item's point is drawn"
        low, high = ax.get_ylim()
        values = [r[m] for r in rows for m in ("plan_difference",)]
        if ax.get_title() == "":  # the data axis: its range is the data's, not stretched by the brackets
            assert high < max(values) * 1.2 or high < 2
    bracket_axes = [ax for ax in fig.axes if not ax.axison]
    assert len(bracket_axes) == 4 and all(ax.texts for ax in bracket_axes)
    many = _rows({m: 3.0 for m in models}, 60)
    assert "one item" not in _texts(build_figure(many, models, analyse(many, models)))  # many items: boxes only


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    items = load_dataset("home-reference", limit=5)
    path = tmp / "items.jsonl"
    path.write_text("".join(json.dumps(i.to_dict()) + "\n" for i in items))
    db = str(tmp / "r.db")
    cfg = EvalConfig(dataset=str(path), models=[SCRIPTED, *ANCHORS], run="small", db_path=db,
                     command_line="cas evaluate (test)")
    llms = {SCRIPTED: ScriptedLLM(lambda prompt: "grab(phone)\n")}
    run_evaluation(cfg, progress=False, llms=llms)
    first = json.loads(RunStore(db).require_run("small").info)
    run_evaluation(cfg, progress=False, llms=llms)  # resumed: nothing to do, but the run's info now says so
    paths = write_report("small", tmp / "out", db, labels={"anchor:human": "another person"})
    return paths, first, db, items


def test_report_statistics_examples_and_start(report):
    paths, first, _, items = report
    md = paths["md"].read_text()
    assert f"| started | {first['started']} |" in md and "| resumed | 1 time(s), last at" in md
    assert "Kendall's W" in md and "| p (Bonferroni) | r |" in md
    assert "> **Too few items:** 5 items are too few for significance" in md
    assert "Pairwise, Levenshtein distance ↓:" in md and "Pairwise, levenshtein" not in md
    assert "| Final state similarity ↑ |" in md  # in the Friedman table: titles, not column names
    assert "| another person | `anchor:human` |" in md  # the models table maps labels to specs
    examples = md.split("## Examples")[1].split("## Statistics")[0]
    assert items[0].commands[0] in examples and "| reference |" in examples
    assert examples.count("| another person |") == examples.count("| reference |") >= 3
    analysis = json.loads(paths["json"].read_text())
    assert analysis["labels"]["anchor:human"] == "another person"


class _Tables(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tables, self.where = [], None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.tables.append({"th": []})
        elif tag == "th":
            self.where = "th"
            self.tables[-1]["th"].append("")

    def handle_endtag(self, tag):
        self.where = None if tag == "th" else self.where

    def handle_data(self, data):
        if self.where == "th":
            self.tables[-1]["th"][-1] += data


def test_report_html_tables_have_headers_and_wrap(report):
    html = report[0]["html"].read_text()
    parser = _Tables()
    parser.feed(html)
    assert len(parser.tables) >= 8
    for table in parser.tables:
        assert table["th"] and any(h.strip() for h in table["th"]), table
    assert "overflow-wrap:anywhere" in html and "overflow-x:auto" in html


def test_figure_file_and_redraw_from_csv(report, tmp_path):
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    paths = report[0]
    png = paths["figure"].read_bytes()
    assert png[:4] == b"\x89PNG" and 20_000 < len(png) < 3_000_000
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert 600 < width < 4000 and 400 < height < 4000
    rows = read_csv_rows(paths["csv"])
    stored = json.loads(paths["json"].read_text())["analysis"]
    again = analyse(rows, [SCRIPTED, *ANCHORS], list(stored["tests"]))
    assert again["tests"]["levenshtein"]["pairwise"] == stored["tests"]["levenshtein"]["pairwise"]
    folder = tmp_path / "copy"
    shutil.copytree(paths["md"].parent, folder)
    (folder / "results.png").unlink()
    root = Path(__file__).resolve().parents[2]
    done = subprocess.run([sys.executable, str(root / "tools" / "report_figure.py"), str(folder)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (folder / "results.png").stat().st_size > 20_000


def test_cas_report_label_option_and_warning(report, tmp_path):
    from typer.testing import CliRunner

    from cas.cli import app

    _, _, db, _ = report
    out = CliRunner().invoke(app, ["report", "small", "--out", str(tmp_path / "r"), "--db", db,
                                   "--label", "anchor:retrieval=nearest"])
    assert out.exit_code == 0, out.output
    assert "cas: warning: 5 items are too few" in out.output
    assert "| nearest |" in (tmp_path / "r" / "report.md").read_text()
    bad = CliRunner().invoke(app, ["report", "small", "--out", str(tmp_path / "r"), "--db", db, "--label", "x=y"])
    assert bad.exit_code == 2 and "cas: --label for a model not in the run: x" in bad.output


def test_results_summary_block_has_effect_sizes_and_the_warning(report):
    module = load_tool("results_summary")
    block = module.summary_block("small", report[2])
    assert block.startswith("<!-- summary:small -->\n| model | items | Plan difference ↓ |")
    assert block.endswith("<!-- /summary:small -->")
    assert "anchor:retrieval vs anchor:human" not in block  # anchors are not tested against anchors
    assert re.search(r"- Levenshtein distance ↓: scripted\+mode=finetuned vs anchor:human: mean difference [-+]\d\.\d{3} "
                     r"over 5 items, Bonferroni-corrected Wilcoxon p = [\d.]+, rank-biserial r = ([-+]\d\.\d\d|n/a)", block)
    assert "- Too few items: 5 items are too few for significance" in block


def test_learning_curve_figure_from_the_shipped_manifest(tmp_path):
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    module = load_tool("finetune_curve")
    manifest = json.loads((root / "src/cas/llm/adapters/smollm2-virtualhome-edit/manifest.json").read_text())
    fig = module.build_curve_figure(manifest)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "optimizer step (batch 4)" and ax.get_ylabel() == "cross-entropy per target token"
    assert {t.get_text() for t in ax.get_legend().get_texts()} == {"training loss (10-step mean)", "validation loss (dev split)"}
    assert ax.get_title().startswith("smollm2 LoRA, ")
    module.curve_figure(manifest, tmp_path / "curve.png")
    png = (tmp_path / "curve.png").read_bytes()
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert png[:4] == b"\x89PNG" and 10_000 < len(png) < 1_000_000 and (width, height) == (768, 432)
