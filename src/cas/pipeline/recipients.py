"""Giving a thing to whom the command fetches it for (`PipelineConfig.recipients`).

"Fetch the lab notebook for the student" asks for the notebook to end up with the student; a small
model without a pool of the domain's programs writes the fetching (`go_to(office) pick(notebook)`)
and stops. The entity after "for" is whom, or where, the thing is for. Where the chosen program acts
on a thing the same clause names before it, never uses the entity after "for", and exactly one action
of the domain takes the two (`hand_over(notebook, student)`, `serve(coffee, window_table)`), that step
goes in after the program's last step on the thing. Things joined to it by "and" ("some chips and a
soda for my friend") are given too, after the last step on any of them. Where several actions take
the two, the worked examples' one is taken, if they use exactly one; else nothing. So "wait for the
nurse" (no thing), "look for the keys" (nothing before them) and a thing the domain gives nobody add
nothing.

"Take the gloves to the professor" asks the same with "to": an entity after "to" that is not a place
(one the navigation action accepts, cas.pipeline.arrival) is whom the thing is for, read the same way.
A place after "to" is where the robot takes the thing, which the way to places reads instead.

It runs before the way to places and the repair of steps that cannot run, so the new step gets the
way to its place and the steps its precondition needs (`+arrive`, `+runnable`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import ActionSchema, Domain
from cas.pipeline.arrival import clause_index, places, preposition_before
from cas.pipeline.candidates import clause_spans
from cas.pipeline.resolve import Mention

FOR = "for"
TO = "to"  # "take the gloves to the professor": whom, where the entity is no place
# what stands between two coordinated things: "and", a comma, and a determiner ("chips and a soda")
_JOIN = re.compile(r"\s*(,\s*and|,|and)\s+((the|a|an|some|my|your|our|his|her|their)\s+)?")


def _giving_actions(domain: Domain) -> list[ActionSchema]:
    """The actions of exactly two entity parameters: what may give one entity to another."""
    return [s for s in domain.actions.values() if len(s.params) == 2 and not any(p.is_text for p in s.params)]


def given(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action],
          limit: int) -> tuple[list[Action], list[Action]]:
    """`actions` with the step that gives each fetched thing to whom the command fetches it for
    (module docstring), at most `limit` steps; and the steps added."""
    out = list(actions)
    added: list[Action] = []
    spans = clause_spans(command)
    in_examples = {step.name for example in domain.examples for step in example.actions}
    where = places(domain)
    for i, mention in enumerate(mentions):
        used = {arg for step in out for arg in step.args}
        if len(out) >= limit or mention.entity in used or not _for_whom(preposition_before(command, mention),
                                                                         mention.entity, where):
            continue
        clause = clause_index(spans, mention.start)
        for k in reversed(range(i)):  # the nearest thing before it first
            thing = mentions[k]
            if thing.entity not in used or thing.entity == mention.entity or clause_index(spans, thing.start) != clause:
                continue
            fits = [s for s in _giving_actions(domain)
                    if domain.check(Action(s.name, (thing.entity, mention.entity))) is None]
            if len(fits) > 1:
                fits = [s for s in fits if s.name in in_examples]
            if len(fits) != 1:
                continue
            things = [t.entity for t in _coordinated(command, mentions, k)
                      if t.entity in used and domain.check(Action(fits[0].name, (t.entity, mention.entity))) is None]
            steps = [Action(fits[0].name, (t, mention.entity)) for t in dict.fromkeys(things)][:limit - len(out)]
            at = max(j for j, s in enumerate(out) if any(t in s.args for t in things)) + 1
            out[at:at] = steps
            added.extend(steps)
            break
    return out, added


def _for_whom(preposition: str, entity: str, where: frozenset[str]) -> bool:
    """Whether an entity after `preposition` is whom (or where) a thing is for: after "for", or after
    "to" where it is not a place."""
    return preposition == FOR or (preposition == TO and entity not in where)


def _coordinated(command: str, mentions: Sequence[Mention], last: int) -> list[Mention]:
    """The mentions joined to `mentions[last]` by "and" or a comma ("some chips and a soda"), in the
    command's order, it included."""
    first = last
    while first > 0 and _JOIN.fullmatch(command[mentions[first - 1].end:mentions[first].start].lower()):
        first -= 1
    return list(mentions[first:last + 1])
