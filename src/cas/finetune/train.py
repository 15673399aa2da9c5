"""LoRA / QLoRA fine-tuning of a causal LM on description -> program pairs, with checkpoints and resume.

A plain training loop over transformers + peft rather than `transformers.Trainer`: the loop is short,
and owning it gives exact resume (the data order is a pure function of the seed and the step, and the
optimizer, scheduler and RNG states are saved), a progress bar with the numbers we want, and no surprise
downloads or logging integrations.

Output directory layout (`out`):
    adapter_config.json, adapter_model.safetensors   the peft adapter (`get_llm("hf:BASE", adapter=out)`)
    adapter.gguf                                     the llama.cpp LoRA (`get_llm("smollm2", adapter=out/adapter.gguf)`)
    manifest.json                                    base model and hash, data, steps, hyper-parameters, losses
    checkpoints/step-NNNNNN/state.pt                 resume points (the last `keep_checkpoints`)
"""

from __future__ import annotations

import json
import math
import random
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from cas import settings
from cas.errors import BadInputError, CasError
from cas.finetune.basemodel import base_model_status, layer_selection
from cas.finetune.data import Tokenized, build_examples, collate, dataset_identity, tokenize_examples, training_pairs
from cas.finetune.presets import TrainConfig

GGUF_NAME = "adapter.gguf"
STATE_NAME = "state.pt"
# Fields that must not change between a run and its resumption (the rest, e.g. steps, may).
_RESUME_FIXED = ("base", "dataset", "train_split", "batch_size", "grad_accum", "lora_r", "lora_alpha", "target_modules",
                 "qlora", "seed", "max_length", "max_train_examples", "chat", "prompt", "neighbours",
                 "neighbour_ranks", "similarity", "copy_neighbours")


class TrainingInterrupted(CasError):
    """Training was stopped (Ctrl-C); a checkpoint was written and `--resume` continues from it."""

    exit_code = 130


@dataclass
class TrainResult:
    out_dir: Path
    steps: int
    train_loss: float | None
    validation_loss: float | None
    validation_loss_initial: float | None
    manifest_path: Path
    gguf_path: Path | None
    seconds: float
    history: list[tuple[int, float]] = field(default_factory=list)


# --- plan: everything that can be decided without loading weights ---------------------------------
def resolve_device(config: TrainConfig) -> str:
    import torch

    if config.device == "cuda" or (config.device == "auto" and torch.cuda.is_available()):
        if not torch.cuda.is_available():
            raise BadInputError("this configuration needs a CUDA GPU (QLoRA on a 7B/14B model); none is visible. "
                                "Use --preset smollm2-cpu on a CPU.")
        return "cuda"
    return "cpu"


def resolve_dtype(config: TrainConfig, device: str):
    """The torch dtype of the base weights. `auto` is bf16 only where the hardware computes it natively:
    on an AVX2-only CPU a bf16 matmul is ~35x slower than fp32 (measured here: 0.6 vs 21.7 GFLOP/s)."""
    import torch

    if config.dtype != "auto":
        return getattr(torch, config.dtype)
    if device == "cuda":
        return torch.bfloat16 if torch.cuda.is_bf16_supported() else torch.float16
    native = any(getattr(torch.cpu, probe, lambda: False)() for probe in ("_is_avx512_bf16_supported", "_is_amx_tile_supported"))
    return torch.bfloat16 if native else torch.float32


def lora_config(config: TrainConfig, available_modules: set[str] | None = None, n_layers: int | None = None):
    """The peft LoraConfig; with `available_modules`, target only the projections the model has; with
    `config.lora_layers` and `n_layers`, only the top layers."""
    from peft import LoraConfig

    layers = layer_selection(config.lora_layers, n_layers)
    targets = list(config.target_modules)
    if available_modules is not None:
        targets = [t for t in targets if t in available_modules]
        if not targets:
            raise BadInputError(f"none of the LoRA target modules {list(config.target_modules)} exist in the model")
    return LoraConfig(r=config.lora_r, lora_alpha=config.lora_alpha, lora_dropout=config.lora_dropout,
                      target_modules=targets, layers_to_transform=layers, bias="none", task_type="CAUSAL_LM")


