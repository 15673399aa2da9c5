"""Fine-tuning (LoRA / QLoRA) on description -> program pairs, and the bridge into the pipeline.

    from cas.finetune import train, get_preset
    result = train(get_preset("smollm2-cpu").config.override(steps=100), "runs/smollm2-vh")
    get_llm("smollm2", adapter=result.gguf_path)          # llama.cpp backend
    get_llm("hf:smollm2", adapter=str(result.out_dir))     # transformers backend

Heavy imports (torch, transformers, peft) happen inside the functions, so importing this package is cheap.
"""

from cas.finetune.presets import DEFAULT_PRESET, PRESETS, TrainConfig, get_preset


def train(*args, **kwargs):
    from cas.finetune.train import train as _train

    return _train(*args, **kwargs)


__all__ = ["DEFAULT_PRESET", "PRESETS", "TrainConfig", "get_preset", "train"]
