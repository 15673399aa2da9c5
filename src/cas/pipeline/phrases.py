"""What is said where the command names only the kind of speech (under `PipelineConfig.reported`).

"Greet the guest" reports nothing, so there are no words to say for it; a small model then writes
the verb as the speech, `say("greet!")` or `say("greet the guest.")`. A person writes what a greeting
says, and the worked examples show it: the home's "Open the door for the visitors and greet them" is
`say("Hello, welcome!")`. So a speech step whose text has no word of its own (only the domain's
keywords, determiners, pronouns, prepositions and the words of what the command names: "greet the
guests at the entrance!") says what the pipeline's examples say for the keyword: the text of the
same speech action's first step in the example whose command has that keyword and shares the most
words with this command (the earlier example of equals), of the texts written as the domain's
examples write speech (`speech_style`: a home program mapped from VirtualHome's `greet(child)` says
`say(child)`, which is no greeting). A step that names no kind of speech (`say(customer)` for "greet
the customer") takes the command's keyword of its action, or its word for a greeting, a welcome or
thanks where the domain has no such keyword ("greet the principal" where only "say" and "tell"
speak). Where no example has the keyword, a greeting, a welcome or thanks says what anyone says
(`STOCK_PHRASES`: "Hello!"); any other keyword, or one not in the command, leaves the step as it is.
Those kinds of speech count as no words of the step's own even where the domain lists none of them
("Thank the principal!" in a school whose speech keywords lack "thank" says "Thank you!").

A command that gives the very words to say, a short greeting or wish and no clause ("go say hi to
my friend", "say good morning to everyone", "say goodnight to the kids", "wish Arthur a happy
birthday"), has the robot say those words, in the domain's style (`interjected`): "Hi!", not the
model's "Go say hi!" or "goodnight to the kids.".

Speech that names an entity the command does not, where the command names one of its type instead,
names the command's (`renamed`: a neighbour's "Would you like some leftovers?" for "offer them some
chips" asks about the chips).

Speech of names alone that is still left (`say("the principal")`) says nothing, and where the command
asks for no speech at all, neither a speech keyword nor anything to report ("don't disturb the
principal"), it goes (`said_nothing`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain, Example
from cas.pipeline.candidates import PRONOUNS
from cas.pipeline.listener import speech_style
from cas.pipeline.references import EVERY
from cas.pipeline.reported import ADDRESSEES, DETERMINERS, Report, speech_actions, text_at
from cas.pipeline.resolve import Mention, blanked, resolver_for
from cas.pipeline.unknown import known_words
from cas.pipeline.verifiers import names_only, spoken

_WORD = re.compile(r"[a-z']+")
# what a kind of speech says where no worked example shows it: a greeting says hello
STOCK_PHRASES = {"greet": "Hello!", "welcome": "Welcome!", "thank": "Thank you!", "congratulate": "Congratulations!",
                 "apologize": "I am sorry.", "apologise": "I am sorry.", "wake": "Wake up!"}
_MAX_WHOM = 8  # words of whom speech is said to, and where they are ("to the guests in the living room")
LINKING = frozenset({"at", "in", "on", "to", "for", "with", "and", "of", "by", "from", "please"})  # "greet the guests at the entrance"


def _words(text: str) -> list[str]:
    return _WORD.findall(text.lower())


def speech_keywords(domain: Domain) -> frozenset[str]:
    """The one-word keywords of the domain's speech actions ("say", "greet", "tell"); read once."""
    return domain.derived("speech-keywords", lambda: frozenset(
        k.lower() for name in speech_actions(domain) for k in domain.actions[name].keywords if " " not in k))


def _no_words_of_its_own(domain: Domain) -> frozenset[str]:
    """The words speech may have and still say nothing of its own, the command's mentions aside: every
    one-word keyword of the domain, determiners, pronouns and `LINKING`; read once."""
    return domain.derived("speech-empty-words", lambda: frozenset(
        k.lower() for schema in domain.actions.values() for k in schema.keywords if " " not in k)
        | DETERMINERS | PRONOUNS | LINKING)


