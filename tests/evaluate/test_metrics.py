from cas.actions import Action, parse_sequence
from cas.evaluate.metrics import length_discrepancy, levenshtein, plan_difference, score_pair, state_similarity

P = parse_sequence


def test_paper_example_move_then_grab():
    # The paper's critical-action example: {move_to(broom), grab(broom)} vs the critical {grab(broom)}.
    full, critical = P("move_to(broom) grab(broom)"), P("grab(broom)")
    assert plan_difference(full, critical) == 1
    assert levenshtein(full, critical) == 1
    assert length_discrepancy(full, critical) == 1


def test_plan_difference_by_hand():
    a = P("find(roommate) say(\"call\") place(phone, table)")
    b = P("approach(roommate) say(\"call\")")
    # A-B = {find(roommate), place(phone,table)}, B-A = {approach(roommate)}
    assert plan_difference(a, b) == 3
    assert plan_difference(b, a) == 3
    assert plan_difference(a, a) == 0


def test_set_versus_multiset():
    a, b = P("grab(phone) grab(phone) wait()"), P("grab(phone) wait()")
    assert plan_difference(a, b) == 0
    assert plan_difference(a, b, multiset=True) == 1


def test_arguments_are_part_of_the_action():
    assert plan_difference(P("grab(phone)"), P("grab(keys)")) == 2
    assert levenshtein(P("grab(phone)"), P("grab(keys)")) == 1  # one substitution


def test_levenshtein_by_hand():
    a = P("move_to(kitchen) grab(soda) move_to(living_room) deliver(soda, user)")
    b = P("grab(soda) deliver(soda, user) say(\"here\")")
    # delete move_to(kitchen), delete move_to(living_room), insert say: 3
    assert levenshtein(a, b) == 3
    assert levenshtein(a, []) == 4
    assert length_discrepancy(a, b) == 1


def test_state_similarity_both_readings():
    I = frozenset({("at", "r", "hall")})  # noqa: E741 - the paper's name for the initial state
    Fh = frozenset({("at", "r", "kitchen"), ("holding", "soda")})
    Fl = frozenset({("at", "r", "kitchen"), ("holding", "keys")})
    # plain: |Fh-Fl| = 1 (holding soda), |Fh-I| = 2  -> 0.5
    assert state_similarity(I, Fh, Fl) == 0.5
    # symmetric: |Fh^Fl| = 2, |Fh^I| = 3 -> 1/3
    assert abs(state_similarity(I, Fh, Fl, symmetric=True) - 1 / 3) < 1e-12
    assert state_similarity(I, Fh, I) == 0.0 and state_similarity(I, Fh, I, symmetric=True) == 0.0
    assert state_similarity(I, Fh, Fh) == 1.0
    assert state_similarity(I, I, Fl) is None  # the reference changes nothing: undefined


def test_score_pair_keys_and_values(home):
    ref = P("move_to(kitchen) grab(soda) deliver(soda, user)")
    out = score_pair(home, ref, P("grab(soda) deliver(soda, user)"))
    for key in ("plan_difference", "plan_difference_multiset", "levenshtein", "length_discrepancy",
                "final_state_similarity", "final_state_similarity_symmetric", "filled_in", "skipped"):
        assert key in out
    assert out["plan_difference"] == 1 and out["levenshtein"] == 1 and out["length_discrepancy"] == 1
    # the planner fills in the walk (and the fridge door) the candidate leaves out: same final state
    assert out["final_state_similarity"] == 1.0
    assert any(f["program"] == "candidate" and "move_to(kitchen)" in f["actions"] for f in out["filled_in"])
    empty = score_pair(home, ref, [])
    assert empty["final_state_similarity"] == 0.0 and empty["levenshtein"] == 3


def test_score_pair_records_impossible_actions(home):
    out = score_pair(home, P("grab(phone)"), P("grab(car) grab(phone)"))
    assert [s["action"] for s in out["skipped"]] == ["grab(car)"]
    assert out["final_state_similarity"] == 1.0
    assert Action("grab", ("car",)) not in []  # Actions hash and compare by value


def test_domain_without_pddl_still_gets_the_other_measures():
    from cas.domain.load import parse_domain

    bare = parse_domain("name: bare\nentities: {thing: [box]}\nactions: {poke: {params: [{name: x, types: [thing]}]}}\n")
    out = score_pair(bare, P("poke(box)"), P(""))
    assert out["levenshtein"] == 1 and out["final_state_similarity"] is None
    assert "no PDDL semantics" in out["final_state_error"]


def test_paper_phone_example(home):
    # Figure 2 of the paper: "look for him / inform him about the call / place the phone on the table";
    # the LLM summary "Find your roommate and tell them they have a phone call" leads to the first two.
    human = P('find(roommate) say("There is a phone call for you") place(phone, table)')
    llm = P('find(roommate) say("You have a phone call")')
    out = score_pair(home, human, llm)
    # the speech differs word for word but is the same action for the measures
    assert out["plan_difference"] == 1 and out["levenshtein"] == 1 and out["length_discrepancy"] == 1
    assert plan_difference(human, llm) == 3  # verbatim comparison, called directly
    # human: found+informed roommate, phone on the table, the robot ends in the kitchen (where the table is)
    # after grabbing the phone (filled in); the LLM program misses the phone's new place and the robot's
    assert 0 < out["final_state_similarity"] < 1
    assert any(f["program"] == "reference" and "grab(phone)" in f["actions"] for f in out["filled_in"])
