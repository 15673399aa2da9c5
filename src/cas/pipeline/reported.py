"""Reported speech: what the robot is to say is not what it is to act on.

"Find your roommate and tell them they have a phone call" names a phone, and a person's program does
not fetch it: `approach(roommate) say("you have a phone call")`. In the home reference programs and
the maintainer-written examples, an entity named inside what is to be said ("tell the guest where the
bathroom is", "say my roommate is out", "ask my friend if they want some leftovers") is acted on
almost never. So the words a speech action reports are found, and the mentions inside them are not
taken as the command's entities (unless the entity is named outside them too).

Where reported speech is, from the domain and English function words only:

- **The speech verbs** are the keywords of the domain's actions that take free text (`say`, `ask`,
  or one that also takes whom it is said to, `notify(person, message)`: "tell", "remind", "ask",
  "inform"...), and, in a domain that has such an action, English's
  "let ... know": "let my roommate know their mother is on the phone" (the words between are the
  addressee, at most `LET_KNOW_GAP` of them in one clause).
- After a speech verb, an optional **addressee**: `to`, then an entity the resolver found (after
  determiners, ordinals and counts: "my second roommate"; any type, since types say nothing of who
  hears) or an object pronoun ("them", "everyone"), and optionally a place
  phrase before a `that` ("everyone in the living room that..."), or "in" or "at" an entity the
  resolver found after an entity addressee ("remind the patient in room 101 to take his pills").
  Entity addressees joined by "and", "or" or a comma are one addressee ("tell Anna and Ben that
  lunch is ready").
- Then the **report** begins when the next word opens a clause: a complementizer or wh-word ("that",
  "where", "whether", "who's"), an infinitive `to` ("to get up", which says "get up"; not "to the
  kitchen"; "not to" says what not to do), or a subject
  ("they", "it's", "my", "there's"). After an addressee, a noun phrase opens one too when a finite
  verb of a closed list ("is", "needs", "will") follows it in the clause, the report without its
  "that": "tell the nurse the patient needs water", and so does a name or a count without a
  determiner ("tell the chef table one is waiting", "let the housekeeper know room 101 needs
  towels"), and so does a bare noun right before a finite verb ("tell everyone dessert is ready").
  Without one nothing is reported: "tell my nephew the story", "answer the door", "say goodbye to the
  guests" keep their entities.
- The report ends at the clause's end: a sentence mark, a comma, or "and", "then", "but" (what follows
  may be the next step: "ask them to hold and hand the phone to my friend"), except an "and" that
  comes before the report's first finite verb and after which one comes: "tell her that Ben and Anna
  are waiting" reports "Ben and Anna are waiting".
- A **verb of courtesy** (`COURTESY`: thank, congratulate, apologize, welcome) reports what it is
  for, after whom it is said to and its own word: "thank the janitor for | cleaning the kitchen",
  "congratulate my nephew on | his new job". The robot says it with the courtesy's own words ("Thank
  you for cleaning the kitchen!", cas.pipeline.listener), and the kitchen is not to be cleaned.

The words of the reports also make what the robot may say (with "you" and "your", since a report
about "them" is said to them), instead of every word of the command. `PipelineConfig.reported`
turns both off for the ablation (docs/pipeline-settings.md).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from cas.actions import Action
from cas.domain.grammar import command_words
from cas.domain.model import Domain
from cas.pipeline.references import COUNTS, EVERY, ORDINALS, OTHER
from cas.pipeline.resolve import Mention

# not "when": "greet the guests when they knock on the door" is a time, not what to say
COMPLEMENTIZERS = frozenset({"that", "where", "what", "who", "whom", "whose", "which", "why", "how", "if",
                             "whether", "where's", "what's", "who's", "how's"})
SUBJECTS = frozenset({"they", "he", "she", "it", "it's", "we", "i", "you", "there", "there's", "they're", "we're",
                      "their", "his", "her", "my", "our", "your", "everyone", "everybody", "someone", "nobody",
                      "dinner", "lunch", "breakfast"})
ADDRESSEES = frozenset({"them", "him", "her", "me", "us", "you", "everyone", "everybody"})
# words that say where an addressee is ("the patient in room 101"), read past to what is said
WHEREABOUTS = frozenset({"in", "at"})
PLAIN_SPEECH = ("say", "tell", "ask")  # verbs that report speech in any domain that speaks
# verbs whose object is what is said, not whom it is said to ("say my roommate is out"; "tell my roommate
# ..."); whom comes after "to" ("announce to everyone that ...")
_SAID_TO_NO_ONE = frozenset({("say",), ("announce",), ("shout",), ("mention",), ("whisper",), ("explain",)})
DETERMINERS = frozenset({"the", "a", "an", "my", "our", "your", "his", "her", "their", "this", "that", "these",
                         "those", "some"})
# what may stand between a determiner and the person it introduces ("my second roommate", "the other guest")
PRE_NOUN = frozenset(ORDINALS) | frozenset(COUNTS) | EVERY | OTHER
PLACE_PREPOSITIONS = frozenset({"in", "at", "on", "upstairs", "downstairs"})
CLAUSE_ENDS = frozenset({"and", "then", "but"})
ADDRESSEES_JOINED = frozenset({"and", "or", ","})  # "tell Anna and Ben that ..."
# finite verbs that make "the patient in ward A needs water" a clause after an addressee, where "the
# story" is only an object: auxiliaries, the commonest verbs of what one person tells another, and the
# present tense of a timetable ("the bus leaves at noon")
_PRESENT = ("needs", "wants", "looks", "seems", "leaves", "arrives", "starts", "begins", "ends", "opens", "closes")
FINITE_VERBS = frozenset({"is", "are", "was", "were", "isn't", "aren't", "wasn't", "weren't", "has", "have", "had",
                          "hasn't", "haven't", "will", "won't", "would", "can", "can't", "could", "should", "must",
                          "may", "might", "does", "doesn't", "did", "didn't", "says", "called", "arrived", "left",
                          "finished", *_PRESENT})
# the verbs that make a clause of a report, with the present as a plural subject has it ("the roses look
# great", "the guests need towels", "the kids don't"); not a noun's end for cas.pipeline.unknown, where
# "the end table" and "the open box" are names
REPORT_VERBS = FINITE_VERBS | {"don't", *(verb[:-1] for verb in _PRESENT)}
# verbs whose object is whom it is told, not what ("tell the manager"; "say housekeeping" says it)
TELLING = frozenset({"tell", "inform", "notify", "remind", "update", "alert", "warn", "let"})
# what stands for the step done, not for what to say ("report it", "tell him so")
PLACEHOLDERS = frozenset({"it", "this", "that", "so"})
# verbs of courtesy, the word after whom they are said to that opens what they are for, and how the
# robot says it (and the mark it ends with): "thank my roommate for cooking dinner" says "Thank you for
# cooking dinner!"
COURTESY = {"thank": ("for", "thank you for", "!"), "congratulate": ("on", "congratulations on", "!"),
            "apologize": ("for", "I am sorry for", "."), "apologise": ("for", "I am sorry for", "."),
            "welcome": ("to", "welcome to", "!")}
LISTENER_WORDS = ("you", "your")  # a report about "them" is said to them
UNKNOWN_ADDRESSEE = 2  # words of an addressee the domain has no entity for ("my husband", "the new intern")
# courtesies whose word, right after the verb, says whom it is said to ("say welcome to the guests")
_WHOM_AFTER = frozenset({"welcome"})
COURTESY_GAP = 3  # words of whom a courtesy is said to that the domain has no entity for ("the new intern")
LET_KNOW_GAP = 6  # words an addressee may take between "let" and "know" ("let both of my roommates know")
PLACE_LOOKAHEAD = 6  # words searched past an addressee for the `that` of "everyone in the living room that"
_TOKEN = re.compile(r"[A-Za-z0-9']+|[.;!?,]")


@dataclass(frozen=True)
class Report:
    """One stretch of reported speech: its character span in the command and its words."""

    start: int
    end: int
    text: str
    # whom it is said to: the entities named between the speech verb and the report ("tell Anna and Ben
    # that ..."), not where they are ("the patient in room 101")
    addressed: tuple[str, ...] = ()
    courtesy: str = ""  # the verb of courtesy it is said with ("thank": what the thanks are for), if any


def speech_actions(domain: Domain) -> list[str]:
    """The domain's speech actions, in its order: those that take free text, alone (`say(text)`,
    `ask(question)`) or with whom it is said to (`notify(person, message)`)."""
    return [name for name, schema in domain.actions.items() if any(p.is_text for p in schema.params)]


def text_at(domain: Domain, step: Action) -> int | None:
    """Where a step's free text is among its arguments: a speech step's words (None for any other step,
    and for one of an action the domain lacks)."""
    schema = domain.actions.get(step.name)
    return None if schema is None else next((k for k, p in enumerate(schema.params) if p.is_text), None)


def speech_verbs(domain: Domain) -> list[tuple[str, ...]]:
    """The keywords (as word tuples, longest first) of the domain's speech actions, and the plain
    verbs of speech (`PLAIN_SPEECH`) where the domain has a speech action at all (a file whose one
    speech action `tell` lists no "ask" still hears "ask the professor whether ..."); read once per
    domain, since every command is searched for them."""
    def build() -> list[tuple[str, ...]]:
        speaking = speech_actions(domain)
        verbs = {tuple(k.lower().split()) for name in speaking for k in domain.actions[name].keywords}
        if speaking:
            verbs |= {(verb,) for verb in PLAIN_SPEECH}
        return sorted(verbs, key=len, reverse=True)

    return domain.derived("speech-verbs", build)


def _tokens(command: str) -> list[tuple[str, int, int]]:
    return [(m.group().lower(), m.start(), m.end()) for m in _TOKEN.finditer(command)]


def _mention_end(mentions: Sequence[Mention], start: int) -> int | None:
    """The end of a mention that begins at character `start`, or None. Any entity may be addressed
    ("tell my roommate", "answer the door"): a domain's types say nothing of who can hear."""
    for m in mentions:
        if m.start == start:
            return m.end
    return None


