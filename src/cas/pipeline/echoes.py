"""Speech that says a part of the command back instead of doing it (under `PipelineConfig.clauses`).

A small editor that cannot read one part of a command often has the robot say it: "Give the toy
elephant to my nephew and tell him a story" as `approach(nephew) say("Give the toy elephant to my
nephew.")`, "Wait for me at the front door" as `say("Wait for me at the front door.")`. The `speech`
verifier rules out a candidate that says the whole command back, but every candidate may say a part
back, and then the part looks done (it has a step). Such a step goes before the left-out parts are
covered (cas.pipeline.coverage), so the part is then translated on its own and done; where the
program would be left with no step at all, it stays (something said beats nothing done).

A step says a part back when its free text has nearly the words of the part (the `speech` verifier's
measure: Jaccard of the word sets at least `ECHO_SIMILARITY`), and the part asks for actions of which
none speaks, and reports nothing. A part that asks for speech ("tell them dinner is ready", "greet
the guest") may well be said in its own words.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.parts import Part
from cas.pipeline.reported import speech_actions

ECHO_SIMILARITY = 0.8  # the `speech` verifier's threshold for speech that repeats the command
_WORD = re.compile(r"[a-z']+")


def _words(text: str) -> set[str]:
    return set(_WORD.findall(text.lower()))


def said_back(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without the speech steps that say a part of the command back (module docstring),
    and those steps."""
    speaking = set(speech_actions(domain))
    silent_parts = [_words(p.text) for p in parts
                    if not p.says and p.evidence.verb_actions and not p.evidence.verb_actions & speaking]
    kept, gone = [], []
    for step in actions:
        texts = [_words(arg) for param, arg in zip(domain.actions[step.name].params, step.args) if param.is_text] \
            if step.name in speaking else []
        if any(said and part and len(said & part) / len(said | part) >= ECHO_SIMILARITY
               for said in texts for part in silent_parts):
            gone.append(step)
        else:
            kept.append(step)
    return kept, gone


__all__ = ["ECHO_SIMILARITY", "said_back"]
