"""Latency of `cas translate` with the embedded default model, per stage, and the raw engine's speed.

Run: .venv/bin/python bench/bench_translate.py [--repeats 3] [--model default]
Prints the median per-stage and total latency per command (model loaded first, cache off), the raw
engine's decode tokens/s on the same prompts in the same run, and the pipeline's overhead as a ratio
of total time to pure generation time. Target (issue 2): median total under 1.5 s on 2 CPU cores.
"""

from __future__ import annotations

import argparse
import statistics
import time

from cas.domain.load import load_domain
from cas.llm.base import GenerationParams
from cas.llm.registry import get_llm
from cas.pipeline.pipeline import Pipeline, PipelineConfig

COMMANDS = [
    "Find your roommate and tell them they have a phone call",
    "Get the mail and put it on the kitchen counter",
    "Vacuum the living room",
    "Turn off the bedroom lamp",
    "Bring an apple to my nephew",
    "Tell the guests the story of Cinderella",
    "Wipe the coffee table",
    "Patrol the house",
]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--model", default="default")
    parser.add_argument("--free", action="store_true", help="without the grammar")
    args = parser.parse_args()
    domain = load_domain("home")
    llm = get_llm(args.model, use_cache=False)
    pipeline = Pipeline(domain, llm, PipelineConfig(constrained=not args.free))
    pipeline.translate("warm up the model")  # load once
    stages: dict[str, list[float]] = {"entities": [], "translation": [], "postprocess": [], "total": []}
    gen_seconds, gen_tokens = 0.0, 0
    for _ in range(args.repeats):
        for command in COMMANDS:
            result = pipeline.translate(command)
            for key in stages:
                stages[key].append(result.timings[key])
    # raw engine, same run: plain generation of 64 tokens on the same commands, no grammar
    for command in COMMANDS:
        start = time.perf_counter()
        out = llm.complete(command, GenerationParams(max_tokens=64))
        gen_seconds += time.perf_counter() - start
        gen_tokens += int(out.info.get("usage", {}).get("completion_tokens", 0))
    print(f"model: {llm.model_id}  commands: {len(COMMANDS)}  repeats: {args.repeats}  grammar: {not args.free}")
    for key, values in stages.items():
        print(f"  {key:12s} median {statistics.median(values):.3f} s   max {max(values):.3f} s")
    tok_s = gen_tokens / gen_seconds if gen_seconds else float("nan")
    print(f"  raw engine   {tok_s:.1f} tokens/s decode+prefill ({gen_tokens} tokens in {gen_seconds:.2f} s)")
    total = statistics.median(stages["total"])
    gen = statistics.median(stages["translation"]) + statistics.median(stages["entities"])
    print(f"  overhead     total / model-call time = {total / gen:.3f} (1.0 = no overhead outside the model)")
    print(f"  target       median total {total:.3f} s vs 1.5 s -> {'met' if total < 1.5 else 'NOT met'}")


if __name__ == "__main__":
    main()
