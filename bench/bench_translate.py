"""Latency of `cas translate` with the embedded default model, per stage, and the raw engine's speed.

Run: .venv/bin/python bench/bench_translate.py [--repeats 3] [--model default] [--domain home] [--reference]
Prints the cold start (the first command: model load, example-pool index) apart from the rest, then the
median per-stage and total latency per command (model loaded, cache off) with the domain's default
pipeline (its `default_model`, candidates and verifiers included), the raw engine's decode tokens/s on
the same prompts in the same run, and the pipeline's overhead as a ratio of total time to pure generation
time. Target: median total under 1.5 s on 2 CPU cores, whatever the candidates cost.

The headline is the first pass over the commands. llama.cpp keeps the computed prompts of earlier calls
in memory (`cache_ram_mib`, on by default), so a command seen before skips most of its prompt's work:
later passes (`--repeats`) are reported on their own line, as what a repeated command costs, and never
mixed into the headline. `--reference` times the 144 commands of the home reference set instead of the
eight below (a median over more commands; the set is only read for its commands here).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from cas.datasets.pools import example_pool
from cas.domain.load import load_domain
from cas.llm.base import GenerationParams
from cas.llm.registry import get_llm, spec_options
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options, resolve_default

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
    parser.add_argument("--domain", default="home", help="home (its own commands) or any domain (its examples' commands)")
    parser.add_argument("--free", action="store_true", help="without the grammar")
    parser.add_argument("--reference", action="store_true", help="the home reference set's 144 commands")
    args = parser.parse_args()
    domain = load_domain(args.domain)
    spec = resolve_default(args.model, domain)
    options = spec_options(spec)[1]
    llm = get_llm(spec, use_cache=False)
    config = config_from_options(options, PipelineConfig(constrained=not args.free))
    pool = example_pool(options["examples"]) if "examples" in options else None
    pipeline = Pipeline(domain, llm, config, examples=pool)
    commands = COMMANDS if domain.name == "home" else [ex.command for ex in domain.examples][:8]
    if args.reference:
        from cas.datasets.home_reference import load_home_reference

        commands = [c for item in load_home_reference() for c in item.commands]
    start = time.perf_counter()
    pipeline.translate("warm up the model")  # load once
    cold = time.perf_counter() - start
    stages: dict[str, list[float]] = {"entities": [], "translation": [], "postprocess": [], "total": []}
    repeated: list[float] = []
    gen_seconds, gen_tokens = 0.0, 0
    for repeat in range(args.repeats):
        for command in commands:
            result = pipeline.translate(command)
            if repeat:
                repeated.append(result.timings["total"])
                continue
            for key in stages:
                stages[key].append(result.timings[key])
    # raw engine, same run: plain generation of 64 tokens on the same commands, no grammar
    for command in commands:
        start = time.perf_counter()
        out = llm.complete(command, GenerationParams(max_tokens=64))
        gen_seconds += time.perf_counter() - start
        gen_tokens += int(out.info.get("usage", {}).get("completion_tokens", 0))
    print(f"model: {spec}  ({llm.model_id})  domain: {domain.name}  commands: {len(commands)}  repeats: {args.repeats}  "
          f"grammar: {not args.free}  generators: {','.join(config.generators)}  load average: {os.getloadavg()[0]:.2f}")
    print(f"  cold start   {cold:.2f} s (first command: model load, example-pool index)")
    for key, values in stages.items():
        print(f"  {key:12s} median {statistics.median(values):.3f} s   max {max(values):.3f} s")
    if repeated:
        print(f"  repeated     median {statistics.median(repeated):.3f} s   max {max(repeated):.3f} s "
              f"(passes 2-{args.repeats}: the engine's prompt cache holds these commands; not the headline)")
    tok_s = gen_tokens / gen_seconds if gen_seconds else float("nan")
    print(f"  raw engine   {tok_s:.1f} tokens/s decode+prefill ({gen_tokens} tokens in {gen_seconds:.2f} s)")
    total = statistics.median(stages["total"])
    gen = statistics.median(stages["translation"]) + statistics.median(stages["entities"])
    print(f"  overhead     total / model-call time = {total / gen:.3f} (1.0 = no overhead outside the model)")
    print(f"  target       median total {total:.3f} s vs 1.5 s -> {'met' if total < 1.5 else 'NOT met'}")


if __name__ == "__main__":
    main()
