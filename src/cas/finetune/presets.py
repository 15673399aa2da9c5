"""Training configurations: one dataclass holds every hyper-parameter, and presets name the runs that matter.

Why presets: the paper's two runs (QLoRA on Mistral 7B for 1000 steps, on Phi-4 for 2000 steps) need a
GPU; the embedded SmolLM2 run is sized to finish in under 30 minutes on a 2-core laptop CPU (bf16, padding
to the batch's longest example rather than to a fixed length, which measured about 3x faster on a CPU).
A preset is a starting point: command-line options override it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, replace

from cas.errors import BadInputError

# The linear projections of a Llama/Mistral-style decoder block; Phi-4 fuses q/k/v and gate/up.
LLAMA_TARGETS = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")
PHI3_TARGETS = ("qkv_proj", "o_proj", "gate_up_proj", "down_proj")


@dataclass(frozen=True)
class TrainConfig:
    """Everything that determines a training run (recorded in the manifest)."""

    base: str = "smollm2"  # embedded name, gguf:PATH, local directory or (locally cached) Hugging Face id
    dataset: str = "virtualhome"  # a registered dataset, or a JSONL file (see cas.finetune.data)
    train_split: str = "train"
    validation_split: str = "validation"
    steps: int = 600
    batch_size: int = 4
    grad_accum: int = 1
    learning_rate: float = 3e-4
    warmup_steps: int = 20
    weight_decay: float = 0.0
    max_grad_norm: float = 1.0
    lora_r: int = 16
    lora_alpha: int = 32
    lora_dropout: float = 0.05
    target_modules: tuple[str, ...] = LLAMA_TARGETS
    lora_layers: int | None = None  # adapt only the top N decoder layers (None: all); backward stops below them
    qlora: bool = False  # 4-bit NF4 base weights (bitsandbytes); the paper's method on a GPU
    dtype: str = "auto"  # base weights: auto (bf16 where the chip computes it natively, else fp32) | bfloat16 | float32 | float16
    max_length: int = 384  # tokens of prompt + target; longer examples are dropped, not cut
    max_train_examples: int | None = None  # None: the whole split
    max_validation_examples: int | None = None
    eval_batch_size: int = 8
    checkpoint_every: int = 100
    keep_checkpoints: int = 2
    log_every: int = 10
    seed: int = 0
    chat: bool = True  # wrap the prompt in the model's chat template when it has one
    prompt: str = "finetuned"  # finetuned (the paper's prompt) | edit (nearest training programs shown; cas.finetune.data)
    neighbours: int = 1  # edit prompt: training programs shown, nearest to the command, the item itself left out
    # Edit prompt: each pair is trained once per rank r = 1..neighbour_ranks, showing the neighbours from the
    # r-th nearest on. The pipeline's edits show the 1st, 2nd, ... nearest (`+candidates=N`); a model trained
    # on the nearest alone never sees the farther neighbours it is asked to edit. Validation stays at rank 1.
    neighbour_ranks: int = 1
    # Edit prompt: each pair also once with the training program nearest to its own shown as its neighbour
    # (cas.finetune.data.near_program), so the model learns to keep a neighbour that already fits.
    copy_neighbours: bool = False
    similarity: str = "stems"  # the example retrieval's similarity (cas.pipeline.examples), as the pipeline's spec sets it
    eval_every: int = 0  # validation loss every N steps (learning curve), with an adapter snapshot in OUT/curve/
    device: str = "auto"  # auto | cpu | cuda
    requires_gpu: bool = False

    def __post_init__(self):
        if self.steps < 1 or self.batch_size < 1 or self.grad_accum < 1:
            raise BadInputError("steps, batch size and gradient accumulation must be >= 1")
        if self.lora_r < 1 or self.learning_rate <= 0:
            raise BadInputError("the LoRA rank must be >= 1 and the learning rate > 0")
        if self.dtype not in ("auto", "bfloat16", "float32", "float16"):
            raise BadInputError(f"unknown dtype '{self.dtype}': use auto, bfloat16, float32 or float16")
        if self.lora_layers is not None and self.lora_layers < 1:
            raise BadInputError("lora_layers must be >= 1 (or unset for all layers)")
        if self.prompt not in ("finetuned", "edit"):
            raise BadInputError(f"unknown training prompt '{self.prompt}': use finetuned or edit")
        if self.neighbours < 0 or self.eval_every < 0:
            raise BadInputError("neighbours and eval_every must be >= 0")
        if self.neighbour_ranks < 1:
            raise BadInputError("neighbour_ranks must be >= 1")
        from cas.pipeline.examples import as_similarity  # lazily: presets are read before any pipeline is needed

        as_similarity(self.similarity)
        if self.device not in ("auto", "cpu", "cuda"):
            raise BadInputError(f"unknown device '{self.device}': use auto, cpu or cuda")

    def to_dict(self) -> dict:
        out = asdict(self)
        out["target_modules"] = list(self.target_modules)
        return out

    def override(self, **changes) -> "TrainConfig":
        """A copy with the given fields changed; `None` values mean "keep the preset's"."""
        known = {f.name for f in fields(self)}
        unknown = set(changes) - known
        if unknown:
            raise BadInputError(f"unknown training option(s): {', '.join(sorted(unknown))}")
        return replace(self, **{k: v for k, v in changes.items() if v is not None})


@dataclass(frozen=True)
class Preset:
    name: str
    description: str
    config: TrainConfig = field(default_factory=TrainConfig)


# The edit-prompt recipe on VirtualHome EUP programs; the presets built on it differ only where they say.
EDIT_CPU = TrainConfig(base="smollm2", dataset="virtualhome-eup", train_split="train-fit", validation_split="dev",
                        steps=1000, batch_size=4, learning_rate=3e-4, warmup_steps=30, lora_r=16, lora_alpha=32,
                        lora_layers=10, dtype="auto", max_length=320, max_validation_examples=64,
                        checkpoint_every=50, keep_checkpoints=2, log_every=10, device="cpu", prompt="edit",
                        neighbours=1, eval_every=100)

PRESETS: dict[str, Preset] = {
    p.name: p
    for p in (
        Preset(
            "smollm2-cpu",
            "The embedded SmolLM2-135M-Instruct (dequantized from its GGUF): LoRA on every linear projection "
            "of the top 10 of 30 layers, bf16 where the CPU has native bf16 and fp32 otherwise; sized for "
            "< 30 min on 2 CPU cores (docs/finetuning.md).",
            TrainConfig(base="smollm2", steps=100, batch_size=4, learning_rate=5e-4, warmup_steps=8, lora_r=16,
                        lora_alpha=32, lora_layers=10, dtype="auto", max_length=256, max_validation_examples=48,
                        checkpoint_every=20, log_every=5, device="cpu"),
        ),
        Preset(
            "smollm2-cpu-edit",
            "The embedded SmolLM2-135M-Instruct trained at a real scale on this CPU to copy and edit the nearest "
            "training program: the edit prompt (one retrieved neighbour, the command's entities), VirtualHome "
            "EUP programs of the train-fit split (the dev split kept apart for choosing settings), 1000 steps of "
            "batch 4 (about 2 epochs), a validation-loss curve on dev every 100 steps (docs/finetuning.md).",
            EDIT_CPU,
        ),
        Preset(
            "smollm2-cpu-edit-ranks",
            "As smollm2-cpu-edit, but each pair is trained with each of its three nearest neighbours in turn "
            "(neighbour_ranks=3), found by the similarity the virtualhome default retrieves with (words): the "
            "pipeline edits the three nearest, and the model trained on the nearest alone never saw the other two. "
            "1200 steps of batch 4 (about one pass over the three-fold examples).",
            replace(EDIT_CPU, steps=1200, neighbour_ranks=3, similarity="words"),
        ),
        Preset(
            "smollm2-cpu-edit-copy",
            "As smollm2-cpu-edit, but each pair is also trained once with the training program nearest to its own "
            "shown as its neighbour, where one is within half the program's length of edits (copy_neighbours): "
            "shown its own program, the shipped edit model still changed it, and these examples teach it to keep "
            "what fits. 1200 steps of batch 4 (about 1.7 passes over the larger set).",
            replace(EDIT_CPU, steps=1200, copy_neighbours=True),
        ),
        Preset(
            "smollm2-cpu-home-edit",
            "The embedded SmolLM2-135M-Instruct trained to copy and edit the nearest home-domain program: the "
            "edit prompt over VirtualHome programs mapped into the home domain (train split) and the "
            "maintainer-written home-examples pool; validation loss on the mapped programs' validation split "
            "every 50 steps (the home reference set is never seen). About 5 epochs of the ~300 pairs.",
            TrainConfig(base="smollm2", dataset="virtualhome-home,home-examples", train_split="train",
                        validation_split="validation", steps=400, batch_size=4, learning_rate=3e-4,
                        warmup_steps=20, lora_r=16, lora_alpha=32, lora_layers=10, dtype="auto", max_length=320,
                        max_validation_examples=64, checkpoint_every=50, keep_checkpoints=2, log_every=10,
                        device="cpu", prompt="edit", neighbours=1, eval_every=50),
        ),
        Preset(
            "mistral-7b-qlora",
            "The paper's M_t: QLoRA (4-bit NF4) on Mistral 7B, 1000 steps. GPU only.",
            TrainConfig(base="mistralai/Mistral-7B-v0.3", steps=1000, batch_size=4, grad_accum=4,
                        learning_rate=2e-4, warmup_steps=50, lora_r=16, lora_alpha=32, qlora=True,
                        dtype="bfloat16", max_length=512, eval_batch_size=16, checkpoint_every=100,
                        device="cuda", requires_gpu=True),
        ),
        Preset(
            "phi-4-qlora",
            "The paper's Phi-4_t: QLoRA (4-bit NF4) on Phi-4 (14B), 2000 steps. GPU only.",
            TrainConfig(base="microsoft/phi-4", steps=2000, batch_size=4, grad_accum=4, learning_rate=2e-4,
                        warmup_steps=100, lora_r=16, lora_alpha=32, target_modules=PHI3_TARGETS, qlora=True,
                        dtype="bfloat16", max_length=512, eval_batch_size=16, checkpoint_every=200,
                        device="cuda", requires_gpu=True),
        ),
    )
}

DEFAULT_PRESET = "smollm2-cpu"


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]
    except KeyError as exc:
        raise BadInputError(f"unknown preset '{name}': use one of {', '.join(PRESETS)}") from exc
