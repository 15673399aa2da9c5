"""The step people write before another even in key steps only: taking a thing before a step that
needs it in hand, going to where a step of no parameters is done (`+fetch`).

"Give the order sheet to the packer" on a warehouse robot is, as its people write it, `pick(order_sheet)
hand(order_sheet, packer)`: every worked example that hands or leaves a thing picks it up first, even
where the command says no "pick up". A domain whose people write the way to each place gets that step
from the way to places (cas.pipeline.arrival, where things are fetched where they are found); one
whose people write key steps only, with a PDDL model whose planner fills in the way (the home, a
warehouse), had nothing to put it in.

From the worked examples alone:

- **The fetch step** is the action of one entity that the examples do to a thing right before their
  next step on it, where that step takes the thing and something more (`pick(tape) hand(tape,
  packer)`: `pick`); the one done so most often.
- **A carried action** is one that the examples do to a thing (its first entity that is no place) only
  after the fetch step took it (`hand`, `place`), as cas.pipeline.arrival reads it.

A carried step on a thing that no earlier step of the program took (the fetch step, or a carried step
on it) gets the fetch step right before it (`hand(order_sheet, packer)` -> `pick(order_sheet)
hand(order_sheet, packer)`; "scan the pallet and bring it to the driver": `scan(pallet) pick(pallet)
hand(pallet, driver)`), where the fetch is admissible for the thing and the program stays within its
step limit.

An action of no parameters that every worked example does right after going to one place (`charge()`
at the charging bay: cas.pipeline.arrival's `sited`) gets the way there where the step before it is no
move there ("store the pallet in aisle two and recharge").

What a small editor copies from a neighbour around the taking is put right as well: a thing taken
again where nothing since let it go (`taken_again`), left where the next step takes it again
(`left_and_taken`), left back where the domain's initial facts start it (`left_where_it_was`), a
thing the command never names moved where it asks for no moving (`moved_unasked`), and a program
that ends by taking up again what it used (`taken_up_at_the_end`). Each only where no part of the
command asks for the step that goes.
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.actions import Action, Removal, format_sequence
from cas.domain.model import ANY, ActionSchema, Domain
from cas.pipeline.arrival import action_for, arrivals_of, carried_actions, first_place, navigation_action, places, thing_of
from cas.pipeline.search import search_action

FETCH = ("auto", "on", "off")


def as_fetch(value: str) -> str:
    """`+fetch=auto|on|off` checked (one message for the library and the CLI)."""
    from cas.errors import checked_option

    return checked_option("fetch", value, FETCH)


def fetch_reading(domain: Domain) -> tuple[str | None, frozenset[str]]:
    """The domain's fetch step and its carried actions, read once from the worked examples (module
    docstring); (None, empty) where the examples show none."""
    def build() -> tuple[str | None, frozenset[str]]:
        nav = navigation_action(domain)
        where = places(domain)
        votes: dict[str, int] = {}
        searching = search_action(domain)
        search = searching.name if searching else None
        for example in domain.examples:
            for at, step in enumerate(example.actions):
                thing = thing_of(domain, step, where, instances=False)
                before = _last_on(example.actions[:at], thing)
                if thing is not None and len(step.args) > 1 and before is not None and before.args == (thing,) \
                        and before.name not in (nav.name if nav else None, search, step.name):
                    votes[before.name] = votes.get(before.name, 0) + 1
        fetch = max(votes, key=lambda name: votes[name]) if votes else None
        return fetch, carried_actions(domain, fetch, nav.name if nav else "", where)

    return domain.derived("fetch-reading", build)


def _last_on(steps: Sequence[Action], thing: str | None) -> Action | None:
    """The last of `steps` that names `thing` (None where none does, or `thing` is None): what the
    worked example last did to it before the step at hand, with other things' steps between skipped
    (`take(bandage) find(vet) hand(bandage, vet)`: `take`)."""
    return next((step for step in reversed(steps) if thing is not None and thing in step.args), None)


def with_fetches(domain: Domain, actions: Sequence[Action], limit: int) -> tuple[list[Action], list[Action]]:
    """`actions` with the fetch step put before each carried step on a thing no earlier step took, and
    the way before each step of no parameters done at one place, at most `limit` steps; and the steps
    added."""
    fetch, carried = fetch_reading(domain)
    nav = navigation_action(domain)
    sited = dict(arrivals_of(domain).sited)
    where = places(domain)
    out: list[Action] = []
    added: list[Action] = []
    taken: set[str] = set()
    for step in actions:
        thing = thing_of(domain, step, where)
        before: Action | None = None
        if fetch is not None and step.name in carried and thing is not None and thing not in taken:
            before = Action(fetch, (thing,))
        elif nav is not None and step.name in sited and not step.args \
                and not (out and out[-1].name == nav.name and first_place(domain, out[-1], where) == sited[step.name]):
            before = Action(nav.name, (sited[step.name],))
        if before is not None and len(actions) + len(added) < limit and domain.check(before) is None:
            out.append(before)
            added.append(before)
        out.append(step)
        if thing is not None and (step.name == fetch or step.name in carried):
            taken.add(thing)
    return out, added


def fetch_steps(domain: Domain) -> frozenset[str]:
    """The domain's fetch steps: the one its worked examples show (`fetch_reading`) and the one the way
    to places reads (`Arrivals.fetch`), where there are such."""
    return frozenset(name for name in (fetch_reading(domain)[0], arrivals_of(domain).fetch) if name is not None)


def taken_again(domain: Domain, actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without a fetch step on a thing that the same fetch step took before and no step since
    has named (`grab(popcorn) open(refrigerator) grab(popcorn)`: it is in hand already), and those
    steps. Any other step on the thing may have let it go (`put_down(blue_block)`, `place(soda,
    table)`), so the fetch after it stays; so does the domain's other fetch step where its two readings
    differ (a kitchen whose examples cook the pasta before serving it reads `cook` as one: `take(eggs)
    cook(eggs)` fries what was taken). Only in a domain whose worked examples show their fetch step
    (module docstring, or the way to places' `Arrivals.fetch`)."""
    fetches = fetch_steps(domain)
    if not fetches:
        return list(actions), []
    held: dict[str, str] = {}  # thing -> the fetch step that took it
    kept: list[Action] = []
    again: list[Action] = []
    for step in actions:
        if step.name in fetches and len(step.args) == 1:
            if held.get(step.args[0]) == step.name:
                again.append(step)
                continue
            held[step.args[0]] = step.name
        else:
            for arg in step.args:
                held.pop(arg, None)
        kept.append(step)
    return kept, again


