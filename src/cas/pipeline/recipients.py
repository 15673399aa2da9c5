"""Giving a thing to whom the command fetches it for (`PipelineConfig.recipients`).

"Fetch the lab notebook for the student" asks for the notebook to end up with the student; a small
model without a pool of the domain's programs writes the fetching (`go_to(office) pick(notebook)`)
and stops. The entity after "for" is whom, or where, the thing is for. Where the chosen program acts
on a thing the same clause names before it, has no step on the two together, and exactly one action
of the domain takes the two (`hand_over(notebook, student)`, `serve(coffee, window_table)`), that step
goes in after the program's last step on the thing; where that last step left the thing at a place
(`drop_off(blanket, room_102)` for "bring a blanket to the patient in room 102"), the giving replaces
it, since the thing cannot be both left there and handed over, unless the command names that place
for its own sake and not as where the recipient is ("leave the chart at the front desk for the
doctor"). A place the command names as where the thing comes from ("bring the medication from the
pharmacy to the nurse") is never one it asks the thing left at. Where the program gives the thing
already, in a clause of its own, a step before that left it at a place another clause names ("take
the medicine to room 101 and give it to the patient") only took it there: it goes, and where nothing
took the thing before, the fetch step stands in its place. Things joined to it by "and" ("some chips
and a soda for my friend") are given too, after the last step on any of them. "It" or "them" before whom
the thing is for stands for a thing an earlier clause names ("find my keys and bring them to me"). Where several actions take
the two, the worked examples' one is taken, if they use exactly one, or, after "to", the one they use
most with a second entity of the recipient's own type, else of its nearest ancestor ("take my keys to the car"
is `place(keys, car)`: the home's examples place things at three locations and deliver one to a
room, and no example takes a vehicle); else nothing. So "wait for the
nurse" (no thing), "look for the keys" (nothing before them) and a thing the domain gives nobody add
nothing.

"Take the gloves to the professor" asks the same with "to": an entity after "to" that is not a place
(one the navigation action accepts, cas.pipeline.arrival) is whom the thing is for, read the same way.
A place after "to" is where the robot takes the thing, which the way to places reads instead. So does
an entity that is no place right after a fetch or giving verb, with the thing right after it: "get the
visitor some water", "fetch the doctor the chart" (`_indirect_objects`).

"Bring an extra pillow to room 101" names no one, yet the hotel's people give the pillow to the guest:
their worked example "Bring fresh towels to room 102" ends with `unload(towels, guest)`, a guest its
command does not name. Where the examples agree on whom things are given at a kind of place (the type
of the place: `usual_recipients`), a thing the program acts on and never gives, taken to such a place
after "to" or fetched "for" it (or left "in" or "at" it by the giving action's own verb: "drop off the
towels in room 101"), is given to them there, unless the command names someone the giving action
takes.

Four slips of a small editor that copies its neighbour's program are put right last. A step that
leaves a thing where the command says it comes from, and only there ("fetch my keys from the bedside
table" as `deliver(keys, bedside_table)`), goes, and after "fetch", "get" or "bring" the thing is
given to the speaker instead (whom "me" names, where the domain names one); so is a thing brought
(after those verbs, sent to no one and nowhere) and left where the command names no place, or only
where it sends the robot ("bring the cake" as `deliver(cake, living_room)`, "go to the kitchen and
bring the cake" as `deliver(cake, kitchen)`: `deliver(cake, user)`). And a thing given to
someone the command never names goes where the command sends it ("take the apple and the banana to
the kitchen" as `deliver(apple, roommate)`: `deliver(apple, kitchen)`), or, where the program also
gives it to one the command names, that step alone stays. And the way to where the command says a
thing comes from, written right after the thing is taken ("grab the broom from the garage" as
`grab(broom) move_to(garage)`), goes before the taking. A thing taken to the place the command sends it
to and never left there ("bring the package from the mail room to Anna's office" as `go_to(mail_room)
pick_up(package) go_to(office_a)`) is left there, with the one action that takes the two.

It runs before the way to places and the repair of steps that cannot run, so the new step gets the
way to its place and the steps its precondition needs (`+arrive`, `+runnable`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import ActionSchema, Domain
from cas.pipeline.arrival import arrivals_of, clause_index, command_locations, first_place, going_actions, locations, navigation_action, place_link, places
from cas.pipeline.candidates import clause_spans
from cas.pipeline.coordination import coordinated_groups
from cas.pipeline.fetching import fetch_reading, fetch_steps
from cas.pipeline.pairs import opposite
from cas.pipeline.resolve import Mention, resolver_for
from cas.pipeline.wording import SKIPPED, comes_from, ends_with, only_after, preposition_before, words_before

_OBJECT_PRONOUNS = frozenset({"it", "them"})
_ARTICLES = frozenset({"the", "a", "an", "some"})
_RECIPIENT_PRONOUN = re.compile(r"\b(?:him|her|them)\b", re.I)  # whom a thing is fetched for ("get her some coffee")
_WORD = re.compile(r"[a-z']+")
FOR = "for"
SPEAKER = "me"  # whom the command's speaker is, where the domain's entities name them ("me": the home's `user`)
BRINGS_BACK = frozenset({"fetch", "get", "bring"})  # verbs whose thing goes back to whom asks ("fetch my keys")
TO = "to"  # "take the gloves to the professor": whom, where the entity is no place
# what stands between two coordinated things: "and", a comma, and a determiner ("chips and a soda")
_JOIN = re.compile(r"\s*(,\s*and|,|and)\s+((the|a|an|some|my|your|our|his|her|their)\s+)?")


def _giving_actions(domain: Domain) -> list[ActionSchema]:
    """The actions of exactly two entity parameters: what may give one entity to another."""
    return [s for s in domain.actions.values() if len(s.params) == 2 and not any(p.is_text for p in s.params)]


def _as_the_examples_give(domain: Domain, fits: Sequence[ActionSchema], whom: str) -> list[ActionSchema]:
    """Of several actions that take a thing and `whom`, the one the worked examples use most often
    with a second entity of `whom`'s own type, else of its nearest ancestor that any of them is used
    with; all of them where none is used most. The home's examples deliver a thing to a room (the
    living room) and place things at three other locations (`place(mail, table)`), so "take the apple
    to the kitchen" delivers it, and "take my keys to the car", a vehicle, places them."""
    target = domain.entity(whom)
    if target is None:
        return list(fits)
    names = {schema.name for schema in fits}
    seconds = [(step.name, other) for example in domain.examples for step in example.actions
               if step.name in names and len(step.args) == 2 and (other := domain.entity(step.args[1])) is not None]
    for kind in domain.type_closure(target):
        counts = {schema.name: sum(1 for name, other in seconds if name == schema.name
                                   and kind in domain.type_closure(other)) for schema in fits}
        most = max(counts.values())
        if most:
            best = [s for s in fits if counts[s.name] == most]
            return best if len(best) == 1 else list(fits)
    return list(fits)


