"""Post-processing (paper section III-C): map raw actions onto the domain and remove what does not fit.

Mapping is keyword-based: a raw verb (VirtualHome's `PutObjBack`, a free `pick up`) is normalised and
looked up in the keywords of the domain's actions. When a verb is a keyword of several actions, the one
whose parameter types fit the arguments most narrowly wins (`Walk(roommate)` -> `approach`), and so
does an action of the same role sharing a keyword with the one named (`move_to(friend)` ->
`approach`). Actions are removed, each with its reason, when they fail to map, name entities the
domain lacks, name one entity twice (`deliver(duck, duck)`), repeat the previous action, or are
extraneous (`wait`). Free text (what `say` says) loses a stutter: a word or a few words repeated back
to back ("it is is is", a greedy small model's loop) are said once, and free text of articles,
prepositions and conjunctions alone (`speak("the")`, a stutter's remains) says
nothing: the step goes, with its reason.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from cas.actions import Action, Removal
from cas.domain.model import ActionSchema, Domain
from cas.domain.names import singular_word
from cas.pipeline.parse import ParsedOutput, RawAction
from cas.pipeline.resolve import EntityResolver, resolver_for

MAX_TEXT = 200
DUPLICATE = "duplicate of the previous action"  # the reason a step right after its own copy goes
# free text made only of these says nothing ("the", "to the"): what is left of a small model's stutter
_SAYS_NOTHING = frozenset({"the", "a", "an", "some", "to", "of", "in", "on", "at", "for", "with", "from", "by",
                           "into", "onto", "and", "or", "but", "that"})
_PREPOSITIONS = {"to", "into", "in", "on", "onto", "at", "from", "for", "with", "up", "back", "over", "the", "a", "an"}
# words after which a verb's -ing form is that verb: "after wiping the table", "finish vacuuming the hall".
# Elsewhere an -ing word is more often a name or a noun ("the living room", "the cleaning supplies")
GERUND_LEADS = frozenset({"after", "before", "while", "when", "by", "upon", "finish", "finished",
                          "start", "started", "keep", "try", "begin", "continue", "done"})
# words after which a verb is what the command forbids ("don't open the door", "close it without
# locking it"): no step, and a step that does it counts against a program (the `verbs` verifier)
NEGATIONS = frozenset({"not", "don't", "dont", "never", "without", "doesn't", "won't", "shouldn't", "mustn't",
                       "can't", "cannot"})


# words that make what follows a condition, and words after which, in a condition, a keyword tells a
# state: "if the front door is open, close it" asks for no `open` (it is open already)
CONDITIONS = frozenset({"if", "unless", "whether"})
COPULAS = frozenset({"is", "are", "was", "were", "isn't", "aren't", "wasn't", "weren't"})


# "leave the projector running", "keep the door closed": a state to keep, no step to take. The state
# word ends the clause or comes before one of the words that may follow it ("... open for the guests").
KEEPING = frozenset({"leave", "keep"})
KEPT_STATES = frozenset({"on", "off", "open", "closed", "shut", "running", "going", "lit", "locked", "unlocked"})
_AFTER_A_STATE = frozenset({"for", "while", "until", "when", "so", "because", "during", "please", "in", "at"})


def kept_state(words: list[str]) -> tuple[int, str] | None:
    """(the index of "leave" or "keep", the state word) where a clause asks that something stays as it
    is ("leave the projector running", "keep the door closed for the guests"), else None. "Leave it on
    the table" puts it somewhere: "on" is followed by what it is on."""
    at = next((i for i, w in enumerate(words) if w in KEEPING), None)
    if at is None:
        return None
    for i in range(at + 2, len(words)):
        if words[i] in KEPT_STATES and (i + 1 == len(words) or words[i + 1] in _AFTER_A_STATE):
            return at, words[i]
    return None


def negation_at(words: list[str]) -> int | None:
    """The index of the first word of a clause after which what follows asks for nothing, or None: a
    negation (`NEGATIONS`: "don't open the door"), or a copula in a condition (`CONDITIONS`, `COPULAS`:
    "if the door is open"), where the keyword tells a state that holds, or a state to keep (`kept_state`:
    "leave the projector running", the index before "leave", -1 where it opens the clause). A negation
    of "forget" or "only" forbids nothing: "don't forget to close the door" asks for it."""
    words = [w.replace("\u2019", "'") for w in words]
    negated = next((i for i, w in enumerate(words) if w in NEGATIONS and words[i + 1:i + 2] not in (["forget"], ["only"])),
                   None)
    condition = next((i for i, w in enumerate(words) if w in CONDITIONS), None)
    state = next((i for i, w in enumerate(words) if condition is not None and i > condition and w in COPULAS), None)
    kept = kept_state(words)
    keeping = kept[0] - 1 if kept else None  # before "leave": its own keyword asks for nothing either
    return min((i for i in (negated, state, keeping) if i is not None), default=None)


