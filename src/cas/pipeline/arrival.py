"""Going where each step happens (`PipelineConfig.arrive`).

A person writing a program for a robot that moves writes the way there: "Get the pasta from the
kitchen and serve it at the window table" is `go_to(kitchen) pick_up(pasta) go_to(window_table)
serve(pasta, window_table)`. A domain written as YAML alone has no model of where the robot is, and a
small model leaves the way out. A domain with a PDDL model whose people write every step gets the way
from its planner where a step's precondition needs it (`+runnable`, cas.sim.repair), but not where
the PDDL cannot say: speech to a person in another room, a place the command names for its own sake.
So `auto` is on in a domain with a navigation action and either no PDDL model or one whose people
write every step (`writes_every_step`); it is off where they write key steps only, as in the home,
where the way to a place is no key step. Three readings put the way in, from the domain file and the
command only:

- **A place the command names and the program leaves out** (`go_to(kitchen)` above, where the program
  is `pick_up(pasta) ...`): the robot goes there, unless the place comes after a negation in its clause
  ("don't go to the laundry, go to the front desk") or after the copula of a condition. After "to",
  "into", "towards" or "for" it goes there after the steps of that clause ("take the sample to the
  lab": pick up, then go); after any other word ("from", "at", "in", or none) before them, and before
  the first step on a thing the command says is there, in whichever clause ("pick up the keys and the
  documents from reception"). A step that says what the command reports belongs to the report's
  clause ("..., then let the professor know it has started"). A clause with no step of its own
  ("..., then come back to the front desk") goes at the end. A place named only inside what is to be
  said ("tell the chef that table two wants a salad") is not one, nor is what a speech verb says
  where a step of the program says it ("announce room service", where room service is also the name
  of the tray the restaurant has).
- **A step at a place the robot is not at** (`serve(pasta, window_table)` right after `pick_up(pasta)`):
  the robot goes there first, where the domain's worked examples write the way so (an example that
  goes to a place right before a step there). An action the examples show at a place more often
  without the way than with it (`seat(guest, window_table)` right after greeting at the door) keeps
  without it.
- **A thing where the file says it is found** (an entity's `location`: the soup in the kitchen; in a
  domain with PDDL, the one place an initial fact ties it to, `person_in professor office`): before
  the first step on it the robot goes there and takes it with the fetch step, the action the worked
  examples do first to a thing right where it is found (`go_to(kitchen) pick_up(soup)`), unless that
  first step is the fetch itself, or a step on the thing alone that takes it nowhere (not carried,
  naming no place or person besides: "turn on the projector in the classroom" goes there and switches
  it on). A thing the program puts where the file says it is found is not there now ("take the books
  back to the library"): it is taken where the robot is, and the program's own move there right
  before taking it goes. Things found in one place are taken on one visit ("the soup and the
  salad"), and a thing found elsewhere, for the same step just done at the same place, is fetched
  before the way there ("the pasta and a glass of wine to the window table": both fetched, then both
  served), and a thing for someone nobody places, given after the robot went somewhere, is fetched
  before the way there, since the one it is for is where the robot went ("knock on room 101 and give
  the guest the newspaper"), and one given to someone nobody places whom the steps right before only
  look for is fetched before the search ("find the intern and give her the badge": the badge first,
  then the search), and a person with a `location` whom the command addresses ("tell the
  chef that ...") is gone to as a place the command names. Each entity of a step is gone to where it is: the thing it acts
  on is fetched, then the robot goes where the person it is given to is. What the fetch step cannot
  take (a person, a fixture) stays where it is found, or where a step with a place took it ("escort
  the visitor to the meeting room"), and the robot goes back there for a later step on it ("bring
  Anna her laptop and a coffee": to her office again with the coffee). This reading also goes with
  the examples' way of writing.
- **Where the command says a thing or person is** (`command_locations`), for that command only:
  "the bags from the lobby" (and every thing coordinated before it: "the keys and the documents from
  reception"), and "in", "at" or "inside" a place where a preposition comes before
  the entity ("to the guest in room 205"), or after a verb's object on which no step takes a place
  ("welcome the guests at table two": `object_locations`). It wins over the file's `location`, and the
  place is gone to for the step on the entity, not for its own sake. After a verb, "put the towels in room 101" says
  where they go, so a direct object's "in" is left to the first reading.

A move of the program's own after which nothing is done there (the robot goes on elsewhere at once),
or one to where the robot already is ("collect the tray from room 101": the way there put in before
the pick-up, the model's own move there after it), is taken out, and reported with the steps added. So
is a move of the program's own that comes before every step of a clause that happens earlier (the model's
`navigate(laundry)` first for "bring breakfast to room 101 and then go to the laundry"), or before a
step of such a clause at another place ("take the balls to the gym and then go back to the classroom"
with the way back before the balls are put down): first, so that its place is read as one the
program leaves out, and the way there goes after its clause's steps.

Where the file has worked examples and none of them moves the robot, its people do not write the way,
and nothing is put in.

A *place* is an entity the navigation action accepts: the action with `role: navigation`, or, in a
file that gives no action that role, the action the command "go to ..." reads as (its keywords), when it
takes one entity of declared types (not `any`, under which every entity would be a place).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from cas.actions import Action
from cas.domain.model import ANY, ActionSchema, Domain
from cas.pipeline.candidates import clause_order, clause_spans
from cas.pipeline.coordination import coordinated_groups
from cas.pipeline.postprocess import negation_at, postprocessor_for
from cas.pipeline.reported import Report, speech_actions, speech_verbs
from cas.pipeline.resolve import Mention, resolver_for
from cas.pipeline.wording import ends_with, preposition_before, words_before

ARRIVE = ("auto", "on", "off")
# a place after one of these is where the robot ends up, so it goes there after the clause's steps
TOWARDS = frozenset({"to", "into", "towards", "toward", "for", "onto"})
# "the guest in room 205": a place after one of these words says where the entity before it is (each
# reading takes the words it trusts: `place_link`)
_LINK = re.compile(r"\s+(in|at|on|inside|from|out of|near|by)\s+(?:(?:the|a|an|my|your|our|his|her|their)\s+)?")
_INSIDE = frozenset({"in", "at", "on", "inside"})
# words before an entity whose "in ..." says where it is ("to the guest in room 205", "for the patient in ...")
_BEFORE_MODIFIED = frozenset({"to", "for", "with", "from", "near", "beside", "by", "about"})


@dataclass(frozen=True)
class Arrivals:
    """What a domain's worked examples say of the way to a place (`arrivals_of`)."""

    writes_way: bool  # the examples use the navigation action at all (or there are none to say otherwise)
    before_steps: bool  # an example goes to a place right before a step there
    without: frozenset[str]  # actions the examples show at a place more often without the way than with it
    fetch: str | None = None  # what the examples do first to a thing where the file says it is found (`pick_up`)
    carried: frozenset[str] = frozenset()  # actions the examples do to a thing only after fetching it (`drop_off`)
    # actions of no parameters that every example does right after going to one place (`charge`: the dock)
    sited: tuple[tuple[str, str], ...] = ()
    # the examples write the way only to fetch a thing where it is found: they never go to a place right
    # before a step there (`drop_off(tube, workshop)` with no `walk_to` before it), but they do go to where
    # a thing is before their fetch step (`walk_to(storage_room) take(tube)`). Only in a domain without
    # PDDL: with it, the steps the PDDL needs are the runnable repair's, which takes one thing at a time
    # where the robot's hand holds one (the lab)
    fetches_only: bool = False


