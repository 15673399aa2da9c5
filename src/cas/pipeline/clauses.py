"""The repairs of `PipelineConfig.clauses`, in their order, as one step of the pipeline.

1. Speech that says a part of the command back goes (cas.pipeline.echoes), so the part is done by
   steps of its own, where the rest of the program leaves that part undone; where that would leave
   no step at all, the program is mended as it was.
2. A step nothing asks for on a place only a part that sends the robot there names is the way there
   (`asked_instead`), and a one-entity step is bound to the object of the verb that asks for it
   (`rebound`; a wrong twin of a step on the object goes).
3. The parts the program leaves out are translated on their own and their steps put in
   (`cover_clauses`); then the parts' steps are put in the order the parts happen (`in_order`):
   where the command tells another order than its words, and with `+order` on also where it is
   their order ("put the cake on the table and call everyone to dinner" says it last).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from cas.actions import Action, Removal, format_sequence
from cas.domain.model import Domain
from cas.pipeline.coverage import asked_instead, cover_clauses, in_order, left_out, rebound
from cas.pipeline.echoes import fragments, said_back
from cas.pipeline.parts import Part
from cas.pipeline.reported import speech_actions
from cas.pipeline.resolve import Mention


@dataclass
class Mended:
    """The program after the clauses' repairs, and what each repair did."""

    actions: list[Action]
    turned: list[Action] = field(default_factory=list)  # steps put right (`asked_instead`, `rebound`)
    added: list[Action] = field(default_factory=list)  # the left-out parts' steps
    reordered: list[Action] = field(default_factory=list)
    sent: list[str] = field(default_factory=list)  # the left-out parts as they were translated
    echoed: list[Action] = field(default_factory=list)  # speech that said a part back
    doubled: list[Action] = field(default_factory=list)  # wrong twins of a step on the asked object

    def removals(self) -> list[Removal]:
        """The steps these repairs took out, each with its reason (`PipelineResult.removed`)."""
        return ([Removal(format_sequence([a]), "it says a part of the command back instead of doing it", a)
                 for a in self.echoed]
                + [Removal(format_sequence([a]), "it does the asked step on another entity, beside the step on what "
                           "the command asks", a) for a in self.doubled])


def mended(domain: Domain, command: str, parts: Sequence[Part], mentions: Sequence[Mention],
           sources: Sequence[str], actions: Sequence[Action], limit: int,
           translate: Callable[[str], Sequence[Action]], by_words: bool = False) -> Mended:
    """`actions` after the clauses' repairs (module docstring); `translate` turns a part into steps;
    `by_words`: the parts' steps are put in the parts' order even where it is the order of the words
    (`PipelineConfig.order`)."""
    def covered(program: list[Action], echoed: list[Action]) -> Mended:
        program, instead = asked_instead(domain, parts, program)
        program, bound, doubled = rebound(domain, command, parts, program, mentions, sources)
        program, added, sent = cover_clauses(domain, parts, program, limit, translate, mentions)
        return Mended(program, instead + bound, added, [], sent, echoed, doubled)

    program, cut = fragments(domain, parts, actions)
    unechoed, echoed, said = said_back(domain, parts, program)
    # only where the rest leaves the parts said back undone, or where the speech can stand for no other
    # part (every part is done without it, and each asks for steps the keywords read that say nothing:
    # "fetch the keys and the phone and give them to my friend"; not "... and wake my roommate up", nor
    # "... and tell them when you are done"); and only where a step is left
    left = set(left_out(domain, parts, unechoed)) if echoed and unechoed else set()
    speaking = set(speech_actions(domain))
    # the parts the speech may stand for: one that asks for nothing the keywords read, or for speech
    unread = {k for k, part in enumerate(parts)
              if not part.evidence.verb_actions or part.says or part.evidence.verb_actions & speaking} - said
    # nor where other speech is left for each such part ("go to the entrance and greet the guest" as
    # `approach(guest_1) say("Go!") say("Go to the entrance!")`: the greeting is the first)
    spare = bool(unread) and sum(1 for a in unechoed if a.name in speaking) >= len(unread)
    result = covered(unechoed, echoed) if echoed and unechoed and (said <= left or not (left or unread) or spare) \
        else None
    if result is None or not result.actions:
        result = covered(program, [])
    if cut:
        result.echoed = cut + result.echoed
    result.actions, result.reordered = in_order(domain, parts, result.actions, by_words)
    return result


__all__ = ["Mended", "mended"]
