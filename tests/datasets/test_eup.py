"""Critical-action reduction on hand-checked examples."""

from cas.actions import parse_sequence
from cas.datasets import eup
from cas.datasets.registry import get_item, load_dataset
from cas.domain.load import load_domain


def seq(text):
    return parse_sequence(text)


def test_the_papers_example_in_the_home_domain(home_domain):
    assert eup.critical_actions(seq("move_to(broom) grab(broom)"), home_domain) == seq("grab(broom)")


def test_roles_come_from_domain_data(home_domain):
    assert eup.action_roles(load_domain("virtualhome")) == {
        "walk": "navigation", "run": "navigation", "find": "navigation", "turn_to": "navigation", "look_at": "navigation"}
    assert set(eup.action_roles(home_domain)) == {"move_to", "approach", "find"}


def test_navigation_before_an_action_on_the_same_object():
    vh = load_domain("virtualhome")
    assert eup.critical_actions(seq("walk(broom) find(broom) grab(broom) sweep(floor)"), vh) == seq("grab(broom) sweep(floor)")


def test_a_final_navigation_nothing_uses_stays_critical():
    vh = load_domain("virtualhome")
    assert eup.critical_actions(seq("grab(cup) walk(bedroom)"), vh) == seq("grab(cup) walk(bedroom)")


def test_moving_to_a_place_is_implied_by_an_action_on_something_there():
    vh = load_domain("virtualhome")
    actions = seq("walk(kitchen) grab(cup) walk(living_room) sit(sofa)")
    state = (("location", "cup", "kitchen"),)
    assert eup.critical_actions(actions, vh, state) == seq("grab(cup) walk(living_room) sit(sofa)")
    judged = eup.judge(actions, vh, state)
    assert (judged[0].rule, judged[0].implied_by) == ("place", 1)
    assert eup.critical_actions(actions, vh) == actions  # without the location fact nothing implies it


def test_say_does_not_imply_approaching_a_person(home_domain):
    actions = seq('approach(roommate) say("You have a phone call.")')
    assert eup.critical_actions(actions, home_domain) == actions


def test_a_real_program_hand_checked():
    item = get_item("virtualhome-eup", "withdoor/results_intentions_march-13-18/file1002_1")
    # walk(home_office) find(chair) sit(chair) find(computer) switch_on(computer) find(mouse) grab(mouse) find(keyboard) grab(keyboard)
    assert list(item.reference) == seq("sit(chair) switch_on(computer) grab(mouse) grab(keyboard)")
    assert item.meta["full_length"] == 9
    assert [j["rule"] for j in item.meta["implied"]] == ["place", "same-target", "same-target", "same-target", "same-target"]


def test_the_reduction_never_lengthens_and_keeps_order():
    full = {i.id: i for i in load_dataset("virtualhome", limit=300)}
    for item in load_dataset("virtualhome-eup", limit=300):
        ref = list(full[item.id].reference)
        positions = iter(range(len(ref)))
        assert all(any(ref[p] == a for p in positions) for a in item.reference)  # a subsequence
        assert item.reference, item.id


def test_planner_based_reduction_through_the_real_state_check(home_domain):
    # the planner fills move_to back in before grab(broom), so the move is implied
    assert eup.critical_actions(seq("move_to(broom) grab(broom)"), home_domain, method="planner") == seq("grab(broom)")
    # nothing later needs the approach (say has no precondition on it): both stay
    both = seq('approach(roommate) say("You have a phone call.")')
    assert eup.critical_actions(both, home_domain, method="planner") == both
    judged = eup.judge(seq("move_to(broom) grab(broom)"), home_domain, method="planner")
    assert (judged[0].rule, judged[0].implied_by) == ("planner", 1)


def test_unknown_method_is_a_dataset_error(home_domain):
    import pytest

    from cas.errors import DatasetError

    with pytest.raises(DatasetError):
        eup.judge(seq("grab(broom)"), home_domain, method="guess")
