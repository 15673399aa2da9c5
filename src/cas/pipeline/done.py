"""What the robot says where a command asks it to tell someone and gives it nothing to tell.

"Clear table 1 and tell the manager", "put the cookbook back and tell the librarian", "... and
report it": the speech verb names whom to tell but not what, and what is meant is that the step before
is done. A person writes that (`say("Table 1 is clear")`), not the addressee's name
(`say("manager")`) or the pronoun (`report("it")`). So the words are the clause before, in the
present perfect of the robot that did it: "I have cleared table 1", "I have put the cookbook back on
the shelf", with the speaker's words turned to the listener's where the speaker is told ("put my keys
away and let me know": "I have put your keys away").

English only, from a closed list of irregular past participles and the regular spelling rules (a final
`e` takes `d`, a consonant and `y` take `ied`, one short vowel before one final consonant doubles
it: "grab" -> "grabbed"); a verb of two words keeps its particle ("turned off the oven").
"""

from __future__ import annotations

from collections.abc import Sequence

from cas.pipeline.listener import SPEAKER

# the irregular past participles of verbs a person may tell a robot
_IRREGULAR = {
    "be": "been", "bring": "brought", "buy": "bought", "catch": "caught", "cut": "cut", "do": "done",
    "draw": "drawn", "drink": "drunk", "drive": "driven", "eat": "eaten", "feed": "fed", "find": "found",
    "get": "got", "give": "given", "go": "gone", "grind": "ground", "hang": "hung", "hide": "hidden",
    "hold": "held", "keep": "kept", "lay": "laid", "lead": "led", "leave": "left", "lend": "lent",
    "let": "let", "light": "lit", "make": "made", "meet": "met", "pay": "paid", "put": "put", "read": "read",
    "ride": "ridden", "ring": "rung", "run": "run", "say": "said", "see": "seen", "sell": "sold",
    "send": "sent", "set": "set", "shake": "shaken", "shut": "shut", "sit": "sat", "sleep": "slept",
    "speak": "spoken", "spin": "spun", "stand": "stood", "sweep": "swept", "take": "taken",
    "teach": "taught", "tell": "told", "think": "thought", "throw": "thrown", "wake": "woken",
    "wear": "worn", "win": "won", "wind": "wound", "write": "written",
}
_VOWELS = frozenset("aeiou")
# what may come before the verb of the clause that was done ("please clear table 1")
_LEADS = frozenset({"please", "and", "then", "first", "now", "also", "just"})


def participle(verb: str) -> str:
    """The past participle of an English verb: "clear" -> "cleared", "put" -> "put", "grab" -> "grabbed"."""
    word = verb.lower()
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if word.endswith("e"):
        return word + "d"
    if len(word) > 1 and word.endswith("y") and word[-2] not in _VOWELS:
        return word[:-1] + "ied"
    vowels = [i for i, c in enumerate(word) if c in _VOWELS]
    if len(vowels) == 1 and vowels[0] == len(word) - 2 and word[-1] not in "wxy" and len(word) <= 4:
        return word + word[-1] + "ed"  # one short vowel before one final consonant
    return word + "ed"


def done_report(words: Sequence[str], to_speaker: bool = False) -> str:
    """"I have ..." for a clause's words from its verb on (any leading "please", "and" passed):
    ["clear", "table", "1"] -> "I have cleared table 1"; "" where no words are left. `to_speaker`: it
    is said to the one who gave the command ("... and let me know"), whose first person is the
    listener's second ("put my keys away" -> "I have put your keys away")."""
    rest = list(words)
    while rest and rest[0].lower() in _LEADS:
        rest = rest[1:]
    if not rest:
        return ""
    told = [SPEAKER.get(w.lower(), w) if to_speaker else w for w in rest[1:]]
    return " ".join(["I have", participle(rest[0]), *told])


__all__ = ["done_report", "participle"]
