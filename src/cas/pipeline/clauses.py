"""The repairs of `PipelineConfig.clauses`, in their order, as one step of the pipeline.

1. Speech that says a part of the command back goes (cas.pipeline.echoes), so the part is done by
   steps of its own, where the rest of the program leaves that part undone; where that would leave
   no step at all, the program is mended as it was.
2. A step nothing asks for on a place only a part that sends the robot there names is the way there
   (`asked_instead`), and a one-entity step is bound to the object of the verb that asks for it
   (`rebound`; a wrong twin of a step on the object goes).
3. The parts the program leaves out are translated on their own and their steps put in
   (`cover_clauses`); in a command of one part that asks only for speech, steps on what it never
   names go; a step of the kind only another part asks for, on what a part whose own step deals with
   it names, goes (`of_another_kind`: no `activate(phone)` for "put the phone on the bedside table and
   turn off the lamp"); then the parts' steps are put in the order the parts happen (`in_order`):
   where the command tells another order than its words, and with `+order` on also where it is
   their order ("put the cake on the table and call everyone to dinner" says it last).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from cas.actions import Action, Removal, format_sequence
from cas.domain.model import ANY, Domain
from cas.pipeline.arrival import going_actions
from cas.pipeline.candidates import entity_args
from cas.pipeline.coverage import asked_instead, cover_clauses, in_order, left_out, of_another_kind, rebound, unverbed
from cas.pipeline.echoes import fragments, said_back
from cas.pipeline.parts import Part
from cas.pipeline.phrases import addressable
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
    unasked: list[Action] = field(default_factory=list)  # steps on what a command that only speaks never names
    misplaced: list[Action] = field(default_factory=list)  # another part's kind of step, on this part's entity

    def removals(self) -> list[Removal]:
        """The steps these repairs took out, each with its reason (`PipelineResult.removed`)."""
        return ([Removal(format_sequence([a]), "it says a part of the command back instead of doing it", a)
                 for a in self.echoed]
                + [Removal(format_sequence([a]), "it does the asked step on another entity, beside the step on what "
                           "the command asks", a) for a in self.doubled]
                + [Removal(format_sequence([a]), "it acts on what the command does not name, and the command asks "
                           "only for speech", a) for a in self.unasked]
                + [Removal(format_sequence([a]), "it is the kind of step another part asks for, on what this part names, "
                           "which this part's own step deals with", a) for a in self.misplaced])


def mended(domain: Domain, command: str, parts: Sequence[Part], mentions: Sequence[Mention],
           sources: Sequence[str], actions: Sequence[Action], limit: int,
           translate: Callable[[str], Sequence[Action]], by_words: bool = False) -> Mended:
    """`actions` after the clauses' repairs (module docstring); `translate` turns a part into steps;
    `by_words`: the parts' steps are put in the parts' order even where it is the order of the words
    (`PipelineConfig.order`)."""
    def covered(program: list[Action], echoed: list[Action]) -> Mended:
        program, instead = asked_instead(domain, parts, program)
        program, bound, doubled = rebound(domain, command, parts, program, mentions, sources)
        program, unbound = unverbed(domain, command, program, mentions)
        program, added, sent = cover_clauses(domain, parts, program, limit, translate, mentions)
        program, unasked = _beside_the_speech(domain, parts, program, added)
        program, misplaced = of_another_kind(domain, parts, program)
        return Mended(program, instead + bound + unbound, added, [], sent, echoed, doubled, unasked, misplaced)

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


def _beside_the_speech(domain: Domain, parts: Sequence[Part], program: list[Action], added: Sequence[Action]
                       ) -> tuple[list[Action], list[Action]]:
    """A command of one part that asks only for speech. Where the program left the speech out and the
    part's own translation said it, the program's other steps on an entity the command never names go
    ("tell my friend the pie is in the fridge" as `grab(groceries) deliver(groceries, friend)`, then
    `approach(friend) say(...)`: the groceries are nobody's). Steps on what it names stay, and where a
    step that goes named someone the command names and no other step does, the way to them takes its
    place (`deliver(groceries, friend)` as `approach(friend)`).

    Where the program speaks itself and the part asks for no action but speech, its steps on what the
    command never names go ("tell my roommate her keys are on the end table" as `approach(roommate)
    receive(groceries) say(...)`; "remind my roommate to take out the trash" as `grab(phone)
    say(...)`; "say that dinner is ready" as `approach(friend) say(...)`), but those that take the
    robot to what is not of a type spoken to (`addressable`: "tell everyone dinner is ready" as
    `move_to(living_room) say(...)`); and where no step is left on whom the command names of such a
    type, the way to them comes before the speech: `approach(roommate)`."""
    speaking = set(speech_actions(domain))
    if len(parts) != 1 or not parts[0].says:
        return program, []
    named = set(parts[0].evidence.entities)
    if any(a.name in speaking for a in added):
        kept, gone = [], []
        for step in program:
            things = entity_args(domain, [step])
            if step in added or step.name in speaking or all(t in named for t in things):
                kept.append(step)
                continue
            gone.append(step)
            kept.extend(way for e in things if e in named and not any(e in other.args for other in program if other not in gone)
                        and (way := _way_to(domain, e)) is not None and way not in kept)
        return kept, gone
    if not _only_speech(domain, parts[0]) or not any(a.name in speaking for a in program):
        return program, []
    going, spoken_to = going_actions(domain, ("navigation", "search")), addressable(domain)

    def listener(entity: str) -> bool:
        return any(domain.is_a(entity, kind) for kind in spoken_to)

    kept = [step for step in program if step.name in speaking
            or all(t in named or (step.name in going and not listener(t)) for t in entity_args(domain, [step]))]
    gone = [step for step in program if step not in kept]
    if not gone:
        return program, []
    first = next(i for i, step in enumerate(kept) if step.name in speaking)
    ways = [way for e in parts[0].evidence.entities
            if listener(e) and not any(e in step.args for step in kept)
            and (way := _way_to(domain, e)) is not None]
    return kept[:first] + ways[:1] + kept[first:], gone


def _only_speech(domain: Domain, part: Part) -> bool:
    """Whether `part` asks for speech and nothing else: each action its verbs ask for speaks, or shares
    the verb with one that does (the home's `tell(story)` is asked by "tell" too)."""
    speaking = set(speech_actions(domain))
    said = {k.lower() for name in speaking for k in domain.actions[name].keywords}
    asked = part.evidence.verb_actions
    return bool(asked & speaking) and all(name in speaking or said & {k.lower() for k in domain.actions[name].keywords}
                                          for name in asked)


def _way_to(domain: Domain, entity: str) -> Action | None:
    """The step that goes to `entity`: of the actions that take the robot somewhere (or look for
    someone) and take it, the one whose parameter is of the fewest types other than "any"
    (`approach(friend)` before `move_to(friend)`); None where none does."""
    ways = [Action(name, (entity,)) for name in sorted(going_actions(domain, ("navigation", "search")))
            if len([p for p in domain.actions[name].params if not p.is_text]) == 1]

    def types(way: Action) -> tuple[str, ...]:
        return next(p for p in domain.actions[way.name].params if not p.is_text).types

    fits = [way for way in ways if domain.check(way) is None]
    return min(fits, key=lambda way: (ANY in types(way), len(types(way))), default=None)


__all__ = ["Mended", "mended"]
