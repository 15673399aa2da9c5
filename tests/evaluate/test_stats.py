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


def test_rank_biserial_by_hand():
    from cas.evaluate.stats import rank_biserial

    # |d| ranks 1, 2, 3: R+ = 1 + 3, R- = 2 -> (4 - 2) / 6
    assert rank_biserial(np.array([1.0, -2.0, 3.0])) == pytest.approx(1 / 3)
    assert rank_biserial(np.array([0.0, 2.0, 1.0])) == 1.0  # the zero is dropped, as the test drops it
    assert rank_biserial(np.array([-1.0, -1.0])) == -1.0
    assert rank_biserial(np.zeros(3)) == 0.0 and rank_biserial(np.array([])) is None
    # it is the test's own statistic rescaled: r = 1 - 4 min(R+, R-) / (n (n + 1)) without ties or zeros
    d = np.array([0.5, -1.5, 2.5, 3.5, -4.5, 5.5, 6.5])
    w = sps.wilcoxon(d).statistic
    assert abs(rank_biserial(d)) == pytest.approx(1 - 4 * w / (len(d) * (len(d) + 1)))


def test_effect_sizes_beside_every_p():
    models = list(DATA)
    data = np.array([DATA[m] for m in models], dtype=float).T
    f = friedman(data)
    assert f["kendall_w"] == pytest.approx(f["chi2"] / (10 * 2))
    concordant = np.array([[1.0, 2.0, 3.0]] * 6)  # every item orders the models alike: W = 1
    assert friedman(concordant)["kendall_w"] == pytest.approx(1.0)
    for p in pairwise(data, models):
        assert -1 <= p["rank_biserial"] <= 1
    a_vs_c = next(p for p in pairwise(data, models) if (p["a"], p["b"]) == ("a", "c"))
    assert a_vs_c["rank_biserial"] == 1.0  # a is above c on every item
    assert one_sample([0.2, 0.5, 0.0, 0.1])["rank_biserial"] == 1.0
    result = analyse(_rows(DATA), models, ("levenshtein",))
    assert result["tests"]["levenshtein"]["friedman"]["kendall_w"] is not None
    assert all("rank_biserial" in p for p in result["tests"]["levenshtein"]["pairwise"])


@pytest.mark.parametrize("n, comparisons, warned", [(5, 1, True), (6, 1, False), (6, 3, True), (7, 3, False),
                                                    (7, 6, True), (8, 6, False), (9, 21, True), (10, 21, False)])
def test_too_few_items_for_any_corrected_test(n, comparisons, warned):
    from cas.evaluate.stats import smallest_p, too_few

    assert (too_few(n, comparisons) is not None) == warned
    # the floor is real: n differences all of one sign give scipy's exact p = 2/2^n, the best there is
    best = sps.wilcoxon(np.arange(1.0, n + 1)).pvalue
    assert best == pytest.approx(2 / 2**n)
    assert (min(1.0, best * comparisons) >= 0.05) == warned
    assert smallest_p(n, comparisons) == pytest.approx(min(1.0, best * comparisons))


def test_analyse_warns_per_measure_when_items_are_too_few():
    few = {m: v[:5] for m, v in DATA.items()}  # 5 items, 3 pairs: the best corrected p is 3 x 2/32
    result = analyse(_rows(few), list(few), ("levenshtein",))
    assert "5 items are too few" in result["tests"]["levenshtein"]["warning"]
    assert analyse(_rows(DATA), list(DATA), ("levenshtein",))["tests"]["levenshtein"]["warning"] is None
    # a measure that no item has (final-state similarity in a domain without PDDL) is not "0 items too few"
    none = analyse(_rows(DATA), list(DATA), ("levenshtein", "final_state_similarity"))["tests"]
    assert none["final_state_similarity"]["items"] == 0 and none["final_state_similarity"]["warning"] is None