def _after_addressee(tokens: list[tuple[str, int, int]], j: int, mentions: Sequence[Mention]) -> int:
    """The token index after an addressee starting at token `j` (j itself when there is none)."""
    k = j + 1 if j < len(tokens) and tokens[j][0] == "to" else j
    if k < len(tokens) and tokens[k][0] in ADDRESSEES:
        return k + 1
    if k == j and j < len(tokens) and tokens[j][0] == "that":  # "announce that the kitchen closes": no addressee
        return j
    after = _after_mention(tokens, k, mentions)
    if after is None:
        return _after_unknown(tokens, j, k, mentions)
    # "tell Anna and Ben that ...": addressees joined by "and" (or "or", or a comma) are one addressee
    while after < len(tokens) and tokens[after][0] in ADDRESSEES_JOINED:
        further = _after_mention(tokens, after + 1, mentions)
        if further is None:
            break
        after = further
    return after


def _after_unknown(tokens: list[tuple[str, int, int]], j: int, k: int, mentions: Sequence[Mention]) -> int:
    """The token index after an addressee the domain has no entity for, at token `k`: a determiner and
    at most `UNKNOWN_ADDRESSEE` plain words right before what opens a report with a word of its own
    ("tell my son | that dinner is ready", "ask the plumber | whether ...", "ask the plumber | to come
    in"); `j` where there is none, so "tell my son" alone still addresses nobody."""
    if k >= len(tokens) or tokens[k][0] not in DETERMINERS:
        return j
    for e in range(k + 2, min(len(tokens), k + 2 + UNKNOWN_ADDRESSEE)):
        word = tokens[e - 1][0]
        if word in SUBJECTS or word in REPORT_VERBS or word in COMPLEMENTIZERS or word in ".;!?," \
                or any(m.start == tokens[e - 1][1] for m in mentions):
            return j
        opener = tokens[e][0]
        if (opener in COMPLEMENTIZERS or opener == "to") and _report_start(tokens, e, mentions) is not None:
            return e
    return j


