"""Would decoding the home default's three edits together (llama.cpp's parallel slots) be faster, and
would it say the same? The measurement behind "Speed of the home default" in docs/results.md.

Run: .venv/bin/python bench/bench_translate.py is the latency of the default as it runs; this script
takes the same three edit requests per command (the default's prompts, grammars and adapter) and sends
them to one llama.cpp server with three slots, first one after another, then all three at once from
three threads (continuous batching), then at once again. It prints seconds per command both ways, the
ratio, and how many of the answers differ between one-at-a-time and batched decoding and between the
two batched runs: batched decoding is only worth having if it says what one-at-a-time decoding says,
every time.

    .venv/bin/python bench/bench_batched_edits.py [--commands 48]
"""

from __future__ import annotations

import argparse
import os
import time
from concurrent.futures import ThreadPoolExecutor

from cas import settings
from cas.datasets.home_reference import load_home_reference
from cas.datasets.pools import pipeline_from_spec
from cas.domain.load import load_domain
from cas.pipeline.entities import infer_entities
from cas.pipeline.examples import select_examples
from cas.pipeline.pipeline import resolve_default
from cas.pipeline.reported import speech_words
from cas.pipeline.translate import translation_request

SLOTS = 3


def requests_for(pipeline, engine, command: str) -> list[dict]:
    """The default's edit requests for one command, built by the pipeline's own pieces (its entities,
    neighbours, model calls and translation request) and put in the engine's form."""
    cfg, domain = pipeline.config, pipeline.domain
    inference = infer_entities(domain, command, None, source="command", references=cfg.references,
                               reported=cfg.reported)
    entities = inference.entities
    examples = select_examples(domain, command, cfg.model_candidates, pipeline.examples, cfg.similarity)
    out = []
    for shown, allowed in pipeline.model_calls(entities, examples, [], pipeline.excluded_entities(inference)):
        prompt, params = translation_request(domain, command, allowed, cfg.mode, cfg.constrained, shown, cfg.max_steps,
                                             strict_entities=cfg.strict_entities,
                                             speech_from_command=cfg.speech_from_command, prompt_entities=entities,
                                             statics=cfg.statics, speech_words=speech_words(inference.reports))
        out.append(engine.request(prompt, engine.effective_params(params)))
    return out


def server_with_slots(model_path: str, lora: str | None):
    import xllamacpp as xlc

    params = xlc.CommonParams()
    params.model.path = model_path
    params.n_ctx = 2048 * SLOTS  # each slot gets the 2048 tokens the default backend has
    params.n_parallel = SLOTS
    params.verbosity = -1
    params.cpuparams.n_threads = params.cpuparams_batch.n_threads = settings.threads()
    params.sampling.temp = 0.0
    params.sampling.seed = 0
    if lora:
        adapter = xlc.CommonAdapterLoraInfo()
        adapter.path, adapter.scale = lora, 1.0
        params.lora_adapters = [adapter]
    return xlc.Server(params)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--commands", type=int, default=48, help="the first N home reference commands")
    args = parser.parse_args()
    domain = load_domain("home")
    spec = resolve_default("default", domain)
    pipeline = pipeline_from_spec(domain, spec, use_cache=False)
    engine = getattr(pipeline.llm, "inner", pipeline.llm)  # the llama.cpp backend
    commands = [c for item in load_home_reference() for c in item.commands][:args.commands]
    jobs = [requests_for(pipeline, engine, c) for c in commands]
    server = server_with_slots(str(engine.model_path), str(engine.lora) if engine.lora else None)

    def answer(request: dict) -> str:
        return server.handle_chat_completions(request)["choices"][0]["message"]["content"]

    answer(jobs[0][0])  # warm up
    start = time.perf_counter()
    one_at_a_time = [[answer(r) for r in job] for job in jobs]
    sequential = (time.perf_counter() - start) / len(jobs)
    with ThreadPoolExecutor(SLOTS) as threads:
        start = time.perf_counter()
        batched = [list(threads.map(answer, job)) for job in jobs]
        together = (time.perf_counter() - start) / len(jobs)
        again = [list(threads.map(answer, job)) for job in jobs]

    def differ(a, b) -> int:
        return sum(x != y for ja, jb in zip(a, b) for x, y in zip(ja, jb))

    calls = sum(len(job) for job in jobs)
    print(f"model: {spec}  commands: {len(jobs)}  calls: {calls}  slots: {SLOTS}  threads: {settings.threads()}  "
          f"load average: {os.getloadavg()[0]:.2f}")
    print(f"  one at a time   {sequential:.3f} s per command (three edits)")
    print(f"  batched         {together:.3f} s per command   ratio {sequential / together:.2f}x")
    print(f"  answers that differ: batched vs one at a time {differ(one_at_a_time, batched)} of {calls}, "
          f"batched vs batched again {differ(batched, again)} of {calls}")


if __name__ == "__main__":
    main()