def as_arrive(value: str) -> str:
    """`+arrive=auto|on|off` checked (one message for the library and the CLI)."""
    from cas.errors import checked_option

    return checked_option("arrive", value, ARRIVE)


def navigation_action(domain: Domain) -> ActionSchema | None:
    """The action that takes the robot to a place: the file's `role: navigation` one, else what "go to"
    reads as through the keywords; None where it takes no one entity of declared types."""
    def place_taking(schema: ActionSchema) -> bool:
        entity_params = [p for p in schema.params if not p.is_text]
        return len(entity_params) == 1 and ANY not in entity_params[0].types

    return domain.derived("navigation_action",
                          lambda: action_for(domain, "navigation", (["go", "to"], ["go"]), place_taking))


def action_for(domain: Domain, role: str, phrases: Sequence[list[str]], fits) -> ActionSchema | None:
    """The file's action with `role` where it `fits` (None where it does not); in a file that gives no
    action that role, the first one that fits among those the words of `phrases` read as through the
    keywords, in their order ("go to", then "go")."""
    declared = [s for s in domain.actions.values() if s.role == role]
    if declared:
        return declared[0] if fits(declared[0]) else None
    post = postprocessor_for(domain)
    for phrase in phrases:
        _, forms = post.keywords_at(phrase, 0)
        read = next((s for f in forms for s in post.candidates(f) if fits(s)), None)
        if read is not None:
            return read
    return None


def arrives_by_default(domain: Domain) -> bool:
    """Whether `+arrive=auto` puts the way in: the domain has a navigation action, and either no PDDL
    model or one whose people write every step (`writes_every_step`). Where they write key steps only,
    as in the home, the way to a place is no key step."""
    def build() -> bool:
        if navigation_action(domain) is None:
            return False
        from cas.sim.repair import writes_every_step  # the planner only where the domain has PDDL

        return not domain.pddl or writes_every_step(domain)

    return domain.derived("arrives_by_default", build)


