"""What the robot says, in the words it says them to the listener (`PipelineConfig.reported`).

"Tell my roommate she has a package" reports "she has a package"; the robot says it to the roommate,
so a person's program says `say("You have a package.")`. The grammar lets a small model say only the
report's words and "you"/"your" (cas.pipeline.reported), and it often cuts or garbles them
(`say("your package has a package.")`, `ask("she!")`). So a speech step that says a report (the
report its words overlap most) says the report turned to whom it is said to, written as the domain's
worked examples write speech (`speech_style`: the home's people write a sentence, capitalised, with
its mark, `say("Dinner is ready.")`; an office file `tell(ben, "the meeting has been moved")`).

- A **statement** ("she has a package", "that dinner is ready", "their mother is on the phone"):
  the third person turned to the second (where the subject is someone else, a plural pronoun and a
  possessive are theirs: "table two wants their pasta", "Mr Brown has taken his pills" stay): he, she, they -> you; him, them, her (an object) -> you;
  his, their, her (before a noun) -> your; himself... -> yourself; the verb right after a turned
  subject agrees ("she has" -> "you have", "he is" -> "you are", "she wants" -> "you want"). Said by
  a `say`: "You have a package."
- The command's **"you"** is the robot, which says it of itself: "tell the gardener when you are
  done" says "I am done." (you -> I as a subject, me as an object; your -> my; "are" after it -> "am").
- **Whether** ("ask my roommate whether she has seen my phone", "if they want some leftovers"), or a
  statement said by a question action: the question itself, its auxiliary first ("Have you seen my
  phone?", "Is the car ready?"), or "do" where the listener is its subject and it has none ("Do you
  want some leftovers?").
- An **infinitive** ("remind my roommate to take out the trash", "ask him to come down"): what to do,
  turned the same way ("tell him to clean his room": "Clean your room."); a question action asks it
  ("Could you come down?"), and another says what "ask ... to" asks with "please" ("Please come to
  reception.") and what "remind ... to" reminds of as a reminder ("Don't forget to take out the
  trash.").
- A **wh-** report ("tell the guest where the bathroom is") is not what the robot says but what it
  answers, which no program knows when it is written: a statement points the answer out, turned the
  same way ("let me know where it was": "Here is where your phone was."); a question ("ask what they
  would like to drink"), by a question action or not, asks it directly: its wh- phrase, then its
  clause turned and asked ("ask my nephew which story he wants to hear": "Which story do you want to
  hear?"; "where the bathroom is": "Where is the bathroom?"); where neither reads ("who is at the
  door"), the step keeps its own words.

Where the program has as many speech steps as the command has reports (two or more), each says one:
the pairing whose steps share most words with their reports, of equal ones in the command's order (a
small model's question often says the first report again). Where it has more, and a step says the
report the step right before it says, one of them says it: the step of the action whose keyword the
clause's verb is ("tell her to enjoy them" as `say(...) ask(...)`: the `say`), else the first. A
courtesy ("thank my roommate for cooking dinner") is said in its own words: "Thank you for cooking
dinner!" (`courteous`). Where the command names the listener "her" or "him", "they" and "them" in
the report are someone else's and stay ("Enjoy them."); where it names them "them", "he" and "her"
are (`_someone_elses`).

A question action is a speech action named "ask..." or whose text parameter is a `question` (the
home's `ask`); a domain whose one speech action also reads "ask" (`tell`, `announce`) says statements
with it, and asks only what "whether" or "if" reports. What is said is English; a domain's own
language is not read here.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from itertools import permutations

from cas.actions import Action
from cas.domain.model import Domain
from cas.pipeline.reported import COURTESY, Report, speech_actions, text_at
from cas.pipeline.resolve import Mention

_TOKEN = re.compile(r"[A-Za-z0-9']+|[^\sA-Za-z0-9']")
SUBJECTS = frozenset({"he", "she", "they"})
OBJECTS = {"him": "you", "them": "you", "himself": "yourself", "herself": "yourself",
           "themselves": "yourself", "themself": "yourself"}
POSSESSIVES = {"his": "your", "their": "your", "theirs": "yours", "hers": "yours"}
CONTRACTIONS = {"he's": "you're", "she's": "you're", "they're": "you're", "they've": "you've", "he'll": "you'll",
                "she'll": "you'll", "they'll": "you'll", "he'd": "you'd", "she'd": "you'd", "they'd": "you'd"}
# the robot, whom the command calls "you", as it names itself when it says the report
ROBOT = {"you": "me", "your": "my", "yours": "mine", "yourself": "myself", "you're": "I'm", "you've": "I've",
         "you'll": "I'll", "you'd": "I'd"}
ROBOT_AGREEMENT = {"are": "am", "were": "was", "aren't": "am not", "weren't": "wasn't"}
# the speaker's first person, said back to them
SPEAKER = {"my": "your", "mine": "yours", "me": "you", "i": "you", "myself": "yourself", "i'm": "you're",
           "i've": "you've", "i'll": "you'll", "our": "your", "us": "you"}
SPEAKER_AGREEMENT = {"am": "are", "was": "were"}
CLAUSE_OPENERS = frozenset({"that", "if", "whether", "when", "and", "because", "so", "but"})  # "you" after one is a subject
# what may be someone else's where the report's subject is someone else ("table two wants their pasta")
PLURAL = frozenset({"they", "them", "their", "theirs", "themselves", "they're", "they'll", "they'd", "they've"})
# the verb after a turned subject: "she has" -> "you have"; a verb of the third person in -s loses it
AGREEMENT = {"is": "are", "was": "were", "has": "have", "does": "do", "isn't": "aren't", "wasn't": "weren't",
             "hasn't": "haven't", "doesn't": "don't"}
AUXILIARIES = frozenset({"are", "were", "have", "do", "did", "can", "could", "will", "would", "should", "must",
                         "may", "might", "shall", "aren't", "weren't", "haven't", "don't", "didn't", "can't",
                         "couldn't", "won't", "wouldn't", "shouldn't"})
# what comes first in a question about someone else ("is the car ready")
FRONTED = frozenset({"is", "are", "was", "were", "can", "could", "will", "would", "should", "has", "have"})
# "has" asks first only as an auxiliary: "has she seen my phone"; "she has a cold" asks "do you have"
PARTICIPLE = re.compile(r"^(been|seen|done|gone|had|got|gotten|made|taken|given|eaten|heard|found|left|read|\w+ed)$")
WHETHER = frozenset({"whether", "if"})
WH = frozenset({"where", "what", "who", "whom", "whose", "which", "why", "how", "when", "where's", "what's",
                "who's", "how's"})
QUESTION_WORDS = ("ask",)
REMINDING = "remind"  # "remind him to ...": "Don't forget to ..."
FIRST_PERSON = frozenset({"i", "me", "my", "myself", "us", "we"})  # the speaker: no "he" or "she" of a report
NOT_THIRD_PERSON_S = frozenset({"this", "us", "its", "yes", "gas", "bus", "less", "always", "towards", "news",
                                "plus", "thus", "perhaps"})


def question_actions(domain: Domain) -> set[str]:
    """The speech actions that only ask: named "ask...", or whose text parameter is a `question` (a
    domain's one speech action, `tell` or `announce`, may have "ask" among its keywords and still say
    statements)."""
    return {name for name in speech_actions(domain)
            if name.lower().startswith(QUESTION_WORDS)
            or any(p.is_text and p.name == "question" for p in domain.actions[name].params)}


def speech_style(domain: Domain) -> tuple[bool, bool]:
    """How the domain's worked examples write what is said: (capitalised, with its closing mark). The
    home's people write `say("Dinner is ready.")`, an office file `tell(ben, "the meeting has been
    moved")`; a domain with no speech in its examples gets sentences."""
    def build() -> tuple[bool, bool]:
        speaking = set(speech_actions(domain))
        texts = [arg for ex in domain.examples for step in ex.actions if step.name in speaking
                 for p, arg in zip(domain.actions[step.name].params, step.args) if p.is_text and arg]
        if not texts:
            return True, True
        capitals = sum(1 for t in texts if t[0].isupper())
        marks = sum(1 for t in texts if t[-1] in ".!?")
        return 2 * capitals >= len(texts), 2 * marks >= len(texts)

    return domain.derived("speech-style", build)