def _after_mention(tokens: list[tuple[str, int, int]], d: int, mentions: Sequence[Mention]) -> int | None:
    """The token index after an entity addressee at token `d` (after its determiners) and where it
    is, or None where no mention begins there."""
    past = _past_mention(tokens, d, mentions, DETERMINERS | PRE_NOUN)
    return None if past is None else _after_whereabouts(tokens, past, mentions)


def _after_whereabouts(tokens: list[tuple[str, int, int]], d: int, mentions: Sequence[Mention]) -> int:
    """The token index after where an addressee is, when a place follows it ("remind the patient in room
    101 | to take his pills"), else `d`."""
    if d >= len(tokens) or tokens[d][0] not in WHEREABOUTS:
        return d
    past = _past_mention(tokens, d + 1, mentions, DETERMINERS)
    return d if past is None else past


def _past_mention(tokens: list[tuple[str, int, int]], d: int, mentions: Sequence[Mention],
                  skipped: frozenset[str]) -> int | None:
    """The token index after a mention that begins at token `d`, once the words of `skipped` there are
    passed, or None where none begins there."""
    while d < len(tokens) and tokens[d][0] in skipped:
        d += 1
    end = _mention_end(mentions, tokens[d][1]) if d < len(tokens) else None
    if end is None:
        return None
    while d < len(tokens) and tokens[d][2] <= end:
        d += 1
    return d


