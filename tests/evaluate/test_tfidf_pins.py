"""Retrieval results pinned before the two TF-IDF implementations became one (cas.textindex): the
retrieval anchor's nearest items and scores, and the worked examples a prompt shows, must not move."""

import pytest

from cas.datasets.registry import load_dataset
from cas.evaluate.anchors import make_anchor

# Re-pinned when the home reference set's third commands became maintainer-written (the documents
# changed, the nearest items did not).
HOME_REFERENCE = [
    ("alarm-1", "alarm-2", 0.3671),
    ("answer-door-3", "greeting-1", 0.4292),
    ("delivery-1", "alarm-3", 0.7382),
    ("find-2", "delivery-3", 0.4507),
    ("groceries-1", "groceries-3", 0.4945),
]
VH = "withdoor/results_intentions_march-13-18/"
VIRTUALHOME_EUP_VALIDATION = [
    ("file1003_2", "file711_2", 0.7688),
    ("file1066_2", "file116_1", 0.664),
    ("file120_2", "file295_1", 0.9539),
    ("file141_2", "file212_1", 0.6742),
    ("file174_2", "file238_1", 0.7709),
]
EXAMPLES = [
    ("Turn off the bedroom lamp", ["Set off the alarm clock in the bedroom.",
                                   "Turn on the lamp in the living room and welcome the guests.",
                                   "Switch off the master bedroom lamp."]),
    ("Bring me a soda from the kitchen", ["Close the kitchen cabinets.",
                                          "Check the garage for the basketball and bring it to the living room.",
                                          "Bring me a soda from the kitchen."]),
    ("Find your roommate and tell them they have a phone call", [
        "Bring me a soda from the kitchen.", "Tell everyone that dinner is ready.",
        "Take the keys from your roommate and put them on the end table."]),
    ("vacuum the hallway please", ["Check the garage for the basketball and bring it to the living room.",
                                   "Put the leftovers in the fridge.", "Vacuum the hallway."]),
]


def _retrieved(dataset, split, items, item_id):
    anchor = make_anchor("anchor:retrieval", dataset, split, items)
    item = next(i for i in items if i.id == item_id)
    raw = anchor.predict(item, item.commands[0]).raw
    return raw["source_item"], raw["score"]


@pytest.mark.parametrize("item_id, source, score", HOME_REFERENCE)
def test_retrieval_anchor_on_the_home_reference_set(item_id, source, score):
    items = load_dataset("home-reference")
    assert _retrieved("home-reference", None, items, item_id) == (source, score)


@pytest.mark.parametrize("item_id, source, score", VIRTUALHOME_EUP_VALIDATION)
def test_retrieval_anchor_on_virtualhome_eup(item_id, source, score):
    items = load_dataset("virtualhome-eup", split="validation", limit=200)
    assert _retrieved("virtualhome-eup", "validation", items, VH + item_id) == (VH + source, score)


@pytest.mark.parametrize("command, expected", EXAMPLES)
def test_worked_examples_nearest_last(home_domain, command, expected):
    from cas.pipeline.examples import select_examples

    assert [e.command for e in select_examples(home_domain, command, 3)] == expected
