"""The paper's statistics (section V) over per-item scores.

Per item, a measure is the mean over its commands (the paper averages its three summaries). Across
models: a Friedman test per measure (items every model has a score for), then pairwise Wilcoxon
signed-rank tests with the Bonferroni correction (p times the number of pairs, capped at 1, as the paper's
footnote says); final-state similarity also gets a one-sample Wilcoxon test against 0 per model.
Wilcoxon uses `zero_method="wilcox"` (zero differences dropped), scikit-posthocs' default; the tests
check these numbers against scikit-posthocs.

Every p-value comes with an effect size, because with few items a large effect can miss significance
and with many a negligible one can reach it: the matched-pairs rank-biserial correlation for each
Wilcoxon test and Kendall's W for each Friedman test. And because the exact two-sided Wilcoxon p over
n pairs can never fall below 2/2^n (every difference of one sign), a measure whose items are too few
for any Bonferroni-corrected pair to reach p < 0.05 carries a warning that says so.
"""

from __future__ import annotations

import math
import warnings
from collections import Counter
from itertools import combinations

import numpy as np
from scipy import stats as sps

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.evaluate.measures import BY_NAME, NAMES, REPORTED
from cas.evaluate.metrics import erase_text


def marker(p: float | None) -> str:
    """The paper's significance marks: ** p<0.01, * p<0.05, † p<0.1."""
    if p is None or (isinstance(p, float) and math.isnan(p)):
        return ""
    return "**" if p < 0.01 else "*" if p < 0.05 else "†" if p < 0.1 else ""


def per_item(rows: list[dict]) -> dict[str, dict[str, dict[str, float]]]:
    """model -> item -> measure -> mean over the item's commands (rows with errors count only where scored)."""
    acc: dict[str, dict[str, dict[str, list[float]]]] = {}
    for row in rows:
        for m in NAMES:
            v = row.get(m)
            if v is None:
                continue
            acc.setdefault(row["model"], {}).setdefault(row["item_id"], {}).setdefault(m, []).append(float(v))
    return {model: {item: {m: float(np.mean(vs)) for m, vs in ms.items()} for item, ms in items.items()}
            for model, items in acc.items()}


def model_means(rows: list[dict]) -> dict[str, dict]:
    """Per model: items scored, rows with errors, and the mean of each measure over items."""
    table = per_item(rows)
    errors: dict[str, int] = {}
    for row in rows:
        if row.get("error"):
            errors[row["model"]] = errors.get(row["model"], 0) + 1
    out = {}
    for model in dict.fromkeys([r["model"] for r in rows]):
        items = table.get(model, {})
        entry: dict[str, float | int | None] = {"items": len(items), "errors": errors.get(model, 0)}
        for m in NAMES:
            vals = [v[m] for v in items.values() if m in v]
            entry[m] = round(float(np.mean(vals)), 4) if vals else None
        out[model] = entry
    return out


def describe(values: list[float]) -> dict:
    if not values:
        return {"n": 0, "mean": None, "median": None, "q1": None, "q3": None}
    a = np.asarray(values, dtype=float)
    q1, med, q3 = np.percentile(a, [25, 50, 75])
    return {"n": int(a.size), "mean": float(a.mean()), "median": float(med), "q1": float(q1), "q3": float(q3)}


def summary_table(table: dict, models: list[str], measures=REPORTED) -> dict[str, dict[str, dict]]:
    """measure -> model -> {n, mean, median, q1, q3}."""
    return {m: {model: describe([v[m] for v in table.get(model, {}).values() if m in v]) for model in models}
            for m in measures}


def paired(table: dict, models: list[str], measure: str) -> tuple[list[str], np.ndarray]:
    """Items every model has a score for, and the (items x models) matrix of scores."""
    common = None
    for model in models:
        keys = {k for k, v in table.get(model, {}).items() if measure in v}
        common = keys if common is None else common & keys
    items = sorted(common or ())
    data = np.array([[table[model][i][measure] for model in models] for i in items], dtype=float)
    return items, data.reshape(len(items), len(models))


ALPHA = 0.05


def rank_biserial(d: np.ndarray) -> float | None:
    """Matched-pairs rank-biserial correlation of the differences `d`: (R+ - R-) / (R+ + R-) over the
    ranks of |d| with zeros dropped (as the test drops them). +1: every nonzero difference is positive;
    0 when all are zero; None without differences."""
    d = np.asarray(d, dtype=float)
    if d.size == 0:
        return None
    d = d[d != 0]
    if d.size == 0:
        return 0.0
    ranks = sps.rankdata(np.abs(d))
    plus, minus = float(ranks[d > 0].sum()), float(ranks[d < 0].sum())
    return (plus - minus) / (plus + minus)


def kendall_w(chi2: float | None, n: int, k: int) -> float | None:
    """Kendall's coefficient of concordance from the Friedman statistic: W = chi2 / (n (k - 1)), in [0, 1]."""
    if chi2 is None or n < 1 or k < 2:
        return None
    return min(1.0, float(chi2) / (n * (k - 1)))


def smallest_p(n: int, comparisons: int = 1) -> float:
    """The smallest two-sided Wilcoxon p that n pairs can give (2/2^n), times the Bonferroni factor."""
    return min(1.0, comparisons * 2.0 / 2.0**n) if n > 0 else 1.0


