"""Accented letters in a command: read as their plain letters, said back as the command wrote them.

Entity names are `lower_snake_case` ASCII (`cafe`), and the pipeline's readings of words (keywords,
mentions, clauses, reported speech) match ASCII letters. A command that writes "café" or "Zoë" would
name no entity and have its words cut at the accent ("caf é"). So the pipeline reads the command with
each accented letter turned to its plain one (`plain`: one character for one, so every offset into the
command stays where it was), and the words its free text takes from the command are given their
accents back (`restore`: "The cafe will close" -> "The café will close").
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence

from cas.actions import Action
from cas.domain.model import Domain

_WORD = re.compile(r"\w+", re.UNICODE)


def _plain_letter(char: str) -> str:
    """"é" -> "e", "ñ" -> "n"; a character whose plain form is not one letter ("ß", "ﬁ") stays."""
    if ord(char) < 128:
        return char
    base = "".join(c for c in unicodedata.normalize("NFKD", char) if not unicodedata.combining(c))
    return base if len(base) == 1 else char


def plain(text: str) -> str:
    """`text` with each accented letter turned to its plain one, of the same length."""
    return "".join(_plain_letter(c) for c in text) if not text.isascii() else text


def accented_words(original: str) -> dict[str, str]:
    """{plain word, lower-cased: the word as `original` writes it} for its words that have accents."""
    out: dict[str, str] = {}
    for m in _WORD.finditer(original):
        word = m.group(0)
        if not word.isascii():
            out.setdefault(plain(word).lower(), word)
    return out


def restore(text: str, words: dict[str, str]) -> str:
    """`text` with each word the command wrote with accents written as the command wrote it, with a
    capital where `text` has one ("Cafe" -> "Café"; "zoe" -> "Zoë" where the command wrote "Zoë")."""
    if not words:
        return text

    def back(m: re.Match) -> str:
        found = words.get(m.group(0).lower())
        if found is None:
            return m.group(0)
        return found[0].upper() + found[1:] if m.group(0)[0].isupper() else found

    return _WORD.sub(back, text)


def restore_program(domain: Domain, actions: Sequence[Action], words: dict[str, str]) -> list[Action]:
    """The program with the accents put back into its free text (what a say or a tell says)."""
    if not words:
        return list(actions)
    out = []
    for action in actions:
        schema = domain.actions.get(action.name)
        params = schema.params if schema else ()
        args = tuple(restore(arg, words) if i < len(params) and params[i].is_text else arg
                     for i, arg in enumerate(action.args))
        out.append(action if args == action.args else Action(action.name, args))
    return out


__all__ = ["accented_words", "plain", "restore", "restore_program"]
