"""Figures about a dataset: counts, lengths, vocabulary, top actions. `cas data stats` prints these,
and docs/data.md quotes that command's output (never hand-typed numbers)."""

from __future__ import annotations

import statistics
from collections import Counter

from cas.datasets.registry import load, select_split


def dataset_stats(name: str, split: str | None = None, top: int = 10) -> dict:
    loaded = load(name)
    items = select_split(loaded.items, split, name) if split else loaded.items
    lengths = [len(i.reference) for i in items]
    actions = Counter(a.name for i in items for a in i.reference)
    args = Counter(x for i in items for a in i.reference for x in a.args)
    titles = Counter(i.title for i in items)
    return {
        "name": loaded.name,
        "split": split,
        "items": len(items),
        "domains": sorted({i.domain for i in items}),
        "commands": sum(len(i.commands) for i in items),
        "titles": len(titles),
        "titles_with_2_or_more": sum(1 for n in titles.values() if n >= 2),
        "actions_total": sum(lengths),
        "length": {
            "min": min(lengths, default=0),
            "median": statistics.median(lengths) if lengths else 0,
            "mean": round(statistics.fmean(lengths), 2) if lengths else 0,
            "max": max(lengths, default=0),
        },
        "vocabulary": {"actions": len(actions), "arguments": len(args)},
        "top_actions": actions.most_common(top),
        "notes": loaded.notes,
    }


def format_stats(stats: dict) -> str:
    """Plain text, one figure a line."""
    length = stats["length"]
    lines = [
        f"dataset: {stats['name']}" + (f" (split {stats['split']})" if stats["split"] else ""),
        f"items: {stats['items']}",
        f"domain: {', '.join(stats['domains'])}",
        f"commands: {stats['commands']}",
        f"titles: {stats['titles']} ({stats['titles_with_2_or_more']} with 2 or more items)",
        f"actions: {stats['actions_total']}",
        f"length: min {length['min']}, median {length['median']}, mean {length['mean']}, max {length['max']}",
        f"vocabulary: {stats['vocabulary']['actions']} actions, {stats['vocabulary']['arguments']} arguments",
        "top actions: " + ", ".join(f"{n} {c}" for n, c in stats["top_actions"]),
    ]
    for key, value in stats["notes"].items():
        lines.append(f"{key}: {value}")
    return "\n".join(lines)