def _in_style(text: str, style: tuple[bool, bool]) -> bool:
    """Whether `text` is written as the domain's own examples write speech (`speech_style`)."""
    capitalised, marked = style
    return (not capitalised or text[:1].isupper()) and (not marked or text[-1:] in ".!?")


def _said_for(domain: Domain, action: str, keyword: str, command: set[str], examples: Sequence[Example]) -> str | None:
    """The text of `action`'s first step in the example whose command has `keyword` and most words of
    `command`, written in the domain's style; None where none is."""
    style = speech_style(domain)
    best: tuple[int, str] | None = None
    for example in examples:
        words = set(_words(example.command))
        if keyword not in words:
            continue
        texts = [arg for step in example.actions if step.name == action
                 for param, arg in zip(domain.actions[action].params, step.args) if param.is_text and arg
                 and _in_style(arg, style)]
        if texts and (best is None or len(words & command) > best[0]):
            best = (len(words & command), texts[0])
    return best[1] if best else None


def phrased(domain: Domain, command: str, actions: Sequence[Action], mentions: Sequence[Mention],
            examples: Sequence[Example]) -> list[Action]:
    """`actions` with each speech step that says only the kind of speech saying what the examples say
    for it (module docstring)."""
    keywords = speech_keywords(domain)
    asked = set(_words(command))
    names = {w for m in mentions for w in _words(m.text)} | DETERMINERS | PRONOUNS | LINKING  # names, and no verb
    empty = _no_words_of_its_own(domain) | names | set(STOCK_PHRASES)  # "Thank my friend!" says only thanks
    out = []
    for step in actions:
        at = text_at(domain, step)
        words = _words(step.args[at]) if at is not None and at < len(step.args) else []
        own = {k.lower() for k in domain.actions[step.name].keywords} if at is not None else set()
        # the kind of speech the step names, else the one the command asks of this action ("greet the
        # customer" as `say(customer)`); of speech of other keywords and no kind of its own, the kind the
        # command names ("go to the bedroom and wake my roommate up" as `say("Go!")`)
        said = [w for w in words if (w in keywords or w in STOCK_PHRASES) and w in asked]
        if not said and set(words) <= names:
            said = [w for w in _words(command) if w in keywords & own or w in STOCK_PHRASES]
        elif not said and set(words) <= empty and not set(words) & set(STOCK_PHRASES):
            said = [w for w in _words(command) if w in STOCK_PHRASES]
        text = (_said_for(domain, step.name, said[0], asked, examples) or STOCK_PHRASES.get(said[0])) \
            if words and said and set(words) <= empty else None
        out.append(step if at is None or text is None else Action(step.name, (*step.args[:at], text, *step.args[at + 1:])))
    return out


# verbs whose object is the words said; "say something", "say a few words" give no words to say
_WISHING = "wish"  # whom, then what is wished: "wish Arthur a happy birthday"
_SAYING = frozenset({"say", "shout", "whisper", "sing", _WISHING})
_MAX_WORDS_SAID = 3  # "say hi", "say good morning", "sing happy birthday"
_WHOM_OPENERS = DETERMINERS | ADDRESSEES | EVERY | {"both"}  # "to each of the two guests"
_ENDS_WHAT_IS_SAID = frozenset({"and", "then", "at", "in", "for", "when", "before", "after"})
_NO_WORDS_GIVEN = frozenset({"something", "anything", "nothing", "few", "word", "words", "one", "again", "so",
                             "yes", "no", "not", "please", "aloud", "out", "loud", "hello's"})