def quantization_config(config: TrainConfig):
    """4-bit NF4 with double quantization and bf16 compute (QLoRA, Dettmers et al. 2023), or None."""
    if not config.qlora:
        return None
    import torch
    from transformers import BitsAndBytesConfig

    return BitsAndBytesConfig(load_in_4bit=True, bnb_4bit_quant_type="nf4", bnb_4bit_use_double_quant=True,
                              bnb_4bit_compute_dtype=torch.bfloat16 if config.dtype == "auto" else getattr(torch, config.dtype))


def plan(config: TrainConfig) -> dict:
    """The run a configuration describes, built without loading weights or data (the presets' dry run):
    with the base model's status (is it here, how many layers) and so the layers LoRA really adapts."""
    base = base_model_status(config.base)
    layers = layer_selection(config.lora_layers, base["layers"])
    if layers:
        adapted = f"the top {len(layers)} of {base['layers']} decoder layers ({layers[0]}-{layers[-1]})"
    elif config.lora_layers:
        adapted = f"the top {config.lora_layers} decoder layers (which ones is known once the base model is here)"
    else:
        adapted = f"all {base['layers']} decoder layers" if base["layers"] else "every decoder layer"
    return {
        "config": config.to_dict(),
        "base_model": base,
        "layers": {"adapted": layers, "of": base["layers"], "summary": adapted},
        "lora": lora_config(config, n_layers=base["layers"]),
        "quantization": quantization_config(config),
        "effective_batch": config.batch_size * config.grad_accum,
        "requires_gpu": config.requires_gpu or config.qlora and config.device == "cuda",
    }


# --- model -------------------------------------------------------------------------------------------
def _load_model(config: TrainConfig, device: str):
    from transformers import AutoModelForCausalLM, AutoTokenizer

    from cas.llm.hf import _quiet_transformers, resolve_model_source

    _quiet_transformers()
    source = resolve_model_source(config.base)
    dtype = resolve_dtype(config, device)
    try:
        tokenizer = AutoTokenizer.from_pretrained(source)
        if config.qlora:
            try:
                import bitsandbytes  # noqa: F401  (only --qlora needs it)
            except ImportError as exc:
                raise BadInputError("--qlora needs bitsandbytes: pip install 'cas[train]'") from exc
            model = AutoModelForCausalLM.from_pretrained(source, quantization_config=quantization_config(config),
                                                         dtype=dtype, device_map={"": 0} if device == "cuda" else {"": "cpu"})
            from peft import prepare_model_for_kbit_training

            model = prepare_model_for_kbit_training(model, use_gradient_checkpointing=device == "cuda")
        else:
            model = AutoModelForCausalLM.from_pretrained(source, dtype=dtype).to(device)  # type: ignore[arg-type]
    except (OSError, ValueError) as exc:
        raise BadInputError(f"cannot load the base model '{config.base}' (nothing is downloaded at run time): {exc}") from exc
    if tokenizer.pad_token_id is None:
        tokenizer.pad_token = tokenizer.eos_token
    from peft import get_peft_model

    leaf_names = {name.rsplit(".", 1)[-1] for name, _ in model.named_modules()}
    n_layers = getattr(model.config, "num_hidden_layers", None)
    model = get_peft_model(model, lora_config(config, leaf_names, n_layers))
    return model, tokenizer, source, dtype


# --- data order: a pure function of (seed, micro-batch index), so resume needs only the step -----------
class BatchOrder:
    def __init__(self, n: int, batch_size: int, seed: int):
        self.n, self.batch_size, self.seed = n, batch_size, seed
        self._epoch: int = -1
        self._perm: list[int] = []

    def indices(self, micro_batch: int) -> list[int]:
        out = []
        for pos in range(micro_batch * self.batch_size, (micro_batch + 1) * self.batch_size):
            epoch, offset = divmod(pos, self.n)
            if epoch != self._epoch:
                rng = random.Random(self.seed * 1_000_003 + epoch)
                self._perm = list(range(self.n))
                rng.shuffle(self._perm)
                self._epoch = epoch
            out.append(self._perm[offset])
        return out


