"""Prompt templates (files in prompts/, `string.Template` syntax) filled from the domain."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from string import Template


@lru_cache(maxsize=None)
def template(name: str) -> Template:
    return Template((resources.files("cas.pipeline") / "prompts" / f"{name}.txt").read_text(encoding="utf-8"))


def render(name: str, **values: str) -> str:
    return template(name).substitute(**values)