def going_actions(domain: Domain, roles: tuple[str, ...] = ("navigation",)) -> frozenset[str]:
    """The actions that take the robot somewhere: those of the file's `roles` (`navigation`; with
    `search`, looking for someone too), and the navigation action the keywords read."""
    nav = navigation_action(domain)
    return frozenset({name for name, schema in domain.actions.items() if schema.role in roles}
                     | ({nav.name} if nav is not None else set()))


def places(domain: Domain) -> frozenset[str]:
    """The entities the navigation action accepts (empty where there is none)."""
    nav = navigation_action(domain)
    if nav is None:
        return frozenset()
    param = next(p for p in nav.params if not p.is_text)
    return frozenset(domain.candidates(param))


def first_place(domain: Domain, action: Action, where: frozenset[str]) -> str | None:
    """The first of a step's arguments that is a place: where the step happens (or the robot goes)."""
    return next((a for a in action.args if a in where), None)


def arrivals_of(domain: Domain) -> Arrivals:
    """Read from the worked examples, once: whether they write the way to a place before a step there,
    the actions they show at a place more often without it, and their fetch step."""
    def build() -> Arrivals:
        nav, where = navigation_action(domain), places(domain)
        if nav is None:
            return Arrivals(False, False, frozenset())
        counts: dict[str, list[int]] = {}  # action -> [with the way, without]
        fetches: dict[str, int] = {}  # a one-entity action done first to a thing right where it is found
        for example in domain.examples:
            # where the file or the example's command says a thing is ("the medicine from the pharmacy")
            told = command_locations(domain, example.command, resolver_for(domain).mentions(example.command), where)
            for before, step in zip(example.actions, example.actions[1:]):
                things = [a for a in step.args if a in domain.entities and a not in where]
                if before.name == nav.name and len(things) == 1 and len(step.args) == 1 \
                        and (told.get(things[0]) or _location(domain, things[0], where)) in before.args:
                    fetches[step.name] = fetches.get(step.name, 0) + 1
            here: str | None = None
            previous: Action | None = None
            for step in example.actions:
                if step.name == nav.name:
                    here = first_place(domain, step, where)
                else:
                    place = first_place(domain, step, where)
                    if place is not None:
                        went = previous is not None and previous.name == nav.name and here == place
                        if went or here != place:
                            counts.setdefault(step.name, [0, 0])[0 if went else 1] += 1
                previous = step
        writes_way = not domain.examples or any(step.name == nav.name for ex in domain.examples for step in ex.actions)
        fetch = max(fetches, key=lambda name: fetches[name]) if fetches else None
        before_steps = any(w for w, _ in counts.values())
        return Arrivals(writes_way, before_steps,
                        frozenset(name for name, (w, wo) in counts.items() if wo > w), fetch,
                        carried_actions(domain, fetch, nav.name, where), _sited(domain, nav.name, where),
                        fetches_only=not before_steps and fetch is not None and not domain.pddl)

    return domain.derived("arrivals", build)


def _sited(domain: Domain, nav: str, where: frozenset[str]) -> tuple[tuple[str, str], ...]:
    """The actions of no parameters that every worked example doing them does right after going to
    one and the same place, with that place: `charge()` is done at the dock ("go charge your battery":
    `navigate(charging_dock) charge()`), so "... and then go charge" goes there first."""
    seen: dict[str, set[str | None]] = {}
    for example in domain.examples:
        for k, step in enumerate(example.actions):
            if domain.actions[step.name].params:
                continue
            before = example.actions[k - 1] if k else None
            seen.setdefault(step.name, set()).add(first_place(domain, before, where)
                                                  if before is not None and before.name == nav else None)
    return tuple((name, next(iter(at))) for name, at in seen.items() if len(at) == 1 and None not in at)  # type: ignore[misc]


def thing_of(domain: Domain, step: Action, where: frozenset[str], instances: bool = True) -> str | None:
    """What a step acts on: its first entity that is no place; a further instance (`plate_2`) counts
    unless `instances` is off (the worked examples are read by the file's own entities)."""
    known = domain.entity if instances else domain.entities.get
    return next((a for a in step.args if known(a) is not None and a not in where), None)