def _report_start(tokens: list[tuple[str, int, int]], j: int, mentions: Sequence[Mention],
                  addressed: bool = False) -> int | None:
    """The token index where a report begins at `j` (the word after the verb and its addressee, when
    `addressed`), or None."""
    if j >= len(tokens):
        return None
    word = tokens[j][0]
    if word in COMPLEMENTIZERS or word in SUBJECTS:
        return j + 1 if word == "that" else j  # "that" opens the report; "where the bathroom is" is one
    # after an addressee, a noun phrase with its finite verb: "the patient needs water", and one with no
    # determiner, a name or a count ("table one is waiting", "room 101 needs towels", "two guests are here")
    opens_phrase = word in DETERMINERS or word in PRE_NOUN or any(m.start == tokens[j][1] for m in mentions)
    if addressed and opens_phrase and (_finite_verb_follows(tokens, j + 1) or _joined_subject(tokens, j + 1)):
        return j
    # and a bare noun right before its finite verb: "tell everyone dessert is ready", "mom called"
    if addressed and word.isalpha() and j + 1 < len(tokens) and tokens[j + 1][0] in FINITE_VERBS:
        return j
    if word == "not" and j + 1 < len(tokens) and tokens[j + 1][0] == "to" and _report_start(tokens, j + 1, mentions) == j + 2:
        return j  # "tell him not to eat it all": what not to do
    if word == "to" and j + 1 < len(tokens):
        nxt = tokens[j + 1]
        if nxt[0] not in DETERMINERS and nxt[0] not in ADDRESSEES and nxt[0] not in PRE_NOUN \
                and not any(m.start == nxt[1] for m in mentions) and nxt[0] not in ".;!?,":
            return j + 1  # "to" opens the report, as "that" does: "ask the doctor to come" says "come"
    if word in PLACE_PREPOSITIONS:
        for k in range(j + 1, min(len(tokens), j + PLACE_LOOKAHEAD + 1)):
            if tokens[k][0] == "that":
                return k + 1
            if tokens[k][0] in ".;!?,":
                break
    return None


