#!/usr/bin/env python3
"""Write the figures in docs/data.md from `cas data stats` (so no count there is typed by hand).

The block between `<!-- stats:NAME -->` and `<!-- /stats:NAME -->` is replaced by the output of
`cas data stats NAME` for each dataset named in such a marker.
    .venv/bin/python tools/data_docs.py          # rewrite the blocks
    .venv/bin/python tools/data_docs.py --check  # exit 1 when a block is stale
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from cas.datasets.stats import dataset_stats, format_stats

DOC = Path(__file__).resolve().parents[1] / "docs" / "data.md"
_BLOCK = re.compile(r"(<!-- stats:(?P<name>[^ ]+?) -->\n)(?P<body>.*?)(<!-- /stats:(?P=name) -->)", re.DOTALL)


def render_block(name: str) -> str:
    split = None
    if "@" in name:
        name, split = name.split("@", 1)
    return "```\n$ cas data stats " + name + (f" --split {split}" if split else "") + "\n" + format_stats(dataset_stats(name, split=split)) + "\n```\n"


def refresh(text: str, only=None) -> str:
    def repl(m):
        if only is not None and m.group("name") not in only:
            return m.group(0)
        return m.group(1) + render_block(m.group("name")) + m.group(4)

    return _BLOCK.sub(repl, text)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    text = DOC.read_text(encoding="utf-8")
    new = refresh(text)
    if args.check:
        print("up to date" if new == text else "docs/data.md figures are stale: run tools/data_docs.py")
        return 0 if new == text else 1
    DOC.write_text(new, encoding="utf-8")
    print(f"updated {len(_BLOCK.findall(text))} blocks in {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