def carried_actions(domain: Domain, fetch: str | None, nav: str, where: frozenset[str]) -> frozenset[str]:
    """The actions that the worked examples do to a thing (their first entity that is no place) only
    after their fetch step took it: "Take the medicine from the pharmacy to room 101" does
    `pick(medicine)` before `drop_off(medicine, room_101)`, so `drop_off` is carried."""
    if fetch is None:
        return frozenset()
    counts: dict[str, list[int]] = {}  # action -> [on a thing fetched before, on one not]
    for example in domain.examples:
        fetched: set[str] = set()
        for step in example.actions:
            if step.name == fetch:
                fetched.update(step.args)
                continue
            thing = thing_of(domain, step, where, instances=False)
            if step.name != nav and thing is not None:
                counts.setdefault(step.name, [0, 0])[0 if thing in fetched else 1] += 1
    return frozenset(name for name, (after, before) in counts.items() if after and not before)


def _unfetched(domain: Domain, step: Action, arrivals: Arrivals, seen: set[str], where: frozenset[str],
               found: Callable[[str], str | None]) -> Action | None:
    """The fetch of the thing a carried step acts on, where nothing before took it and no place is known
    for it (`found`: a known one is the fetch of the reading by location), as in "deliver the medication
    to room 101": `pick(medicine)` first; else None."""
    thing = thing_of(domain, step, where)
    fetch = arrivals.fetch
    if thing is None or thing in seen or found(thing) or fetch is None or step.name not in arrivals.carried:
        return None
    taking = Action(fetch, (thing,))
    return taking if domain.check(taking) is None else None


def arrival_summary(domain: Domain) -> dict | None:
    """What `+arrive` reads from this domain file, for `cas domain` to show: the navigation action, its
    places, what the worked examples say (the actions of no parameters done at one place among them),
    each location, and the locations it cannot use (not a place the navigation action takes); None
    where there is no navigation action."""
    nav = navigation_action(domain)
    if nav is None:
        return None
    where = places(domain)
    found = locations(domain)
    arrivals = arrivals_of(domain)
    return {"navigation": nav.name, "places": sorted(where), "writes_way": arrivals.writes_way,
            "before_steps": arrivals.before_steps, "fetches_only": arrivals.fetches_only,
            "without": sorted(arrivals.without), "fetch": arrivals.fetch, "carried": sorted(arrivals.carried),
            "sited": dict(arrivals.sited),
            "locations": {n: loc for n, loc in found.items() if loc in where},
            "unused_locations": {n: loc for n, loc in found.items() if loc not in where}}


def command_locations(domain: Domain, command: str, mentions: Sequence[Mention], where: frozenset[str]) -> dict[str, str]:
    """Where the command says a thing or person is, for this command only: a place right after it with
    "from" or "out of" ("the suitcases from the lobby", and so every thing coordinated before it: "the
    keys and the documents from reception"), or the place of a machine or person there ("the rack out of
    the freezer": the freezer's room), or a place with "in", "at" or "inside" where a preposition comes
    before it ("to the guest in room 205"). After a verb, "put the towels in room 101" says where they
    go, so a direct object with "in" is left to the first reading."""
    out: dict[str, str] = {}
    groups = coordinated_groups(domain, command, mentions)
    for thing, place in zip(mentions, mentions[1:]):
        if thing.entity in where:
            continue
        link = place_link(command, thing, place)
        if link == "from" and (source := place.entity if place.entity in where else _location(domain, place.entity, where)):
            group = next((g for g in groups if thing.entity in g), [thing.entity])
            for each in group[:group.index(thing.entity) + 1]:
                out.setdefault(each, source)
        elif place.entity not in where:
            continue
        elif link in _INSIDE and preposition_before(command, thing) in _BEFORE_MODIFIED:
            out.setdefault(thing.entity, place.entity)
    return out


def place_link(command: str, thing: Mention, place: Mention) -> str | None:
    """The word that joins a mention to the mention right after it when only a determiner may stand
    beside it ("in" for "the guest in room 205"; "in", "at", "inside", "from", "near" or "by"), else None."""
    link = _LINK.fullmatch(command[thing.end:place.start].lower())
    return ("from" if link.group(1) == "out of" else link.group(1)) if link else None


def object_locations(domain: Domain, command: str, mentions: Sequence[Mention], where: frozenset[str],
                     actions: Sequence[Action]) -> dict[str, str]:
    """Where the command says a verb's object is: "welcome the guests at table two" names where the
    guests are, since no step on them takes a place; "put the towels in room 101" says where they go,
    since `drop_off(towels, room_101)` does, and so does "drop off the towels in room 101" where the
    verb's actions take the thing and something more (`unload(towels, guest)`: `command_locations`
    leaves all of these to this). Every thing coordinated before the object is there too ("turn on
    the lights and the projector in the boardroom")."""
    out: dict[str, str] = {}
    groups = coordinated_groups(domain, command, mentions)
    for thing, place in zip(mentions, mentions[1:]):
        if thing.entity in where or place.entity not in where or preposition_before(command, thing) in _BEFORE_MODIFIED:
            continue
        if _puts_somewhere(domain, command, thing) or place_link(command, thing, place) not in _INSIDE:
            continue
        group = next((g for g in groups if thing.entity in g), [thing.entity])
        for each in group[:group.index(thing.entity) + 1]:
            steps = [step for step in actions if each in step.args]
            if steps and not any(a in where for step in steps for a in step.args):
                out.setdefault(each, place.entity)
    return out


