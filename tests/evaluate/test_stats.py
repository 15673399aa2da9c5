import numpy as np
import pandas as pd
import pytest
import scikit_posthocs as sp
from scipy import stats as sps

from cas.evaluate.stats import analyse, friedman, marker, one_sample, pairwise


def _rows(data: dict[str, list[float]], measure="levenshtein"):
    rows = []
    for model, values in data.items():
        for i, v in enumerate(values):
            rows.append({"model": model, "item_id": f"i{i}", measure: v})
    return rows


DATA = {"a": [3, 4, 2, 5, 4, 3, 6, 5, 4, 3], "b": [2, 3, 2, 3, 2, 2, 4, 3, 3, 1], "c": [1, 2, 1, 1, 2, 1, 2, 2, 1, 0]}


def test_markers():
    assert [marker(p) for p in (0.005, 0.03, 0.07, 0.2, None)] == ["**", "*", "†", "", ""]


def test_friedman_matches_scipy_and_hand():
    data = np.array([DATA["a"], DATA["b"], DATA["c"]], dtype=float).T
    got = friedman(data)
    want = sps.friedmanchisquare(*DATA.values())
    assert got["chi2"] == pytest.approx(want.statistic) and got["p"] == pytest.approx(want.pvalue)
    # by hand: c < b < a on every item except item 2 (a=2, b=2, c=1: ranks 2.5, 2.5, 1)
    n, k = 10, 3
    ranks = np.array([sps.rankdata(row) for row in data])
    chi2 = 12 / (n * k * (k + 1)) * np.sum(ranks.sum(axis=0) ** 2) - 3 * n * (k + 1)
    # scipy applies the tie correction; without ties the two agree
    assert got["chi2"] >= chi2 - 1e-9


def test_pairwise_bonferroni_matches_scikit_posthocs():
    models = list(DATA)
    data = np.array([DATA[m] for m in models], dtype=float).T
    ours = {(p["a"], p["b"]): p["p_bonferroni"] for p in pairwise(data, models)}
    long = pd.DataFrame([(m, i, v) for m in models for i, v in enumerate(DATA[m])], columns=["model", "item", "value"])
    ref = sp.posthoc_wilcoxon(long, val_col="value", group_col="model", p_adjust="bonferroni", zero_method="wilcox")
    for (a, b), p in ours.items():
        assert p == pytest.approx(ref.loc[a, b])
    raw = sps.wilcoxon(np.array(DATA["a"]) - np.array(DATA["b"]), zero_method="wilcox").pvalue
    assert ours[("a", "b")] == pytest.approx(min(1.0, raw * 3))


def test_one_sample_against_zero():
    vals = [0.5, 0.2, 0.0, 0.7, 0.4, 0.9, 0.3, 0.6]
    got = one_sample(vals)
    assert got["p"] == pytest.approx(sps.wilcoxon([v for v in vals if v != 0]).pvalue)
    assert got["marker"] == "*"  # 7 positive differences, exact two-sided p = 2/128
    assert one_sample([0.0, 0.0])["p"] == 1.0


def test_analyse_averages_commands_per_item():
    rows = [{"model": "m", "item_id": "x", "final_state_similarity": 1.0},
            {"model": "m", "item_id": "x", "final_state_similarity": 0.0},
            {"model": "m", "item_id": "y", "final_state_similarity": 0.5}]
    out = analyse(rows, ["m"], measures=("final_state_similarity",))
    s = out["summary"]["final_state_similarity"]["m"]
    assert s["n"] == 2 and s["mean"] == pytest.approx(0.5)
    assert out["tests"]["final_state_similarity"]["friedman"]["p"] is None  # one model: no Friedman
