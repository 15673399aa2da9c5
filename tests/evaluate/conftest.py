import pytest

from cas.domain.load import parse_domain

TINY_PDDL = """
(define (domain tiny)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types room item - object)
  (:predicates (robot_at ?x - object) (item_at ?i - item ?r - room) (holding ?i - item) (is_open ?r - room))
  (:action go :parameters (?x - room) :precondition (and)
    :effect (and (forall (?y - room) (not (robot_at ?y))) (robot_at ?x)))
  (:action open :parameters (?r - room) :precondition (robot_at ?r) :effect (is_open ?r))
  (:action grab :parameters (?i - item)
    :precondition (and (not (holding ?i)) (exists (?r - room) (and (item_at ?i ?r) (robot_at ?r) (is_open ?r))))
    :effect (and (holding ?i) (forall (?r - room) (not (item_at ?i ?r)))))
  (:action drop :parameters (?i - item ?r - room) :precondition (and (holding ?i) (robot_at ?r))
    :effect (and (not (holding ?i)) (item_at ?i ?r))))
"""

TINY_YAML = """
name: tiny
types: {room: null, item: null}
entities:
  room: [hall, pantry, attic]
  item: [cookie, ghost]
actions:
  go: {params: [{name: to, types: [room]}]}
  open: {params: [{name: room, types: [room]}]}
  grab: {params: [{name: thing, types: [item]}]}
  drop: {params: [{name: thing, types: [item]}, {name: room, types: [room]}]}
  say: {params: [{name: words, types: [text]}]}
pddl:
  text: |
%s
  init: [robot_at hall, item_at cookie pantry]
""" % "\n".join("    " + line for line in TINY_PDDL.strip().splitlines())


@pytest.fixture(scope="session")
def tiny():
    return parse_domain(TINY_YAML)


@pytest.fixture(scope="session")
def home():
    from cas.domain.load import load_domain

    return load_domain("home")