def verb_forms(verb: str) -> list[str]:
    """`PutObjBack` -> ['put obj back', 'putobjback']; `move_to` -> ['move to', 'moveto']."""
    spaced = re.sub(r"(?<=[a-z])(?=[A-Z])", " ", verb.strip())
    spaced = " ".join(re.findall(r"[a-z]+", spaced.lower()))
    return [f for f in dict.fromkeys([spaced, spaced.replace(" ", "")]) if f]


@dataclass
class _Binding:
    action: Action | None
    problem: str | None
    specificity: int = 0


class PostProcessor:
    """Built once per domain: the keyword index and the entity resolver."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.resolver: EntityResolver = resolver_for(domain)
        self.by_name: dict[str, ActionSchema] = {}
        self.by_keyword: dict[str, list[ActionSchema]] = {}
        for schema in domain.actions.values():
            for form in verb_forms(schema.name):
                self.by_name.setdefault(form, schema)
            for keyword in schema.keywords:
                for form in verb_forms(keyword):
                    self.by_keyword.setdefault(form, []).append(schema)
        # for each action, the others of its role that share a keyword with it, read once: the narrower
        # reading of an action named outright (`move_to(friend)` is `approach(friend)`; `map_action`)
        self.same_role: dict[str, list[ActionSchema]] = {
            schema.name: [other for other in domain.actions.values() if other is not schema and schema.role
                          and other.role == schema.role and set(other.keywords) & set(schema.keywords)]
            for schema in domain.actions.values()}
        self.max_keyword_words = max((len(k.split()) for k in self.by_keyword), default=1)
        self.first_words = frozenset(k.split()[0] for k in self.by_keyword)
        # the entity names that begin with an -ing word ("washing machine"): that word names, not does
        self.named_ing: dict[str, list[tuple[str, ...]]] = {}
        for form in self.resolver.index:
            head, *_ = form.split() or [""]
            if head.endswith("ing"):
                self.named_ing.setdefault(head, []).append(tuple(form.split()))

    def heads(self, words: list[str], start: int) -> list[str]:
        """The forms word `start` may be read in as a keyword's first word: itself, and where it is the
        -ing form of one after a word of `GERUND_LEADS` (or "without", which forbids it: `NEGATIONS`) and
        begins no entity's name, that verb ("after wiping the table": `wipe`; "putting": `put`; not "the
        washing machine")."""
        word = words[start]
        if len(word) < 5 or not word.endswith("ing") or not start or words[start - 1] not in GERUND_LEADS | {"without"}:
            return [word]
        if any(tuple(words[start:start + len(name)]) == name for name in self.named_ing.get(word, ())):
            return [word]
        stem = word[:-3]
        bases = [stem, stem + "e", *([stem[:-1]] if stem[-1] == stem[-2] else [])]
        return [word, *[b for b in bases if b in self.first_words][:1]]

    def keywords_at(self, words: list[str], start: int) -> tuple[int, list[str]]:
        """The longest keyword that begins at word `start`: (its length in words, its forms that are
        keywords), or (0, []) when none does. The one reading of "which keyword is here" that the keyword
        candidate and the command's evidence share."""
        heads = self.heads(words, start) if start < len(words) else []
        for n in range(min(self.max_keyword_words, len(words) - start), 0, -1):
            for head in heads:  # "wiping" as `wipe`
                window = [head, *words[start + 1:start + n]]
                # a phrase's last word also in the singular: "take the orders" is the keyword "take the
                # order" (not a word alone: "lights" is no verb "light")
                singular = [" ".join([*window[:-1], singular_word(window[-1])])] if n > 1 else []
                for phrase in dict.fromkeys([" ".join(window), *singular]):
                    forms = [f for f in verb_forms(phrase) if f in self.by_keyword]
                    if forms:
                        return n, forms
        return 0, []

    def readings_at(self, words: list[str], start: int, split: list[tuple[int, int, str]]) -> list[tuple[int, list[str]]]:
        """The ways to read the keyword that begins at word `start`, the one to try first first, as
        (length in words, forms). `split` is `split_keywords(words, ...)`, computed once per clause. A verb
        of one word whose keyword of several words goes on past its object ("put the block on the red
        one": "put ... on", not "put") is read as that one first; then as itself. A word that is no
        keyword alone begins one whose parts have words between them ("take their order": "take ...
        order", not the "order" after it)."""
        length, forms = self.keywords_at(words, start)
        longer = [(end - start, [keyword]) for begin, end, keyword in split if begin == start][:1]
        if not forms:
            return longer
        return [*(longer if length == 1 else []), (length, forms)]

    def split_keywords(self, words: list[str], gap: int = 3) -> list[tuple[int, int, str]]:
        """The keywords of several words that occur with words between their parts ("turn the lamp
        off", at most `gap` words between two parts), as (the first part's index, the index after the
        last part, the keyword), by position; contiguous ones are `keywords_at`'s."""
        found = []
        for keyword in self.by_keyword:
            parts = keyword.split()
            if len(parts) < 2:
                continue
            for start, word in enumerate(words):
                if word != parts[0] and (not word.endswith("ing") or parts[0] not in self.heads(words, start)):
                    continue
                at, ok = start, True
                for piece in parts[1:]:
                    window = words[at + 1:at + 2 + gap]
                    if piece not in window:
                        ok = False
                        break
                    at += 1 + window.index(piece)
                if ok and at - start >= len(parts):  # not contiguous
                    found.append((start, at + 1, keyword))
                    break
        return sorted(found)

    # --- mapping -----------------------------------------------------------------------------
    def candidates(self, verb: str) -> list[ActionSchema]:
        """Actions a verb may mean: the action of that name first, then those listing it as a keyword."""
        found: list[ActionSchema] = []
        for form in verb_forms(verb):
            if form in self.by_name:
                found.append(self.by_name[form])
            found.extend(self.by_keyword.get(form, []))
        return list(dict.fromkeys(found))

    def map_action(self, raw: RawAction) -> tuple[Action | None, str | None]:
        """The domain action a raw action means, or (None, why not)."""
        verb, args = raw.verb, raw.args
        if raw.free_form:
            head, args = self._split_free_form(raw.verb)
            if head is None:
                return None, f"no action of this domain matches '{raw.text}'"
            verb = head
        schemas = self.candidates(verb)
        if not schemas:
            return None, f"no action of this domain matches '{raw.verb}'"
        bindings = [self._bind(schema, args) for schema in schemas]
        good = [b for b in bindings if b.action is not None]
        if not good:
            return None, bindings[0].problem
        named = self.by_name.get(verb_forms(verb)[0])
        if named is not None and bindings[0].action is not None and schemas[0] is named:
            # the action of that very name beats a keyword, unless one of its role that shares a keyword
            # with it takes the same entities more narrowly (`move_to(friend)` is `approach(friend)`: "go
            # to my friend" is both; `find(friend)` stays, "find" is no keyword of `approach`)
            kin = [b for schema in self.same_role[named.name] if (b := self._bind(schema, args)).action is not None
                   and b.action.args == bindings[0].action.args and b.specificity < bindings[0].specificity]
            return min(kin, key=lambda b: b.specificity).action if kin else bindings[0].action, None
        return min(good, key=lambda b: b.specificity).action, None

    def _split_free_form(self, phrase: str) -> tuple[str | None, tuple[str, ...]]:
        """`pick up the phone` -> ('pick up', ('phone',)) by the longest keyword prefix."""
        words = phrase.split()
        for n in range(min(self.max_keyword_words, len(words)), 0, -1):
            head = " ".join(words[:n])
            if self.candidates(head):
                rest = words[n:]
                while rest and rest[0].lower() in _PREPOSITIONS:
                    rest = rest[1:]
                tail = " ".join(rest)
                mentioned = [m.entity for m in self.resolver.mentions(tail)]
                return head, tuple(mentioned) if mentioned else ((tail,) if tail else ())
        return None, ()

    def _bind(self, schema: ActionSchema, raw_args: tuple[str, ...]) -> _Binding:
        values: list[str] = []
        specificity = 0
        for i, param in enumerate(schema.params):
            if i >= len(raw_args):
                if param.optional:
                    break
                return _Binding(None, f"{schema.name} needs its {param.name}; '{schema.name}' got {len(raw_args)} argument(s)")
            raw = raw_args[i].strip()
            if param.is_text:
                entity = self.resolver.resolve(raw, fuzzy=False)
                if entity is not None and len(schema.params) == 1 and raw.replace(" ", "_").lower() == entity:
                    return _Binding(None, f"{schema.name} needs words to say, got the entity '{raw}'")
                text = without_stutter(" ".join(raw.split()))[:MAX_TEXT]
                if not text:
                    return _Binding(None, f"{schema.name}: empty {param.name}")
                if all(w.strip(".,!?;:'\"").lower() in _SAYS_NOTHING for w in text.split()):
                    return _Binding(None, f"{schema.name}: '{text}' says nothing")
                text = without_dangling(text)
                values.append(text)
                specificity += 10_000
                continue
            entity = self.resolver.resolve(raw)
            if entity is None:
                return _Binding(None, f"unknown entity '{raw}'")
            if not self.domain.fits(entity, param):
                return _Binding(None, f"'{entity}' is not a {' or '.join(param.types)} ({schema.name} {param.name})")
            values.append(entity)
            specificity += len(self.domain.candidates(param))
        if len(raw_args) > len(schema.params) and not schema.params:
            return _Binding(None, f"{schema.name} takes no arguments")
        entities = [v for v, p in zip(values, schema.params) if not p.is_text]
        if len(set(entities)) < len(entities):  # `deliver(toy_elephant, toy_elephant)`: no step acts on a thing with itself
            return _Binding(None, f"{schema.name} names '{next(e for e in entities if entities.count(e) > 1)}' twice")
        return _Binding(Action(schema.name, tuple(values)), None, specificity)

    # --- the whole step ----------------------------------------------------------------------
    def process(self, parsed: ParsedOutput) -> tuple[list[Action], list[Removal]]:
        kept: list[Action] = []
        removed: list[Removal] = []
        for text in parsed.unparsed:
            removed.append(Removal(text[:MAX_TEXT], "not an action"))
        for raw in parsed.actions:
            action, problem = self.map_action(raw)
            at = len(kept)  # where it was, for the editor's Restore
            if action is None:
                removed.append(Removal(raw.text[:MAX_TEXT], problem or "no matching action", at=at))
                continue
            if self.domain.actions[action.name].extraneous:
                removed.append(Removal(raw.text[:MAX_TEXT], f"extraneous: {action.name} does nothing", action, at))
                continue
            if kept and kept[-1] == action:
                removed.append(Removal(raw.text[:MAX_TEXT], DUPLICATE, action, at))
                continue
            kept.append(action)
        return kept, removed