def _base(verb: str) -> str:
    """A verb of the third person without its -s: "wants" -> "want", "goes" -> "go", "tries" -> "try"."""
    low = verb.lower()
    if low in AGREEMENT:
        return AGREEMENT[low]
    if low in NOT_THIRD_PERSON_S or not low.endswith("s") or low.endswith("ss") or len(low) < 3:
        return verb
    if low.endswith("ies") and len(low) > 4:
        return verb[:-3] + "y"
    if low.endswith(("ches", "shes", "sses", "xes", "zes", "oes")):
        return verb[:-2]
    return verb[:-1]


def _turned(words: list[str], imperative: bool = False, speaker: bool = False, third: bool = True,
            listeners: frozenset[str] = frozenset(), others: frozenset[str] = frozenset()) -> list[str]:
    """The words with the third person turned to the listener's second, and the command's second (the
    robot) to the robot's first ("you are done" -> "I am done"; module docstring). Where the
    subject is someone else ("table two wants their pasta"), a plural pronoun is theirs and stays, and
    so does a possessive ("Mr Brown has taken his pills") but that of the pronoun the command names
    the listener by (`listeners`: "tell her that Ben needs her help"); a singular object is still the
    listener ("the patient is asking for her"). `imperative`: the words say
    what to do, so every one is the listener's ("clean their room"). `speaker`: the listener is the
    one who gave the command, whose first person is the listener's second ("my keys" -> "your keys").
    `third`: off, the third person stays (a wh- report's "how much he weighs" is the puppy's weight).
    `others`: pronouns that are someone else's, which stay (`_someone_elses`)."""
    first = words[0].lower() if words else ""
    theirs = not imperative and first not in SUBJECTS | set(POSSESSIVES) | {"her", "he's", "she's", "they're", "you"}
    named = theirs and first not in _EMPTY_SUBJECTS  # someone is the subject, not "it is time to ..."
    out: list[str] = []
    for k, word in enumerate(words):
        low = word.lower()
        nxt = words[k + 1].lower() if k + 1 < len(words) else ""
        before = words[k - 1].lower() if k else ""
        if low in ROBOT and not imperative:  # the command's "you" is the robot: "tell them you are done"
            out.append("I" if low == "you" and (not k or before in CLAUSE_OPENERS) else ROBOT[low])
        elif before == "you" and out and out[-1] == "I" and low in ROBOT_AGREEMENT:
            out.append(ROBOT_AGREEMENT[low])
        elif speaker and low in SPEAKER:  # said back to the one who spoke: "my keys" -> "your keys"
            out.append(SPEAKER[low])
        elif speaker and before in {"i", "i'm"} and low in SPEAKER_AGREEMENT:
            out.append(SPEAKER_AGREEMENT[low])
        elif (theirs and low in PLURAL) or not third or low in others:
            out.append(word)
        elif named and low not in listeners and (low in POSSESSIVES or (low == "her" and _before_a_noun(nxt))):
            out.append(word)  # the subject's own: "Mr Brown has taken his pills"
        elif low in SUBJECTS or (low == "her" and out and out[-1].lower() in {"is", "are", "was", "were"}):
            out.append("you")
        elif low in OBJECTS:
            out.append(OBJECTS[low])
        elif low in POSSESSIVES:
            out.append(POSSESSIVES[low])
        elif low == "her":  # a possessive before a word, an object at the end or before a preposition
            out.append("your" if _before_a_noun(nxt) else "you")
        elif low in CONTRACTIONS:
            out.append(CONTRACTIONS[low])
        elif k > 0 and words[k - 1].lower() in SUBJECTS:
            out.append(_base(word))
        else:
            out.append(word)
    return out


