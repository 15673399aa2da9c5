"""Probe an edit model: shown the item's own program as its only neighbour, does it give it back?

Run: .venv/bin/python tools/copy_probe.py --dataset virtualhome-eup --split dev \
         --model "smollm2+adapter=smollm2-virtualhome-edit+mode=edit" --out docs/finetuning/copy-probe.md

Why: the edit prompt shows the nearest training programs and asks for the command's program. When the
neighbour already is the answer, a good editor copies it. This is a test of the editor, not a setting:
each item's pool is the item alone (its command and reference program), so the retrieval cannot miss and
every difference from the reference is the model's own change. One greedy edit per item
(`candidates=1`, no verifiers), through the same pipeline and post-processing as `cas translate`. The
table (exact copies, mean Levenshtein distance to the program shown, the mean change in length) is
computed here, with the command that made it as its first line; the model's answers are cached like
every other call, so a rerun is free.
"""

from __future__ import annotations

import argparse
import shlex
import statistics
import sys
from pathlib import Path

from cas.actions import levenshtein
from cas.datasets.registry import load_dataset
from cas.domain.load import load_domain
from cas.domain.model import Example
from cas.errors import BadInputError
from cas.llm.registry import get_llm, spec_options
from cas.pipeline.pipeline import Pipeline, config_from_options


def probe(spec: str, items: list, domain) -> dict:
    """The copy figures of one model over `items` (each shown its own reference as the only neighbour)."""
    options = {**spec_options(spec)[1], "candidates": "1"}
    options.pop("examples", None)
    llm = get_llm(spec)
    config = config_from_options(options, None)
    exact, distances, growth, refused = 0, [], [], 0
    for item in items:
        reference = list(item.reference)
        pipeline = Pipeline(domain, llm, config, examples=[Example(item.commands[0], tuple(reference))])
        try:
            actions = pipeline.translate(item.commands[0]).actions
        except BadInputError:  # a command the pipeline refuses (too long), as `cas evaluate` records it
            refused += 1
            continue
        exact += actions == reference
        distances.append(levenshtein(actions, reference))
        growth.append(len(actions) - len(reference))
    return {"items": len(distances), "refused": refused, "exact": exact, "levenshtein": statistics.mean(distances),
            "length_change": statistics.mean(growth)}


def table(rows: dict[str, dict], command: str) -> str:
    lines = [f"`{command}`", "", "| model | items (refused) | exact copies | Levenshtein to the program shown | length change |",
             "|---|---|---|---|---|"]
    for spec, r in rows.items():
        lines.append(f"| `{spec}` | {r['items']} ({r['refused']}) | {r['exact']} ({r['exact'] / r['items']:.1%}) | {r['levenshtein']:.3f} "
                     f"| {r['length_change']:+.3f} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--dataset", required=True)
    parser.add_argument("--split", default="")
    parser.add_argument("--model", action="append", required=True, help="an edit model spec (repeatable)")
    parser.add_argument("--limit", type=int, default=None, help="the first N items only")
    parser.add_argument("--out", type=Path, default=None, help="write the table here (else print it)")
    args = parser.parse_args(argv)
    items = [it for it in load_dataset(args.dataset, args.split or None) if it.commands and it.reference][: args.limit]
    if not items:
        parser.error(f"no item of {args.dataset} {args.split} has a command and a reference program")
    domain = load_domain(items[0].domain)
    rows = {spec: probe(spec, items, domain) for spec in args.model}
    text = table(rows, "python tools/copy_probe.py " + shlex.join(sys.argv[1:] if argv is None else argv))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text, encoding="utf-8")
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