def _schedule(config: TrainConfig):
    warm = max(0, min(config.warmup_steps, config.steps - 1))

    def factor(step: int) -> float:
        if step < warm:
            return (step + 1) / (warm + 1)
        return max(0.0, (config.steps - step) / max(1, config.steps - warm))

    return factor


def batch_loss(model, batch: dict, device: str):
    """(mean cross-entropy over the batch's target tokens, number of target tokens). Logits are computed
    for the target positions only (`logits_to_keep`): the 49k-word output layer over every prompt position
    is a fifth of a small model's compute, and none of it feeds the loss."""
    import torch

    keep = int(batch["keep"])
    inputs = {k: batch[k].to(device) for k in ("input_ids", "attention_mask", "position_ids")}
    labels = batch["labels"].to(device)
    logits = model(**inputs, logits_to_keep=keep).logits  # (B, keep, V): positions L-keep .. L-1
    tail = labels[:, labels.shape[1] - keep + 1:]  # the tokens those positions (but the last) predict
    pred = logits[:, :-1, :].float()
    loss = torch.nn.functional.cross_entropy(pred.reshape(-1, pred.shape[-1]), tail.reshape(-1), ignore_index=-100)
    return loss, int((tail != -100).sum())


def evaluate_loss(model, data: list[Tokenized], pad_id: int, batch_size: int, device: str) -> float | None:
    """Mean cross-entropy per target token over a split (token-weighted, so long programs count fully)."""
    import torch

    if not data:
        return None
    was_training = model.training
    model.eval()
    total, tokens = 0.0, 0
    order = sorted(range(len(data)), key=lambda i: len(data[i].input_ids))  # similar lengths: less padding
    with torch.no_grad():
        for start in range(0, len(order), batch_size):
            loss, n = batch_loss(model, collate([data[i] for i in order[start:start + batch_size]], pad_id), device)
            total += float(loss) * n
            tokens += n
    if was_training:
        model.train()
    return total / max(1, tokens)


# --- checkpoints ---------------------------------------------------------------------------------------
def latest_checkpoint(out_dir: Path) -> Path | None:
    root = Path(out_dir) / "checkpoints"
    found = sorted(p for p in root.glob("step-*") if (p / STATE_NAME).is_file()) if root.is_dir() else []
    return found[-1] if found else None


def _save_checkpoint(out_dir: Path, step: int, model, optimizer, scheduler, history, config: TrainConfig,
                     extra: dict) -> Path:
    import torch
    from peft import get_peft_model_state_dict

    target = Path(out_dir) / "checkpoints" / f"step-{step:06d}"
    tmp = target.with_name(target.name + ".tmp")
    tmp.mkdir(parents=True, exist_ok=True)
    state = {
        "step": step,
        "adapter": {k: v.detach().cpu() for k, v in get_peft_model_state_dict(model).items()},
        "optimizer": optimizer.state_dict(),
        "scheduler": scheduler.state_dict(),
        "rng": {"torch": torch.get_rng_state(), "python": random.getstate(),
                "cuda": torch.cuda.get_rng_state_all() if torch.cuda.is_available() else None},
        "history": history,
        "config": config.to_dict(),
        **extra,
    }
    torch.save(state, tmp / STATE_NAME)
    if target.exists():
        shutil.rmtree(target)
    tmp.rename(target)
    all_ckpts = sorted(p for p in target.parent.glob("step-*") if p.is_dir() and not p.name.endswith(".tmp"))
    for old in all_ckpts[: max(0, len(all_ckpts) - max(1, config.keep_checkpoints))]:
        shutil.rmtree(old, ignore_errors=True)
    return target


def _check_resumable(saved: dict, config: TrainConfig) -> None:
    now = config.to_dict()
    changed = [k for k in _RESUME_FIXED if saved.get(k) != now.get(k)]
    if changed:
        raise BadInputError(f"cannot resume: the checkpoint was made with different {', '.join(changed)}")