def given(domain: Domain, command: str, mentions: Sequence[Mention], actions: Sequence[Action],
          limit: int, where_from: Sequence[str] | None = None) -> tuple[list[Action], list[Action], list[Action]]:
    """`actions` with the step that gives each fetched thing to whom the command fetches it for
    (module docstring), at most `limit` steps; the steps added; and the program's steps the giving
    replaced (each left the thing at a place). `where_from`: where the command says things come from
    or are (the pipeline's reading; by default what it names only after "from")."""
    out = list(actions)
    added: list[Action] = []
    replaced: list[Action] = []
    spans = clause_spans(command)
    in_examples = {step.name for example in domain.examples for step in example.actions}
    where = places(domain)
    told = command_locations(domain, command, mentions, where)
    # where a thing comes from is never where the command asks it left ("bring the medication from the
    # pharmacy to the nurse")
    not_sources = [m for m in mentions if not comes_from(command, m)]
    sources = set(only_after(command, mentions, "from") if where_from is None else where_from)
    # "get her some coffee": the pronoun is whom, as a name would be
    mentions = sorted([*mentions, *_pronoun_recipients(domain, command, mentions, where)], key=lambda m: m.start)
    groups = coordinated_groups(domain, command, mentions)  # things coordinated past where one comes from too
    indirect = _indirect_objects(domain, command, mentions, where)
    for i, mention in enumerate(mentions):
        used = {arg for step in out for arg in step.args}
        if len(out) >= limit or (i not in indirect and not _for_whom(preposition_before(command, mention),
                                                                     mention.entity, where)):
            continue
        clause = clause_index(spans, mention.start)
        # "find my keys and bring them to me": a pronoun before whom it is for stands for a thing an
        # earlier clause names
        pronoun = bool(_OBJECT_PRONOUNS & set(_WORD.findall(command[spans[clause][0]:mention.start].lower())))
        # the nearest thing before it first; "get the visitor some water": the thing after it
        for k in [indirect[i]] if i in indirect else reversed(range(i)):
            thing = mentions[k]
            if thing.entity not in used or thing.entity == mention.entity or \
                    not (clause_index(spans, thing.start) == clause or pronoun):
                continue
            if any(thing.entity in step.args and mention.entity in step.args for step in out):
                # given already ("start it" after "take the plates to the incubator" is no giving); a
                # clause before that left it at a place ("take the medicine to room 101 and give it to
                # the patient") only took it there
                left, fetched = _left_before_given(domain, out, thing.entity, mention.entity, where,
                                                   [m for m in not_sources if clause_index(spans, m.start) == clause])
                replaced += left
                added += fetched
                break
            fits = [s for s in _giving_actions(domain)
                    if domain.check(Action(s.name, (thing.entity, mention.entity))) is None]
            if len(fits) > 1:
                fits = [s for s in fits if s.name in in_examples]
            if len(fits) > 1 and preposition_before(command, mention) == TO:  # not "look for the chair"
                fits = _as_the_examples_give(domain, fits, mention.entity)
            if len(fits) != 1:
                continue
            # joined by "and" or a comma, or coordinated past where one comes from ("a water from the
            # fridge and some crackers"; cas.pipeline.coordination)
            joined = [t.entity for t in _coordinated(command, mentions, k)]
            joined += [e for group in groups if thing.entity in group
                       for e in group if e not in joined]
            things = [t for t in joined
                      if t in used and domain.check(Action(fits[0].name, (t, mention.entity))) is None]
            steps = [Action(fits[0].name, (t, mention.entity)) for t in dict.fromkeys(things)
                     if not any(t in step.args and mention.entity in step.args for step in out)][:limit - len(out)]
            at = max(j for j, s in enumerate(out) if any(t in s.args for t in things)) + 1  # after the last on any
            # a place the command names for its own sake is where it asks the thing left ("leave the
            # chart at the front desk for the doctor"); where the recipient is, or a place it does not
            # name, is only where the giving happens
            theirs = told.get(mention.entity) or locations(domain).get(mention.entity)
            # ... but never where it comes from (`not_sources`)
            named = {m.entity for m in not_sources} - {theirs}
            # (a place the navigation action does not take, as in a home whose `move_to` takes anything,
            # is still no place to leave the thing where it comes from: "get me a soda from the fridge")
            leaving: list[int] = []  # from the last: once a later step leaving it goes, the one before is the last
            for j in reversed(range(len(out))):
                rest = [s for k, s in enumerate(out) if k not in leaving]
                if _leaves(domain, rest, j, {g.args[0] for g in steps}, where | sources, mention.entity) \
                        and out[j].args[1] not in named:
                    leaving.insert(0, j)
            out[at:at] = steps
            for j in reversed(leaving):  # left at a place, where it is given to someone instead
                replaced.append(out.pop(j))
            added.extend(steps)
            break
    out, usual = _to_the_usual_recipient(domain, command, mentions, out, limit)
    out, back, taken_back = _not_back_where_it_came_from(domain, command, mentions, out, sources)
    out, sent, unsent = _where_the_command_sends_it(domain, command, mentions, out)
    out, twice = _left_twice(domain, out)
    out, left = _left_where_it_is_sent(domain, command, mentions, out, limit, in_examples)
    out, emptied = _undone_for_nothing(domain, mentions, actions, out)
    return _there_before_taking(domain, out, sources), added + usual + back + sent + left, \
        replaced + taken_back + unsent + twice + emptied