def words_to_say(domain: Domain, command: str, mentions: Sequence[Mention], reports: Sequence[Report]) -> str | None:
    """The words a command gives to say after a verb of saying ("say hi to my friend": "Hi!"), in the
    domain's speech style; None where it gives none: no such verb, or what follows it names something,
    opens a clause ("say that ..."), is more than `_MAX_WORDS_SAID` words or is no words of its own.
    The words end at a clause's end or at "to" before whom they are said to ("to the guests", "to
    everyone", a name), not at "nice to meet you"."""
    if reports:
        return None
    named = {w for m in mentions for w in _words(m.text)}
    starts = {m.start for m in mentions}
    tokens = list(_WORD.finditer(blanked(command, [(m.start, m.end) for m in mentions]).lower()))
    stop = DETERMINERS | PRONOUNS | named | _NO_WORDS_GIVEN | ADDRESSEES

    def before_whom(k: int) -> bool:  # token k is "to" before whom it is said
        rest = command[tokens[k].end():]
        after = tokens[k].end() + len(rest) - len(rest.lstrip())  # where the next word begins
        return after in starts or k + 1 == len(tokens) or tokens[k + 1].group() in _WHOM_OPENERS

    for i, token in enumerate(tokens):
        if token.group() not in _SAYING:
            continue
        said: list[str] = []
        first = i + 1
        if token.group() == _WISHING:  # "wish Arthur a happy birthday", "wish them good luck"
            while first < len(tokens) and tokens[first].group() in ADDRESSEES | DETERMINERS:
                first += 1
        for k in range(first, len(tokens)):
            w = tokens[k].group()
            if w in _ENDS_WHAT_IS_SAID or (w == "to" and before_whom(k)):
                break
            said.append(w)
        if said and len(said) <= _MAX_WORDS_SAID and not set(said) & stop and said[0] not in LINKING \
                and not set(said) & speech_keywords(domain):
            capitalised, marked = speech_style(domain)
            text = " ".join(said)
            return (text[:1].upper() + text[1:] if capitalised else text) + ("!" if marked else "")
    return None


def interjected(domain: Domain, command: str, actions: Sequence[Action], mentions: Sequence[Mention],
                reports: Sequence[Report]) -> list[Action]:
    """`actions` with each speech step that has the words the command gives to say (`words_to_say`)
    saying just them (module docstring)."""
    text = words_to_say(domain, command, mentions, reports)
    if text is None:
        return list(actions)
    given = _words(text)
    out = []
    for step in actions:
        at = text_at(domain, step)
        words = _words(step.args[at]) if at is not None and at < len(step.args) else []
        inside = any(words[k:k + len(given)] == given for k in range(len(words)))
        out.append(Action(step.name, (*step.args[:at], text, *step.args[at + 1:])) if at is not None and inside else step)
    return out


def renamed(domain: Domain, command: str, actions: Sequence[Action]) -> list[Action]:
    """`actions` with each entity a speech step names that the command does not swapped for the one
    entity of its type the command names and the step does not, in the command's own words ("Welcome
    our guests and offer them some chips" as `ask("Would you like some leftovers?")`, a neighbour's
    words: "Would you like some chips?"). Where no such entity, or several, is named, the words stay."""
    resolver = resolver_for(domain)
    named = resolver.mentions(command)
    entities = {m.entity for m in named}
    out = []
    for step in actions:
        at = text_at(domain, step)
        text = step.args[at] if at is not None and at < len(step.args) else ""
        said = resolver.mentions(text) if text else []
        for mention in reversed(said):
            # a pronoun ("can I help you", "call me") is no name of the neighbour's
            if mention.entity in entities or domain.entity(mention.entity) is None \
                    or mention.text.lower() in PRONOUNS | ADDRESSEES:
                continue
            own = [m for m in named if m.entity not in {s.entity for s in said}
                   and domain.share_type(m.entity, mention.entity)]
            if len({m.entity for m in own}) == 1:
                words = own[0].text.lower() if not own[0].text.isupper() else own[0].text
                text = text[:mention.start] + words + text[mention.end:]
        out.append(step if not said or at is None else Action(step.name, (*step.args[:at], text, *step.args[at + 1:])))
    return out


