"""An office domain written by the tests that need a domain other than the shipped home: numbered
visitors, lights in rooms (by an initial fact and by a name prefix), a head noun no alias claims."""

from pathlib import Path

from cas.domain.load import load_domain

OFFICE = """\
name: office
types: {room: null, fixture: null, item: null, person: null}
entities:
  room: [lab, office, hall]
  fixture:
    - {name: office_light, aliases: [light, lights]}
    - ceiling_light
    - hall_light
    - table
    - coffee_table
    - lab_shelf
    - hall_shelf
  item: [blue_folder, stapler]
  person:
    - {name: visitor_1, aliases: [visitor, guest]}
    - visitor_2
    - visitor_3
actions:
  switch_on: {params: [{name: thing, types: [fixture]}], keywords: [switch on, turn on]}
  greet: {params: [{name: who, types: [person]}], keywords: [greet, welcome]}
  bring: {params: [{name: what, types: [item]}], keywords: [bring]}
  go_to: {params: [{name: where, types: [room]}], keywords: [go to]}
  say: {params: [{name: speech, types: [text]}], keywords: [say, tell]}
  take_to: {params: [{name: what, types: [item]}, {name: where, types: [room]}], keywords: [take]}
pddl:
  domain: office.pddl
  init:
    - in_room office_light office
    - in_room ceiling_light lab
    - in_room coffee_table lab
"""

OFFICE_PDDL = """\
(define (domain office)
  (:requirements :strips :typing)
  (:types room fixture item person - object)
  (:predicates (in_room ?f - fixture ?r - room) (on ?f - fixture) (greeted ?p - person) (have ?i - item)
               (at ?r - room))
  (:action switch_on :parameters (?f - fixture) :precondition (not (on ?f)) :effect (on ?f))
  (:action greet :parameters (?p - person) :precondition (not (greeted ?p)) :effect (greeted ?p))
  (:action bring :parameters (?i - item) :precondition (not (have ?i)) :effect (have ?i))
  (:action go_to :parameters (?r - room) :precondition (not (at ?r)) :effect (at ?r))
  (:action take_to :parameters (?i - item ?r - room) :precondition (have ?i) :effect (not (have ?i))))
"""


def write_office(folder: Path):
    """The office domain written to `folder` and loaded."""
    (folder / "office.yaml").write_text(OFFICE, encoding="utf-8")
    (folder / "office.pddl").write_text(OFFICE_PDDL, encoding="utf-8")
    return load_domain(str(folder / "office.yaml"))
