"""OpenAI-compatible HTTP servers: vLLM, Ollama, llama.cpp server, LM Studio, hosted APIs.

This is how users scale out: point `--model openai:MODEL` at a server (`CAS_OPENAI_BASE_URL` or
`OPENAI_BASE_URL`, default http://127.0.0.1:8000/v1). Grammars are sent the way vLLM and llama.cpp
server accept them (`guided_grammar` / `grammar`); servers that ignore them still work.
"""

from __future__ import annotations

import httpx

from cas import settings
from cas.errors import BackendError
from cas.llm.base import LLM, GenerationParams, TransientError

DEFAULT_BASE_URL = settings.DEFAULT_OPENAI_BASE_URL


class OpenAICompatLLM(LLM):
    backend = "openai"
    supports_grammar = True

    def __init__(self, spec: str, model: str, base_url: str | None = None, api_key: str | None = None,
                 timeout: float = 120.0, chat: bool = True):
        super().__init__(spec)
        self.model = model
        self.base_url = base_url.rstrip("/") if base_url else settings.openai_base_url()
        self._api_key = api_key or settings.openai_api_key()
        self.timeout = timeout
        self.chat = chat
        self._client = httpx.Client(timeout=timeout)

    @property
    def model_id(self) -> str:
        return f"{self.model}@{self.base_url}"

    def _generate(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        body: dict = {
            "model": self.model,
            "max_tokens": params.max_tokens,
            "temperature": params.temperature,
            "seed": params.seed,
        }
        if params.stop:
            body["stop"] = list(params.stop)
        if params.grammar:
            body["grammar"] = params.grammar  # llama.cpp server
            body["guided_grammar"] = params.grammar  # vLLM
        elif params.json_schema:
            body["response_format"] = {"type": "json_schema",
                                       "json_schema": {"name": "output", "schema": params.json_schema}}
        if self.chat:
            body["messages"] = [{"role": "user", "content": prompt}]
            url = f"{self.base_url}/chat/completions"
        else:
            body["prompt"] = prompt
            url = f"{self.base_url}/completions"
        headers = {"Authorization": f"Bearer {self._api_key}"} if self._api_key else {}
        try:
            response = self._client.post(url, json=body, headers=headers)
        except (httpx.ConnectError, httpx.ConnectTimeout) as exc:
            raise BackendError(
                f"cannot reach the OpenAI-compatible server at {self.base_url} ({exc.__class__.__name__}); "
                "start it or set CAS_OPENAI_BASE_URL"
            ) from exc
        except httpx.TimeoutException as exc:
            raise TransientError(f"timeout after {self.timeout}s: {exc}") from exc
        except httpx.TransportError as exc:
            raise TransientError(str(exc)) from exc
        if response.status_code == 429 or response.status_code >= 500:
            raise TransientError(f"HTTP {response.status_code}: {response.text[:200]}")
        if response.status_code in (401, 403):
            raise BackendError(f"{self.base_url} refused the request (HTTP {response.status_code}); "
                               "set CAS_OPENAI_API_KEY or OPENAI_API_KEY")
        if response.status_code >= 400:
            raise BackendError(f"{self.base_url}: HTTP {response.status_code}: {response.text[:300]}")
        try:
            data = response.json()
            choice = data["choices"][0]
            text = choice["message"]["content"] if self.chat else choice["text"]
        except (ValueError, KeyError, IndexError, TypeError) as exc:
            raise BackendError(f"{self.base_url}: unexpected response: {response.text[:300]}") from exc
        return text or "", {"usage": data.get("usage", {})}
