"""A scripted stand-in for an LLM, for tests of parsing and control flow and for dry runs.

It answers from a list (in turn, cycling) or a function of the prompt. It is a real backend in every
other respect: it goes through the cache and the retry logic like the others.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from cas.llm.base import LLM, GenerationParams


class ScriptedLLM(LLM):
    backend = "scripted"
    supports_grammar = True

    def __init__(self, responses: Sequence[str] | Callable[[str], str], spec: str = "scripted", **kw):
        kw.setdefault("use_cache", False)
        super().__init__(spec, **kw)
        self.responses = responses
        self.prompts: list[str] = []
        self.params: list[GenerationParams] = []

    @property
    def model_id(self) -> str:
        return "scripted"

    def _generate(self, prompt: str, params: GenerationParams) -> tuple[str, dict]:
        self.prompts.append(prompt)
        self.params.append(params)
        if callable(self.responses):
            return self.responses(prompt), {}
        return self.responses[(len(self.prompts) - 1) % len(self.responses)], {}
