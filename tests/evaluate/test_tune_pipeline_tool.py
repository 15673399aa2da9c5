"""tools/tune_pipeline.py rewrites its own table in docs/pipeline-settings.md and nothing else."""

from pathlib import Path

import pytest

from tests.tools import load_tool


def _tool():
    return load_tool("tune_pipeline")


def test_the_block_is_replaced_and_the_rest_of_the_document_kept(tmp_path):
    tool = _tool()
    doc = tmp_path / "settings.md"
    doc.write_text(f"# Title\n\nbefore\n{tool.BEGIN}\nold table\n{tool.END}\n\n## Candidates\n\nafter\n")
    text = tool.with_block(doc, "new table")
    assert text == f"# Title\n\nbefore\n{tool.BEGIN}\nnew table\n{tool.END}\n\n## Candidates\n\nafter\n"


def test_a_new_document_gets_a_title_and_a_document_without_the_block_is_refused(tmp_path):
    tool = _tool()
    assert tool.with_block(tmp_path / "new.md", "t").startswith(f"# Pipeline settings, measured\n\n{tool.BEGIN}\nt\n")
    doc = tmp_path / "other.md"
    doc.write_text("# Someone's notes\n")
    with pytest.raises(SystemExit, match="no <!-- tune-pipeline -->"):
        tool.with_block(doc, "t")


def test_the_shipped_document_has_the_block():
    doc = Path(__file__).resolve().parents[2] / "docs" / "pipeline-settings.md"
    tool = _tool()
    text = doc.read_text(encoding="utf-8")
    assert text.count(tool.BEGIN) == 1 and text.index(tool.BEGIN) < text.index(tool.END) < text.index("## Candidates")