def _puts_somewhere(domain: Domain, command: str, thing: Mention) -> bool:
    """Whether the verb right before a mention is a keyword only of actions that take it and something
    more ("drop off the towels": `unload(towels, guest)`), so a place after it is where it goes."""
    words = words_before(command, thing)
    verbs = [schemas for form, schemas in postprocessor_for(domain).by_keyword.items() if ends_with(words, form)]
    schemas = [s for found in verbs for s in found]
    return bool(schemas) and all(len(s.params) > 1 and domain.fits(thing.entity, s.params[0]) for s in schemas)


def _said(domain: Domain, command: str, mention: Mention, actions: Sequence[Action]) -> bool:
    """Whether a mention is what a speech verb says, and a step of the program says it: "announce room
    service" names no tray to fetch from the restaurant. (Where the mention is not right after the
    verb, "look for the nurse at the front desk", a step that says it is no reason to stay put.)"""
    verb = preposition_before(command, mention)
    speaking = {s.name for s in postprocessor_for(domain).by_keyword.get(verb, []) if any(p.is_text for p in s.params)}
    said = " ".join(arg.lower() for step in actions if step.name in speaking
                    for arg, param in zip(step.args, domain.actions[step.name].params) if param.is_text)
    return bool(re.search(rf"\b{re.escape(mention.text.lower())}\b", said))


def clause_index(spans: Sequence[tuple[int, int]], position: int) -> int:
    """The index of the clause a character position falls in (the last one starting at or before it)."""
    index = 0
    for i, (start, _) in enumerate(spans):
        if start <= position:
            index = i
    return index


