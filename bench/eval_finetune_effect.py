#!/usr/bin/env python3
"""The measured effect of a fine-tuned adapter: the evaluation (`cas.evaluate`) of the embedded model
without it (pretrained-mode prompt), with it (fine-tuned-mode prompt), and the anchors, in one table.

    .venv/bin/python bench/eval_finetune_effect.py ADAPTER.gguf [--dataset virtualhome-eup] [--split validation]
        [--limit 30] [--model smollm2] [--run-prefix ft-effect]

Two evaluation runs (the evaluation's mode is per run): `<prefix>-base` with the base model and the anchors,
`<prefix>-adapter` with the adapter. Both are stored, so `cas evaluate report RUN --out DIR` gives the full
reports. Prints a markdown table of the per-model means (docs/finetuning.md has one).
"""

from __future__ import annotations

import argparse
import sys


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("adapter")
    ap.add_argument("--dataset", default="virtualhome-eup")
    ap.add_argument("--split", default="validation")
    ap.add_argument("--limit", type=int, default=30)
    ap.add_argument("--model", default="smollm2")
    ap.add_argument("--anchors", default="anchor:retrieval,anchor:empty")
    ap.add_argument("--run-prefix", default="ft-effect")
    args = ap.parse_args()

    from cas.evaluate.runner import EvalConfig, run_evaluation
    from cas.llm.registry import get_llm

    label = f"{args.model}+lora"
    anchors = [a for a in args.anchors.split(",") if a]
    base = run_evaluation(EvalConfig(dataset=args.dataset, split=args.split, limit=args.limit,
                                     models=[args.model, *anchors], mode="pretrained",
                                     run=f"{args.run_prefix}-base"), progress=False)
    tuned = run_evaluation(EvalConfig(dataset=args.dataset, split=args.split, limit=args.limit, models=[label],
                                      mode="finetuned", run=f"{args.run_prefix}-adapter"),
                           progress=False, llms={label: get_llm(args.model, adapter=args.adapter)})
    rows = {**{f"{k} (pretrained prompt)" if k == args.model else k: v for k, v in base.per_model.items()},
            f"{args.model} + adapter (fine-tuned prompt)": tuned.per_model[label]}
    measures = ("plan_difference", "levenshtein", "final_state_similarity", "length_discrepancy")
    print(f"{args.dataset} {args.split}, first {args.limit} items; runs {base.run}, {tuned.run}\n")
    print("| model | items | errors | " + " | ".join(measures) + " |")
    print("|---|---|---|" + "---|" * len(measures))
    for name, m in rows.items():
        cells = ["-" if m.get(k) is None else f"{m[k]:.3f}" for k in measures]
        print(f"| {name} | {m['items']} | {m['errors']} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
