"""The one measure table agrees with what uses it: the store's columns, score_pair's keys, the report."""

from cas.actions import parse_sequence
from cas.evaluate.measures import ANALYSED, BY_NAME, MEASURES, NAMES, REPORTED, heading
from cas.evaluate.metrics import score_pair
from cas.evaluate.store import EvalResult


def test_every_measure_is_a_store_column_and_a_score():
    columns = set(EvalResult.__table__.columns.keys())
    assert set(NAMES) <= columns
    scores = score_pair(_home(), parse_sequence("move_to(kitchen) grab(soda)"), parse_sequence("grab(soda)"))
    assert set(NAMES) <= set(scores)


def test_reported_and_analysed_are_measures_with_headings():
    assert set(REPORTED) <= set(ANALYSED) == set(NAMES)
    assert heading("plan_difference") == "Plan difference (lower is better)"
    assert heading("final_state_similarity") == "Final state similarity (higher is better)"
    assert [m.direction for m in MEASURES if not m.lower_is_better] == ["↑", "↑"]
    assert all(BY_NAME[n].description for n in NAMES)


def _home():
    from cas.domain.load import load_domain

    return load_domain("home")