def without_loops(actions: Sequence[Action]) -> tuple[list[Action], list[Removal]]:
    """`actions` with every run of two or more steps that comes again right after itself said once:
    `grab(plate) put_back(plate, dishwasher) grab(plate) put_back(plate, dishwasher)` -> the first two.
    A small model in a loop writes a block again; people almost never do (about one VirtualHome program
    in eighty). A single step repeated is `process`'s duplicate; the block's later copy goes, with its
    place in the program for the editor's Restore."""
    kept = list(actions)
    removed: list[Removal] = []
    found = True
    while found:
        found = False
        for size in range(2, len(kept) // 2 + 1):
            start = next((i for i in range(len(kept) - 2 * size + 1) if kept[i:i + size] == kept[i + size:i + 2 * size]), None)
            if start is not None:
                removed += [Removal(str(action), "repeats the steps right before it", action, start + size)
                            for action in kept[start + size:start + 2 * size]]
                del kept[start + size:start + 2 * size]
                found = True
                break
    return kept, removed


def without_repeats(actions: Sequence[Action], domain: Domain | None = None) -> tuple[list[Action], list[Removal]]:
    """`actions` with each step that is the very step right before it taken out, and those steps. The
    repairs after parsing move and add steps, and may bring two copies together that the model wrote
    apart (`place(apple, refrigerator) open(refrigerator) place(apple, refrigerator)`, the opening put
    first): nobody writes a step twice back to back, as `process` reads a model's own repeat. Nor a
    step on entities again where no step since named what it acts on or acted on no entity, nor, for
    the way somewhere, went anywhere (given the `domain`, which says what speech and the way are): it
    is done already."""
    kept: list[Action] = []
    removed: list[Removal] = []
    for action in actions:
        if kept and (kept[-1] == action or (domain is not None and _untouched_since(domain, kept, action))):
            removed.append(Removal(str(action), DUPLICATE, action, len(kept)))
            continue
        kept.append(action)
    return kept, removed


def _untouched_since(domain: Domain, kept: Sequence[Action], action: Action) -> bool:
    """Whether `action`, a step on entities only (not speech: "Welcome!" is said to each guest), is in
    `kept` already with no step since naming any of them: it is done already (`grab(cake) place(cake,
    table) open(refrigerator) place(cake, table)`)."""
    if not action.args or action not in kept or action.name not in domain.actions \
            or any(p.is_text for p in domain.actions[action.name].params):
        return False
    last = max(i for i, step in enumerate(kept) if step == action)
    # a step on none of its entities may still undo it: for the way somewhere, the way elsewhere ("go to
    # the kitchen" twice, with the way to the office between); for any, a step of no entities
    # (`stand_up()` between two `sit(chair)`)
    from cas.pipeline.arrival import going_actions  # (arrival reads the keywords through this module)

    going = going_actions(domain, ("navigation", "search"))
    way = action.name in going
    return not any(set(step.args) & set(action.args) or not step.args or (way and step.name in going)
                   for step in kept[last + 1:])


STARTED_OVER = "the program starts over here: a copy of its first steps"
# words by which a command asks for steps again ("shake it twice", "do it again")
_AGAIN = frozenset({"again", "twice", "thrice", "times", "repeat", "repeatedly", "more"})


def _in_order_within(steps: Sequence[Action], earlier: Sequence[Action]) -> bool:
    """Whether every step of `steps` comes in `earlier`, in the same order (a subsequence)."""
    it = iter(earlier)
    return all(any(step == other for other in it) for step in steps)


def started_over(command: str, actions: Sequence[Action]) -> tuple[list[Action], list[Removal]]:
    """`actions` without a tail of two steps or more that starts the program over, and those steps: a
    small model that has done the command starts it again until it runs out of tokens ("put some ice
    in the shaker, add the gin and shake it" as `pick(ice) add(ice, shaker) pick(gin) pour(gin, shaker)
    shake() pick(ice) pick(gin)`). A tail starts over when it opens with the program's first step and
    has no step that the steps before it do not have, in the same order. The earliest such tail is
    cut; not where the command asks for something again ("twice", "again")."""
    if _AGAIN & set(re.findall(r"[a-z]+", command.lower())):
        return list(actions), []
    for start in range(2, len(actions) - 1):
        if actions[start] == actions[0] and _in_order_within(actions[start:], actions[:start]):
            return list(actions[:start]), [Removal(str(a), STARTED_OVER, a, start) for a in actions[start:]]
    return list(actions), []


def without_stutter(text: str, longest: int = 4) -> str:
    """`text` with every run of a repeated word or phrase (up to `longest` words, case and end punctuation
    ignored) said once: "it is is is" -> "it is", "the time the time" -> "the time". No one writes a
    repeat back to back to a robot, while a small model in a loop does."""
    words = text.split()
    key = [w.strip(".,!?;:").lower() for w in words]
    changed = True
    while changed:
        changed = False
        for n in range(1, longest + 1):
            i = 0
            while i + 2 * n <= len(words):
                if key[i:i + n] == key[i + n:i + 2 * n] and all(key[i:i + n]):
                    del words[i:i + n], key[i:i + n]  # the last copy stays: it carries the punctuation
                    changed = True
                else:
                    i += 1
    return " ".join(words)


# words that cannot end what is said: what is left where a constrained model could not say the name after them
_DANGLING = frozenset({"to", "the", "a", "an", "and", "or", "my", "your"})


def without_dangling(text: str) -> str:
    """`text` without the words at its end, before its closing mark, that need a word after them
    ("goodnight to!" -> "goodnight!"): a grammar that lets the model say only some words (the words a
    command reports, cas.pipeline.reported) leaves them where the name that followed them is not allowed."""
    body = text.rstrip().rstrip(".!?")
    mark = text.rstrip()[len(body):]
    words = body.split()
    cut = len(words)
    while cut > 1 and words[cut - 1].lower() in _DANGLING:
        cut -= 1
    if cut == len(words):
        return text
    return " ".join(words[:cut]).rstrip(",;:") + mark


def postprocessor_for(domain: Domain) -> PostProcessor:
    return domain.derived("postprocessor", lambda: PostProcessor(domain))


def ground(domain: Domain, parsed: ParsedOutput) -> tuple[list[Action], list[Removal]]:
    """Map and filter parsed model output into the domain's actions (the library entry point)."""
    return postprocessor_for(domain).process(parsed)


__all__ = ["CONDITIONS", "COPULAS", "GERUND_LEADS", "KEEPING", "KEPT_STATES", "NEGATIONS", "PostProcessor", "ground",
           "kept_state", "negation_at", "postprocessor_for", "verb_forms", "started_over", "without_loops", "without_repeats"]
