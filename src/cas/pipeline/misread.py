"""Steps of an action whose keyword the command says only as the name of a thing (under
`PipelineConfig.clauses`).

A domain's entity may be named by a word that is also an action's keyword: the home's `vacuum` is an
appliance and the keyword of `vacuum(area)`. A small editor reads the noun as the verb: "Turn the
vacuum off and put it back in the garage" as `vacuum(garage) deactivate(vacuum) move_to(garage)`.
Such a step goes where its action's keywords occur in the command only inside the words that name
entities, and no part of the command asks for it (cas.pipeline.parts reads a name where a verb stands,
"vacuum the hallway", as the verb: that is asked for). Navigation is left alone: the way to a place is
what people leave implied, not a misreading. Where the program would be left with no step, it stays.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.parts import Part, asked_by_any
from cas.pipeline.reported import DETERMINERS
from cas.pipeline.resolve import Mention
from cas.pipeline.verifiers import command_evidence

_WORD = re.compile(r"[a-z']+")


def named_only(domain: Domain, command: str, mentions: Sequence[Mention]) -> set[str]:
    """The actions whose keywords the command says only inside the words that name its entities after
    a determiner ("the vacuum", "my vacuum": a noun; VirtualHome's "brush teeth" is the verb, though
    "brush" names the toothbrush too)."""
    blanked = command
    for m in mentions:
        if set(_WORD.findall(command[:m.start].lower())[-1:]) & DETERMINERS:
            blanked = blanked[:m.start] + " " * (m.end - m.start) + blanked[m.end:]
    everywhere = command_evidence(domain, command, [], every_reading=True).verb_actions
    outside = command_evidence(domain, blanked, [], every_reading=True).verb_actions
    return set(everywhere - outside)


def misread_nouns(domain: Domain, command: str, parts: Sequence[Part], mentions: Sequence[Mention],
                  actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without the steps that read a thing's name as a verb (module docstring), and those."""
    suspects = named_only(domain, command, mentions) - asked_by_any(domain, parts)
    suspects = {name for name in suspects if domain.actions[name].role != "navigation"}
    kept = [a for a in actions if a.name not in suspects]
    if not kept or len(kept) == len(actions):
        return list(actions), []
    return kept, [a for a in actions if a.name in suspects]


__all__ = ["misread_nouns", "named_only"]
