"""The embedded backend: a GGUF model run in-process by llama.cpp (xllamacpp's prebuilt CPU wheels).

Works offline right after install. A loaded model is kept per process (keyed by file, adapter and
context size) and reused by every command, pipeline and evaluation in that process.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from cas import settings
from cas.errors import BackendError
from cas.files import hash_file
from cas.llm.base import LLM, GenerationParams, loading

_servers: dict[tuple, object] = {}
_servers_lock = threading.Lock()


class LlamaCppLLM(LLM):
    """`chat=True` sends the prompt as one user turn through the model's chat template (instruct
    models); `chat=False` continues the raw prompt (base models)."""

    backend = "llamacpp"
    constraint_form = "gbnf"
    max_retries = 0  # in-process: nothing transient to retry

    def __init__(self, spec: str, model_path: str | Path, chat: bool = True, lora: str | Path | None = None,
                 n_ctx: int = 2048, label: str | None = None):
        super().__init__(spec)
        self.model_path = Path(model_path)
        if not self.model_path.is_file():
            raise BackendError(f"GGUF model file not found: {self.model_path}")
        self.lora = Path(lora) if lora else None
        if self.lora is not None and not self.lora.is_file():
            raise BackendError(f"LoRA adapter file not found: {self.lora}")
        self.chat = chat
        self.n_ctx = n_ctx
        self.label = label or self.model_path.stem

    @property
    def model_id(self) -> str:
        ident = f"{self.label}@sha256:{hash_file(self.model_path)[:16]}"
        if self.lora is not None:
            ident += f"+lora@sha256:{hash_file(self.lora)[:16]}"
        return ident + ("" if self.chat else "#completion")

    def describe(self) -> dict:
        out = super().describe()
        out.update(path=str(self.model_path), sha256=hash_file(self.model_path), chat=self.chat)
        if self.lora is not None:
            out.update(lora=str(self.lora), lora_sha256=hash_file(self.lora))
        return out

    def server(self):
        """The loaded model, shared by every LlamaCppLLM on the same file in this process."""
        key = (str(self.model_path.resolve()), str(self.lora) if self.lora else None, self.n_ctx)
        with _servers_lock:
            server = _servers.get(key)
            if server is None:
                with loading(self.label):
                    server = _servers[key] = self._load()
            return server

    def _load(self):
        import xllamacpp as xlc

        params = xlc.CommonParams()
        params.model.path = str(self.model_path)
        params.n_ctx = self.n_ctx
        params.n_parallel = 1
        params.verbosity = -1
        threads = settings.threads()
        params.cpuparams.n_threads = threads
        params.cpuparams_batch.n_threads = threads
        params.sampling.temp = 0.0
        params.sampling.seed = 0
        if self.lora is not None:
            adapter = xlc.CommonAdapterLoraInfo()
            adapter.path = str(self.lora)
            adapter.scale = 1.0
            params.lora_adapters = [adapter]
        try:
            return xlc.Server(params)
        except Exception as exc:  # the engine raises plain RuntimeErrors on a bad file
            raise BackendError(f"llama.cpp could not load {self.model_path}: {exc}") from exc

    def request(self, prompt: str, params: GenerationParams) -> dict[str, Any]:
        """The engine's request for one call (`params` as `effective_params` gives them): a chat turn, or
        the raw prompt for `chat=False`."""
        request: dict[str, Any] = {
            "max_tokens": params.max_tokens,
            "temperature": params.temperature,
            "seed": params.seed,
        }
        if params.stop:
            request["stop"] = list(params.stop)
        if params.grammar:
            request["grammar"] = params.grammar
        elif params.json_schema:
            request["json_schema"] = params.json_schema
        if self.chat:
            request["messages"] = [{"role": "user", "content": prompt}]
        else:
            request["prompt"] = prompt
        return request

    def _generate(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        request = self.request(prompt, params)
        server = self.server()
        response = server.handle_chat_completions(request) if self.chat else server.handle_completions(request)
        if not isinstance(response, dict) or "choices" not in response:
            raise BackendError(f"llama.cpp returned an error: {str(response)[:300]}")
        choice = response["choices"][0]
        text = choice["message"]["content"] if self.chat else choice["text"]
        return text or "", {"timings": response.get("timings", {}), "usage": response.get("usage", {})}