LISTENERS_OWN = {"her": "her", "him": "his", "them": "their"}  # "tell her ..." -> "her" is the listener's
SINGULAR = frozenset({"he", "she", "him", "her", "his", "hers", "himself", "herself", "he's", "she's", "he'll",
                      "she'll", "he'd", "she'd"})


def _someone_elses(before: Sequence[str]) -> frozenset[str]:
    """The pronouns of a report that cannot be the listener's, by the pronoun the command names the
    listener with (`before`: the clause's words before the report): one named "her" or "him" is not
    "them" ("tell her to enjoy them": "Enjoy them."), and one named "them" is not "her" or "him" ("tell
    them to give her the keys": "Give her the keys.")."""
    named = {w for w in before if w in LISTENERS_OWN}
    if named & {"her", "him"} and "them" not in named:
        return PLURAL
    if named == {"them"}:
        return SINGULAR
    return frozenset()


_EMPTY_SUBJECTS = frozenset({"it", "it's", "there", "there's", "this", "that", "time"})


def _before_a_noun(following: str) -> bool:
    """Whether "her" before `following` is a possessive ("her keys"), not an object ("for her", "to her
    and ...")."""
    return bool(following) and following.isalpha() and following not in {"to", "for", "in", "at", "on", "and"}


def _sentence(words: list[str], mark: str, style: tuple[bool, bool] = (True, True)) -> str:
    """Words as one sentence, joined with punctuation closed up, in the domain's `style`
    (`speech_style`: capitalised, ending in `mark` unless it ends in a mark already)."""
    text = ""
    for word in words:
        text += word if (not text or not word[0].isalnum() and word[0] not in "'") else " " + word
    text = text.strip()
    if not text:
        return text
    capitalised, marked = style
    if capitalised:
        text = text[0].upper() + text[1:]
    return text if text[-1] in ".!?" or not (marked or mark == "?") else text + mark