def left_and_taken(domain: Domain, asked: set[str], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without each step that leaves a thing somewhere, of an action the command asks for
    in no part (`asked`: the actions its parts ask for), where the next step on the thing is a fetch
    step that takes it again ("open the fridge and take out the leftovers" as `open(refrigerator)
    place(leftovers, refrigerator) close(refrigerator) grab(leftovers)`, the neighbour "put the
    leftovers in the fridge" copied), and those steps. Only in a domain whose worked examples show
    their fetch step (`fetch_steps`)."""
    fetches = fetch_steps(domain)
    out: list[Action] = []
    gone: list[Action] = []
    for at, step in enumerate(actions):
        thing = step.args[0] if len(step.args) == 2 and step.name not in fetches | asked else None
        after = next((later for later in actions[at + 1:] if thing in later.args), None) if thing else None
        if after is not None and after.name in fetches and after.args == (thing,) and after.name in asked:
            gone.append(step)
        else:
            out.append(step)
    return out, gone


def takes(domain: Domain, fetch: str, entity: str) -> bool:
    """Whether the fetch step may take `entity` (a thing, not where things are)."""
    return domain.check(Action(fetch, (entity,))) is None


def starting_places(domain: Domain) -> dict[str, str]:
    """Where each thing the fetch step takes starts, read once from the domain's initial facts: the
    one entity the fetch step cannot take that a fact of two entities ties it to (`item_at candy
    living_room_cabinets`); none for a thing two facts put in two places."""
    def build() -> dict[str, str]:
        fetch = fetch_reading(domain)[0]
        found: dict[str, set[str]] = {}
        if fetch is None or not domain.pddl:
            return {}
        from cas.domain.pddl import init_facts

        for fact in init_facts(domain)[0]:
            if len(fact) == 3 and all(a in domain.entities for a in fact[1:]) and takes(domain, fetch, fact[1]) \
                    and not takes(domain, fetch, fact[2]):
                found.setdefault(fact[1], set()).add(fact[2])
        return {thing: next(iter(where)) for thing, where in found.items() if len(where) == 1}

    return domain.derived("starting-places", build)


def left_where_it_was(domain: Domain, asked: set[str], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without each step, of an action no part asks for, that leaves a thing the program took
    where it starts (`starting_places`: "open the cabinets in the living room and get the candy" as
    `... grab(candy) place(candy, living_room_cabinets)`), and those steps. Only where the command asks
    for something (`asked`), and in a domain with initial facts and a fetch step."""
    fetches, start = fetch_steps(domain), starting_places(domain)
    if not asked or not start:
        return list(actions), []
    out: list[Action] = []
    gone: list[Action] = []
    taken: set[str] = set()
    for step in actions:
        if step.name in fetches and len(step.args) == 1:
            taken.add(step.args[0])
        if len(step.args) == 2 and step.name not in asked | fetches and step.args[0] in taken \
                and start.get(step.args[0]) == step.args[1]:
            gone.append(step)
        else:
            out.append(step)
    return out, gone


def _moving_actions(domain: Domain, fetch: str) -> frozenset[str]:
    """The actions that move a thing: two entity parameters or more, the first taking something the
    fetch step takes (`place`, `deliver`); read once per domain."""
    def build() -> frozenset[str]:
        found = set()
        for name, schema in domain.actions.items():
            params = [p for p in schema.params if not p.is_text]
            if len(params) >= 2 and any(takes(domain, fetch, e) for e in domain.candidates(params[0])):
                found.add(name)
        return frozenset(found)

    return domain.derived("moving-actions", build)


def moved_unasked(domain: Domain, asked: set[str], named: set[str], actions: Sequence[Action]
                  ) -> tuple[list[Action], list[Action], list[Action]]:
    """`actions` without the steps that move a thing the command never names (`named`), where it asks
    for something but neither the fetch step nor any action that moves a thing (one whose first entity
    parameter takes what the fetch step takes): "close the fridge door" as `open(refrigerator)
    grab(groceries) place(groceries, refrigerator) close(refrigerator)`, a neighbour's groceries put
    away; the fetch of such a thing goes where no step left uses it. A thing taken to use ("clean the
    table" as `grab(rag) wipe(table)`) is not moved and stays. So does a step on where the moved thing
    went or came from, where the command names it ("close the fridge door" closes it); where it does
    not, and no step left acts on it, that step served only the moving and goes too ("go to the
    kitchen" as `open(refrigerator) grab(groceries) place(groceries, refrigerator)` keeps no opening of
    a fridge nobody asked about). With the moving steps taken out, and the steps that only served them."""
    fetch = fetch_reading(domain)[0]
    if fetch is None or not asked:
        return list(actions), [], []
    moving = _moving_actions(domain, fetch)
    if fetch in asked or asked & moving:
        return list(actions), [], []
    moved = [step for step in actions if step.name != fetch and len(step.args) >= 2 and step.args[0] not in named
             and takes(domain, fetch, step.args[0]) and step.name in moving]
    if not moved:
        return list(actions), [], []
    rest = [step for step in actions if step not in moved]
    idle = [step for step in rest if step.name == fetch and step.args[0] not in named
            and not any(step.args[0] in other.args for other in rest if other is not step)]
    gone = moved + idle
    left = [step for step in actions if step not in gone]
    served = {arg for step in gone for arg in step.args}
    served_only = [step for step in left if step.args and all(a in served and a not in named for a in step.args)
                   and not any(set(step.args) & set(other.args) for other in left if other != step)]
    return [step for step in left if step not in served_only], gone, served_only


def around_the_taking(domain: Domain, asked: set[str], named: set[str], actions: Sequence[Action]
                      ) -> tuple[list[Action], list[Removal], bool]:
    """`actions` after `left_and_taken`, `left_where_it_was` and `moved_unasked` (`asked`: the actions
    the command's parts ask for; `named`: the entities it names), each step taken out with its reason,
    and whether a moving went (an opening only it used may now be undone at once)."""
    actions, retaken = left_and_taken(domain, asked, actions)
    actions, put_back = left_where_it_was(domain, asked, actions)
    actions, moved, served = moved_unasked(domain, asked, named, actions)
    reasons = ((retaken, "it leaves a thing that the next step on it takes again, and no part asks for the leaving"),
               (put_back, "it leaves a thing the program took where it was, and no part asks for the leaving"),
               (moved, "it moves what the command never names, which asks for no moving"),
               (served, "it only served a moving of what the command never names, and acts on nothing it names"))
    return actions, [Removal(format_sequence([a]), reason, a) for steps, reason in reasons for a in steps], bool(moved)


def taking_actions(domain: Domain) -> frozenset[str]:
    """The actions that take a thing up: the fetch steps (`fetch_steps`), else the one-entity action
    that "take", "pick up" or "grab" reads as through the keywords (VirtualHome's `grab`)."""
    def build() -> frozenset[str]:
        found = fetch_steps(domain)
        if found:
            return found

        def one_entity(schema: ActionSchema) -> bool:
            params = [p for p in schema.params if not p.is_text]
            return len(params) == 1 and ANY not in params[0].types

        read = action_for(domain, "fetch", (["take"], ["pick", "up"], ["grab"]), one_entity)
        return frozenset({read.name} if read is not None else set())

    return domain.derived("taking-actions", build)


def taken_up_at_the_end(domain: Domain, actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """`actions` without a last step that takes up again a thing the program took and then used or
    put down (`grab(pen) write(paper) put_back(pen, desk) grab(pen)`: nobody's program ends by picking
    the pen up again), and that step."""
    taking = taking_actions(domain)
    if len(actions) < 3 or actions[-1].name not in taking or len(actions[-1].args) != 1:
        return list(actions), []
    thing = actions[-1].args[0]
    first = next((i for i, step in enumerate(actions[:-1]) if step.name in taking and step.args == (thing,)), None)
    if first is None or not any(thing in step.args for step in actions[first + 1:-1]):
        return list(actions), []
    return list(actions[:-1]), [actions[-1]]


def _of_other_kinds(domain: Domain, thing: str, place: str) -> bool:
    """Whether two entities of the domain are of different types (a thing and where it is left)."""
    return thing in domain.entities and place in domain.entities and \
        domain.entities[thing].type != domain.entities[place].type


def left_on_the_way(domain: Domain, actions: Sequence[Action], named: Sequence[str]
                    ) -> tuple[list[Action], list[Action]]:
    """`actions` without a step that leaves a thing at a place the command does not name where a later
    step takes the same thing on elsewhere with nothing on it between (`grab(toy_elephant)
    open(living_room_cabinets) place(toy_elephant, living_room_cabinets) deliver(toy_elephant, bedroom)`
    for "carry the toy elephant upstairs to the bedroom": it cannot be delivered from the cabinet
    unheld), with the opening and closing of that place that only it needed; and the steps taken out.
    Only in a domain whose worked examples show their fetch step, as `taken_again`."""
    if fetch_reading(domain)[0] is None:
        return list(actions), []
    dropped: set[int] = set()
    for at, step in enumerate(actions):
        if len(step.args) != 2 or step.args[1] in named or not _of_other_kinds(domain, *step.args):
            continue
        thing, place = step.args
        later = next((k for k in range(at + 1, len(actions)) if thing in actions[k].args), None)
        if later is None or len(actions[later].args) != 2 or actions[later].args[0] != thing \
                or actions[later].args[1] == place:
            continue
        # the place opened right before it and closed right after, where no other step names it
        others = {k for k, a in enumerate(actions) if place in a.args and k != at}
        served = {k for k in others if actions[k].args == (place,) and k in (at - 1, at + 1)}
        dropped |= {at} | (served if served == others else set())
    return [a for k, a in enumerate(actions) if k not in dropped], [a for k, a in enumerate(actions) if k in dropped]


__all__ = ["FETCH", "as_fetch", "fetch_reading", "fetch_steps", "left_on_the_way", "taken_again", "with_fetches"]