def too_few(n: int, comparisons: int = 1) -> str | None:
    """A warning when n pairs are too few for any of `comparisons` corrected tests to reach p < 0.05."""
    floor = smallest_p(n, comparisons)
    if floor < ALPHA:
        return None
    tests = f"{comparisons} Bonferroni-corrected comparisons" if comparisons > 1 else "one test"
    return (f"{n} items are too few for significance: with {tests} the smallest attainable p is {floor:.3g} "
            f"(2/2^n{f' x {comparisons}' if comparisons > 1 else ''}), not below {ALPHA}")


def _wilcoxon(x: np.ndarray, y: np.ndarray | None = None) -> tuple[float | None, float]:
    d = x if y is None else x - y
    if d.size == 0:
        return None, float("nan")
    if np.all(d == 0):
        return 0.0, 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = sps.wilcoxon(d, zero_method="wilcox")
    return float(res.statistic), float(res.pvalue)


def friedman(data: np.ndarray) -> dict:
    """Friedman chi-square across the model columns (needs 3+ models and 2+ items)."""
    n, k = data.shape
    if k < 3 or n < 2:
        return {"chi2": None, "df": k - 1, "p": None, "n": n, "kendall_w": None, "note": "needs 3+ models and 2+ items"}
    if np.all(data == data[:, :1]):
        return {"chi2": 0.0, "df": k - 1, "p": 1.0, "n": n, "kendall_w": 0.0, "note": "all models tie on every item"}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = sps.friedmanchisquare(*[data[:, j] for j in range(k)])
    return {"chi2": float(res.statistic), "df": k - 1, "p": float(res.pvalue), "n": n,
            "kendall_w": kendall_w(float(res.statistic), n, k)}


def pairwise(data: np.ndarray, models: list[str]) -> list[dict]:
    """Wilcoxon signed-rank per pair of models, Bonferroni-corrected (p x pairs, capped at 1), with the
    rank-biserial correlation of a - b (positive: a scores higher)."""
    pairs = list(combinations(range(len(models)), 2))
    out = []
    for a, b in pairs:
        stat, p = _wilcoxon(data[:, a], data[:, b])
        p_adj = None if math.isnan(p) else min(1.0, p * len(pairs))
        out.append({"a": models[a], "b": models[b], "n": int(data.shape[0]), "statistic": stat, "p": p,
                    "p_bonferroni": p_adj, "marker": marker(p_adj),
                    "rank_biserial": rank_biserial(data[:, a] - data[:, b]),
                    "mean_difference": float(np.mean(data[:, a] - data[:, b])) if data.size else None})
    return out


def one_sample(values: list[float]) -> dict:
    """One-sample Wilcoxon against 0 (does the program make any progress towards the reference state?)."""
    stat, p = _wilcoxon(np.asarray(values, dtype=float))
    return {"n": len(values), "statistic": stat, "p": None if math.isnan(p) else p,
            "marker": marker(None if math.isnan(p) else p), "rank_biserial": rank_biserial(np.asarray(values, dtype=float)),
            "warning": too_few(len(values)) if values else None}


def analyse(rows: list[dict], models: list[str] | None = None, measures=REPORTED) -> dict:
    """Everything the report shows: descriptive tables, Friedman, post-hoc pairs, one-sample tests, and
    per measure a `warning` when its items are too few for any corrected pair to reach p < 0.05."""
    table = per_item(rows)
    models = models or list(dict.fromkeys(r["model"] for r in rows))
    tests: dict[str, dict] = {}
    one_sampled: dict[str, dict] = {}
    result = {"models": models, "summary": summary_table(table, models, measures), "tests": tests, "one_sample": one_sampled}
    for m in measures:
        items, data = paired(table, models, m)
        pairs = len(models) * (len(models) - 1) // 2
        tests[m] = {"items": len(items), "friedman": friedman(data),
                    "pairwise": pairwise(data, models) if len(models) > 1 and len(items) else [],
                    "lower_is_better": BY_NAME[m].lower_is_better if m in BY_NAME else True,
                    # no item at all is not "too few": the measure does not apply (a domain without PDDL)
                    "warning": too_few(len(items), pairs) if pairs and items else None}
    for fss in ("final_state_similarity", "final_state_similarity_symmetric"):
        one_sampled[fss] = {
            model: one_sample([v[fss] for v in table.get(model, {}).values() if fss in v]) for model in models}
    return result


def recall_and_exact(rows: list[dict]) -> dict[str, tuple[float, float, int]]:
    """model -> (mean action recall, share of exact matches, items), per-item means over commands.

    Action recall is the share of the reference's actions (a multiset) that the output contains; exact
    match is the output being the reference, action for action. Free-text arguments compare as equal,
    as in every measure. Rows with an error are left out."""
    domains: dict = {}
    per: dict[str, dict[str, list[tuple[float, float]]]] = {}
    for row in rows:
        if row.get("error"):
            continue
        if row["domain"] not in domains:
            domains[row["domain"]] = load_domain(row["domain"])
        domain = domains[row["domain"]]
        ref = [erase_text(domain, a) for a in parse_sequence(row["reference"] or "")]
        out = [erase_text(domain, a) for a in parse_sequence(row["actions"] or "")]
        got = Counter(out)
        hit = sum(min(n, got[a]) for a, n in Counter(ref).items())
        recall = hit / len(ref) if ref else 1.0
        per.setdefault(row["model"], {}).setdefault(row["item_id"], []).append((recall, float(ref == out)))
    result = {}
    for model, items in per.items():
        means = [(sum(r for r, _ in v) / len(v), sum(e for _, e in v) / len(v)) for v in items.values()]
        result[model] = (sum(r for r, _ in means) / len(means), sum(e for _, e in means) / len(means), len(means))
    return result
