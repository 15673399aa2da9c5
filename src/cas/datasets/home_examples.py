"""The home example pool (data/home_examples.yaml): maintainer-written commands and programs.

About 170 commands in the `home` domain, each with the critical actions a person would write for it,
across the 18 Task Traces categories. Written by the CAS project maintainers (not crowdsourced) as
retrieval and fine-tuning data for the home domain: the pipeline's worked examples
(`cas translate --examples home-examples`, a model spec's `+examples=home-examples`) and training pairs.
It is not evaluation data; it was written independently of the home reference set, and a test checks
that no command of one is a command of the other. No splits: the whole set is one pool.
"""

from __future__ import annotations

from functools import lru_cache

import yaml

from cas.actions import parse_sequence
from cas.datasets.base import DatasetItem, command_key
from cas.datasets.home_reference import categories, check_header, data_path
from cas.errors import CasError, DatasetError

DOMAIN = "home"
FILE = "home_examples.yaml"
AUTHORED_BY = "the CAS project maintainers (hand-written, not crowdsourced)"
KIND = "maintainer-written examples (retrieval and fine-tuning pool, not evaluation)"


@lru_cache(maxsize=1)
def read_examples() -> tuple[dict, ...]:
    """The examples of data/home_examples.yaml, validated (`validate`)."""
    path = data_path(FILE)
    return validate(yaml.safe_load(path.read_text(encoding="utf-8")) or {}, path.name)


def validate(data: dict, source: str = FILE) -> tuple[dict, ...]:
    """`{"examples": [...]}` -> the examples as dicts with parsed actions; a `DatasetError` naming the
    example for a missing or repeated id or command, an unknown category, or an action the home
    domain does not admit."""
    from cas.domain.load import load_domain

    domain = load_domain(DOMAIN)
    known = set(categories())
    ids: set[str] = set()
    commands: set[str] = set()
    out = []
    for n, ex in enumerate(data.get("examples") or [], start=1):
        if not isinstance(ex, dict):
            raise DatasetError(f"{source}: example {n} is not a mapping")
        where = f"{source}: example {n} ({ex.get('id', '?')})"
        check_header(ex, where, ids, known)
        command = str(ex.get("command") or "").strip()
        if not command:
            raise DatasetError(f"{where}: no command")
        key = command_key(command)
        if key in commands:
            raise DatasetError(f"{where}: the command is already in the pool")
        commands.add(key)
        try:
            actions = tuple(parse_sequence(str(ex.get("actions") or "")))
        except (CasError, ValueError) as exc:
            raise DatasetError(f"{where}: actions: {exc}") from None
        if not actions:
            raise DatasetError(f"{where}: no actions")
        for action in actions:
            problem = domain.check(action)
            if problem:
                raise DatasetError(f"{where}: {action}: {problem}")
        out.append({"id": str(ex["id"]), "category": ex["category"], "command": command, "actions": actions})
    if not out:
        raise DatasetError(f"{source}: no examples")
    return tuple(out)


def load_home_examples() -> list[DatasetItem]:
    """One item per example: its command, its actions as the reference, the category as the title."""
    return [
        DatasetItem(
            id=ex["id"],
            title=ex["category"],
            commands=(ex["command"],),
            reference=ex["actions"],
            domain=DOMAIN,
            meta={"category": ex["category"], "authored_by": AUTHORED_BY, "kind": KIND},
        )
        for ex in read_examples()
    ]
