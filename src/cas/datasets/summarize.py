"""The paper's summarization step (section IV-C): numbered step descriptions -> one short command.

The prompt is the paper's, kept in `prompts/summarize.txt`: the task description, the instruction
"Please summarize the following steps as a short sentence. Skip or combine unimportant steps. Phrase it
as a command to yourself in the second person.", then the numbered step descriptions. Generation is at
temperature 0 with any backend (`cas.llm.registry.get_llm`), so a cached run is reproducible.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path

import yaml

from cas.errors import DatasetError

MAX_TOKENS = 48


@lru_cache(maxsize=1)
def template() -> str:
    return (resources.files("cas.datasets") / "prompts" / "summarize.txt").read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def task_descriptions() -> dict[str, str]:
    """Task Traces category -> task description (data/task_traces/tasks.yaml)."""
    path = Path(str(resources.files("cas.datasets") / "data" / "task_traces" / "tasks.yaml"))
    return {str(k): str(v) for k, v in (yaml.safe_load(path.read_text(encoding="utf-8")) or {}).items()}


def task_for(category: str) -> str:
    tasks = task_descriptions()
    if category not in tasks:
        raise DatasetError(f"no task description for category '{category}': known are {', '.join(tasks)}")
    return tasks[category]


def summary_prompt(task: str, descriptions) -> str:
    """The exact prompt for one sequence."""
    steps = "\n".join(f"{i}. {d.strip()}" for i, d in enumerate(descriptions, start=1))
    return template().format(task=task.strip(), steps=steps).rstrip() + "\n"


def clean_summary(text: str) -> str:
    """First non-empty line, without list marks or quotes."""
    for line in (text or "").splitlines():
        line = line.strip().lstrip("-*0123456789.) ").strip().strip('"').strip()
        if line:
            return line
    return ""


def summarize(task: str, descriptions, llm) -> tuple[str, dict]:
    """(summary, provenance) for one sequence; provenance names the backend and model."""
    from cas.llm.base import GenerationParams

    prompt = summary_prompt(task, descriptions)
    completion = llm.complete(prompt, GenerationParams(temperature=0.0, max_tokens=MAX_TOKENS, seed=0))
    provenance = {"generated": True, "backend": completion.backend, "model": completion.model,
                  "temperature": 0.0, "raw": completion.text}
    return clean_summary(completion.text), provenance