def arrived(domain: Domain, command: str, mentions: Sequence[Mention], reports: Sequence[Report],
            actions: Sequence[Action], limit: int) -> tuple[list[Action], list[Action], list[Action]]:
    """`actions` with the way to each place put in (the module's readings), at most `limit` steps; the
    steps added; and the program's own moves taken out, each one to where the robot went on from at once."""
    nav = navigation_action(domain)
    where = places(domain)
    arrivals = arrivals_of(domain)
    if nav is None or not actions or not arrivals.writes_way:
        return list(actions), [], []
    out = list(actions)
    added: list[Action] = []
    spans = clause_spans(command)
    outside = [m for m in mentions if not any(r.start <= m.start < r.end for r in reports)
               and not _said(domain, command, m, actions)]
    first_clause: dict[str, int] = {}
    for m in outside:
        first_clause.setdefault(m.entity, clause_index(spans, m.start))
    said = {r.text.lower().strip(): clause_index(spans, r.start) for r in reports}
    verbs = speech_verbs(domain)
    talking = [k for k, (start, end) in enumerate(spans)
               if any(_has_phrase(_WORDS.findall(command[start:end].lower()), verb) for verb in verbs)]
    speaking = frozenset(speech_actions(domain))
    told = {**object_locations(domain, command, outside, where, actions), **command_locations(domain, command, outside, where)}
    out, strays = _without_strays(out, nav.name, _step_clauses(out, first_clause, said, talking, speaking),
                                  clause_order(command, spans), [first_place(domain, s, where) for s in out])

    # a thing the program puts where the file says it is found is not there now: it is put back
    # ("take the books back to the library"), so it is taken where the robot is
    returned = {thing for step in out if step.name not in (nav.name, arrivals.fetch)
                and (thing := thing_of(domain, step, where)) is not None
                and first_place(domain, step, where) == _location(domain, thing, where)} - set(told)

    def found(name: str) -> str | None:
        return told.get(name) or (None if name in returned else _location(domain, name, where))

    # a place the command names and the program leaves out, or the location of what it names and leaves out
    used = {arg for step in out for arg in step.args}
    for mention in outside:
        if mention.entity in used or len(out) >= limit or _forbidden(command, spans, mention):
            continue
        if arrivals.before_steps and any(place == mention.entity and thing in used for thing, place in told.items()):
            continue  # where a thing the program acts on is: the robot goes there for the step on it
        place: str | None = mention.entity
        after = preposition_before(command, mention) in TOWARDS
        if place not in where:
            place, after = found(mention.entity), False
            if place is None or place in used:
                continue
        clause = clause_index(spans, mention.start)
        step_clauses = _step_clauses(out, first_clause, said, talking, speaking)
        if after:
            at = max((i + 1 for i, c in enumerate(step_clauses) if c <= clause), default=0)
            # but before a step of the clause that gives its thing to someone the clause names, who is
            # there ("bring the salad to the table for the diner": `go_to(table) serve(salad, guest)`)
            here_named = {m.entity for m in outside if clause_index(spans, m.start) == clause}
            at = next((i for i, c in enumerate(step_clauses[:at]) if c == clause and any(
                a in here_named and a not in where and not _takeable(domain, arrivals, a) for a in out[i].args[1:])), at)
        else:
            at = next((i for i, c in enumerate(step_clauses) if c >= clause), len(out))
            # before the first step on a thing the command says is there, whichever clause it is in
            # ("pick up the keys and the documents from reception")
            at = min([at, *(i for i, s in enumerate(out) if any(told.get(a) == place for a in s.args))])
        step = Action(nav.name, (place,))
        out.insert(at, step)
        added.append(step)
        used.update((place, mention.entity))

    # a step at a place the robot is not at, or on a thing where it is found, where the examples write the way
    moved = [s for s in strays if s not in added]  # put back where its clause's steps are, or gone
    if not arrivals.before_steps and not arrivals.fetches_only:
        return out, added, moved
    # the program's own move to where a thing it puts back is found, right before it takes the thing
    # there, goes: the thing is not there ("take the books back to the library" is not `go_to(library)
    # pick_up(books) ...`)
    back = [i for i, s in enumerate(out[:-1]) if s.name == nav.name and out[i + 1].name == arrivals.fetch
            and (thing := thing_of(domain, out[i + 1], where)) in returned
            and first_place(domain, s, where) == _location(domain, thing, where) and s not in added]
    dropped: list[Action] = [out[i] for i in back]
    out = [s for i, s in enumerate(out) if i not in back]
    steps: list[Action] = []
    ways_added: list[Action] = []
    here: str | None = None
    came_from: str | None = None  # where the robot was before the last step that moved it
    seen: set[str] = set()  # what earlier steps acted on: it is with the robot, or was left where it was wanted

    sited = dict(arrivals.sited)
    for step in out:
        target = first_place(domain, step, where) or sited.get(step.name)
        if step.name == nav.name:
            if target is not None and target == here:  # a move to where the robot is already: none
                if not _forget(added, step):
                    dropped.append(step)
                continue
            steps.append(step)
            came_from, here = here, target
            continue
        # what an earlier step acted on is with the robot or where it was wanted; but one the fetch step
        # cannot take stays where it is found, or where a step took it: "bring Anna her laptop and a
        # coffee" goes back to Anna's office with the coffee
        located = [a for a in step.args if a not in where and found(a) and (a not in seen or not _takeable(domain, arrivals, a))]
        carried = _unfetched(domain, step, arrivals, seen, where, found)
        if carried is not None:  # taken where the robot was before it went to the step's place
            went = bool(steps) and steps[-1].name == nav.name and first_place(domain, steps[-1], where) == target
            steps.insert(len(steps) - 1 if went else len(steps), carried)
            ways_added.append(carried)
            seen.update(carried.args)
        ways: list[tuple[str, Action | None]] = []  # (where to go, the step to take there first)
        for k, thing in enumerate(dict.fromkeys(located)):  # the first is what the step acts on: it is fetched
            fetch = arrivals.fetch
            taking = Action(fetch, (thing,)) if k == 0 and fetch and fetch != step.name and _moves(domain, arrivals, step) \
                and domain.check(Action(fetch, (thing,))) is None else None
            # where people go only to fetch, a step on a thing done where it is (`put_away(wrench)`) has no way
            if arrivals.before_steps or taking is not None or thing != step.args[0] or step.name == fetch:
                ways.append((found(thing) or "", taking))
        if target is not None and step.name not in arrivals.without and arrivals.before_steps:
            ways.append((target, None))
        for place, first in ways:
            earlier = _departure(steps, nav.name, place) if place != here else None
            if first is not None and earlier is not None:  # taken on the robot's earlier visit there, with what it took then
                steps.insert(earlier, first)
                ways_added.append(first)
                seen.update(first.args)
                continue
            run = _same_run(steps, nav.name, here, step.name) if place != here and target is not None \
                and target == here else None
            if first is not None and run is None and place != here and target is None \
                    and _met_here(domain, step, first, where, found):
                run = _arrival(steps, nav.name, here)  # the one it is for is where the robot went: fetched before
            if first is not None and run is not None:  # fetched before the way to where the same step was just done
                trip = [Action(nav.name, (place,)), first]
                steps[run:run] = trip
                ways_added.extend(trip)
                seen.update(first.args)
                continue
            # the thing for someone nobody places is fetched before the robot looks for them ("find the
            # intern and give her the badge": the badge first, then the search, then the giving)
            meeting = _meeting(steps, step, nav.name, where, found) if first is not None and place != here else 0
            if first is not None and meeting:
                trip = [*([Action(nav.name, (place,))] if place else []), first]
                steps[len(steps) - meeting:len(steps) - meeting] = trip
                ways_added.extend(trip)
                seen.update(first.args)
                if place:
                    came_from, here = here, place
                continue
            if place != here:
                if steps and steps[-1].name == nav.name:  # it went there for nothing: it goes on from where it was
                    idle = steps.pop()
                    if not _forget(added, idle) and not _forget(ways_added, idle):
                        dropped.append(idle)  # the program's own
                    here = came_from
                if place != here:
                    way = Action(nav.name, (place,))
                    steps.append(way)
                    ways_added.append(way)
                    came_from, here = here, place
            if first is not None:
                steps.append(first)
                ways_added.append(first)
                seen.update(first.args)
        steps.append(step)
        seen.update(step.args)
        if step.name != nav.name and (place := first_place(domain, step, where)) is not None:
            # "escort the visitor to the meeting room": she is there now
            told.update((a, place) for a in step.args if a not in where)
        if target is not None and target != here:  # a step at a place, with no way there ("seat the guests at table one"), ends there
            came_from, here = here, target
    if len(steps) > limit:  # beyond the step limit: the program as the first reading left it
        return out, added, moved
    return steps, added + ways_added, dropped + moved