def _clause_end(tokens: list[tuple[str, int, int]], k: int) -> int:
    """The index of the token that ends the clause running from token `k` (len(tokens) at the end)."""
    while k < len(tokens) and tokens[k][0] not in CLAUSE_ENDS and tokens[k][0] not in ".;!?,":
        k += 1
    return k


def _finite_verb_follows(tokens: list[tuple[str, int, int]], k: int) -> bool:
    """Whether a word of `REPORT_VERBS` comes at or after token `k`, before the clause ends."""
    return any(tokens[m][0] in REPORT_VERBS for m in range(k, _clause_end(tokens, k)))


def _joined_subject(tokens: list[tuple[str, int, int]], k: int) -> bool:
    """Whether the clause from token `k` ends at an "and" with no finite verb before it and one after
    it, in the next clause: "Ben | and Anna are waiting", "the printer | and the projector are broken"."""
    end = _clause_end(tokens, k)
    return end < len(tokens) and tokens[end][0] == "and" and not _finite_verb_follows(tokens, k) \
        and _finite_verb_follows(tokens, end + 1)


def _let_know(tokens: list[tuple[str, int, int]], i: int) -> int | None:
    """The index of the "know" of a "let ... know" that begins at token `i`, or None: "know" within
    `LET_KNOW_GAP` words of "let", before the clause ends, with an addressee between ("let me know")."""
    if tokens[i][0] != "let":
        return None
    end = min(_clause_end(tokens, i + 1), i + 2 + LET_KNOW_GAP)
    return next((k for k in range(i + 2, end) if tokens[k][0] == "know"), None)


def reported_speech(domain: Domain, command: str, mentions: Sequence[Mention]) -> list[Report]:
    """The stretches of `command` that a speech action is to report (module docstring)."""
    verbs = speech_verbs(domain)
    if not verbs:
        return []
    tokens = _tokens(command)
    words = [t[0] for t in tokens]
    reports: list[Report] = []
    i = 0
    while i < len(tokens):
        thanked = _courtesy(tokens, i, mentions)
        if thanked is not None:  # "thank my roommate for cooking dinner": what the thanks are for
            first, last = thanked
            reports.append(Report(tokens[first][1], tokens[last - 1][2], command[tokens[first][1]:tokens[last - 1][2]],
                                  _addressed(tokens, i + 1, first, mentions), courtesy=words[i]))
            i = last
            continue
        know = _let_know(tokens, i)
        verb = next((v for v in verbs if tuple(words[i:i + len(v)]) == v), None)
        if know is not None:  # "let <addressee> know": the report begins after "know"
            length = know + 1 - i
            begin = _report_start(tokens, know + 1, mentions, addressed=True)
        elif verb is not None:
            length = len(verb)
            # "say my roommate is out": after "say" comes what is said, or "to" whom it is said ("announce
            # to everyone that ..."), never whom it is said to alone
            j = i + length if verb in _SAID_TO_NO_ONE and tokens[i + length:i + length + 1] and \
                tokens[i + length][0] != "to" else _after_addressee(tokens, i + length, mentions)
            begin = _report_start(tokens, j, mentions, addressed=j > i + length)
        else:
            i += 1
            continue
        # "let me know when they are ready", "tell me when it's done": after an addressee, "when" opens
        # what is to be said (that it is so), after a verb of telling (not "ask him when he is back",
        # nor "greet the guests when they knock")
        addressed_at = know + 1 if know is not None else (j if j > i + length else None)
        if begin is None and addressed_at is not None and addressed_at + 1 < len(tokens) \
                and tokens[addressed_at][0] == "when" and words[i] in TELLING:
            begin = addressed_at + 1
        if begin is None or begin >= len(tokens):
            i += length
            continue
        # "that Ben and Anna are waiting": an "and" before the report's verb joins its subjects
        part = begin
        while _joined_subject(tokens, part):
            part = _clause_end(tokens, part) + 1
        end = _clause_end(tokens, part)
        if end > begin and not {t[0] for t in tokens[begin:end]} <= PLACEHOLDERS:  # "report it": nothing said
            whom = _addressed(tokens, i + 1, begin, mentions)
            reports.append(Report(tokens[begin][1], tokens[end - 1][2], command[tokens[begin][1]:tokens[end - 1][2]], whom))
        i = max(end, i + 1)
    return reports


