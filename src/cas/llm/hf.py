"""Hugging Face transformers, optionally with a peft LoRA adapter (the paper's Mistral 7B and Phi-4).

Install the extra first: `pip install 'cas[hf]'`. `hf:ID_OR_DIR` loads a model; an embedded GGUF can
be named too (`hf:gguf:PATH`), which transformers dequantizes. Runs on a GPU when torch sees one.
"""

from __future__ import annotations

import threading
from pathlib import Path

from cas.errors import BackendError
from cas.llm.base import LLM, GenerationParams

_models: dict[tuple, tuple] = {}
_lock = threading.Lock()


def load_hf_model(model: str, adapter: str | None = None):
    """(model, tokenizer), loaded once per process; `model` is an id, a directory or `gguf:PATH`."""
    key = (model, adapter)
    with _lock:
        if key in _models:
            return _models[key]
        try:
            import torch
            from transformers import AutoModelForCausalLM, AutoTokenizer
        except ImportError:
            raise BackendError("the hf backend needs transformers and torch: pip install 'cas[hf]'") from None
        kwargs: dict = {}
        source = model
        if model.startswith("gguf:"):
            path = Path(model[5:])
            source, kwargs["gguf_file"] = str(path.parent), path.name
        try:
            tokenizer = AutoTokenizer.from_pretrained(source, **kwargs)
            dtype = torch.bfloat16 if torch.cuda.is_available() else torch.float32
            lm = AutoModelForCausalLM.from_pretrained(source, dtype=dtype, **kwargs)
        except OSError as exc:
            raise BackendError(f"transformers could not load '{model}' (no download at run time): {exc}") from None
        if adapter:
            from peft import PeftModel

            lm = PeftModel.from_pretrained(lm, adapter)
        if torch.cuda.is_available():
            lm = lm.to("cuda")
        lm.eval()
        _models[key] = (lm, tokenizer)
        return lm, tokenizer


class HFLLM(LLM):
    backend = "hf"
    supports_grammar = False

    def __init__(self, spec: str, model: str, adapter: str | None = None, chat: bool = True, **kw):
        super().__init__(spec, **kw)
        self.model = model
        self.adapter = adapter
        self.chat = chat

    @property
    def model_id(self) -> str:
        ident = self.model
        if self.adapter:
            from cas.llm.llamacpp import hash_file

            weights = Path(self.adapter) / "adapter_model.safetensors"
            ident += f"+adapter@sha256:{hash_file(weights)[:16]}" if weights.exists() else f"+{self.adapter}"
        return ident

    def _generate(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        import torch

        lm, tokenizer = load_hf_model(self.model, self.adapter)
        if self.chat and getattr(tokenizer, "chat_template", None):
            text = tokenizer.apply_chat_template([{"role": "user", "content": prompt}], tokenize=False,
                                                 add_generation_prompt=True)
        else:
            text = prompt
        inputs = tokenizer(text, return_tensors="pt").to(lm.device)
        torch.manual_seed(params.seed)
        gen_kwargs = dict(max_new_tokens=params.max_tokens, pad_token_id=tokenizer.eos_token_id)
        if params.temperature > 0:
            gen_kwargs.update(do_sample=True, temperature=params.temperature)
        else:
            gen_kwargs.update(do_sample=False)
        with torch.no_grad():
            output = lm.generate(**inputs, **gen_kwargs)
        completion = tokenizer.decode(output[0][inputs["input_ids"].shape[1]:], skip_special_tokens=True)
        for stop in params.stop:
            if stop and stop in completion:
                completion = completion[: completion.index(stop)]
        return completion, {"usage": {"completion_tokens": int(output.shape[1] - inputs["input_ids"].shape[1])}}
