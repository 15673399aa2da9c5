"""Step 1, entity inference: narrow the domain's entities to those the command is about.

The model is asked with the paper's prompt; its answer is split on commas, lines and bullets and each
name resolved to a known entity (exact, variants, aliases, fuzzy). What cannot be resolved is dropped
and reported. Entities the command names outright are added too (marked `command`): a small model
often misses the obvious, and a name in the command is the strongest evidence there is. Which
source is used is a setting (`source`), recorded per entity in the result.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Literal, cast, get_args

from cas.domain.grammar import entity_list_constraint
from cas.domain.model import Domain
from cas.errors import BadInputError
from cas.llm.base import LLM, Completion, GenerationParams
from cas.pipeline.prompts import render
from cas.pipeline.references import refine_mentions
from cas.pipeline.reported import Report, outside_reports, reported_speech
from cas.pipeline.resolve import Mention, blanked, resolver_for

_PRONOUN = re.compile(r"\b(?:it|them|they)\b", re.IGNORECASE)  # a thing referred to again
_DOING = re.compile(r"[a-z]+ing\b", re.IGNORECASE)  # what is thanked for is a doing ("for doing the dishes")


@dataclass
class EntityInference:
    entities: list[str]
    sources: dict[str, str]  # entity -> "model" | "command"
    unresolved: list[str]
    mentions: list[Mention] = field(default_factory=list)
    reports: list[Report] = field(default_factory=list)  # reported speech ("tell them they have a phone call")
    reported_only: list[str] = field(default_factory=list)  # entities named only inside it (the phone)
    prompt: str = ""
    completion: Completion | None = None


def entity_prompt(domain: Domain, command: str) -> str:
    return render("entities", entities=", ".join(domain.entities), command=command)


def split_entity_answer(text: str) -> list[str]:
    """`phone, roommate`, `- phone\\n- roommate`, `["phone", "roommate"]`, `1. phone` -> names."""
    text = re.sub(r"^[^:\n]{0,60}:\s*", "", text.strip()) if ":" in text.split("\n")[0] else text
    pieces = re.split(r"[,\n;]|\band\b", text)
    names = []
    for piece in pieces:
        piece = re.sub(r"^\s*(?:\d+[.)]|[-*\u2022])\s*", "", piece).strip().strip("[]\"'`.").strip()
        if piece and len(piece) <= 60:
            names.append(piece)
    return names


EntitySource = Literal["auto", "model", "command", "both"]
SOURCES: tuple[str, ...] = get_args(EntitySource)


def as_source(value: str) -> EntitySource:
    """An entity source from user input, or BadInputError."""
    if value not in SOURCES:
        raise BadInputError(f"unknown entity source '{value}': use {', '.join(SOURCES)}")
    return cast(EntitySource, value)


def infer_entities(domain: Domain, command: str, llm: LLM | None, constrained: bool = True,
                   max_entities: int = 6, source: EntitySource = "auto", references: bool = True,
                   reported: bool = True) -> EntityInference:
    """`source`: "model" (the paper's step alone), "command" (only what the command names), "both",
    or "auto": what the command names when it names anything, else ask the model (measured best with
    the embedded models, which list unrelated entities; docs/pipeline-settings.md). `references`: read
    counted, ordinal and generic mentions as the entities they mean ("both guests", "the lamp" of the
    room named; `cas.pipeline.references`). `reported`: a mention only inside reported speech ("tell them
    they have a phone call") is not an entity of the command (`cas.pipeline.reported`), but for what a
    courtesy is for where a pronoun after it may stand for it ("thank my roommate for the groceries and
    put them in the fridge")."""
    resolver = resolver_for(domain)
    prompt = entity_prompt(domain, command)
    completion = None
    entities: list[str] = []
    sources: dict[str, str] = {}
    unresolved: list[str] = []
    mentions = resolver.mentions(command)
    if references:
        said = [(r.start, r.end) for r in reported_speech(domain, command, mentions)] if reported else []
        mentions = refine_mentions(domain, command, mentions, said)
    reports = reported_speech(domain, command, mentions) if reported else []
    outside = outside_reports(mentions, reports)
    # what a courtesy is for, a thing (not a doing: "for doing the dishes"), where a pronoun after it may
    # stand for it ("thank my roommate for the groceries and put them in the fridge"), stays a thing of
    # the command
    unsaid = blanked(command, [(r.start, r.end) for r in reports])
    referred = [r for r in reports if r.courtesy and not _DOING.match(r.text) and _PRONOUN.search(unsaid[r.end:])]
    kept = [m for m in mentions if m in outside or any(r.start <= m.start < r.end for r in referred)]
    reported_only = list(dict.fromkeys(m.entity for m in mentions if m not in kept))
    mentions = kept
    ask_model = source in ("model", "both") or (source == "auto" and not mentions)
    if llm is not None and ask_model:
        params = GenerationParams(max_tokens=48, stop=("\n\n",),
                                  constraint=entity_list_constraint(domain, max_entities) if constrained else None)
        completion = llm.complete(prompt, params)
        for name in split_entity_answer(completion.text):
            entity = resolver.resolve(name)
            if entity is None:
                unresolved.append(name)
            elif entity not in sources and entity not in reported_only:
                entities.append(entity)
                sources[entity] = "model"
    if source != "model":
        for mention in mentions:
            if mention.entity not in sources:
                entities.append(mention.entity)
                sources[mention.entity] = "command"
    return EntityInference(entities, sources, unresolved, mentions, reports, reported_only, prompt, completion)
