"""The summarization step through the real embedded model (temperature 0 reproduces the stored text)."""

import pytest

from cas.datasets.home_reference import read_generated, read_sequences
from cas.datasets.summarize import clean_summary, summarize, task_for


def test_clean_summary():
    assert clean_summary('\n1. "Find your roommate."\nmore') == "Find your roommate."
    assert clean_summary("  \n ") == ""


@pytest.mark.model
def test_stored_summary_is_what_the_default_model_says_at_temperature_0(tmp_path):
    from cas.llm.registry import get_llm

    stored = read_generated()["summaries"]
    seq = next(s for s in read_sequences() if s["id"] == "declutter-2")
    llm = get_llm(stored[seq["id"]]["spec"], use_cache=False)
    if llm.model_id != stored[seq["id"]]["model"]:
        pytest.fail(f"the default model changed ({llm.model_id}); rerun tools/summarize_home_reference.py")
    text, provenance = summarize(task_for(seq["category"]), seq["descriptions"], llm)
    assert provenance["generated"] is True and provenance["model"] == llm.model_id
    assert text == stored[seq["id"]]["text"]
