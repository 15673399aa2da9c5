"""Speed of the final-state measure and of the editor's check, and agreement with Fast Downward.

Prints, measured in this one run on this machine:
- final-state similarity pairs per second: the library path (grounded problem reused, plans cached by
  (state, action)) against the naive path (ground again and plan afresh for every pair), and the ratio;
- the same pairs with Fast Downward as the planner (a process per fill-in) on a few pairs, and the ratio;
- `check_program` latency on an 8-step home program after warm-up (the editor's call; target < 0.3 s);
- agreement: for every fill-in Fast Downward also planned, whether the plan length and the final state
  match the in-process search.

    .venv/bin/python bench/bench_state.py [--pairs 60] [--fd-pairs 3] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import time
import warnings

warnings.filterwarnings("ignore")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=60)
    ap.add_argument("--fd-pairs", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    from cas.actions import parse_sequence
    from cas.datasets.registry import load_dataset
    from cas.domain.load import load_domain
    from cas.evaluate.metrics import state_similarity
    from cas.sim.state import Simulator

    home = load_domain("home")
    items = load_dataset("home-reference")
    refs = [list(i.reference) for i in items]
    pairs = [(refs[i], refs[(i * 7 + 3) % len(refs)]) for i in range(min(args.pairs, len(refs)))]

    def fss(sim, a, b):
        ra, rb = sim.simulate(a), sim.simulate(b)
        return state_similarity(ra.initial, ra.final, rb.final)

    t = time.perf_counter()
    lib = Simulator(home)
    lib.grounded(lib.initial_facts()[0])
    print(f"parse + ground the home domain once: {time.perf_counter() - t:.2f} s "
          f"({len(lib.grounded(lib.initial_facts()[0])[0].actions)} ground actions)")

    def run_library():
        for a, b in pairs:
            fss(lib, a, b)

    def run_naive():
        for a, b in pairs:
            sim = Simulator(home, cache=False)  # grounds again, plans afresh
            fss(sim, a, b)

    run_library()  # warm-up: fills the plan cache as a long evaluation would
    lib_t = statistics.median(_time(run_library) for _ in range(args.repeats))
    naive_t = statistics.median(_time(run_naive) for _ in range(max(1, args.repeats - 1)))
    n = len(pairs)
    print(f"final-state similarity, {n} pairs: library {n / lib_t:8.1f} pairs/s   naive {n / naive_t:8.2f} pairs/s   "
          f"speed-up x{naive_t / lib_t:.0f}")
    cold = Simulator(home)
    cold.grounded(cold.initial_facts()[0])
    cold_t = _time(lambda: [fss(cold, a, b) for a, b in pairs])
    print(f"  grounded once, empty plan cache: {n / cold_t:8.1f} pairs/s (speed-up from the cache x{cold_t / lib_t:.1f}, "
          f"from reusing the grounding x{naive_t / cold_t:.1f})")

    fd = Simulator(home, planner="fast-downward", cache=False)
    fd.grounded(fd.initial_facts()[0])
    needs = lambda prog: any(s.status == "needs_steps" for s in lib.simulate(prog).steps)  # noqa: E731
    sub = [(a, b) for a, b in pairs if needs(a) or needs(b)][: args.fd_pairs]
    fd_t = _time(lambda: [fss(fd, a, b) for a, b in sub])
    own = Simulator(home, cache=False)
    own.grounded(own.initial_facts()[0])
    own_t = _time(lambda: [fss(own, a, b) for a, b in sub])
    print(f"Fast Downward (fast-downward-opt, a process per fill-in), {len(sub)} pairs: {len(sub) / fd_t:.3f} pairs/s; "
          f"in-process search on the same pairs {len(sub) / own_t:.1f} pairs/s, x{fd_t / own_t:.0f}")

    same_len = same_state = fills = 0
    differ: set = set()
    for a, b in sub:
        for prog in (a, b):
            r_fd, r_own = fd.simulate(prog), own.simulate(prog)
            for s_fd, s_own in zip(r_fd.steps, r_own.steps):
                if s_fd.status == "needs_steps" or s_own.status == "needs_steps":
                    fills += 1
                    same_len += len(s_fd.implied) == len(s_own.implied)
            same_state += r_fd.final == r_own.final
            differ |= r_fd.final ^ r_own.final
    print(f"agreement on {fills} fill-ins: same plan length {same_len}/{fills}; "
          f"same final state {same_state}/{2 * len(sub)} programs")
    if differ:
        print(f"  facts that differ (equal-length plans, another choice): {sorted(differ)[:6]}")

    prog = parse_sequence('move_to(entrance) grab(mail) place(mail, table) activate(living_room_lamp) '
                          'approach(guest_1) say("Welcome!") grab(soda) deliver(soda, user)')
    from cas.sim.state import check_program

    check_program(home, prog)  # warm-up (parse, ground)
    edits = [prog[:k] + prog[k + 1:] for k in range(len(prog))]  # the editor re-checks after each deletion
    first = statistics.median(_time(lambda e=e: check_program(home, e)) for e in edits)
    again = statistics.median(_time(lambda: check_program(home, prog)) for _ in range(5))
    print(f"check_program, 8 steps, after warm-up: new edit {first * 1000:.1f} ms (median of {len(edits)}), "
          f"repeated {again * 1000:.2f} ms (target < 300 ms)")


def _time(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
