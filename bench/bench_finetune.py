#!/usr/bin/env python3
"""Fine-tuning speed on this machine: seconds per optimizer step of a preset, and its projected run time.

    .venv/bin/python bench/bench_finetune.py [--preset smollm2-cpu] [--steps 3] [--dataset virtualhome]

Prints the matmul throughput of fp32 against bf16 (why `dtype=auto` picks fp32 on CPUs without native
bf16), then times `--steps` real training steps (after one warm-up step) on batches of the preset's data,
and projects the preset's full run (steps x s/step + two validation passes). Figures, no assertions.
"""

from __future__ import annotations

import argparse
import sys
import time


def matmul_gflops(dtype, n: int = 768, reps: int = 6) -> float:
    import torch

    a, b = torch.randn(n, n).to(dtype), torch.randn(n, n).to(dtype)
    a @ b
    t = time.perf_counter()
    for _ in range(reps):
        a @ b
    return reps * 2 * n**3 / (time.perf_counter() - t) / 1e9


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="smollm2-cpu")
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--dataset", default=None)
    args = ap.parse_args()
    import torch

    from cas import settings
    from cas.finetune.data import build_examples, collate, load_pairs, tokenize_examples
    from cas.finetune.presets import get_preset
    from cas.finetune.train import _load_model, batch_loss, resolve_device

    threads = settings.threads()
    torch.set_num_threads(threads)
    f32, bf16 = matmul_gflops(torch.float32), matmul_gflops(torch.bfloat16)
    print(f"threads {threads}; matmul fp32 {f32:.1f} GFLOP/s, bf16 {bf16:.1f} GFLOP/s (fp32/bf16 = {f32 / bf16:.1f}x)")

    config = get_preset(args.preset).config.override(dataset=args.dataset)
    device = resolve_device(config)
    t = time.perf_counter()
    model, tokenizer, _source, dtype = _load_model(config, device)
    print(f"model {config.base} loaded in {time.perf_counter() - t:.1f} s, dtype {dtype}, device {device}")
    pairs = load_pairs(config.dataset, config.train_split)[: config.batch_size * (args.steps + 1) * 4]
    data, _ = tokenize_examples(tokenizer, build_examples(pairs), config.chat, config.max_length)
    opt = torch.optim.AdamW([p for p in model.parameters() if p.requires_grad], lr=config.learning_rate)
    times, tokens = [], []
    for step in range(args.steps + 1):
        batch = collate(data[step * config.batch_size:(step + 1) * config.batch_size], tokenizer.pad_token_id)
        t = time.perf_counter()
        loss, _ = batch_loss(model, batch, device)
        loss.backward()
        opt.step()
        opt.zero_grad(set_to_none=True)
        if step:  # the first step warms up allocators and kernels
            times.append(time.perf_counter() - t)
            tokens.append(int(batch["attention_mask"].sum()))
    per_step = sum(times) / len(times)
    print(f"{args.steps} steps of batch {config.batch_size} (~{sum(tokens) / len(tokens):.0f} tokens a batch): "
          f"{per_step:.2f} s/step")
    print(f"preset {args.preset}: {config.steps} steps -> projected {config.steps * per_step / 60:.1f} min of training "
          f"(+ two validation passes over {config.max_validation_examples or 'all'} examples)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