_WORDS = re.compile(r"[a-z']+")


def _has_phrase(words: Sequence[str], phrase: tuple[str, ...]) -> bool:
    """Whether the words hold the phrase's words in a row."""
    return any(tuple(words[i:i + len(phrase)]) == phrase for i in range(len(words) - len(phrase) + 1))


def _moves(domain: Domain, arrivals: Arrivals, step: Action) -> bool:
    """Whether a step takes its thing somewhere, so the robot must take it first: it is carried (the
    examples do it only after the fetch step) or names more than its thing (a place, a person). A step
    on the thing alone is done where the thing is ("turn on the projector in the classroom" goes there
    and switches it on; "scan the pallet")."""
    return step.name in arrivals.carried or sum(1 for a in step.args if domain.entity(a) is not None) > 1


def _takeable(domain: Domain, arrivals: Arrivals, name: str) -> bool:
    """Whether the domain's fetch step can take the entity: a thing the robot takes along, not a person
    or a fixture."""
    return arrivals.fetch is not None and domain.check(Action(arrivals.fetch, (name,))) is None


def _forbidden(command: str, spans: Sequence[tuple[int, int]], mention: Mention) -> bool:
    """Whether a mention comes after a negation in its clause ("don't go to the laundry, go to the front
    desk"), or after the copula of a condition ("if the door is open"): no place to go to for its own
    sake."""
    start, _ = spans[clause_index(spans, mention.start)]
    return negation_at(re.findall(r"[a-z'\u2019]+", command[start:mention.start].lower())) is not None


def _meeting(steps: Sequence[Action], step: Action, nav: str, where: frozenset[str],
             found: Callable[[str], str | None]) -> int:
    """How many of the last steps deal only with one to whom `step` gives its thing, who is no place
    and whom nothing places (`find(intern)` before `give(badge, intern)`): where the thing is fetched
    before them."""
    n = 0
    while n < len(steps):
        last = steps[-1 - n]
        if last.name == nav or len(last.args) != 1 or last.args[0] not in step.args[1:] \
                or last.args[0] in where or found(last.args[0]):
            break
        n += 1
    return n


def _departure(steps: Sequence[Action], nav: str, place: str) -> int | None:
    """Where the robot last left `place` in `steps`: the index of the move after its last move there
    (None where it never went there, or is there still)."""
    arrivals = [i for i, s in enumerate(steps) if s.name == nav and place in s.args]
    if not arrivals:
        return None
    return next((i for i in range(arrivals[-1] + 1, len(steps)) if steps[i].name == nav), None)


def _same_run(steps: Sequence[Action], nav: str, here: str | None, name: str) -> int | None:
    """Where the robot last went to `here`, when every step since is `name` ("serve the pasta, then the
    wine": the wine is fetched before the way to the table, as people write it), else None."""
    arrived_at = _arrival(steps, nav, here)
    if arrived_at is None or arrived_at == len(steps) - 1 or any(s.name != name for s in steps[arrived_at + 1:]):
        return None
    return arrived_at


