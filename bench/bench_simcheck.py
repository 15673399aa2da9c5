#!/usr/bin/env python3
"""CAS's simulation against VirtualHome's evolving-graph simulator: the full figures (issue 14).

Reads the simulator's 518 programs and their recorded initial and final scene graphs from the installed
`eai-eval` wheel (bin/setup installs it: `pip install --no-deps eai-eval==1.0.5`; nothing of it is in
the repository), replays each with CAS (cas.evaluate.simcheck) from the simulator's initial graph and from the dataset's own initial
state, and prints per-kind precision and recall of the changed facts, then the Spearman correlation of
final-state similarity (CAS vs the same formula on the simulator's states) over same-title pairs.

    PYTHONPATH=src nice .venv/bin/python bench/bench_simcheck.py [--limit N] [--per-title K]
"""

from __future__ import annotations

import argparse
import sys
import time

from scipy.stats import spearmanr

from cas.domain.load import load_domain
from cas.evaluate import simcheck


def kinds_table(replays, signs: str = "+-") -> str:
    rows = [f"  {'kind':12s} {'precision':>9s} {'recall':>7s} {'both':>6s} {'cas':>6s} {'sim':>6s}"]
    for kind, a in sorted(simcheck.agreement(replays, signs).items(), key=lambda kv: (kv[0] == "all", kv[0])):
        rows.append(f"  {kind:12s} {a.precision:9.3f} {a.recall:7.3f} {a.both:6d} {a.cas:6d} {a.ref:6d}")
    return "\n".join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=None, help="first N programs only")
    parser.add_argument("--per-title", type=int, default=8, help="pairs per title for the rank agreement")
    args = parser.parse_args()
    programs = simcheck.load_sim_programs()[: args.limit]
    if not programs:
        print("eai-eval is not installed: pip install --no-deps eai-eval==1.0.5 (bin/setup does)", file=sys.stderr)
        return 2
    domain = load_domain("virtualhome")
    pairs = simcheck.same_title_pairs(programs, args.per_title)
    for start in ("simulator", "dataset"):
        t = time.perf_counter()
        replays = [simcheck.replay(p, domain, start) for p in programs]
        exact = sum(r.changes("ref") == r.changes("cas") for r in replays)
        print(f"start: {start} ({len(replays)} programs, {exact} agree exactly, {time.perf_counter() - t:.0f} s)")
        print(kinds_table(replays))
        for sign, what in (("+", "added"), ("-", "removed")):
            a = simcheck.agreement(replays, sign)["all"]
            print(f"  {what} facts only: precision {a.precision:.3f} recall {a.recall:.3f} ({a.ref} in the simulator)")
        t = time.perf_counter()
        scored = [simcheck.pair_similarity(a, b, domain, start) for a, b in pairs]
        scored = [(c, s) for c, s in scored if c is not None and s is not None]
        rho = spearmanr([c for c, _ in scored], [s for _, s in scored]).statistic if len(scored) > 2 else float("nan")
        print(f"  final-state similarity, same-title pairs: Spearman {rho:.3f} over {len(scored)} pairs "
              f"({len(pairs) - len(scored)} undefined; {time.perf_counter() - t:.0f} s)\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