def _question(words: list[str]) -> list[str]:
    """"you want some leftovers" -> "do you want some leftovers"; "you have seen my phone" -> "have you
    seen my phone"; "you are hungry" -> "are you hungry" (words already turned)."""
    if len(words) < 2:
        return words
    if words[0].lower() != "you":  # "the car is ready" -> "is the car ready"
        at = next((k for k, w in enumerate(words[:5]) if w.lower() in FRONTED), None)
        return words if at is None or at == 0 else [words[at], *words[:at], *words[at + 1:]]
    verb = words[1].lower()
    if verb in AUXILIARIES - {"have", "haven't"} or (verb in {"have", "haven't"} and len(words) > 2
                                                       and PARTICIPLE.match(words[2].lower())):
        return [words[1], "you", *words[2:]]
    return ["do", *words]


def said_to_listener(report: str, before: Sequence[str], question: bool,
                     style: tuple[bool, bool] = (True, True), other: bool = False, speaker: bool = False) -> str | None:
    """What the robot says for `report` with a question action or not, in the domain's `style`
    (`speech_style`), or None where it does not say it as it is (a wh- report; module docstring).
    `before`: the words of the command's clause before the report, which tell how it is reported
    ("to": an infinitive; "ask ... to": a request). `other`: the command names someone else of the
    listener's kind before the report, whom a pronoun subject is ("escort the visitor to office b and
    tell Ben he is here": "he is here"), so the words stay in the third person. `speaker`: it is said
    to the one who gave the command ("my keys" -> "your keys")."""
    words = _TOKEN.findall(report)
    while words and not words[-1][0].isalnum():
        words.pop()
    if not words:
        return None
    first = words[0].lower()
    if first in WH:  # what the robot answers: it points the answer out ("Here is where your phone was.")
        if question or QUESTION_WORDS[0] in before:
            return _asked_directly(words, style, speaker)
        return _sentence(["here", "is", first, *_turned(words[1:], speaker=speaker, third=False)], ".", style)
    if first == "that":
        words = words[1:]
    others = _someone_elses(before)
    if first == "not" and [w.lower() for w in words[1:2]] == ["to"]:  # "tell him not to eat it all": "don't eat it all"
        words = _turned(words[2:], imperative=True, speaker=speaker, others=others)
        if question:
            return _sentence(["could", "you", "please", "not", *words], "?", style)
        return _sentence(["don't", *words], ".", style)
    if before[-1:] == ["to"] or first == "to":  # "remind them to take out the trash": what to do
        words = _turned(words[1:] if first == "to" else words, imperative=True, speaker=speaker, others=others)
        if question:
            return _sentence(["could", "you", *words], "?", style)
        # "ask the intern to come to reception" is a request: "please come to reception"; "remind my
        # roommate to take out the trash" a reminder: "don't forget to take out the trash"
        if REMINDING in before:
            return _sentence(["don't", "forget", "to", *words], ".", style)
        return _sentence(["please", *words] if QUESTION_WORDS[0] in before else words, ".", style)
    asks = first in WHETHER
    if asks:
        words = words[1:]
    subject = words[0].lower() if words else ""
    if not (other and (subject in SUBJECTS or subject in CONTRACTIONS)):
        # the possessive of the pronoun the command names the listener by is theirs: "tell her that Ben
        # needs her help"
        listeners = frozenset(LISTENERS_OWN[w] for w in before if w in LISTENERS_OWN)
        words = _turned(words, speaker=speaker, listeners=listeners, others=others)
    if asks or question:
        return _sentence(_question(words), "?", style)
    return _sentence(words, ".", style)


