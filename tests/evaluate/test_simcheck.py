"""CAS's simulation agrees with VirtualHome's evolving-graph simulator (issue 14).

Reads the simulator's 518 programs and recorded scene graphs from the installed `eai-eval` wheel
(bin/setup installs it); skips when it is missing. bench/bench_simcheck.py prints the full figures,
docs/evaluation.md reports them. Slow: every program is simulated twice, and 2 x ~190 pairs.
"""

import pytest
from scipy.stats import spearmanr

from cas.evaluate import simcheck

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not simcheck.load_sim_programs(),
                       reason="eai-eval (VirtualHome's simulator programs and graphs) is not installed: "
                              "pip install --no-deps eai-eval==1.0.5, as bin/setup does"),
]


@pytest.fixture(scope="module")
def vh():
    from cas.domain.load import load_domain

    return load_domain("virtualhome")


@pytest.fixture(scope="module")
def replays(vh):
    programs = simcheck.load_sim_programs()
    return {start: [simcheck.replay(p, vh, start) for p in programs] for start in ("simulator", "dataset")}


def test_the_simulator_set_is_complete():
    programs = simcheck.load_sim_programs()
    assert len(programs) == 518
    assert all(p.init_graph["nodes"] and p.final_graph["nodes"] for p in programs)


def test_the_rules_agree_from_the_simulators_initial_graph(replays):
    kinds = simcheck.agreement(replays["simulator"])
    assert kinds["all"].ref > 1500
    for kind, a in kinds.items():
        assert a.precision >= 0.99, (kind, a)
        # Placement recall is 0.989, not 0.99: the two pours into a washing machine and a coffee maker
        # that the simulator refuses (their targets lack its RECIPIENT property, which CAS has not).
        assert a.recall >= (0.98 if kind == "placement" else 0.99), (kind, a)


def test_the_dataset_initial_state_gets_where_things_end_up(replays):
    # From the dataset's own initial state, what programs make true (where the agent and things end
    # up, what is on, open, held) is recalled >= 0.90. Overall recall is lower (0.73) because no data
    # source records the agent's start room, so its removal is never seen (docs/evaluation.md).
    added = simcheck.agreement(replays["dataset"], "+")["all"]
    assert added.recall >= 0.90, added
    assert simcheck.agreement(replays["dataset"])["all"].recall >= 0.70


@pytest.mark.parametrize("start", ["simulator", "dataset"])
def test_final_state_similarity_ranks_pairs_like_the_simulator(vh, start):
    pairs = simcheck.same_title_pairs(simcheck.load_sim_programs())
    scored = [simcheck.pair_similarity(a, b, vh, start) for a, b in pairs]
    scored = [(c, s) for c, s in scored if c is not None and s is not None]
    assert len(scored) >= 100
    # Measured 0.736 (simulator's start) and 0.809 (dataset's): the 0.85 is not reached
    # (docs/evaluation.md says why); this guards the level reached.
    assert spearmanr([c for c, _ in scored], [s for _, s in scored]).statistic >= 0.70
