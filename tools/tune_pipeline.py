"""Choose the pipeline's defaults on a development set, and write the table to docs/pipeline-settings.md.

Run: .venv/bin/python tools/tune_pipeline.py [--dataset virtualhome-home] [--split train] [--limit 25]

The development set is VirtualHome programs mapped into the home domain, training split: never the home
reference set or a validation split, which report quality (docs/results.md). Each variant changes one
setting of the default; the measures are the evaluation's own (`cas.evaluate.metrics.score_pair`), averaged
over the items. Responses are cached, so a rerun costs nothing and gives the same table.
"""

from __future__ import annotations

import argparse
import shlex
import statistics
import sys
from dataclasses import replace
from pathlib import Path

from cas.datasets.registry import load_dataset
from cas.domain.load import load_domain
from cas.evaluate.metrics import score_pair
from cas.llm.registry import get_llm
from cas.pipeline.pipeline import Pipeline, PipelineConfig

DEFAULT = PipelineConfig()
VARIANTS: list[tuple[str, str, dict]] = [
    ("default", "smollm2", {}),
    ("no grammar (free decoding)", "smollm2", {"constrained": False}),
    ("3 worked examples", "smollm2", {"shots": 3}),
    ("no worked examples", "smollm2", {"shots": 0}),
    ("grammar keeps actions the entities cannot fill", "smollm2", {"strict_entities": False}),
    ("speech not limited to the command's words", "smollm2", {"speech_from_command": False}),
    ("entities from the model and the command", "smollm2", {"entities": "both"}),
    ("Gemma 3 270M base instead of SmolLM2", "gemma3-270m", {}),
]
MEASURES = ("levenshtein", "plan_difference", "length_discrepancy", "final_state_similarity")


def mean(values) -> float | None:
    values = [v for v in values if v is not None]
    return statistics.mean(values) if values else None


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--dataset", default="virtualhome-home")
    parser.add_argument("--split", default="train")
    parser.add_argument("--limit", type=int, default=25)
    parser.add_argument("--out", default="docs/pipeline-settings.md")
    args = parser.parse_args()
    items = load_dataset(args.dataset, split=args.split, limit=args.limit)
    domain = load_domain(items[0].domain)
    rows = []
    empty = [score_pair(domain, it.reference, [], it.initial_state) for it in items]
    rows.append(("empty program (the floor)", "-", {m: mean(s[m] for s in empty) for m in MEASURES}, 0))
    for label, model, change in VARIANTS:
        pipeline = Pipeline(domain, get_llm(model), replace(DEFAULT, **change))
        scores, n_empty = [], 0
        for it in items:
            result = pipeline.translate(it.commands[0])
            n_empty += not result.actions
            scores.append(score_pair(domain, it.reference, result.actions, it.initial_state))
        rows.append((label, model, {m: mean(s[m] for s in scores) for m in MEASURES}, n_empty))
        print(label, rows[-1][2], file=sys.stderr, flush=True)
    write(Path(args.out), args, rows, len(items))


def write(path: Path, args, rows, n: int) -> None:
    fmt = lambda v: "-" if v is None else f"{v:.2f}"  # noqa: E731
    command = "python tools/tune_pipeline.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    lines = [
        f"Written by `{command.strip()}` (development set: `{args.dataset}`, split `{args.split}`, first "
        f"{n} items, one command each; home domain). Each row changes one setting of the default "
        f"`PipelineConfig()`: {DEFAULT}. Lower is better for the distances, higher for final-state similarity.",
        "",
        "| variant | model | Levenshtein | plan difference | length discrepancy | final-state similarity | empty outputs |",
        "|---|---|---|---|---|---|---|",
    ]
    for label, model, means, n_empty in rows:
        lines.append(f"| {label} | {model} | " + " | ".join(fmt(means[m]) for m in MEASURES) + f" | {n_empty}/{n} |")
    lines += ["", "Read each row against the default row and the empty program's floor. With this few items a "
              "difference of a few tenths is within noise; the defaults were chosen where the distances were "
              "lowest. The quality figures on held-out data are in docs/results.md."]
    path.write_text(with_block(path, "\n".join(lines)), encoding="utf-8")
    print(f"wrote {path}", file=sys.stderr)


BEGIN, END = "<!-- tune-pipeline -->", "<!-- /tune-pipeline -->"


def with_block(path: Path, block: str) -> str:
    """The document with its tune-pipeline block replaced by `block`. Why a block: the rest of the
    document holds the other measured settings (written by results_summary.py) and their prose, which a
    rerun of this table must not erase. A new document gets a title and the block."""
    wrapped = f"{BEGIN}\n{block}\n{END}"
    if not path.exists():
        return f"# Pipeline settings, measured\n\n{wrapped}\n"
    text = path.read_text(encoding="utf-8")
    start, end = text.find(BEGIN), text.find(END)
    if start < 0 or end < start:
        raise SystemExit(f"{path} has no {BEGIN} ... {END} block to replace; add the two markers where the table goes")
    return text[:start] + wrapped + text[end + len(END):]


if __name__ == "__main__":
    main()