_WH_SUBJECTS = SUBJECTS | frozenset({"it", "you", "i", "we", "there"}) | frozenset(CONTRACTIONS)
_MAX_WH_PHRASE = 3  # "which story", "how many apples", before the subject


def _asked_directly(words: list[str], style: tuple[bool, bool], speaker: bool) -> str | None:
    """A wh- report asked as the question itself: its wh- phrase, then its clause turned and asked
    ("which story he wants to hear": "Which story do you want to hear?"; "where he wants the hay":
    "Where do you want the hay?"; "what time it is": "What time is it?"), or with its closing "is"
    first where its subject is a noun, turned the same way ("where the bathroom is": "Where is the
    bathroom?"; "how their day was": "How was your day?"); None where
    neither reads (the wh- word is the subject: "who is at the door"): the step keeps its words."""
    at = next((k for k, w in enumerate(words[1:_MAX_WH_PHRASE + 1], 1) if w.lower() in _WH_SUBJECTS), None)
    if at is not None:
        return _sentence([*words[:at], *_question(_turned(words[at:], speaker=speaker))], "?", style)
    if len(words) > 2 and words[-1].lower() in {"is", "are", "was", "were"}:
        return _sentence([words[0], words[-1], *_turned(words[1:-1], speaker=speaker)], "?", style)
    return None


def _overlap(text: str, report: str) -> int:
    said = {w.lower() for w in _TOKEN.findall(text) if w[0].isalnum()}
    return len(said & {w.lower() for w in _TOKEN.findall(report) if w[0].isalnum()})


def spoken(domain: Domain, command: str, actions: Sequence[Action], reports: Sequence[Report],
           mentions: Sequence[Mention] = ()) -> list[Action]:
    """`actions` with each speech step that says a report (the one its words share most words with,
    at least one) saying it to the listener (`said_to_listener`); the rest as they are. Where there are
    as many speech steps as reports (two to `_MOST_PAIRED`), each says one (`_paired`); where there
    are more, a step saying the report the step before says is one step (module docstring). `mentions`:
    the command's, which tell whether someone else of the listener's kind is named before the report."""
    if not reports:
        return list(actions)
    asking = question_actions(domain)
    style = speech_style(domain)
    at_of = {k: at for k, a in enumerate(actions) if (at := text_at(domain, a)) is not None and at < len(a.args)}
    paired = _paired(actions, at_of, reports)
    out = []
    said_by: dict[int, Report] = {}  # the step's place in `out`: the report it says
    for k, step in enumerate(actions):
        if k not in at_of:
            out.append(step)
            continue
        at = at_of[k]
        best = paired[k] if paired else max(reports, key=lambda r: _overlap(step.args[at], _said_with(r)))
        if not paired and _overlap(step.args[at], _said_with(best)) == 0:
            out.append(step)
            continue
        clause = re.split(r"[.;!?,]|\b(?:and|then)\b", command[:best.start].lower())[-1]
        if len(at_of) > len(reports) and out and said_by.get(len(out) - 1) is best:
            # the step before says this report already ("tell her to enjoy them" as `say(...) ask(...)`):
            # one step says it, the one of the action the clause's verb names, else the first
            if _named_by(domain, step.name, clause) and not _named_by(domain, out[-1].name, clause):
                out.pop()
            else:
                continue
        said_by[len(out)] = best
        if best.courtesy:
            out.append(Action(step.name, (*step.args[:at], courteous(best, style), *step.args[at + 1:])))
            continue
        speaker = _to_the_speaker(best, mentions)
        # said to the speaker, a pronoun subject is what it stands for, not the listener
        said = said_to_listener(_named_for_the_speaker(command, best, mentions) if speaker else best.text,
                                re.findall(r"[a-z']+", clause), step.name in asking, style,
                                speaker or _someone_else(domain, best, mentions), speaker)
        out.append(step if said is None else Action(step.name, (*step.args[:at], said, *step.args[at + 1:])))
    return out


