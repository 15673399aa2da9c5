"""A scripted model that plays both model steps of the pipeline: one answer to the entity prompt,
another to the translation prompt. Tests of control flow, the editor's tests and dry runs all use this
one stand-in, so none of them has to know how the prompts begin.

The same thing from the command line is a `scripted:FILE.json` whose `responses` key is
`ENTITY_PROMPT_MARKER` (see cas.llm.scripted).
"""

from __future__ import annotations

from cas.llm.scripted import ScriptedLLM, by_fragment
from cas.pipeline.prompts import template

# The entity prompt's fixed opening: the template's text before its first field.
ENTITY_PROMPT_MARKER = template("entities").template.split("$", 1)[0].strip()


def two_step_llm(entities: str, translation: str) -> ScriptedLLM:
    """Answers the entity-inference prompt with `entities` and every other prompt with `translation`."""
    return ScriptedLLM(by_fragment({ENTITY_PROMPT_MARKER: entities}, default=translation))
