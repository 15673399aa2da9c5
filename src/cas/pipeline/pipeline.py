"""The three steps composed: command -> entities -> raw sequence -> grounded action sequence.

`Pipeline` holds a domain, a model and the settings; `translate` returns a `PipelineResult` that records
everything needed to trust the output: the resolved entities, the raw text of both model calls, every
removed action with its reason, and per-stage timings.
"""

from __future__ import annotations

import time
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field

from cas.actions import Action, Removal
from cas.domain.model import Domain, Example
from cas.errors import BadInputError
from cas.llm.base import LLM
from cas.pipeline.entities import EntitySource, as_source, infer_entities
from cas.pipeline.examples import select_examples
from cas.pipeline.parse import parse_output
from cas.pipeline.postprocess import ground
from cas.pipeline.translate import Mode, as_mode, generate

MAX_COMMAND_CHARS = 500


@dataclass(frozen=True)
class PipelineConfig:
    mode: Mode = "pretrained"  # "finetuned": no action list in the prompt (a model trained on programs)
    constrained: bool = True  # grammar-constrained decoding from the domain (measured better: docs/pipeline-settings.md)
    shots: int = 1  # worked examples in the pretrained prompt: the nearest to the command (measured: docs/pipeline-settings.md)
    max_steps: int = 8
    strict_entities: bool = True  # grammar: leave out actions the relevant entities cannot fill
    speech_from_command: bool = True  # grammar: what say/ask say is made of the command's words
    entities: EntitySource = "auto"  # where entities come from: auto | model | command | both (see entities.py)

    def __post_init__(self):
        as_mode(self.mode)  # a library caller's typo fails here, with the CLI's message
        as_source(self.entities)
        if self.shots < 0 or self.max_steps < 1:
            raise BadInputError("shots must be >= 0 and max_steps >= 1")


@dataclass
class PipelineResult:
    command: str
    domain: str
    model: str
    entities: list[str]
    actions: list[Action]
    removed: list[Removal]
    raw: dict[str, str]
    unresolved_entities: list[str] = field(default_factory=list)
    entity_sources: dict[str, str] = field(default_factory=dict)
    provenance: list[list[str]] = field(default_factory=list)  # per action: command words it came from
    timings: dict[str, float] = field(default_factory=dict)
    cached: bool = False

    def to_dict(self) -> dict:
        return {
            "command": self.command,
            "domain": self.domain,
            "model": self.model,
            "entities": self.entities,
            "entity_sources": self.entity_sources,
            "unresolved_entities": self.unresolved_entities,
            "actions": [a.to_dict() for a in self.actions],
            "provenance": self.provenance,
            "raw": self.raw,
            "removed": [r.to_dict() for r in self.removed],
            "timings": self.timings,
            "cached": self.cached,
        }


def clean_command(command: str, limit: int = MAX_COMMAND_CHARS) -> str:
    """Normalise a command (unicode NFC, whitespace and control characters to single spaces) and check it."""
    if command is None:
        raise BadInputError("the command is empty")
    text = unicodedata.normalize("NFC", str(command))
    text = "".join(ch if unicodedata.category(ch)[0] != "C" else " " for ch in text)
    text = " ".join(text.split())
    if not text:
        raise BadInputError("the command is empty")
    if len(text) > limit:
        raise BadInputError(f"the command is {len(text)} characters long; the limit is {limit}")
    return text


class Pipeline:
    def __init__(self, domain: Domain, llm: LLM, config: PipelineConfig | None = None,
                 entity_llm: LLM | None = None, examples: Sequence[Example] | None = None):
        """`examples`: a pool of worked examples to retrieve from instead of the domain's own (for
        instance a dataset's training split, `cas translate --examples virtualhome:train`)."""
        self.domain = domain
        self.examples = examples
        self.llm = llm
        self.entity_llm = entity_llm or llm
        self.config = config or PipelineConfig()

    def translate(self, command: str) -> PipelineResult:
        command = clean_command(command)
        cfg = self.config
        t0 = time.perf_counter()
        inference = infer_entities(self.domain, command, self.entity_llm, constrained=cfg.constrained,
                                   source=cfg.entities)
        t1 = time.perf_counter()
        examples = select_examples(self.domain, command, cfg.shots, self.examples) if cfg.mode == "pretrained" else []
        _, completion = generate(self.domain, self.llm, command, inference.entities, cfg.mode, cfg.constrained,
                                 examples, cfg.max_steps, strict_entities=cfg.strict_entities,
                                 speech_from_command=cfg.speech_from_command)
        t2 = time.perf_counter()
        parsed = parse_output(completion.text)
        actions, removed = ground(self.domain, parsed)
        t3 = time.perf_counter()
        words: dict[str, str] = {}
        for mention in inference.mentions:
            words.setdefault(mention.entity, mention.text)
        provenance = [[words[a] for a in action.args if a in words] for action in actions]
        return PipelineResult(
            command=command,
            domain=self.domain.name,
            model=self.llm.model_id,
            entities=inference.entities,
            actions=actions,
            removed=removed,
            raw={"entities": inference.completion.text if inference.completion else "", "translation": completion.text},
            unresolved_entities=inference.unresolved,
            entity_sources=inference.sources,
            provenance=provenance,
            timings={"entities": t1 - t0, "translation": t2 - t1, "postprocess": t3 - t2, "total": t3 - t0},
            cached=completion.cached and (inference.completion is None or inference.completion.cached),
        )
