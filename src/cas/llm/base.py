"""The one interface every backend implements, and the caching and retry logic they share.

A backend implements `_generate(prompt, params) -> (text, info)`. `LLM.complete` adds the response
cache (keyed by backend, model identity, prompt and parameters) and bounded retries with backoff on
errors the backend marks transient.
"""

from __future__ import annotations

import json
import time
from abc import ABC, abstractmethod
from dataclasses import asdict, dataclass, field

from cas.errors import BackendError


@dataclass(frozen=True)
class GenerationParams:
    temperature: float = 0.0
    max_tokens: int = 128
    stop: tuple[str, ...] = ()
    grammar: str | None = None  # GBNF (llama.cpp); backends without grammar support ignore or reject it
    json_schema: dict | None = field(default=None, hash=False)
    seed: int = 0

    def cache_key(self) -> str:
        return json.dumps(asdict(self), sort_keys=True, default=str)


@dataclass
class Completion:
    text: str
    backend: str
    model: str
    cached: bool = False
    seconds: float = 0.0
    info: dict = field(default_factory=dict)  # engine timings, token counts


class TransientError(Exception):
    """Raised by a backend for failures worth retrying (timeouts, 429, 5xx, dropped connections)."""


class LLM(ABC):
    backend: str = "base"
    supports_grammar: bool = False
    max_retries: int = 3
    retry_base_delay: float = 1.0

    def __init__(self, spec: str, use_cache: bool = True, db_path=None):
        self.spec = spec
        self.use_cache = use_cache
        self.db_path = db_path

    @property
    @abstractmethod
    def model_id(self) -> str:
        """A stable identity of the model (name and, for local files, a content hash)."""

    @abstractmethod
    def _generate(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        """Run the model once. Raise TransientError for retryable failures, BackendError otherwise."""

    def describe(self) -> dict:
        return {"spec": self.spec, "backend": self.backend, "model": self.model_id}

    def complete(self, prompt: str, params: GenerationParams | None = None) -> Completion:
        params = params or GenerationParams()
        if params.grammar and not self.supports_grammar:
            params = GenerationParams(**{**asdict(params), "grammar": None})
        cache = None
        if self.use_cache:
            from cas.llm.cache import ResponseCache

            cache = ResponseCache(self.db_path)
            hit = cache.get(self.backend, self.model_id, prompt, params)
            if hit is not None:
                return Completion(text=hit, backend=self.backend, model=self.model_id, cached=True)
        start = time.perf_counter()
        text, info = self._with_retries(prompt, params)
        seconds = time.perf_counter() - start
        if cache is not None:
            cache.put(self.backend, self.model_id, prompt, params, text)
        return Completion(text=text, backend=self.backend, model=self.model_id, seconds=seconds, info=info)

    def _with_retries(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        for attempt in range(self.max_retries + 1):
            try:
                return self._generate(prompt, params)
            except TransientError as exc:
                if attempt == self.max_retries:
                    raise BackendError(f"{self.backend}: gave up after {attempt + 1} tries: {exc}") from None
                time.sleep(self.retry_base_delay * (2**attempt))
        raise AssertionError("unreachable")
