"""Readings of the eighth round of new commands, through the real embedded model and each domain's
default pipeline: clauses done in the order they happen ("... after putting the buffer away"), the
-ing form of a verb ("after wiping the table"), a pronoun object that stands for a machine ("switch it
on"), where a thing comes from ("from room 101 to the lab"), and "them" before whom a thing is for
("find my keys and bring them to me"). The unit tests of each reading are beside their modules' tests."""

from pathlib import Path

import pytest

from cas.datasets.pools import pipeline_from_spec
from cas.domain.load import load_domain

DOMAINS = Path(__file__).resolve().parents[2] / "examples" / "domains"


def default_answer(domain_name: str, command: str) -> list[str]:
    domain = load_domain(domain_name if domain_name == "home" else DOMAINS / domain_name / f"{domain_name}.yaml")
    return [str(a) for a in pipeline_from_spec(domain, "default", use_cache=False).translate(command).actions]


@pytest.mark.parametrize("domain, command, wanted", [
    # the machine the pronoun stands for is started after the plates go in
    ("lab", "Put the culture plates in the incubator and switch it on.", ["put_in(plates, incubator)", "start(incubator)"]),
    # left at the lab, where it goes; fetched at room 101, where it comes from
    ("ward", "Take the blood sample from room 101 to the lab.", ["navigate(room_101)", "pick(sample)", "navigate(lab)",
                                                              "drop_off(sample, lab)"]),
    # the keys given to whom "them" is brought to
    ("home", "Find my keys and bring them to me.", ["deliver(keys, user)"]),
])
def test_the_real_default_does_what_the_command_asks_in_its_order(domain, command, wanted):
    answer = default_answer(domain, command)
    at = [answer.index(step) for step in wanted if step in answer]
    assert len(at) == len(wanted) and at == sorted(at), answer


def test_the_real_default_clears_the_table_before_it_serves_after_clearing():
    answer = default_answer("restaurant", "After clearing table one, bring the soup to it.")
    assert "clear(table_1)" in answer and "serve(soup, table_1)" in answer, answer
    assert answer.index("clear(table_1)") < answer.index("serve(soup, table_1)"), answer
