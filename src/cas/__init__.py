"""CAS: natural-language commands to human-like robot action sequences.

The library API that the CLI, the web editor and the tests share:

    from cas import load_domain, get_llm, Pipeline
    pipeline = Pipeline(load_domain("home"), get_llm("default"))
    result = pipeline.translate("Find your roommate and tell them they have a phone call")
"""

from cas.actions import Action, Removal, format_sequence, parse_sequence
from cas.errors import CasError
from cas.version import __version__

__all__ = [
    "Action",
    "Removal",
    "CasError",
    "format_sequence",
    "parse_sequence",
    "load_domain",
    "get_llm",
    "Pipeline",
    "__version__",
]


def __getattr__(name: str):  # lazy: importing cas must not load a model or a planner
    if name == "load_domain":
        from cas.domain.load import load_domain

        return load_domain
    if name == "get_llm":
        from cas.llm.registry import get_llm

        return get_llm
    if name == "Pipeline":
        from cas.pipeline.pipeline import Pipeline

        return Pipeline
    raise AttributeError(name)
