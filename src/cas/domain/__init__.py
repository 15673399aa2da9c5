"""A domain: the entities of one home or robot, its typed actions, their keywords and PDDL semantics.

Everything else (prompts, grammars, post-processing, the evaluator) is derived from a `Domain`.
"""

from cas.domain.model import ActionSchema, Domain, Entity, Example, Parameter

__all__ = ["ActionSchema", "Domain", "Entity", "Example", "Parameter"]