# --- the run -----------------------------------------------------------------------------------------
def _progress(total: int, enabled: bool):
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    return Progress(TextColumn("[bold]finetune"), BarColumn(), MofNCompleteColumn(),
                    TextColumn("loss {task.fields[loss]}"), TextColumn("{task.fields[rate]} steps/s"),
                    TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                    console=Console(stderr=True), disable=not enabled, transient=False)


def train(config: TrainConfig, out_dir: str | Path, resume: bool = False, progress: bool = True,
          export_gguf: bool | None = None, stop_after: int | None = None,
          on_log: Callable[[int, float], None] | None = None) -> TrainResult:
    """Fine-tune `config.base` with LoRA (QLoRA with `config.qlora`) and write the adapter, its llama.cpp
    GGUF (when the base is a GGUF-derived or Llama-family model; `export_gguf` forces either way) and the
    manifest into `out_dir`. `resume` continues from the latest checkpoint there. `stop_after` ends the run
    early after that many steps with a checkpoint, as an interrupt would (what the resume test uses)."""
    import torch

    from cas.finetune.manifest import base_fingerprint, build_manifest, write_manifest

    out_dir = Path(out_dir)
    device = resolve_device(config)
    if out_dir.exists() and not resume and latest_checkpoint(out_dir) is not None:
        raise BadInputError(f"{out_dir} already holds a training run: pass --resume to continue it or choose another --out")
    checkpoint = latest_checkpoint(out_dir) if resume else None
    if resume and checkpoint is None and (out_dir / "manifest.json").is_file():
        raise BadInputError(f"{out_dir} holds a finished run with no checkpoint to resume")
    out_dir.mkdir(parents=True, exist_ok=True)
    threads = settings.threads()
    torch.set_num_threads(threads)
    random.seed(config.seed)
    torch.manual_seed(config.seed)

    train_pairs, val_pairs = training_pairs(config)

    model, tokenizer, source, dtype = _load_model(config, device)
    # Validation prompts retrieve their neighbours from the training pairs, as inference does.
    train_examples = build_examples(train_pairs, config.prompt, neighbours=config.neighbours,
                                    ranks=config.neighbour_ranks, similarity=config.similarity,
                                    copy_neighbours=config.copy_neighbours)
    val_examples = build_examples(val_pairs, config.prompt, pool=train_pairs, neighbours=config.neighbours,
                                  similarity=config.similarity)
    train_data, dropped = tokenize_examples(tokenizer, train_examples, config.chat, config.max_length)
    val_data, val_dropped = tokenize_examples(tokenizer, val_examples, config.chat, config.max_length)
    if not train_data:
        raise BadInputError(f"every training example is longer than max_length={config.max_length} tokens")
    pad_id = tokenizer.pad_token_id

    params = [p for p in model.parameters() if p.requires_grad]
    optimizer = torch.optim.AdamW(params, lr=config.learning_rate, weight_decay=config.weight_decay)
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, _schedule(config))
    history: list[tuple[int, float]] = []
    curve: list[tuple[int, float]] = []  # (step, validation loss) every eval_every steps
    start_step, val_initial, elapsed_before = 0, None, 0.0
    resumed_at: list[int] = []

    if checkpoint is not None:
        from peft import set_peft_model_state_dict

        state = torch.load(checkpoint / STATE_NAME, map_location="cpu", weights_only=False)
        _check_resumable(state["config"], config)
        set_peft_model_state_dict(model, state["adapter"])
        optimizer.load_state_dict(state["optimizer"])
        scheduler.load_state_dict(state["scheduler"])
        scheduler.lr_lambdas[0] = _schedule(config)  # the total step count may have grown
        torch.set_rng_state(state["rng"]["torch"])
        random.setstate(state["rng"]["python"])
        if state["rng"].get("cuda") is not None and torch.cuda.is_available():
            torch.cuda.set_rng_state_all(state["rng"]["cuda"])
        history = [tuple(h) for h in state["history"]]
        curve = [tuple(c) for c in state.get("curve", [])]
        start_step = int(state["step"])
        resumed_at = list(state.get("resumed_at", [])) + [start_step]
        val_initial = state.get("validation_loss_initial")
        elapsed_before = float(state.get("seconds", 0.0))
    else:
        val_initial = evaluate_loss(model, val_data, pad_id, config.eval_batch_size, device)
        if config.eval_every and val_initial is not None:
            curve.append((0, round(val_initial, 5)))

    order = BatchOrder(len(train_data), config.batch_size, config.seed)
    model.train()
    t0 = time.perf_counter()
    step = start_step
    recent: list[float] = []
    last_end = min(config.steps, stop_after) if stop_after is not None else config.steps

    def checkpoint_now() -> None:
        _save_checkpoint(out_dir, step, model, optimizer, scheduler, history, config,
                         {"validation_loss_initial": val_initial, "resumed_at": resumed_at, "curve": curve,
                          "seconds": elapsed_before + time.perf_counter() - t0})

    previous_term = _interrupt_on_sigterm()
    try:
        with _progress(config.steps, progress) as bar:
            task = bar.add_task("train", total=config.steps, completed=start_step, loss="-", rate="-")
            while step < last_end:
                optimizer.zero_grad(set_to_none=True)
                step_loss = 0.0
                for micro in range(config.grad_accum):
                    idx = order.indices(step * config.grad_accum + micro)
                    loss, _ = batch_loss(model, collate([train_data[i] for i in idx], pad_id), device)
                    loss = loss / config.grad_accum
                    loss.backward()
                    step_loss += float(loss.detach())
                if config.max_grad_norm:
                    torch.nn.utils.clip_grad_norm_(params, config.max_grad_norm)
                optimizer.step()
                scheduler.step()
                step += 1
                if not math.isfinite(step_loss):
                    raise BadInputError(f"the training loss became {step_loss} at step {step}; lower the learning rate")
                recent.append(step_loss)
                rate = (step - start_step) / max(1e-9, time.perf_counter() - t0)
                if step % config.log_every == 0 or step == last_end:
                    mean = sum(recent) / len(recent)
                    history.append((step, round(mean, 5)))
                    recent = []
                    if on_log:
                        on_log(step, mean)
                    if progress and not bar.console.is_terminal:  # a log file: one line per log interval
                        eta = (config.steps - step) / max(rate, 1e-9)
                        bar.console.print(f"step {step}/{config.steps} loss {mean:.4f} {rate:.3f} steps/s "
                                          f"ETA {eta / 60:.1f} min", highlight=False)
                bar.update(task, completed=step, loss=f"{history[-1][1]:.3f}" if history else f"{step_loss:.3f}",
                           rate=f"{rate:.2f}")
                if config.eval_every and step % config.eval_every == 0 and step < config.steps:
                    curve.append((step, round(_curve_point(model, out_dir, step, val_data, pad_id, config, device), 5)))
                    if progress and not bar.console.is_terminal:
                        bar.console.print(f"step {step}: validation loss {curve[-1][1]:.4f}", highlight=False)
                if config.checkpoint_every and step % config.checkpoint_every == 0 and step < config.steps:
                    checkpoint_now()
    except KeyboardInterrupt as exc:
        checkpoint_now()
        raise TrainingInterrupted(f"interrupted at step {step}/{config.steps}; checkpoint saved in {out_dir}; "
                                  "run the same command with --resume to continue") from exc
    finally:
        _restore_sigterm(previous_term)
    seconds = elapsed_before + time.perf_counter() - t0
    if step < config.steps:  # stop_after: leave a resume point and no final adapter
        checkpoint_now()
        return TrainResult(out_dir, step, history[-1][1] if history else None, None, val_initial,
                           out_dir / "manifest.json", None, seconds, history)

    val_final = evaluate_loss(model, val_data, pad_id, config.eval_batch_size, device)
    if config.eval_every and val_final is not None:
        curve.append((step, round(val_final, 5)))
    model.save_pretrained(str(out_dir))
    (out_dir / "README.md").unlink(missing_ok=True)  # peft's empty model card; the manifest says it all
    window = min(50, max(config.log_every, step // 4))  # the last quarter of the run, at most 50 steps
    tail = [loss for s, loss in history if s > step - window]
    train_final = sum(tail) / len(tail) if tail else None

    if export_gguf is None:
        from cas.finetune.export import ARCHITECTURES

        base_cfg = json.loads((Path(source) / "config.json").read_text()) if (Path(source) / "config.json").is_file() else {}
        export_gguf = base_cfg.get("model_type") in ARCHITECTURES and not config.qlora or _is_gguf_base(config.base)
    gguf_path = None
    if export_gguf:
        from cas.finetune.export import export_lora_gguf

        gguf_path = export_lora_gguf(out_dir, out_dir / GGUF_NAME, base_dir=source)

    files = {"adapter_model.safetensors": out_dir / "adapter_model.safetensors"}
    if gguf_path is not None:
        files[GGUF_NAME] = gguf_path
    manifest = build_manifest(
        config=config.to_dict(),
        base=base_fingerprint(config.base, source),
        data={"dataset": config.dataset, **dataset_identity(config.dataset), "train_split": config.train_split,
              "validation_split": config.validation_split, "train_examples": len(train_data),
              "validation_examples": len(val_data), "dropped_too_long": {"train": dropped, "validation": val_dropped},
              "target_format": "predicate lines name(args), one a line, ended by a blank line",
              "prompt": f"translation_prompt(mode='{config.prompt}')" + (f", {config.neighbours} retrieved neighbour(s)"
                        f" by {config.similarity} similarity" + (f", each pair once per rank 1..{config.neighbour_ranks}"
                                                                 if config.neighbour_ranks > 1 else "")
                        + (", each pair also once with the program nearest its own" if config.copy_neighbours else "")
                        if config.prompt == "edit" else "") + (" through the chat template" if config.chat else ", raw")},
        steps=step,
        resumed_at=resumed_at,
        losses={"train_final": round(train_final, 5) if train_final is not None else None,
                "train_final_window_steps": window,
                "validation_initial": round(val_initial, 5) if val_initial is not None else None,
                "validation_final": round(val_final, 5) if val_final is not None else None,
                "history": [list(h) for h in history],
                "validation_curve": [list(c) for c in curve]},
        seeds={"seed": config.seed, "data_order": "random.Random(seed * 1000003 + epoch).shuffle",
               "torch": config.seed},
        device=f"{device} ({str(dtype).replace('torch.', '')})",
        seconds=seconds,
        files=files,
    )
    manifest_path = write_manifest(out_dir, manifest)
    shutil.rmtree(out_dir / "checkpoints", ignore_errors=True)  # the run is complete: its resume points are not needed
    return TrainResult(out_dir, step, train_final, val_final, val_initial, manifest_path, gguf_path, seconds, history)


def _curve_point(model, out_dir: Path, step: int, val_data: list[Tokenized], pad_id: int, config: TrainConfig,
                 device: str) -> float:
    """One point of the learning curve: the validation loss now, and the adapter as it is now in
    OUT/curve/step-NNNNNN (a peft directory, kept after the run), so that a quality measure can be
    taken at every point afterwards (`cas evaluate --model hf:BASE+adapter=OUT/curve/step-...`)."""
    loss = evaluate_loss(model, val_data, pad_id, config.eval_batch_size, device)
    model.save_pretrained(str(Path(out_dir) / "curve" / f"step-{step:06d}"))
    (Path(out_dir) / "curve" / f"step-{step:06d}" / "README.md").unlink(missing_ok=True)
    return float("nan") if loss is None else loss


def _interrupt_on_sigterm():
    """Treat SIGTERM (a `kill`, a job scheduler's stop) like Ctrl-C, so it also leaves a checkpoint.
    Background jobs ignore SIGINT, so SIGTERM is how one stops them."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        raise KeyboardInterrupt

    return signal.signal(signal.SIGTERM, handler)


def _restore_sigterm(previous) -> None:
    import signal

    if previous is not None:
        signal.signal(signal.SIGTERM, previous)


def _is_gguf_base(base: str) -> bool:
    from cas.llm.registry import EMBEDDED

    return base in EMBEDDED or base.startswith("gguf:")
