"""The paper's human-likeness measures (section IV-B) for one (reference, candidate) pair.

- plan difference `|A-B| + |B-A|` over the actions as sets (the paper, after Fox et al. 2006); the
  multiset variant counts repeats (`[a, a]` vs `[a]` differ by 1 instead of 0);
- Levenshtein distance over action sequences (an action = name plus arguments), via rapidfuzz;
- length discrepancy `abs(len(A) - len(B))`;
- in `score_pair`, free-text arguments (what `say` says) do not count: `say("hi")` = `say("hello")`;
- final-state similarity `1 - |F_h - F_l| / |F_h - I|` with the states each program reaches when
  simulated (cas.sim.state). `-` is read as plain set difference over the facts true in a state
  (the paper's formula as written: facts the candidate adds beyond the reference are not penalised);
  the symmetric variant reads both differences as symmetric differences, `1 - |F_h ^ F_l| / |F_h ^ I|`,
  which penalises wrong additions too. Both are 0 for an empty candidate, 1 for one that reaches the
  reference's state, and can go below 0. When the reference changes nothing (`|F_h - I| = 0`) the
  similarity is undefined: None, and the statistics leave that item out. See docs/evaluation.md.
"""

from __future__ import annotations

from collections import Counter
from typing import Any, Sequence

from cas.actions import Action, action_key, levenshtein
from cas.domain.model import TEXT_PLACEHOLDER, Domain, erase_text  # noqa: F401  (erase_text: the measures' rule)
from cas.errors import DomainError
from cas.sim.measure import measured, state_similarity  # noqa: F401  (the measure's state rule lives with the simulator)


def plan_difference(a: Sequence[Action], b: Sequence[Action], multiset: bool = False) -> int:
    """|A-B| + |B-A|: actions in one program but not the other, order ignored."""
    if multiset:
        ca, cb = Counter(map(action_key, a)), Counter(map(action_key, b))
        return sum((ca - cb).values()) + sum((cb - ca).values())
    sa, sb = set(map(action_key, a)), set(map(action_key, b))
    return len(sa - sb) + len(sb - sa)


def length_discrepancy(a: Sequence[Action], b: Sequence[Action]) -> int:
    return abs(len(a) - len(b))


def score_pair(domain: Domain, reference: Sequence[Action], candidate: Sequence[Action], initial_state=()) -> dict:
    """Every measure for one pair, with what the simulation filled in and skipped in each program.

    Free-text arguments are compared as equal (`erase_text`); the sequence functions above, called
    directly, compare arguments verbatim.
    """
    from cas.sim.measure import simulate_together

    reference, candidate = list(reference), list(candidate)
    ref_n = [erase_text(domain, a) for a in reference]
    cand_n = [erase_text(domain, a) for a in candidate]
    out: dict[str, Any] = {
        "plan_difference": plan_difference(ref_n, cand_n),
        "plan_difference_multiset": plan_difference(ref_n, cand_n, multiset=True),
        "levenshtein": levenshtein(ref_n, cand_n),
        "length_discrepancy": length_discrepancy(ref_n, cand_n),
        "final_state_similarity": None,
        "final_state_similarity_symmetric": None,
        "filled_in": [],
        "skipped": [],
    }
    try:
        ref, cand = simulate_together(domain, [reference, candidate], initial_state)
    except DomainError as exc:  # a domain without PDDL semantics: the other measures still hold
        out["final_state_error"] = str(exc)
        return out
    initial, ref_final, cand_final = (measured(domain, x) for x in (ref.initial, ref.final, cand.final))
    tag = lambda items, which: [{**item, "program": which} for item in items]  # noqa: E731
    out.update({
        "final_state_similarity": state_similarity(initial, ref_final, cand_final),
        "final_state_similarity_symmetric": state_similarity(initial, ref_final, cand_final, symmetric=True),
        "filled_in": tag(ref.filled_in, "reference") + tag(cand.filled_in, "candidate"),
        "skipped": tag(ref.skipped, "reference") + tag(cand.skipped, "candidate"),
        "reference_changes": _changes(initial, ref_final),
        "candidate_changes": _changes(initial, cand_final),
    })
    return out


def _changes(initial: frozenset, final: frozenset) -> dict:
    fmt = lambda facts: sorted(f"({' '.join(f)})" for f in facts)  # noqa: E731
    return {"added": fmt(final - initial), "removed": fmt(initial - final)}