def _named_by(domain: Domain, action: str, clause: str) -> bool:
    """Whether one of the action's keywords is said in the clause ("tell" in "... and tell her to")."""
    words = " " + " ".join(re.findall(r"[a-z']+", clause)) + " "
    return any(f" {keyword.lower()} " in words for keyword in domain.actions[action].keywords)


_MOST_PAIRED = 4  # reports whose pairings with speech steps are all tried


def _paired(actions: Sequence[Action], at_of: dict[int, int], reports: Sequence[Report]) -> dict[int, Report]:
    """Each speech step's report where there are as many of the one as of the other, two or more: the
    pairing whose steps share most words with their reports, of equal ones the command's order. "Tell my
    roommate I will be home late and ask if they need anything" as `say("I will be home late.") ask("will
    I be home late")`: the question asks the second report, not the first again. Else none."""
    steps = sorted(at_of)
    if not 2 <= len(steps) == len(reports) <= _MOST_PAIRED:
        return {}
    ordered = sorted(reports, key=lambda r: r.start)
    best, most = ordered, -1
    for order in permutations(ordered):
        total = sum(_overlap(actions[k].args[at_of[k]], _said_with(r)) for k, r in zip(steps, order))
        if total > most:
            best, most = list(order), total
    return dict(zip(steps, best))


_SMALL = frozenset({"you", "for", "on", "to", "i", "am"})


def _said_with(report: Report) -> str:
    """A report's words, and for one of courtesy its verb and the words it is said with ("thank", not
    "for"): speech that says `Thank my friend!` says the thanks for the flowers."""
    if not report.courtesy:
        return report.text
    return " ".join([report.text, report.courtesy, *(w for w in COURTESY[report.courtesy][1].split() if w.lower() not in _SMALL)])


def courteous(report: Report, style: tuple[bool, bool] = (True, True)) -> str:
    """What the robot says for a report of courtesy, to whom it is said, in the domain's `style`:
    "Thank you for cooking dinner!", "Congratulations on your new job!" ("his" is the listener's)."""
    _, opening, mark = COURTESY[report.courtesy]
    words = _TOKEN.findall(report.text)
    while words and not words[-1][0].isalnum():
        words.pop()
    return _sentence([*opening.split(), *_turned(words, imperative=True)], mark, style)


def _to_the_speaker(report: Report, mentions: Sequence[Mention]) -> bool:
    """Whether whom the report is said to is the one who gave the command ("let me know ...")."""
    return bool(report.addressed) and all(any(m.entity == e and m.end <= report.start and m.text.lower() in FIRST_PERSON
                                              for m in mentions) for e in report.addressed)


# the report's subject pronoun: first, or right after a wh- word ("where it was")
_LEADING_PRONOUN = re.compile(r"^((?:where|what|when|how|why|which) )?(it|they)\b", re.IGNORECASE)
_THE = frozenset({"the", "my", "your", "our"})


def _named_for_the_speaker(command: str, report: Report, mentions: Sequence[Mention]) -> str:
    """A report said to the speaker, where its subject is "it" or "they", with the subject named as the
    command last named it before: "vacuum the hallway and let me know when it is clean" says "the
    hallway is clean" (the speaker knows no "it" of the robot's); else the report."""
    if not _LEADING_PRONOUN.match(report.text):
        return report.text
    before = [m for m in mentions if m.end <= report.start and m.entity not in report.addressed
              and m.text.lower() not in FIRST_PERSON and m.text.lower() not in {"it", "them", "they"}]
    if not before:
        return report.text
    last = before[-1]
    det = re.findall(r"[a-z']+", command[:last.start].lower())[-1:]  # "the hallway", "my keys"
    named = det if det and det[0] in _THE else []
    return _LEADING_PRONOUN.sub(lambda m: (m.group(1) or "") + " ".join([*named, last.text]), report.text, count=1)


def _someone_else(domain: Domain, report: Report, mentions: Sequence[Mention]) -> bool:
    """Whether the command names, before the report, an entity of an addressee's primary type that is
    not addressed and not the speaker (the visitor escorted before "tell Ben he is here")."""
    kinds = {domain.entities[e].type for e in report.addressed if e in domain.entities}
    return any(m.end <= report.start and m.entity not in report.addressed and m.entity in domain.entities
               and domain.entities[m.entity].type in kinds and m.text.lower() not in FIRST_PERSON for m in mentions)


__all__ = ["question_actions", "said_to_listener", "spoken"]
