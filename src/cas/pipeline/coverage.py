"""Clauses the program leaves out, and the steps that do them (`PipelineConfig.clauses`).

A small editor often does the first part of a command and drops the rest: "Turn on the lamp in the
master bedroom and open the door" gives `activate(master_bedroom_lamp)` alone, because the neighbour it
edits has one step. The command itself says what is missing, part by part, as the editor's flags read
it (`cas.pipeline.parts`; the editor would say "nothing does 'open the door'"):

- A part **asks for** the actions of its keywords (outside the entities it names and outside reported
  speech), extraneous actions left out (`wait`). A part that asks for none ("the back door" of "close
  the front door and the back door", "it's probably in the kitchen") is context: coordination and the
  entities cover those.
- It is **left out** when the program has none of the actions it asks for or their kin (any navigation
  for "walk to...", any speech for "greet them") and uses none of the entities it names (a pronoun
  names what the part before named: "find them" after "my roommate's keys" is done by `grab(keys)`;
  but where the part names something of its own, that is what must be used: "bring them to me" after
  "find my keys" is not done by `grab(keys)`; and a part that asks for more than the way somewhere
  is not done by the way to what it names: "take the mail to my roommate" is not done by
  `approach(roommate)`; nor does another part's own step on the entity count: what that part
  asks, on what it names itself, or a step on two entities it alone names: "open the dishwasher ...
  load the plates into the dishwasher ... turn on the dishwasher" is not turned on by the opening
  and the loading). A part that asks to speak and reports something is done
  by speech alone: "... and tell them the car is in the garage" is not done by the step that gave them
  the mail, nor "tell my nephew it's time for bed" by the story its "tell" may also mean. A part that
  reports something, or opens with a kind of speech (`STOCK_PHRASES`: "welcome them", "thank my
  friend"), asks for speech even where no keyword of the domain's reads its verb; where the program
  has fewer speech steps than such parts, one of them is done only by speech that has a word of its
  own ("thank my roommate for doing the dishes and ask them to take out the trash" is not
  asked by the thanks). Where neither the part's translation nor its keyword reading says a kind of
  speech, it says what anyone says ("Welcome!"). A command of
  one part is left out only where it asks for more than the way and the program has none of what it
  asks nor its kin ("sweep the entrance with the broom" as `grab(broom)`).
  A part that asks only for an extraneous action at a place ("then wait for me in the hallway") asks
  for the way there, where the program never goes to that place; that step is made from the domain's
  navigation action, with no model call. A part that asks only for navigation before a part that asks
  for something else ("walk to the kitchen, open the fridge") is left out only in a domain whose people
  write the way they are told (`ways_written`: the home's "go to the bedroom and read Cinderella" is
  `move_to(bedroom) tell(cinderella)`); where the worked examples leave it out (VirtualHome's key
  actions), it is the way to the fridge and never left out. And one that goes on from the part before
  ("... and to come down") is never left out: it is no step of its own.

A left-out part is translated on its own, by the same pipeline with this setting off, each mention
replaced by the name of the entity it meant in the whole command ("turn the lamp off" after "go to the
bedroom" becomes "turn the bedroom lamp off") and each pronoun by its antecedent ("bring them to me"
after "grab my keys" becomes "bring keys to me"). Of its steps, only those that do what the part asks
go in (`doing`): the asked actions on the entities it names, and the first step on each entity it
names (the fridge opened for "put the dishes in the fridge"). A step the program has already is left
out. The steps go in before the first step that
belongs to a later part (an entity first named after it), so the program keeps the command's order.
The steps added are reported (`PipelineResult.clauses_added`), and the program keeps the step limit.

Then the parts' steps are put in the order the parts happen (`in_order`): "before you vacuum the
hallway, close the front door" is `close(front_door) vacuum(hallway)` however the edit ordered them,
and "return to the dock after putting the buffer away" puts the buffer away first (`clause_order` in
cas.pipeline.candidates). The steps moved are reported (`PipelineResult.reordered`).

Before the left-out parts are sent, two slips of the editor's steps on what the parts name are put
right (both reported under `PipelineResult.turned`): a step nothing asks for, on what only a part that
sends the robot somewhere names, is the way there (`asked_instead`: "go to the kitchen, get some
chips..." with `vacuum(kitchen)`), and a one-entity step on what the command does not name is bound
to the object of the verb that asks for its action (`rebound`: "grab the broom from the garage and
sweep the kitchen" with `vacuum(garage)`). And an entity the command names only with the verb of a
step's own action is the one other entity it names that fits and no step uses (`unverbed`: "feed the
sheep some hay" with `feed(sheep, feed)`, in a farm whose chicken feed is `feed`).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.arrival import navigation_action, places
from cas.pipeline.candidates import entity_args, keyword_candidate
from cas.pipeline.fetching import fetch_reading
from cas.pipeline.pairs import opposite
from cas.pipeline.parts import Part, asked, asked_by_any, command_parts, kin, stem
from cas.pipeline.phrases import STOCK_PHRASES
from cas.pipeline.references import verb_mentions
from cas.pipeline.reported import reported_speech, speech_actions
from cas.pipeline.resolve import Mention, blanked, resolver_for
from cas.pipeline.verifiers import says_back, spoken
from cas.pipeline.wording import ends_with, preposition_before, words_before

_WORD = re.compile(r"[A-Za-z']+")
_OPENERS = frozenset({"please", "and", "then", "also", "now"})  # words before a part's verb
# words too common to tell which part a speech step says: articles, pronouns, prepositions, auxiliaries
_LITTLE = frozenset({"the", "and", "for", "you", "your", "them", "they", "him", "her", "his", "their", "our", "with",
                     "that", "this", "are", "was", "were", "has", "have", "will", "can", "not", "from", "into"})
OBJECT_PRONOUNS = frozenset({"it", "them", "him", "her"})  # what stands for an entity named before
PERSONAL_PRONOUNS = frozenset({"him", "her"})  # a person, not a thing carried


def _navigation(domain: Domain, name: str) -> bool:
    return domain.actions[name].role == "navigation"


_AT = frozenset({"in", "at", "by", "near", "inside", "to", "into"})  # "wait for me in the hallway"


def _ways(domain: Domain, part: Part) -> list[Action]:
    """The way to each place a part names after "in", "at", "by"... ("wait for me in the hallway"; not
    whom it waits for): the first navigation action that takes it."""
    goes = [a for a in domain.actions.values() if a.role == "navigation" and len(a.params) == 1]
    ways = []
    for m in resolver_for(domain).mentions(part.text):
        way = next((a for a in goes if domain.fits(m.entity, a.params[0])), None)
        if preposition_before(part.text, m) in _AT and way is not None:
            ways.append(Action(way.name, (m.entity,)))
    return ways


def _a_place(domain: Domain, part: Part) -> set[str]:
    """The places a part names (stems, as `left_out` compares them)."""
    return {stem(w.args[0]) for w in _ways(domain, part)}


def _the_way_first(domain: Domain, wants: Sequence[set[str]], i: int) -> bool:
    """Whether part `i` asks only for navigation and a later part asks for something else ("walk to
    the kitchen, | open the fridge"); `wants`: what each part asks for."""
    return bool(wants[i]) and all(_navigation(domain, a) for a in wants[i]) and any(
        not _navigation(domain, a) for later in wants[i + 1:] for a in later)


def ways_written(domain: Domain) -> bool:
    """Whether the domain's people write the way where a command tells the robot to go somewhere before
    it does something else: in most of the worked examples whose command does so ("go to the bedroom
    and read Cinderella": `move_to(bedroom) tell(cinderella)`), a navigation step takes the place
    that part names; and where no example's command does, since the command says it. VirtualHome's
    people leave "walk to the kitchen" out of their programs of key actions, and its examples show it."""
    def build() -> bool:
        kept = told = 0
        for example in domain.examples:
            parts = command_parts(domain, example.command)
            wants = [asked(domain, p) for p in parts]
            for i, part in enumerate(parts):
                places_named = _a_place(domain, part) or {stem(e) for e in part.evidence.entities}
                if not _the_way_first(domain, wants, i) or not places_named:
                    continue
                told += 1
                kept += any(_navigation(domain, a.name) and {stem(e) for e in a.args} & places_named
                            for a in example.actions)
        return told == 0 or 2 * kept > told

    return domain.derived("ways-written", build)


def left_out(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> list[int]:
    """The indexes of the parts (of two or more) the program leaves out (module docstring); of a
    command of one part, that part where it asks for steps besides the way somewhere and the program
    has none of them nor their kin ("sweep the entrance with the broom" as `grab(broom)`; not "walk
    through the hallway", whose way people who write key steps leave out)."""
    speaking = set(speech_actions(domain))
    if len(parts) == 1:
        wanted = {a for a in asked(domain, parts[0]) if not _navigation(domain, a)}
        if parts[0].says:  # "thank the janitor for ...", "tell my friend the pie is in the fridge": speech
            return [0] if speaking and not speaking & {a.name for a in actions} else []
        return [0] if wanted and not kin(domain, wanted) & {a.name for a in actions} else []
    names = {a.name for a in actions}
    used = {stem(e) for e in entity_args(domain, actions)}
    # going to someone is not doing what a part asks with them: "take the mail to my roommate and ask
    # whether she wants tea" as `approach(roommate) ask(...)` has not taken the mail; nor is taking a
    # thing up doing what else a part asks with it: "put the clean dishes in the cabinets" is not done
    # by `grab(clean_dishes)` (the domain's fetch step, where a part asks for neither it nor its kin)
    fetch, _ = fetch_reading(domain)
    done_on = {stem(e) for e in entity_args(domain, [a for a in actions if not _navigation(domain, a.name)])}
    beyond_fetch = {stem(e) for e in entity_args(domain, [a for a in actions if not _navigation(domain, a.name)
                                                          and a.name != fetch])}
    wants = [_asks(domain, p, speaking) for p in parts]
    # fewer speech steps than parts that report something or open with a kind of speech: such a part is
    # told only by speech with its words ("thank my roommate for doing the dishes and ask them to take out
    # the trash" as one thanks; "tell the housekeeper room 101 needs sheets and thank her")
    short_of_speech = sum(1 for a in actions if a.name in speaking) < sum(1 for p in parts if _speaks(p))
    out = []
    for i, part in enumerate(parts):
        words = _WORD.findall(part.text.lower())
        if not words or words[0] == "to":
            continue
        if not wants[i]:
            # "then wait for me in the hallway": an extraneous verb at a place the program never goes to
            # asks for the way there
            places = _a_place(domain, part) if part.evidence.verb_actions else set()
            if places and not places & used:
                out.append(i)
            continue
        # what the part itself names; what its pronoun stands for only where it names nothing else
        # ("bring them to me" after "find my keys" is not done by the keys' own step)
        own = {stem(e) for e in part.evidence.entities if e not in part.antecedents}
        # a part that reports something is done by speech alone: "give the mail to my roommate and tell
        # them the car is in the garage" is not told by the giving, nor "tell my nephew it's time for
        # bed" by the story its "tell" may also mean
        says = part.says and bool(wants[i] & speaking)
        if kin(domain, wants[i] & speaking if says else wants[i]) & names and not (
                _speaks(part) and wants[i] & speaking and short_of_speech and not _said_in(domain, part, actions)):
            continue
        doing = used if all(_navigation(domain, a) for a in wants[i]) else \
            done_on if fetch is None or fetch in kin(domain, wants[i]) else beyond_fetch
        # nor is a step that another part asks for doing this one where the part's entity is only where
        # that step puts its own thing: "clean the entrance, then restock the bread" is not cleaned by
        # `restock(bread, entrance)` (but "unstack the red block and put it on the table" acts on the
        # red block in `put_down(red_block)`)
        theirs = set().union(*(kin(domain, w) for j, w in enumerate(wants) if j != i)) - kin(domain, wants[i])
        if doing is not used:
            doing = doing & {stem(e) for a in actions if not _navigation(domain, a.name)
                             and not _owned_elsewhere(domain, a, parts, wants, i, theirs)
                             for e in entity_args(domain, [a])[:None if a.name not in theirs else 1]}
        if not says and (own or {stem(e) for e in part.antecedents}) & doing:
            continue
        if _the_way_first(domain, wants, i) and not ways_written(domain):
            continue  # "walk to the kitchen, open the fridge": the way to what is done there
        out.append(i)
    return out


def _said_in(domain: Domain, part: Part, actions: Sequence[Action]) -> bool:
    """Whether a speech step of the program has a word of the part's own, past the little words."""
    own = {w for w in _WORD.findall(part.text.lower()) if len(w) > 2} - _LITTLE
    return any(own & {w.lower() for w in _WORD.findall(text)} for text in spoken(domain, list(actions)))


def _asks(domain: Domain, part: Part, speaking: set[str]) -> set[str]:
    """What a part asks for (`asked`), and speech where it reports something or opens with a kind of
    speech (`STOCK_PHRASES`) in words no keyword of the domain's reads ("thank the janitor for cleaning
    the kitchen", "welcome them" where no speech action lists "thank" or "welcome")."""
    return asked(domain, part) or (set(speaking) if part.says or _kind_of_speech(part) else set())


def _speaks(part: Part) -> bool:
    """Whether a part reports something or opens with a kind of speech ("and thank her")."""
    return part.says or _kind_of_speech(part) is not None


def _kind_of_speech(part: Part) -> str | None:
    """The kind of speech a part opens with ("welcome them", "and thank my friend"), or None."""
    words = [w for w in _WORD.findall(part.text.lower()) if w not in _OPENERS][:1]
    return words[0] if words and words[0] in STOCK_PHRASES else None


def _owned_elsewhere(domain: Domain, step: Action, parts: Sequence[Part], wants: Sequence[set[str]], i: int,
                     theirs: set[str]) -> bool:
    """Whether `step` is another part's than `i`'s own: what that part asks, on what it names ("open
    the dishwasher. ... turn on the dishwasher" is not turned on by `open(dishwasher)`; `theirs`: the
    actions other parts ask for, less part `i`'s own and their kin; "put it on the table" names the
    red block only by its pronoun, so `put_down(red_block)` is no more its step than the unstacking's),
    or a step on two or more entities that part names itself and part `i` does not ("load the plates
    into the dishwasher", in words the keywords lack, as `put_back(plate, dishwasher)`), or, for a part
    that asks for no speech, a step of an action no part asks for, of a kind only another part asks for
    (`_of_another_kind`)."""
    args = {stem(e) for e in entity_args(domain, [step])}

    def own(j: int) -> set[str]:
        return {stem(e) for e in parts[j].evidence.entities if e not in parts[j].antecedents}

    if len(args) >= 2 and not args <= own(i) and any(args <= own(j) for j in range(len(parts)) if j != i):
        return True
    if not wants[i] & set(speech_actions(domain)) and _of_another_kind(domain, step.name, wants, i):
        return True  # a guess of another part's kind, which no part asks for ("activate(phone)")
    if step.name not in theirs:
        return False
    return any(step.name in kin(domain, wants[j]) and args & own(j) for j in range(len(parts)) if j != i)


def _of_another_kind(domain: Domain, name: str, wants: Sequence[set[str]], i: int) -> bool:
    """Whether an action no part asks for (nor its kin) is of a kind (the domain file's `kind`:
    `devices`, `handling`) that another part asks for and part `i` does not: "put the phone on the
    bedside table and turn off the lamp" is not done by `activate(phone)`, a switching the other part
    asks for put on the phone."""
    def kinds(names: set[str]) -> set[str]:
        return {k for a in kin(domain, names) if (k := domain.actions[a].kind)}

    kind = domain.actions[name].kind
    return bool(kind) and bool(wants[i]) and not any(name in kin(domain, w) for w in wants) \
        and kind not in kinds(wants[i]) and any(kind in kinds(wants[j]) for j in range(len(wants)) if j != i)


def of_another_kind(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program without each step of a kind only another part asks for (`_of_another_kind`), on what
    one part alone names, where a step that part asks for is on it too (`activate(phone)` beside
    `place(phone, bedside_table)` for "put the phone on the bedside table and turn off the lamp"); and
    those steps."""
    speaking = set(speech_actions(domain))
    wants = [_asks(domain, p, speaking) for p in parts]
    kept, gone = [], []
    for step in actions:
        args = {stem(e) for e in entity_args(domain, [step])}
        naming = [i for i, p in enumerate(parts) if args & {stem(e) for e in p.evidence.entities}]
        if args and len(naming) == 1 and _of_another_kind(domain, step.name, wants, naming[0]) \
                and any(other.name in kin(domain, wants[naming[0]]) and args & {stem(e) for e in entity_args(domain, [other])}
                        for other in actions):
            gone.append(step)
        else:
            kept.append(step)
    return kept, gone


def doing(domain: Domain, steps: Sequence[Action], wanted: set[str], entities: Sequence[str],
          referred: Sequence[str] = (), kinds: Sequence[str] = (), meant: Sequence[str] = ()) -> list[Action]:
    """The steps of a part's own translation that do what it asks: an action it asks for (`wanted`) on
    entities it names or its pronoun stands for where the program acted on it already (`referred`), or
    on none, and the first step on each entity it names (the fridge opened for "put the dishes in the
    fridge"; not on what is `referred`: the program has a step on it). The rest is the small model's
    guess, not the part: a lamp switched on for "walk to the kitchen", a phone grabbed for "take the
    parcel" (a word the domain does not know), the door closed again after "get the door", the shoes
    taken off again for "put them on the shoe rack". An asked action may also be on an entity of a
    type the part names by the type's word (`kinds`: "tell my nephew a story" as `tell(paddington)`),
    or on one the part may mean by a word of its name (`meant`: "the cabinets", which the resolver
    left to neither the kitchen's nor the living room's).
    A step a later one undoes, where only that one is asked for, is no step of the part ("lock the
    front door" as `open(front_door) grab(mail) close(front_door)`)."""
    named = set(entities) - set(referred)
    kept, touched = [], set[str]()
    for at, step in enumerate(steps):
        if step.name not in wanted and any(later.args == step.args and later.name in wanted
                                           and opposite(domain, later.name, step.name) for later in steps[at + 1:]):
            continue  # "lock the front door" as `open(front_door) close(front_door)`: undone later
        args = set(entity_args(domain, [step]))
        unnamed = args - named - set(referred)
        if (step.name in wanted and all(e in meant or any(domain.is_a(e, k) for k in kinds) for e in unnamed)) \
                or (args & named) - touched:
            kept.append(step)
            touched |= args & named
    return kept


def standalone(part: Part, mentions: Sequence[Mention] = (), carried: Sequence[str] = ()) -> str:
    """A part as a command of its own: each of the command's `mentions` in it replaced by its entity's
    name (what it meant in the whole command: "the lamp" of the bedroom is `bedroom lamp`), and each
    object pronoun by the names of what it stands for. In a part that reports something, the pronoun
    is whom it is said to, not a thing the program carries (`carried`): "give the rubber duck to my
    nephew and tell him it's bath time" sends "tell nephew it's bath time"; so is "him" or "her" in
    any part ("give the toy elephant to my nephew and tell him a story"), and "it" beside them is the
    thing carried ("pick up Anna's laptop ... and bring it to her": "bring laptop to anna")."""
    text = part.text
    for m in sorted((m for m in mentions if part.start <= m.start and m.end <= part.end), key=lambda m: -m.start):
        text = text[:m.start - part.start] + m.entity.replace("_", " ") + text[m.end - part.start:]
    if not part.antecedents:
        return text
    personal = bool({w.lower() for w in _WORD.findall(part.text)} & PERSONAL_PRONOUNS)
    meant = [e for e in part.antecedents if e not in carried] if part.says or personal else []
    # beside a personal pronoun, "it" is the thing carried ("bring it to her": the laptop, to Anna)
    things = [e for e in part.antecedents if e in carried] if personal and not part.says else []

    def names(entities: Sequence[str]) -> str:
        return " and ".join(e.replace("_", " ") for e in entities)

    def meaning(word: re.Match) -> str:
        low = word.group().lower()
        if low not in OBJECT_PRONOUNS:
            return word.group()
        return names(things) if low == "it" and things else names(meant or part.antecedents)

    return _WORD.sub(meaning, text)


def carried_things(domain: Domain, actions: Sequence[Action]) -> list[str]:
    """What a program carries: the first entity of each step that takes two ("deliver(rubber_duck,
    nephew)": the duck), and what its fetch step takes (`grab(keys)`)."""
    fetch, _ = fetch_reading(domain)
    return list(dict.fromkeys(args[0] for step in actions if (args := entity_args(domain, [step]))
                              and (len(args) > 1 or step.name == fetch)))


def insert_at(domain: Domain, actions: Sequence[Action], parts: Sequence[Part], i: int) -> int:
    """Where part `i`'s steps go: before the first step whose entities are all first named in a part
    whose steps come later (`Part.rank`: the steps of a later part of the command, or of the part an
    "after ..." part follows), or whose action only later parts ask for ("give my friend the
    leftovers and say goodbye": before the `say`; "greet the customer and give her the eggs": before
    `give(eggs, customer)`, though the customer is named first), or, for the way somewhere, a
    step on what no part names that no part up to it asks for; else at the end."""
    first: dict[str, int] = {}
    for part in sorted(parts, key=lambda p: p.rank):
        for e in part.evidence.entities:
            first.setdefault(e, part.rank)
    rank = parts[i].rank
    # the way somewhere goes before what no part names and no part up to it asks for ("go to the kitchen
    # and wash the dishes" as `open(kitchen_cabinets) wipe(kitchen_cabinets)`: the way first)
    going = all(_navigation(domain, a) for a in asked(domain, parts[i]))
    for at, action in enumerate(actions):
        args = entity_args(domain, [action])
        if args and all(first.get(a, -1) > rank for a in args):
            return at
        if going and args and not any(a in first for a in args) \
                and not any(action.name in asked(domain, p) for p in parts if p.rank <= rank):
            return at
        askers = [p.rank for p in parts if action.name in asked(domain, p)]
        if askers and min(askers) > rank:
            return at
    return len(actions)


def cover_clauses(domain: Domain, parts: Sequence[Part], actions: list[Action], limit: int,
                  translate: Callable[[str], Sequence[Action]], mentions: Sequence[Mention] = ()
                  ) -> tuple[list[Action], list[Action], list[str]]:
    """The program with the steps of every left-out part put in (`translate` turns a part into steps),
    the steps added, and the parts as they were sent. `parts`: the command's (`command_parts`, with
    reported speech and the pipeline's `mentions`, whose entities the parts are sent as)."""
    program, added, sent = list(actions), [], []
    speaking = set(speech_actions(domain))
    for i in left_out(domain, parts, actions):
        if not _asks(domain, parts[i], speaking):  # "then wait for me in the hallway": the way there, no model call
            steps = [w for w in _ways(domain, parts[i]) if w not in program][:1][:max(0, limit - len(program))]
            at = insert_at(domain, program, parts, i)
            program[at:at] = steps
            added.extend(steps)
            continue
        text = standalone(parts[i], mentions, carried_things(domain, program))
        sent.append(text)
        # what a part that reports something names inside the report is said, not acted on
        said = [(r.start, r.end) for r in reported_speech(domain, text, resolver_for(domain).mentions(text))] \
            if parts[i].says else []
        own = command_parts(domain, text, said)
        kind = _kind_of_speech(parts[i])
        wanted = asked_by_any(domain, own) or (speaking if parts[i].says or kind else set())
        named = [e for p in own for e in p.evidence.entities if e not in p.antecedents]
        acted_on = set(entity_args(domain, program))
        referred = [e for e in parts[i].antecedents if e in acted_on]  # what the program acted on already
        # speech that says the part back is no doing of it ("tell my roommate a story" as
        # `say("tell my roommate a story.")`), unless the part reports it ("say my roommate is out")
        translated = [step for step in translate(text)
                      if parts[i].says or not any(says_back(said, parts[i].text) for said in spoken(domain, [step]))]
        # the part's words no mention took
        unread = {w.lower() for w in _WORD.findall(blanked(parts[i].text, [
            (m.start - parts[i].start, m.end - parts[i].start) for m in mentions
            if parts[i].start <= m.start and m.end <= parts[i].end]))}
        # the words an unnamed entity may be meant by: its type's ("a story") or one of its own name's
        # that the resolver left to no one entity ("the cabinets": the kitchen's or the living room's)
        kinds = [t for t in domain.types if t in unread]
        # a word of several entities' names, which the resolver cannot pick one of ("cabinets")
        named_by = {w: [e for e in domain.entities if w in e.split("_")] for w in unread}
        meant = [e for es in named_by.values() if len(es) > 1 for e in es]
        done = doing(domain, translated, wanted, named, referred, kinds, meant)
        if wanted and not any(step.name in wanted for step in done):
            # "read Hamlet to my nephew" as `approach(nephew) tell(lord_of_the_rings)`: the part's keyword
            # reading (`tell(hamlet)`) after what the translation does; a step on a thing, not the way
            # to a place or a step on nothing, which people who write key steps leave out ("walk into
            # the living room", "stand up"), but where they write the way they are told and the part
            # tells nothing else ("go to the bathroom and ...": `move_to(bathroom)`)
            going = all(_navigation(domain, w) for w in wanted) and ways_written(domain)
            read = [a for a in keyword_candidate(domain, text).actions if a not in translated
                    and ((going and _navigation(domain, a.name))
                         or (parts[i].says and a.name in speaking and a.name in wanted)
                         or (not _navigation(domain, a.name)
                             and (args := entity_args(domain, [a])) and not set(args) <= places(domain)))]
            done = doing(domain, translated + read, wanted, named, referred, kinds, meant)
        if kind and not asked(domain, parts[i]) and not any(step.name in speaking for step in done):
            # "welcome them" that neither the translation nor the keywords say: what anyone says
            done.extend(_stock_speech(domain, kind))
        steps = [s for s in dict.fromkeys(done) if s not in program]  # each once
        steps = steps[:max(0, limit - len(program))]
        if steps:
            at = insert_at(domain, program, parts, i)
            program[at:at] = steps
            added.extend(steps)
    return program, added, sent


def _stock_speech(domain: Domain, kind: str) -> list[Action]:
    """A step of the domain's first speech action that takes nothing but its text, saying what anyone
    says for a kind of speech ("Welcome!"); none where no speech action takes only text."""
    plain = next((name for name in speech_actions(domain) if len(domain.actions[name].params) == 1), None)
    return [Action(plain, (STOCK_PHRASES[kind],))] if plain else []


def _only_sends(domain: Domain, part: Part) -> bool:
    """Whether a part asks for nothing but a way somewhere ("go to the kitchen")."""
    asks = asked(domain, part)
    return bool(asks) and all(_navigation(domain, a) for a in asks)


def asked_instead(domain: Domain, parts: Sequence[Part], actions: Sequence[Action]) -> tuple[list[Action], list[Action]]:
    """The program with each step that nothing asks for, on what one part alone names where that part
    only sends the robot there, as the way there (the one navigation action it asks for that takes
    the same arguments), put where that part's steps go (`insert_at`); and the new steps. A small
    editor guesses what to do at a place the command only sends the robot to: "Go to the kitchen, get
    some chips and bring them to me" as `grab(chips)
    deliver(chips, user) vacuum(kitchen)` is `move_to(kitchen) grab(chips) deliver(chips, user)`. Only
    a step no part asks for (nor its kin), the program's last on its entities, where the program has
    no step of that action on them nor one on other entities (then it is what the program does, not a
    guess at a place); a step on something the command does not name (the fridge opened for the
    soda) is never touched. A step on what two parts name is the way to the place one of them only
    sends the robot to, where a step some part asks for deals with the rest ("Head to the garage and
    grab the basketball" as `grab(basketball) deliver(basketball, garage)`: the basketball is grabbed,
    the delivery is the way to the garage)."""
    wanted = kin(domain, asked_by_any(domain, parts))
    program, made = list(actions), []
    for step in actions:
        args = entity_args(domain, [step])
        if step.name in wanted or not args:
            continue
        # the program does it elsewhere too, on what another part names: no guess at one place ("run the
        # vacuum cleaner through the kitchen and then down the hallway", where "vacuum" is in a name)
        if any(other.name == step.name and other is not step and set(entity_args(domain, [other])) - set(args)
               for other in actions):
            continue
        naming = [i for i, p in enumerate(parts) if set(args) & set(p.evidence.entities)]
        way = tuple(args)
        if len(naming) > 1:
            # "head to the garage and grab the basketball" as `grab(basketball) deliver(basketball,
            # garage)`: the step goes where one part only sends the robot, with what another part asks
            # for done by a step of its own; what is left of it is the way there
            sending = [i for i in naming if _only_sends(domain, parts[i])]
            way = tuple(e for e in args if len(sending) == 1 and e in parts[sending[0]].evidence.entities)
            rest = set(args) - set(way)
            if len(way) != 1 or not rest or not all(any(other is not step and other.name in wanted and e in other.args
                                            for other in actions) for e in rest):
                continue
            naming = sending
        if len(naming) != 1 or not set(way) <= set(parts[naming[0]].evidence.entities):
            continue
        # a part that only sends the robot somewhere ("go to" reads `move_to` or `approach`): the way
        # that takes these arguments
        asks = asked(domain, parts[naming[0]])
        if not _only_sends(domain, parts[naming[0]]):
            continue
        fits = [a for a in (Action(name, way) for name in sorted(asks)) if domain.check(a) is None]
        instead = fits[0] if len(fits) == 1 else None
        at = program.index(step)
        if instead is None or instead in program \
                or any(set(args) & set(entity_args(domain, [later])) for later in program[at + 1:]):
            continue
        program.pop(at)
        where = insert_at(domain, program, parts, naming[0])
        program.insert(where, instead)
        made.append(instead)
    return program, made


def rebound(domain: Domain, command: str, parts: Sequence[Part], actions: Sequence[Action],
            mentions: Sequence[Mention], sources: Sequence[str] = ()) -> tuple[list[Action], list[Action], list[Action]]:
    """The program with each one-entity step on the object of the verb that asks for its action:
    "Grab the broom from the garage and sweep the kitchen" as `grab(broom) vacuum(garage)` is
    `vacuum(kitchen)` (the editor bound the verb to the wrong place). Only where exactly one part asks
    for the action and names, right after one of its keywords (determiners skipped), exactly one
    entity it takes, and no step of it is on that entity already; and only a step on what the
    command does not name, or names only as where something comes from (`sources`: "from the
    garage"). So not a step on something the command names for its own sake (VirtualHome's "turn to
    the television and point the remote control" points at the television), nor onto an entity
    after a preposition ("read a story to the children" reads the book; "wash my hands with soap"),
    nor the way to a place ("fetch towels for the guest in room 101 and then return to the lobby"
    goes to room 101 though only "return" asks to go anywhere). Where the program has the step on
    the object already, the wrong one goes ("grab the broom from the garage and sweep the hallway" as
    `vacuum(garage) vacuum(hallway)`; "clean the end table" as `wipe(table) wipe(end_table)`; "clean
    the kitchen countertop", where the room before the countertop is a modifier). With the new steps
    and the steps taken out."""
    program, made, doubled = list(actions), [], []
    nav = navigation_action(domain)
    named = {m.entity for m in mentions} - set(sources)
    for at, step in enumerate(actions):
        args = entity_args(domain, [step])
        asking = [p for p in parts if step.name in asked(domain, p)]
        if len(args) != 1 or len(step.args) != 1 or len(asking) != 1 or args[0] in named \
                or _navigation(domain, step.name) or (nav is not None and step.name == nav.name):
            continue
        part, keywords = asking[0], domain.actions[step.name].keywords
        # right after a keyword, or after a mention that is (a modifier: "clean the kitchen countertop")
        objects = [m.entity for m in mentions if part.start <= m.start and m.end <= part.end
                   and (_after_keyword(command, m, keywords)
                        or any(p.end <= m.start and not command[p.end:m.start].strip() and _after_keyword(command, p, keywords)
                               for p in mentions))
                   and domain.check(Action(step.name, (m.entity,))) is None]
        objects = list(dict.fromkeys(objects))
        if len(objects) == 1 and Action(step.name, (objects[0],)) not in program:
            program[at] = Action(step.name, (objects[0],))
            made.append(program[at])
        elif len(objects) == 1:
            doubled.append(at)  # `vacuum(garage) vacuum(hallway)`: the step on where the broom comes from goes
    return [s for at, s in enumerate(program) if at not in doubled], made, [actions[at] for at in doubled]


def _swapped(step: Action, entity: str, other: str) -> Action:
    """`step` with `other` wherever it has `entity`."""
    return Action(step.name, tuple(other if a == entity else a for a in step.args))


def unverbed(domain: Domain, command: str, actions: Sequence[Action], mentions: Sequence[Mention]
             ) -> tuple[list[Action], list[Action]]:
    """The program with an entity named only by a verb (`references.verb_mentions`: "Feed" of "Feed
    the sheep some hay", which also names the farm's `feed`) replaced, in every step, by the one other
    entity the command names that no step uses and that fits each step of the verb's action on it
    (`feed(sheep, hay)`, and the `pick_up(hay)` before it); with the steps that changed. Only where one
    such entity fits, and only where a step of the verb's own action has the verb's entity."""
    verbs = verb_mentions(domain, command, mentions)
    nouns = list(dict.fromkeys(m.entity for m in mentions if m not in verbs))
    program, turned = list(actions), []
    for verb in verbs:
        entity, word = verb.entity, " ".join(_WORD.findall(verb.text.lower()))
        own = [s for s in program if entity in s.args and word in {k.lower() for k in domain.actions[s.name].keywords}]
        if entity in nouns or not own:
            continue
        used = set(entity_args(domain, program))
        fits = [n for n in nouns if n not in used and all(domain.check(_swapped(s, entity, n)) is None for s in own)]
        if len(fits) != 1:
            continue
        for at, step in enumerate(program):
            if entity in step.args and domain.check(_swapped(step, entity, fits[0])) is None:
                program[at] = _swapped(step, entity, fits[0])
                turned.append(program[at])
    return program, turned


def _after_keyword(command: str, mention: Mention, keywords: Sequence[str]) -> bool:
    """Whether a mention comes right after one of `keywords` (determiners and particles skipped)."""
    return any(ends_with(_without_particles(words_before(command, mention)), k.lower()) for k in keywords)


_PARTICLES = frozenset({"down", "up", "off", "out", "away"})  # "wipe down the counter": the verb is "wipe"


def _without_particles(words: list[str]) -> list[str]:
    """`words` without the particles right at their end ("wipe down" -> "wipe")."""
    while words and words[-1] in _PARTICLES:
        words = words[:-1]
    return words


def in_order(domain: Domain, parts: Sequence[Part], actions: Sequence[Action],
             by_words: bool = False) -> tuple[list[Action], list[Action]]:
    """The program with its parts' steps in the order the parts happen (`Part.rank`: "before you vacuum
    the hallway, close the front door" closes first; "put the cake on the table and call everyone to
    dinner" says it last), and the steps moved. A step belongs to the first part that asks for its
    action (or its kin; speech, where the part reports or opens with a kind of speech, `_asks`) and
    names all its entities, or to the one part that asks for it where no part names them; a step
    that belongs to none goes with the step after it where it is the way somewhere (the way to a place
    or a person goes with what is done there, speech too), and otherwise with the next step that names
    an entity, past speech
    (`grab(cake)` before `say(...)` goes with `place(cake, table)`; `grab(rag)` with the wiping).
    Where fewer than two parts have steps, the program is as it was; and so where no part's order
    differs from its words' and `by_words` is off (`PipelineConfig.order`: on VirtualHome's long
    descriptions which part a step is of is a guess)."""
    if not by_words and all(p.rank == k for k, p in enumerate(parts)):
        return list(actions), []
    speaking = set(speech_actions(domain))
    wants = [_asks(domain, p, speaking) for p in parts]  # "and wake my roommate up" asks for speech
    owner: list[int | None] = []
    for step in actions:
        args = {stem(e) for e in entity_args(domain, [step])}
        askers = [k for k in range(len(parts)) if step.name in kin(domain, wants[k])]
        # of the parts that ask for it, the first that names its entities; else, for a step on what no
        # part names (not the way there), the one part that asks for it ("read him a story" as
        # `tell(snow_white)`)
        unnamed = not any(args & {stem(e) for e in p.evidence.entities} for p in parts) and not _navigation(domain, step.name)
        owner.append(next((k for k in askers if args <= {stem(e) for e in parts[k].evidence.entities}),
                          askers[0] if len(askers) == 1 and args and unnamed else None))
    following: int | None = None  # the owner of the next step that names an entity
    after: int | None = None  # the owner of the step right after
    for at in reversed(range(len(owner))):
        if owner[at] is None:  # the way goes with what is done there; another step past speech
            owner[at] = after if _navigation(domain, actions[at].name) else following
        if entity_args(domain, [actions[at]]) or following is None:
            following = owner[at]
        after = owner[at]
    if len({o for o in owner if o is not None}) < 2:
        return list(actions), []
    last = next((o for o in reversed(owner) if o is not None), 0)
    ranked = [(parts[o if o is not None else last].rank, at) for at, o in enumerate(owner)]
    order = [at for _, at in sorted(ranked)]
    program = [actions[at] for at in order]
    return program, [actions[at] for k, at in enumerate(order) if at != k]


__all__ = ["asked_instead", "carried_things", "cover_clauses", "doing", "in_order", "insert_at", "left_out",
           "of_another_kind", "rebound", "standalone", "unverbed"]
