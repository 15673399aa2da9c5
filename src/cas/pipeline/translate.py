"""Step 2, command translation: the paper's prompt, with the domain's actions listed in predicate form,
each with its description, (pretrained mode) or not (fine-tuned mode), optional worked examples, and an optional constraint built
from the domain so that the raw output is admissible by construction (a grammar or a JSON schema,
whichever the backend takes: cas.domain.grammar).

Mode `edit` is for a model fine-tuned to copy and edit: the prompt is the nearest training program(s)
and the command, nothing else (no instructions, no action list). A small model is good at editing a
program it is shown and poor at writing one from an action list; the instructions and the action list
would only make every training step and every call longer.

The domain shapes the pretrained prompt: its action descriptions, and its `plan_style` (the sentence
asking for key steps as a person writes them, or every step as a planner does). The edit and fine-tuned
prompts stay as they were: the shipped adapters were trained on them.
"""

from __future__ import annotations

from typing import Literal, cast, get_args

from cas.actions import format_sequence
from cas.domain.grammar import command_words, sequence_constraint
from cas.domain.model import Domain, Example
from cas.errors import BadInputError
from cas.llm.base import LLM, Completion, GenerationParams
from cas.pipeline.prompts import render

Mode = Literal["pretrained", "finetuned", "edit"]
MODES: tuple[str, ...] = get_args(Mode)


def as_mode(value: str) -> Mode:
    """A prompt mode from user input (a CLI option, a `+mode=` in a model spec), or BadInputError."""
    if value not in MODES:
        raise BadInputError(f"unknown mode '{value}': use {' or '.join(MODES)}")
    return cast(Mode, value)


def translation_prompt(domain: Domain, command: str, entities: list[str], mode: Mode = "pretrained",
                       examples: list[Example] | tuple[Example, ...] = ()) -> str:
    entity_text = ", ".join(entities) if entities else "none"
    if mode == "finetuned":
        return render("translate_finetuned", entities=entity_text, command=command)
    shots = "".join(render("example", command=ex.command, steps=format_sequence(list(ex.actions)))
                    for ex in examples)
    if mode == "edit":
        return render("translate_edit", examples=shots.lstrip("\n"), entities=entity_text, command=command)
    actions = "\n".join(f"{a.signature()}: {a.description}" if a.description else a.signature()
                         for a in domain.actions.values())
    return render("translate_pretrained", actions=actions, style=render(f"style_{domain.plan_style or 'key_steps'}"),
                  examples=shots, entities=entity_text, command=command)


def translation_request(domain: Domain, command: str, entities: list[str], mode: Mode = "pretrained",
                        constrained: bool = True, examples=(), max_steps: int | None = None,
                        max_tokens: int | None = None, strict_entities: bool = True, speech_from_command: bool = True,
                        prompt_entities: list[str] | None = None, statics: bool = True,
                        speech_words: list[str] | None = None) -> tuple[str, GenerationParams]:
    """The translation call's prompt and parameters (see `generate`), for a caller that sends them itself
    (bench/bench_batched_edits.py sends the default's requests to a server of its own)."""
    prompt = translation_prompt(domain, command, entities if prompt_entities is None else prompt_entities, mode, examples)
    constraint = None
    if constrained:
        constraint = sequence_constraint(domain, entities, max_steps, strict=strict_entities,
                                         text_words=(speech_words or command_words(command)) if speech_from_command else None,
                                         statics=statics)
    tokens = max_tokens or max(160, 20 * (max_steps or domain.max_steps))
    return prompt, GenerationParams(max_tokens=tokens, stop=("\n\n",), constraint=constraint)


def generate(domain: Domain, llm: LLM, command: str, entities: list[str], mode: Mode = "pretrained",
             constrained: bool = True, examples=(), max_steps: int | None = None, max_tokens: int | None = None,
             strict_entities: bool = True, speech_from_command: bool = True,
             prompt_entities: list[str] | None = None, statics: bool = True,
             speech_words: list[str] | None = None) -> tuple[str, Completion]:
    """The translation call. `entities` fill the grammar's arguments; `prompt_entities` (default: the
    same) are the ones the prompt lists, so edit mode can offer a neighbour's entities to the grammar
    while its prompt lists only the command's, as at training. `max_steps` None: the domain's;
    `max_tokens` None: room for that many steps (160 tokens for the usual 8, as always); `statics`: the
    grammar's arguments limited by the PDDL's static preconditions (`sequence_constraint`); `speech_words`:
    the words say/ask may use when speech comes from the command (None: all of the command's)."""
    prompt, params = translation_request(domain, command, entities, mode, constrained, examples, max_steps, max_tokens,
                                         strict_entities, speech_from_command, prompt_entities, statics, speech_words)
    return prompt, llm.complete(prompt, params)