def _arrival(steps: Sequence[Action], nav: str, here: str | None) -> int | None:
    """The index of the robot's last move to `here` in `steps`, or None."""
    return next((i for i in range(len(steps) - 1, -1, -1) if steps[i].name == nav and here in steps[i].args), None)


def _met_here(domain: Domain, step: Action, fetch: Action, where: frozenset[str],
              found: Callable[[str], str | None]) -> bool:
    """Whether a step with no place of its own is done with someone nobody says where to find, besides
    the thing fetched for it ("knock on room 101 and give the guest the newspaper": the guest): that one
    is where the robot went, so the thing is fetched before the way there, not handed over where it was
    found."""
    return any(a not in fetch.args and a not in where and domain.entity(a) is not None and found(a) is None
               for a in step.args)


def _forget(steps: list[Action], step: Action) -> bool:
    """Take this very step (not an equal one) out of a list of added steps; whether it was there."""
    for i, x in enumerate(steps):
        if x is step:
            del steps[i]
            return True
    return False


def locations(domain: Domain) -> dict[str, str]:
    """Where each entity is found, by name: its `location` in the file; else, in a domain with PDDL, the
    one place an initial fact ties it to (`item_in gloves storage_room`, `person_in professor office`).
    An entity two initial facts put in two places has none: which one a step needs is the planner's call."""
    def build() -> dict[str, str]:
        where = places(domain)
        found: dict[str, set[str]] = {}
        if domain.pddl:
            from cas.domain.pddl import init_facts

            for fact in init_facts(domain)[0]:
                if len(fact) == 3 and fact[2] in where and fact[1] in domain.entities and fact[1] not in where:
                    found.setdefault(fact[1], set()).add(fact[2])
        out = {}
        for entity in domain.entities.values():  # in the file's order
            if entity.location is not None:
                out[entity.name] = entity.location
            elif len(found.get(entity.name, ())) == 1:
                out[entity.name] = next(iter(found[entity.name]))
        return out

    return domain.derived("locations", build)


def _location(domain: Domain, name: str, where: frozenset[str]) -> str | None:
    """Where an entity is found (`locations`), when that is a place."""
    found = locations(domain).get(name)
    return found if found in where else None


def _without_strays(steps: list[Action], nav: str, step_clauses: list[int], order: list[int],
                    at_places: Sequence[str | None]) -> tuple[list[Action], list[Action]]:
    """The program without its moves that come before every step of a clause that happens earlier (the
    model's `navigate(laundry)` first for "bring breakfast to room 101 and then go to the laundry"), or
    before a step of such a clause at another place ("take the balls to the gym and then go back to the
    classroom" as `... go_to(classroom) put_down(balls, gym)`), and those moves: the place is then read
    as any the program leaves out, and the way goes where its clause's steps are. (A move after a
    clause's first step may be on the way of its later steps, those at no other place: "pick up the
    newspaper and take it to room 102" gives it there.) `at_places`: per step, the place it is at."""
    rank = {clause: at for at, clause in enumerate(order)}
    ranked = lambda i: rank.get(step_clauses[i], step_clauses[i])  # noqa: E731
    first: dict[int, int] = {}
    for i, clause in enumerate(step_clauses):
        first.setdefault(clause, i)
    late = lambda i: any(at > i and rank.get(c, c) < ranked(i) for c, at in first.items()) or any(  # noqa: E731
        ranked(j) < ranked(i) and at_places[j] is not None and at_places[j] != at_places[i]
        for j in range(i + 1, len(steps)) if steps[j].name != nav)
    strays = [i for i, step in enumerate(steps) if step.name == nav and late(i)]
    return [s for i, s in enumerate(steps) if i not in strays], [steps[i] for i in strays]


def _step_clauses(actions: Sequence[Action], first_clause: dict[str, int], said: dict[str, int],
                  talking: Sequence[int] = (), speaking: frozenset[str] = frozenset()) -> list[int]:
    """Per step, the clause it comes from: the latest clause that first names one of its entities
    ("hand them to the nurse" is the nurse's clause); a step that says what the command reports, the
    report's clause ("..., then let the professor know it has started"); a speech step that says
    neither, the next clause with a verb of speech (`talking`: "take the order at table one, then tell
    the chef" says that it is taken in the second); any other step naming none follows the one before."""
    out: list[int] = []
    for step in actions:
        named = [first_clause[a] for a in step.args if a in first_clause]
        named += [said[a.lower().strip()] for a in step.args if a.lower().strip() in said]
        before = out[-1] if out else 0
        if not named and step.name in speaking:
            named = [next((k for k in talking if k >= before), before)]
        out.append(max(named) if named else before)
    return out
