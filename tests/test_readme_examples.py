"""The README's example translations are what the real embedded default prints, so the README stays true."""

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def readme_examples() -> list[tuple[str, list[str]]]:
    """(command, printed lines) for each `$ ./bin/cas translate "..."` of the README's text blocks."""
    examples: list[tuple[str, list[str]]] = []
    for block in re.findall(r"```text\n(.*?)```", README.read_text(encoding="utf-8"), re.S):
        for line in block.splitlines():
            match = re.match(r'\$ \./bin/cas translate "(.*)"$', line)
            if match:
                examples.append((match.group(1), []))
            elif examples and line.strip() and not line.startswith(("$", "cas: ")):
                examples[-1][1].append(line)
    return examples


def test_the_readme_has_its_three_examples():
    assert [len(lines) > 0 for _, lines in readme_examples()] == [True, True, True]


@pytest.mark.model
def test_the_readme_examples_are_what_the_default_prints():
    from cas.actions import format_sequence
    from cas.datasets.pools import pipeline_from_spec
    from cas.domain.load import load_domain

    pipeline = pipeline_from_spec(load_domain("home"), "default", use_cache=False)
    for command, printed in readme_examples():
        assert format_sequence(pipeline.translate(command).actions).splitlines() == printed, command
