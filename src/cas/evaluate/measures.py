"""The human-likeness measures, once: name, title, direction and what each means.

Why one table: the score command, the store's columns, the statistics and the report each used to
keep their own list (six in all), and they had begun to disagree on order and titles. Everything
that lists measures reads `MEASURES` (every measure, in the store's column order) or `REPORTED`
(the paper's four, in the figure's order).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Measure:
    name: str  # the key in score_pair's result, the store's column, the CSV's header
    title: str
    short: str  # the column label in `cas evaluate`'s summary lines
    lower_is_better: bool
    description: str

    @property
    def direction(self) -> str:
        """↓ when lower is better, ↑ when higher is."""
        return "↓" if self.lower_is_better else "↑"

    @property
    def heading(self) -> str:
        """`Plan difference (lower is better)`: a report section's or a figure panel's title."""
        return f"{self.title} ({'lower' if self.lower_is_better else 'higher'} is better)"


MEASURES: tuple[Measure, ...] = (
    Measure("plan_difference", "Plan difference", "plan_diff", True,
            "|A-B| + |B-A| over the actions as sets (order and repeats ignored)"),
    Measure("plan_difference_multiset", "Plan difference, multiset", "plan_diff_ms", True,
            "the plan difference over multisets: repeats count"),
    Measure("levenshtein", "Levenshtein distance", "lev", True,
            "insertions, deletions and substitutions of whole actions"),
    Measure("length_discrepancy", "Length discrepancy", "len", True, "abs(len(A) - len(B))"),
    Measure("final_state_similarity", "Final state similarity", "fss", False,
            "1 - |F_h - F_l| / |F_h - I| over the facts true in the simulated final states"),
    Measure("final_state_similarity_symmetric", "Final state similarity, symmetric", "fss_sym", False,
            "1 - |F_h ^ F_l| / |F_h ^ I|: wrong additions are penalised too"),
)

BY_NAME: dict[str, Measure] = {m.name: m for m in MEASURES}
NAMES: tuple[str, ...] = tuple(m.name for m in MEASURES)
REPORTED: tuple[str, ...] = ("plan_difference", "levenshtein", "final_state_similarity", "length_discrepancy")
ANALYSED: tuple[str, ...] = REPORTED + ("final_state_similarity_symmetric", "plan_difference_multiset")


def heading(name: str) -> str:
    """The measure's heading, or the bare name for something that is not a measure."""
    measure = BY_NAME.get(name)
    return measure.heading if measure else name