def _undone_for_nothing(domain: Domain, mentions: Sequence[Mention], before: Sequence[Action],
                        actions: list[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without a step and its opposite right after it (`open(kitchen_cabinets)
    close(kitchen_cabinets)`) where a step between them went above (the thing left in the cabinets,
    where it is given to someone instead), on an entity the command does not name: opened for nothing;
    and those steps. A pair that stood together in the program as it came (`before`) is left alone."""
    named = {m.entity for m in mentions}
    together = set(zip(before, before[1:]))
    out, taken = list(actions), []
    j = 0
    while j + 1 < len(out):
        a, b = out[j], out[j + 1]
        if a.args and a.args == b.args and a.args[0] not in named and (a, b) not in together \
                and opposite(domain, a.name, b.name):
            taken += out[j:j + 2]
            del out[j:j + 2]
        else:
            j += 1
    return out, taken


def _left_where_it_is_sent(domain: Domain, command: str, mentions: Sequence[Mention], actions: list[Action],
                           limit: int, in_examples: set[str]) -> tuple[list[Action], list[Action]]:
    """`actions` with the step that leaves a thing at the place the command sends it to, where the
    program takes the thing there and stops ("bring the package from the mail room to Anna's office" as
    `go_to(mail_room) pick_up(package) go_to(office_a)`: `drop_off(package, office_a)` after). Only
    where no step acts on the thing with another entity, the program goes to the place after its first
    step on the thing, and one action takes the two (of several, the one the worked examples use, if
    exactly one); at most `limit` steps. With the steps put in."""
    nav = navigation_action(domain)
    if nav is None:
        return actions, []
    where = places(domain)
    out, made = list(actions), []
    for thing in dict.fromkeys(m.entity for m in mentions):
        to = _sent_to(command, mentions, thing)
        on = [j for j, step in enumerate(out) if thing in step.args]
        if to is None or to not in where or thing in where or not on or len(out) >= limit \
                or any(len(out[j].args) > 1 for j in on):
            continue
        there = [j for j, step in enumerate(out) if j > on[0] and step.name == nav.name and step.args == (to,)]
        fits = [s.name for s in _giving_actions(domain) if domain.check(Action(s.name, (thing, to))) is None]
        if len(fits) > 1:
            fits = [name for name in fits if name in in_examples]
        if not there or len(fits) != 1:
            continue
        step = Action(fits[0], (thing, to))
        out.insert(there[-1] + 1, step)
        made.append(step)
    return out, made


def _there_before_taking(domain: Domain, actions: list[Action], sources: set[str]) -> list[Action]:
    """`actions` with the way to where the command says a thing comes from put before the first step
    on the thing, where a small editor wrote it right after ("grab the broom from the garage" as
    `grab(broom) move_to(garage)`: the robot takes the broom in the garage, so it goes there first).
    Only the domain's fetch step (read from the worked examples), where no step before went there and
    it is the first step on its thing."""
    going = going_actions(domain)
    fetches = fetch_steps(domain)
    out = list(actions)
    for j in range(1, len(out)):
        step, before = out[j], out[j - 1]
        if step.name not in going or len(step.args) != 1 or step.args[0] not in sources or not before.args \
                or before.name not in fetches:
            continue
        thing = before.args[0]
        if thing == step.args[0] or thing in sources or any(thing in s.args or s == step for s in out[:j - 1]):
            continue
        out[j - 1], out[j] = step, before
    return out


def _left_twice(domain: Domain, actions: list[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without a step that leaves or gives a thing where the step right before on it did
    already ("leave it on the coffee table" as `place(mail, coffee_table) deliver(mail, coffee_table)`:
    a small editor's two readings of one verb), and those steps."""
    giving = {s.name for s in _giving_actions(domain)}
    out: list[Action] = []
    taken: list[Action] = []
    for step in actions:
        earlier = next((s for s in reversed(out) if step.args and step.args[0] in s.args), None)
        if step.name in giving and len(step.args) == 2 and earlier is not None and earlier.name in giving \
                and earlier.name != step.name and earlier.args == step.args:
            taken.append(step)
        else:
            out.append(step)
    return out, taken


def _where_the_command_sends_it(domain: Domain, command: str, mentions: Sequence[Mention],
                                actions: list[Action]) -> tuple[list[Action], list[Action], list[Action]]:
    """`actions` where a thing is given to, or left at, what the command sends it to, not someone it
    never names: "take the apple and the banana to the kitchen" as `deliver(apple, roommate)` (a small
    editor's copy of its neighbour's recipient) is `deliver(apple, kitchen)`; and where the program
    gives the thing to one the command names too ("bring me the apple" as `deliver(apple, roommate)
    deliver(apple, user)`), the step to the unnamed one goes. Only a step of two entities whose first
    the command names and whose second it does not; the entity it is sent to is the first after "to"
    past the thing and the things joined to it ("the apple and the banana to the kitchen"), and the
    step's action must take the two. With the steps put in and those taken out."""
    named = {m.entity for m in mentions}
    out, made, taken = list(actions), [], []
    for step in actions:
        if len(step.args) != 2 or step.args[0] not in named or step.args[1] in named \
                or step.args[1] not in domain.entities:
            continue
        to = _sent_to(command, mentions, step.args[0])
        instead = Action(step.name, (step.args[0], to)) if to is not None else None
        at = out.index(step)
        if instead is not None and instead not in out and domain.check(instead) is None:
            out[at] = instead
            made.append(instead)
            taken.append(step)
        elif any(s.args[0] == step.args[0] and s.args[1] in named for s in out if len(s.args) == 2 and s is not step
                 and s.name == step.name):
            taken.append(out.pop(at))  # given to one it names as well: not also to one it does not
    return out, made, taken


def _sent_to(command: str, mentions: Sequence[Mention], thing: str) -> str | None:
    """What the command sends `thing` to: the entity right after "to", past the thing's mention, the
    things joined to it by "and" or a comma, and where it comes from ("the apple from the table to the
    kitchen"); None where none is."""
    for k, mention in enumerate(mentions):
        if mention.entity != thing:
            continue
        while k + 1 < len(mentions) and _JOIN.fullmatch(command[mentions[k].end:mentions[k + 1].start].lower()):
            k += 1
        while k + 1 < len(mentions) and comes_from(command, mentions[k + 1]):  # "from the table to ..."
            k += 1
        between = [w for w in _WORD.findall(command[mentions[k].end:mentions[k + 1].start].lower())
                   if w not in SKIPPED] if k + 1 < len(mentions) else []
        if between == [TO]:
            return mentions[k + 1].entity
    return None


def _not_back_where_it_came_from(domain: Domain, command: str, mentions: Sequence[Mention], actions: list[Action],
                                 sources: set[str]) -> tuple[list[Action], list[Action], list[Action]]:
    """`actions` where no step leaves a thing where the command says it comes from, and only there
    ("fetch my keys from the bedside table" as `grab(keys) deliver(keys, bedside_table)`, a small
    editor's copy of its neighbour's `deliver(x, user)` with the one place the command names): after a
    verb that brings a thing back to whom asks (`BRINGS_BACK`: "fetch", "get", "bring"), it is given to
    the speaker (whom "me" names, where the domain names one and the step's action takes them);
    otherwise the step goes. A step whose thing the program uses again is left alone, unless a later
    step leaves or gives it elsewhere ("move the chips from the countertop to the coffee table" as
    `place(chips, countertop) place(chips, coffee_table)`): then it goes. After such a verb, a thing
    left where the command names no place, or only where it sends the robot, and sent to no one and
    nowhere (`_brought_to_no_one`: "bring the cake" as `deliver(cake, living_room)`), is given to the
    speaker too. With the steps put in and those taken out."""
    out, added, taken = list(actions), [], []
    speaker = domain.derived("speaker", lambda: next((m.entity for m in resolver_for(domain).mentions(SPEAKER)), None))
    giving = {s.name for s in _giving_actions(domain)}
    nav = navigation_action(domain)
    gone_to = _only_gone_to(domain, command, mentions)
    for j, step in reversed(list(enumerate(out))):
        if step.name not in giving or (nav is not None and step.name == nav.name) or len(step.args) != 2 \
                or step.args[0] in sources:
            continue
        thing = next((m for m in mentions if m.entity == step.args[0]), None)
        # given back to the speaker, after a verb that brings the thing back ("fetch", "get", "bring")
        back = Action(step.name, (step.args[0], speaker)) if speaker is not None and thing is not None \
            and set(words_before(command, thing)[-2:]) & BRINGS_BACK else None
        if step.args[1] not in sources:
            # "bring the cake" as `deliver(cake, living_room)`, "go to the kitchen and bring the cake" as
            # `deliver(cake, kitchen)`: to the speaker
            if back is not None and back not in out and domain.check(back) is None \
                    and _brought_to_no_one(domain, command, mentions, step, gone_to):
                taken.append(out.pop(j))
                out.insert(j, back)
                added.append(back)
            continue
        onward = any(later.name in giving and len(later.args) == 2 and later.args[0] == step.args[0]
                     and later.args[1] not in sources for later in out[j + 1:])
        if not onward and any(step.args[0] in later.args for later in out[j + 1:]):
            continue
        taken.append(out.pop(j))
        if not onward and back is not None and back not in out and domain.check(back) is None:
            out.insert(j, back)
            added.append(back)
    return out, added, taken


def _brought_to_no_one(domain: Domain, command: str, mentions: Sequence[Mention], step: Action,
                       gone_to: set[str]) -> bool:
    """Whether a step that leaves a thing at a place leaves it where the command names no place, or
    only where it sends the robot (`gone_to`), and the command sends the thing to no one and nowhere:
    nothing after "to" past it, and no other entity it names that the step's action could take instead
    ("bring my roommate the cake")."""
    thing, place = step.args
    if _sent_to(command, mentions, thing) is not None \
            or not (place in gone_to or not any(m.entity == place for m in mentions)):
        return False
    return not any(m.entity in domain.entities and m.entity not in gone_to and m.entity != thing
                   and Action(step.name, (thing, m.entity)) != step and domain.check(Action(step.name, (thing, m.entity))) is None
                   for m in mentions)


def _only_gone_to(domain: Domain, command: str, mentions: Sequence[Mention]) -> set[str]:
    """The entities the command names only as where it sends the robot ("go to the kitchen and ..."):
    every mention of them right after "to" after a one-word keyword of an action that goes somewhere."""
    verbs = {k.lower() for name in going_actions(domain) for k in domain.actions[name].keywords if " " not in k}
    by_entity: dict[str, list[Mention]] = {}
    for m in mentions:
        by_entity.setdefault(m.entity, []).append(m)
    return {e for e, ms in by_entity.items()
            if all((before := words_before(command, m)[-2:]) and before[-1] == TO and len(before) == 2 and before[0] in verbs
                   for m in ms)}


def _left_before_given(domain: Domain, out: list[Action], thing: str, whom: str, where: frozenset[str],
                       in_clause: Sequence[Mention]) -> tuple[list[Action], list[Action]]:
    """Take out (and return, with the step put in its place) the step that leaves `thing` at a place
    right before the step that gives it to `whom`, where the giving's clause does not name that place
    ("leave the chart at the nurses station for the doctor" asks for both). Where no step before took the thing, the domain's fetch
    step (`Arrivals.fetch`) takes its place: it was carried there."""
    giving = next(k for k, step in enumerate(out) if thing in step.args and whom in step.args)
    on_thing = [j for j in range(giving) if thing in out[j].args]
    if not on_thing or not _leaves(domain, out[:giving], on_thing[-1], {thing}, where, whom) \
            or out[on_thing[-1]].args[1] in {m.entity for m in in_clause}:
        return [], []
    at = on_thing[-1]
    left = out.pop(at)
    fetch = arrivals_of(domain).fetch
    if len(on_thing) == 1 and fetch and domain.check(Action(fetch, (thing,))) is None:
        out.insert(at, Action(fetch, (thing,)))
        return [left], [out[at]]
    return [left], []


def _leaves(domain: Domain, steps: Sequence[Action], j: int, things: set[str], where: frozenset[str],
            recipient: str | None = None) -> bool:
    """Whether `steps[j]` leaves one of `things` at a place and is the last step on it: "bring a blanket to
    the patient in room 102" is no `drop_off(blanket, room_102)` once the blanket is handed to the
    patient. A place is one of `where`, or, given the `recipient`, what a step of an action that could
    not take the recipient there puts the thing at (the home, whose way to places takes anything, has
    no places to read: "get the candy from the kitchen and bring it to my nephew" as `place(candy,
    kitchen_cabinets)`, where `place` takes no person)."""
    step = steps[j]
    nav = navigation_action(domain)
    if len(step.args) != 2 or step.args[0] not in things or (nav is not None and step.name == nav.name) \
            or any(step.args[0] in s.args for s in steps[j + 1:]):
        return False
    schema = domain.actions.get(step.name)
    return step.args[1] in where or (recipient is not None and schema is not None and len(schema.params) == 2
                                     and not domain.fits(recipient, schema.params[1]))


def usual_recipients(domain: Domain) -> dict[str, tuple[str, str]]:
    """Whom the worked examples give a thing to at a kind of place when their command names no one:
    "Bring fresh towels to room 102" ends `navigate(room_102) ... unload(towels, guest)`, so a thing taken
    to a room goes to the guest. By the place's type: (the giving action, the recipient), where the
    examples agree on one."""
    def build() -> dict[str, tuple[str, str]]:
        nav, where = navigation_action(domain), places(domain)
        giving = {s.name for s in _giving_actions(domain)}
        seen: dict[str, set[tuple[str, str]]] = {}
        for example in domain.examples:
            named = {m.entity for m in resolver_for(domain).mentions(example.command)}
            here: str | None = None
            for step in example.actions:
                if nav is not None and step.name == nav.name:
                    here = first_place(domain, step, where)
                elif step.name in giving and here is not None and step.args[1] not in named | where:
                    seen.setdefault(_kind(domain, here), set()).add((step.name, step.args[1]))
        return {kind: next(iter(found)) for kind, found in seen.items() if len(found) == 1}

    return domain.derived("usual-recipients", build)


def _kind(domain: Domain, name: str) -> str:
    """An entity's first type: the kind of place it is."""
    entity = domain.entity(name)
    return entity.types[0] if entity else ""


def _to_the_usual_recipient(domain: Domain, command: str, mentions: Sequence[Mention], actions: list[Action],
                            limit: int) -> tuple[list[Action], list[Action]]:
    """"Bring an extra pillow to room 101": a thing the program acts on and never gives, taken to a place
    after "to" (or fetched "for" it: "fetch a pillow for room 102") where the examples give things to
    someone the command does not name (`usual_recipients`), is given to them there: after the
    program's steps at that place, or where it has none, after its last step on the thing with the
    way there first."""
    usual, where, nav = usual_recipients(domain), places(domain), navigation_action(domain)
    if not usual or nav is None or len(actions) >= limit:
        return actions, []
    giving = {s.name for s in _giving_actions(domain)}
    given_already = {step.args[0] for step in actions if step.name in giving and step.args}
    used = {arg for step in actions for arg in step.args}
    for place in (m for m in mentions if m.entity in where):
        kind = _kind(domain, place.entity)
        if kind not in usual:
            continue
        name, whom = usual[kind]
        if preposition_before(command, place) not in (TO, FOR) and not _left_there(domain, command, mentions, place, name):
            continue
        if any(domain.fits(m.entity, domain.actions[name].params[1]) for m in mentions):
            return actions, []  # the command names whom: the reading of "for"/"to" decides
        things = [m.entity for m in mentions if m.start < place.start and m.entity in used
                  and m.entity not in given_already and domain.check(Action(name, (m.entity, whom))) is None]
        if not things:
            continue
        there = [i for i, s in enumerate(actions) if place.entity in s.args]
        if there:  # after the steps there (the way to it is the way to places' to put in), before moving on
            at = next((i for i in range(there[-1] + 1, len(actions)) if actions[i].name == nav.name), len(actions))
            steps = []
        else:  # the way there after the last step on the things
            at = max(i for i, s in enumerate(actions) if any(t in s.args for t in things)) + 1
            steps = [Action(nav.name, (place.entity,))]
        steps = (steps + [Action(name, (thing, whom)) for thing in dict.fromkeys(things)])[:limit - len(actions)]
        return actions[:at] + steps + actions[at:], steps
    return actions, []


def _left_there(domain: Domain, command: str, mentions: Sequence[Mention], place: Mention, giving: str) -> bool:
    """"Drop off the towels in room 101": a place right after a thing with "in" or "at" is where the thing
    goes, where the verb before the thing is a keyword of the giving action (after "pick up" it says
    where the thing is)."""
    before = [m for m in mentions if m.end <= place.start]
    if not before or place_link(command, before[-1], place) not in ("in", "at"):
        return False
    words = words_before(command, before[-1])
    return any(ends_with(words, k) for k in domain.actions[giving].keywords)


def _indirect_objects(domain: Domain, command: str, mentions: Sequence[Mention], where: frozenset[str]) -> dict[int, int]:
    """The mentions that are whom a fetch or giving verb's thing is for, by index, each with the
    thing's: "get the visitor some water", "fetch the doctor the chart" (an entity that is no place,
    right after the verb, then the thing with only determiners between). The verb is a keyword of
    the domain's fetch step (cas.pipeline.arrival) or of an action that gives the thing to them, so
    "show me the photo" says nothing of giving."""
    # the fetch step the way to places reads, or, in a domain whose examples write no way (the home),
    # the one its examples do right before acting on the thing elsewhere ("get me a soda": `grab`)
    fetch = arrivals_of(domain).fetch or fetch_reading(domain)[0]
    out: dict[int, int] = {}
    for i, (whom, thing) in enumerate(zip(mentions, mentions[1:])):
        between = _WORD.findall(command[whom.end:thing.start].lower())
        if whom.entity in where or whom.entity == thing.entity or any(w not in SKIPPED for w in between):
            continue
        before = words_before(command, whom)
        verbs = [s for s in domain.actions.values() if s.params and domain.fits(thing.entity, s.params[0])
                 and (s.name == fetch or domain.check(Action(s.name, (thing.entity, whom.entity))) is None)]
        if any(ends_with(before, k) for s in verbs for k in s.keywords):
            out[i] = i + 1
    return out


def _pronoun_recipients(domain: Domain, command: str, mentions: Sequence[Mention], where: frozenset[str]) -> list[Mention]:
    """An object pronoun right before a thing ("bring the visitor to the meeting room and get her some
    coffee", "fetch him the chart"), as a mention of whom it stands for: the latest entity named before
    it that is no place and that a giving action can give the thing to. Whether a verb of fetching or
    giving comes before it is `_indirect_objects`' to read, as for a name."""
    out = []
    for pronoun in _RECIPIENT_PRONOUN.finditer(command):
        thing = next((m for m in mentions if m.start >= pronoun.end()), None)
        between = _WORD.findall(command[pronoun.end():thing.start].lower()) if thing is not None else []
        # "her" is whom only before an article ("get her some coffee"); before the thing it is a
        # possessive ("get the professor her notebook")
        if thing is None or any(w not in SKIPPED for w in between) or \
                (pronoun.group().lower() == "her" and not (between and between[0] in _ARTICLES)):
            continue
        whom = next((m for m in reversed(mentions) if m.end <= pronoun.start() and m.entity not in where
                     and m.entity != thing.entity
                     and any(domain.check(Action(s.name, (thing.entity, m.entity))) is None for s in _giving_actions(domain))),
                    None)
        if whom is not None:
            out.append(Mention(whom.entity, pronoun.start(), pronoun.end(), pronoun.group()))
    return out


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
