"""Looking for a person before dealing with them, where nobody says where they are (part of `+arrive`).

"Give the patient chart to the doctor" on a ward robot is, as a person writes it, `find(doctor)
hand_over(chart, doctor)`: the robot cannot hand anything to someone it has not found, and nothing
says where the doctor is. The way to places (cas.pipeline.arrival) reads where things and people are
from the file and the command; for a person neither gives a place to, the robot looks for them with the
domain's search action right before the first step that deals with them:

- **The search action** is the file's `role: search` action, or, in a file that gives no action that
  role, what "find" (or "look for") reads as through the keywords, when it takes one entity of declared
  types; the people it looks for are the entities that parameter takes.
- **Dealing with a person** is a step that names them (`hand_over(chart, doctor)`); or, for the first
  person the command names outside what is to be said, its first speech step ("let the nurse know
  that room 102 needs a blanket"); whichever comes first ("welcome Mrs Jones and take her to the exam
  room" looks for her before the welcome).
- **Nobody says where** means the person has no location in the file (or the PDDL's initial state), the
  command names no place right after them ("the patient in room 102", "the nurse at the front desk"),
  and the program has no search for them already. A person named as "me" or "you" is the one the robot
  talks to, and is not looked for; nor is one named as "everyone" (or "anybody"): whoever is around
  hears an announcement.

Like the rest of `+arrive`, this acts only where the worked examples write the way to places, or
where they look for a person before dealing with them (`searches_written`: a vet clinic's examples
that never go anywhere but write `find(owner) say(...)`).
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import ANY, ActionSchema, Domain
from cas.pipeline.arrival import action_for, arrivals_of, locations, place_link, places
from cas.pipeline.reported import Report, speech_actions
from cas.pipeline.resolve import Mention

SEARCH_ROLE = "search"
# a place right after a person with one of these says where they are ("the patient in room 102")
_PLACED = frozenset({"in", "at", "inside", "near", "by"})
_ADDRESSED = frozenset({"me", "you", "us", "myself", "yourself"})
# whoever is around: an announcement to them looks for no one
_EVERYONE = frozenset({"everyone", "everybody", "anyone", "anybody", "all"})


def search_action(domain: Domain) -> ActionSchema | None:
    """The action that looks for a person (the module docstring), or None."""
    def one_entity(schema: ActionSchema) -> bool:
        return len(schema.params) == 1 and not schema.params[0].is_text and ANY not in schema.params[0].types

    return domain.derived("search_action", lambda: action_for(domain, SEARCH_ROLE, (["find"], ["look", "for"]), one_entity))


def searches_written(domain: Domain) -> bool:
    """Whether a worked example looks for a person before a later step deals with them (names them, or
    speaks): "Tell the owner the doctor will see them soon" as `find(owner) say(...)`, in a domain
    whose examples never write the way to a place. Read once."""
    def build() -> bool:
        search = search_action(domain)
        speaking = set(speech_actions(domain))
        return search is not None and any(
            step.name == search.name and any(step.args[0] in later.args or later.name in speaking
                                            for later in example.actions[at + 1:])
            for example in domain.examples for at, step in enumerate(example.actions) if step.args)

    return domain.derived("searches_written", build)


def searched_types(domain: Domain) -> frozenset[str]:
    """The types of the entities the worked examples look for (`owner`'s `person`, not the `animal` they
    lead without looking): read once."""
    def build() -> frozenset[str]:
        search = search_action(domain)
        return frozenset(domain.entities[step.args[0]].type for example in domain.examples for step in example.actions
                         if search is not None and step.name == search.name and step.args and step.args[0] in domain.entities)

    return domain.derived("searched_types", build)


def looked_for(domain: Domain, command: str, mentions: Sequence[Mention], reports: Sequence[Report],
               actions: Sequence[Action], limit: int) -> tuple[list[Action], list[Action]]:
    """`actions` with a search for each person the program deals with and nobody says where to find, at
    most `limit` steps; and the steps added."""
    search = search_action(domain)
    out = list(actions)
    writes_way = arrivals_of(domain).writes_way
    if search is None or not out or not (writes_way or searches_written(domain)):
        return out, []
    wanted = search.params[0]
    where, found = places(domain), locations(domain)
    outside = [m for m in mentions if not any(r.start <= m.start < r.end for r in reports)]
    # where only the examples' searches say to look (`searches_written`), for the kinds they look for
    sought = None if writes_way else searched_types(domain)
    people = [m for m in outside if domain.fits(m.entity, wanted) and m.entity not in where
              and (sought is None or (m.entity in domain.entities and domain.entities[m.entity].type in sought))]
    speaking = set(speech_actions(domain))
    added: list[Action] = []
    for k, person in enumerate(dict.fromkeys(m.entity for m in people)):
        said = [m for m in people if m.entity == person]
        if len(out) >= limit or person in found or any(_placed(command, outside, m, where) for m in said) \
                or any(command[m.start:m.end].lower() in _ADDRESSED | _EVERYONE for m in said) \
                or Action(search.name, (person,)) in out:
            continue
        # the first step that deals with them: names them, or (the first person) speaks
        dealt = [i for i, step in enumerate(out) if person in step.args or (k == 0 and step.name in speaking)]
        if not dealt:
            continue
        at = dealt[0]
        step = Action(search.name, (person,))
        out.insert(at, step)
        added.append(step)
    return out, added


def _placed(command: str, mentions: Sequence[Mention], mention: Mention, where: frozenset[str]) -> bool:
    """Whether a place comes right after the mention with "in", "at"... ("the patient in room 102")."""
    after = next((m for m in mentions if m.start >= mention.end), None)
    return after is not None and after.entity in where and place_link(command, mention, after) in _PLACED
