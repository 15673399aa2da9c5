"""LLM backends behind one small interface (`LLM.complete`), registered by spec string."""

from cas.llm.base import LLM, Completion, GenerationParams

__all__ = ["LLM", "Completion", "GenerationParams"]
