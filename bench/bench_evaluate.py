"""Speed of a whole `cas evaluate` item (answer, simulate both programs, score, store a row).

Prints items per second and seconds per row, median of several runs on fresh databases, for the anchors
(no model: what scoring and storage cost) on the home reference set and on VirtualHome EUP validation
items, and optionally for a model spec (its first run fills the response cache; the second reads it).

    .venv/bin/python bench/bench_evaluate.py [--repeats 3] [--vh-items 20] [--model default --model-items 2]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
import warnings
from pathlib import Path

warnings.filterwarnings("ignore")


def _run(dataset, models, split=None, limit=None, db=None):
    from cas.evaluate.runner import EvalConfig, run_evaluation

    t = time.perf_counter()
    s = run_evaluation(EvalConfig(dataset=dataset, models=models, split=split, limit=limit, run="bench", db_path=db),
                       progress=False)
    return time.perf_counter() - t, s


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--vh-items", type=int, default=20)
    ap.add_argument("--model", default=None)
    ap.add_argument("--model-items", type=int, default=2)
    args = ap.parse_args()
    anchors = ["anchor:retrieval", "anchor:empty"]
    with tempfile.TemporaryDirectory() as tmp:
        for dataset, split, limit in (("home-reference", None, None), ("virtualhome-eup", "validation", args.vh_items)):
            _run(dataset, anchors, split, limit, str(Path(tmp) / f"warm-{dataset}.db"))  # warm-up: load data, parse, ground
            times, rows = [], 0
            for k in range(args.repeats):
                sec, s = _run(dataset, anchors, split, limit, str(Path(tmp) / f"{dataset}-{k}.db"))
                times.append(sec)
                rows = s.total
            med = statistics.median(times)
            items = rows / len(anchors)
            print(f"{dataset:16s} anchors {'+'.join(a.split(':')[1] for a in anchors)}: {rows} rows in {med:.2f} s "
                  f"(median of {args.repeats}): {rows / med:.1f} rows/s, {items / med:.1f} commands/s per model")
        if args.model:
            db = str(Path(tmp) / "model.db")
            first, s = _run("home-reference", [args.model], None, args.model_items, db)
            second, _ = _run("home-reference", [args.model], None, args.model_items, str(Path(tmp) / "model2.db"))
            print(f"home-reference with {args.model}: {s.total} rows, first run {first / s.total:.2f} s/row, "
                  f"again (response cache) {second / s.total:.3f} s/row, x{first / second:.0f}")


if __name__ == "__main__":
    main()
