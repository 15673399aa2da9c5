"""Speech that says a part of the command back instead of doing it (under `PipelineConfig.clauses`).

A small editor that cannot read one part of a command often has the robot say it: "Give the toy
elephant to my nephew and tell him a story" as `approach(nephew) say("Give the toy elephant to my
nephew.")`. The `speech` verifier rules out a candidate that says the whole command back, but every
candidate may say a part back, and then the part looks done (it has a step). Such a step goes before
the left-out parts are covered (cas.pipeline.coverage), so the part is then translated on its own
and done; but only where the rest of the program leaves that part undone (so never in a command of
one part, which the coverage does not split), and where some step is left. Where the part is done
by other steps ("Turn off the alarm and wake my roommate up" as `deactivate(clock) approach(roommate)
say("Turn off the alarm!")`), the speech stands for another part, one that asks for speech in words
the domain's keywords lack ("wake ... up"), and it stays.

A step says a part back when its free text has nearly the words of the part (the `speech`
verifier's measure, `verifiers.says_back`), or of the part with the parts of no verb that the clauses
cut from it ("Fetch the keys | the phone"), and the part asks for actions of which none speaks, and
reports nothing. Where the rest does every part, and each part asks for steps the keywords read
("Fetch the keys and the phone and give them to my friend" as `grab(keys) deliver(keys, friend)
say("Fetch the keys and the phone.")`), the speech stands for no other part either, and goes. A part
that asks for speech ("tell them dinner is ready", "greet the guest") may well be said in its own
words.

Speech made of nothing but a few of a silent part's instruction words, fewer than the Jaccard measure
needs: the keywords it says its steps with, its names of entities, and articles and prepositions ("Go
to the hallway and wait for the guests" as `approach(guest_1) say("Go!")`, "Check on my roommate in the
bedroom" as `say("roommate in bedroom.")`), is a **fragment** of the part: it has no word of its own,
so it goes wherever a step is left (`fragments`). A part's other words may well be what to say ("give
a warm hello": `say("With a warm hello!")` stays), and where another part asks for something in
words the keywords lack, the speech may stand for that part however it is worded ("Turn off the alarm
and wake my roommate up" as `... say("Turn off the alarm!")`): then it stays too. Speech that says
back a condition, the part that tells when to act, goes in any case ("When my friend arrives, let them
in" as `say("When my friend arrives.")`), and so does speech that says back a state to keep ("Keep the
TV on and bring me a soda" as `... ask("Keep the TV on.")`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.domain.names import ARTICLES
from cas.pipeline.parts import Part
from cas.pipeline.postprocess import kept_state
from cas.pipeline.reported import speech_actions
from cas.pipeline.resolve import resolver_for
from cas.pipeline.verifiers import named_words, says_back, spoken

_WORD = re.compile(r"[a-z']+")
_CONDITIONS = (["if"], ["when"], ["once"], ["whenever"], ["unless"])  # words that open a condition
# words a fragment of a part may have beside the part's own: articles, prepositions and the like
_FILLER = frozenset({"the", "a", "an", "to", "in", "into", "on", "at", "for", "of", "with", "from", "and", "my",
                     "your", "now", "please", "up", "down", "out", "over", "back", "through", "there"})


def _objects_only(part: Part) -> bool:
    """Whether a part is only a noun phrase the clauses cut from its verb ("the phone" of "fetch the keys
    and the phone"): it asks for nothing, reports nothing and begins with an article or a possessive
    ("invite my friend inside" is a part of its own, which speech may stand for)."""
    words = part.text.lower().split()
    return not part.says and not part.evidence.verb_actions and bool(words) and words[0] in ARTICLES


def said_back(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]
              ) -> tuple[list[Action], list[Action], set[int]]:
    """The program without the speech steps that say a part of the command back (module docstring),
    those steps, and the indexes of the parts they say."""
    speaking = set(speech_actions(domain))
    silent = {k: p.text for k, p in enumerate(parts)
              if not p.says and p.evidence.verb_actions and not p.evidence.verb_actions & speaking}
    # a silent part with the verb-less parts after it, which the clauses cut from it ("Fetch the keys |
    # the phone": its objects joined by "and")
    spans: dict[int, tuple[set[int], str]] = {}
    for k in silent:
        upto = k
        while upto + 1 < len(parts) and _objects_only(parts[upto + 1]):
            upto += 1
        spans[k] = (set(range(k, upto + 1)), " and ".join(part.text for part in parts[k:upto + 1]))
    dropped = {k: named_words(domain, text) for k, text in silent.items()}
    kept, gone, said_parts = [], [], set()
    for step in actions:
        texts = spoken(domain, [step])
        # the part's names and articles may be left out of what says it back ("bring my roommate a glass
        # of water and some crackers" as `say("Bring my water and some crackers.")`)
        echoed = {k for said in texts for k, part in silent.items() if says_back(said, part, dropped[k])}
        echoed |= {j for said in texts for k, (covered, text) in spans.items() if len(covered) > 1
                   and says_back(said, text, named_words(domain, text)) for j in covered}
        if echoed:
            gone.append(step)
            said_parts |= echoed
        else:
            kept.append(step)
    return kept, gone, said_parts


def _instruction_words(domain: Domain, part: Part) -> set[str]:
    """The words of a part that tell the robot what to do: its asked actions' keywords as it says them,
    and its names of entities ("go to the hallway": go, hallway)."""
    text = part.text.lower()
    words = set(_WORD.findall(text))
    told = {w for name in part.evidence.verb_actions for keyword in domain.actions[name].keywords
            if set(kw := _WORD.findall(keyword.lower())) <= words for w in kw}
    return told | {w for m in resolver_for(domain).mentions(text) for w in _WORD.findall(text[m.start:m.end])}


def _fragment(said: str, told: set[str]) -> bool:
    """Whether `said` has no word but a part's instruction words (`_instruction_words`) and filler,
    and at least one of them (module docstring)."""
    words = _WORD.findall(said.lower())
    return any(w in told for w in words) and all(w in told or w in _FILLER for w in words)


def _when_or_kept(part: Part) -> bool:
    """Whether a part opens a condition ("when my friend arrives") or says a state to keep ("keep the
    TV on")."""
    words = _WORD.findall(part.text.lower())
    return words[:1] in _CONDITIONS or kept_state(words) is not None


def fragments(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without its speech steps that are fragments of a silent part (module docstring),
    and those steps; the program unchanged where nothing else would be left."""
    speaking = set(speech_actions(domain))
    # a condition ("when my friend arrives, ...") is when to act, and a state to keep ("keep the TV on")
    # what not to change: never what to say
    conditions = [p.text for p in parts if not p.says and _when_or_kept(p)]
    # a part that asks for something in words the keywords lack ("wake my roommate up", "welcome our
    # guests") may be what the speech stands for, however it is worded: then only conditions go
    wordless = any(not p.says and not p.evidence.verb_actions and not _objects_only(p) and p.text not in conditions
                   for p in parts)
    silent = [] if wordless else [_instruction_words(domain, p) for p in parts
                                  if not p.says and p.evidence.verb_actions and not p.evidence.verb_actions & speaking]
    kept: list[Action] = []
    gone: list[Action] = []
    for step in actions:
        texts = spoken(domain, [step])
        echo = any(_fragment(t, part) for t in texts for part in silent) or any(
            says_back(t, part) or _fragment(t, set(_WORD.findall(part.lower()))) for t in texts for part in conditions)
        (gone if echo else kept).append(step)
    return (kept, gone) if kept else (list(actions), [])


__all__ = ["fragments", "said_back"]