def _courtesy(tokens: list[tuple[str, int, int]], i: int, mentions: Sequence[Mention]) -> tuple[int, int] | None:
    """The token span of what a verb of courtesy at token `i` is for (`COURTESY`: "thank my roommate |
    for | cooking dinner", "apologize to the guest for | the noise", "welcome everyone to | our home"),
    to the clause's end; None where no such verb is there or nothing follows its word."""
    if tokens[i][0] not in COURTESY:
        return None
    word = COURTESY[tokens[i][0]][0]
    # past whom it is said to, a person the domain may have no entity for ("thank the janitor for ...")
    j = _after_addressee(tokens, i + 1, mentions)
    if j == i + 1 and tokens[i][0] in _WHOM_AFTER:  # "say welcome to the two guests": whom, not where
        return None
    j = next((k for k in range(j, min(_clause_end(tokens, j), j + COURTESY_GAP + 1)) if tokens[k][0] == word), j)
    if j + 1 >= len(tokens) or tokens[j][0] != word:
        return None
    end = _clause_end(tokens, j + 1)
    return (j + 1, end) if end > j + 1 else None


def _addressed(tokens: list[tuple[str, int, int]], start: int, end: int, mentions: Sequence[Mention]) -> tuple[str, ...]:
    """The entities whose mentions begin at tokens `start` to `end` (the addressee, between the speech
    verb and the report), but for one after "in" or "at" past its determiners: where they are."""
    whom: list[str] = []
    for t in range(start, end):
        mention = next((m for m in mentions if m.start == tokens[t][1]), None)
        before = t - 1
        while before >= 0 and tokens[before][0] in DETERMINERS:
            before -= 1
        if mention is not None and (before < 0 or tokens[before][0] not in WHEREABOUTS):
            whom.append(mention.entity)
    return tuple(dict.fromkeys(whom))


def outside_reports(mentions: Sequence[Mention], reports: Sequence[Report]) -> list[Mention]:
    """The mentions that are not inside a report, and those whose entity is also named outside one."""
    def inside(m: Mention) -> bool:
        return any(r.start <= m.start and m.end <= r.end for r in reports)

    named_outside = {m.entity for m in mentions if not inside(m)}
    return [m for m in mentions if not inside(m) or m.entity in named_outside]


def report_words(report: Report) -> list[str]:
    """The words of what a report says, as written (numbers kept: "in 10 minutes"), read as the grammar
    reads the words a `say` may use."""
    return command_words(report.text)


def speech_words(reports: Sequence[Report]) -> list[str] | None:
    """The words the robot may say: the reports' own and `LISTENER_WORDS`; None when nothing is reported."""
    if not reports:
        return None
    words = [w for r in reports for w in [*courtesy_words(r), *report_words(r)]]
    return list(dict.fromkeys(words + [w for w in LISTENER_WORDS if w not in words]))


def courtesy_words(report: Report) -> list[str]:
    """The words a report of courtesy is said with ("thank you for"), none for another report."""
    return COURTESY[report.courtesy][1].split() if report.courtesy else []


__all__ = ["COURTESY", "Report", "courtesy_words", "outside_reports", "report_words", "reported_speech",
           "speech_actions", "speech_verbs", "speech_words", "text_at"]