def addressable(domain: Domain) -> frozenset[str]:
    """The types of entities one speaks to, as the file says it: those a speech action's other
    parameters take (`inform(person, message)`), and the type of whom "me" names (the home's `user`,
    the person giving the command); read once per domain."""
    def build() -> frozenset[str]:
        kinds = {t for name in speech_actions(domain) for p in domain.actions[name].params if not p.is_text for t in p.types}
        me = resolver_for(domain).resolve("me", fuzzy=False)
        if me is not None and me in domain.entities:
            kinds.add(domain.entities[me].type)
        return frozenset(kinds)

    return domain.derived("addressable-types", build)


def _addressee_tail(domain: Domain, words: list[str], command: list[str], named: set[str]) -> int | None:
    """Where speech's closing "to <whom>" begins, where the command says it to the same words after a
    speech keyword, perhaps with where they are ("to the guests in the living room"): an object pronoun
    or "everyone", an entity one speaks to (`named`: the command's reported speech is said to it, or it is
    of a type one speaks to, `addressable`), or a determiner and one word the domain does not know ("to
    the kids"); else None. Not any entity: "call everyone to the kitchen" says where to come."""
    spoken, known = speech_keywords(domain), known_words(domain)
    for at in (i for i in range(len(words) - 2, 0, -1) if words[i] == "to"):
        whom = words[at + 1:]
        if len(whom) > _MAX_WHOM:
            return None
        # whom, before where they are
        person = whom[:next((i for i, w in enumerate(whom) if i and w in ("in", "at")), len(whom))]
        head = [w for w in person if w not in DETERMINERS]
        if not head or not ((len(head) == 1 and head[0] in ADDRESSEES - {"you"}) or " ".join(head) in named
                            or (person[0] in DETERMINERS and len(head) == 1 and head[0] not in known)):
            continue
        for k in range(len(command) - len(whom)):
            if command[k] == "to" and command[k + 1:k + 1 + len(whom)] == whom and any(w in spoken for w in command[:k]):
                return at
    return None


def without_addressee(domain: Domain, command: str, actions: Sequence[Action], mentions: Sequence[Mention],
                      reports: Sequence[Report] = ()) -> list[Action]:
    """`actions` with each speech step that ends with whom the command says it to ("Say good morning to
    everyone" as `say("good morning to everyone!")`) saying it without them: the robot says it to them.
    Its closing mark stays. Not words of what the command reports ("tell my roommate to go to the
    kitchen": where to go)."""
    words = _words(blanked(command, [(r.start, r.end) for r in reports]))
    addressed = {e for r in reports for e in r.addressed}
    people = addressable(domain)
    named = {" ".join(w for w in _words(m.text) if w not in DETERMINERS) for m in mentions
             if m.entity in addressed or any(domain.is_a(m.entity, kind) for kind in people)}
    out = []
    for step in actions:
        at = text_at(domain, step)
        text = step.args[at] if at is not None and at < len(step.args) else ""
        cut = _addressee_tail(domain, _words(text), words, named) if text else None
        if cut is None or at is None:
            out.append(step)
            continue
        # the text up to its `cut`-th word, with the closing mark it had
        last = list(_WORD.finditer(text.lower()))[cut - 1]
        mark = text.rstrip()[-1:] if text.rstrip()[-1:] in (".", "!", "?") else ""
        out.append(Action(step.name, (*step.args[:at], text[:last.end()].rstrip(" ,") + mark, *step.args[at + 1:])))
    return out


def said_nothing(domain: Domain, command: str, actions: Sequence[Action], reports: Sequence[Report] = ()
                 ) -> tuple[list[Action], list[Action]]:
    """`actions` without their speech of names alone (`verifiers.names_only`) where the command asks
    for no speech (module docstring), and those steps."""
    if reports or set(_words(command)) & (speech_keywords(domain) | set(STOCK_PHRASES)):
        return list(actions), []
    kept: list[Action] = []
    gone: list[Action] = []
    for step in actions:
        texts = spoken(domain, [step])
        (gone if texts and all(names_only(domain, t) for t in texts) else kept).append(step)
    return kept, gone


__all__ = ["STOCK_PHRASES", "interjected", "phrased", "renamed", "said_nothing", "speech_keywords", "without_addressee",
           "words_to_say"]
