; PDDL semantics of the `warehouse` example domain (warehouse.yaml): a mobile picking robot in a small
; warehouse. One action per domain action, same name, the same entity parameters in order (report's
; message, free text, has no PDDL action). Objects and the initial state come from warehouse.yaml.
; Written for the CAS project, MIT licence.
(define (domain warehouse)
  (:requirements :strips :typing :equality :existential-preconditions :conditional-effects)
  (:types zone item person - object)
  (:predicates
    (robot_at ?z - zone)              ; the robot is in zone ?z
    (handempty)                       ; the robot carries nothing
    (holding ?i - item)
    (stored ?i - item ?z - zone)      ; ?i stands in zone ?z
    (scanned ?i - item)
    (has ?p - person ?i - item)       ; ?i was handed to ?p
    (charged)
    ; static facts
    (works_in ?p - person ?z - zone)
    (charger ?z - zone))

  (:action move_to
    :parameters (?to - zone)
    :precondition (and)
    :effect (and (forall (?z - zone) (when (not (= ?z ?to)) (not (robot_at ?z)))) (robot_at ?to)))

  (:action pick
    :parameters (?i - item)
    :precondition (and (handempty) (exists (?z - zone) (and (stored ?i ?z) (robot_at ?z))))
    :effect (and (holding ?i) (not (handempty)) (forall (?z - zone) (not (stored ?i ?z)))))

  (:action place
    :parameters (?i - item ?z - zone)
    :precondition (and (holding ?i) (robot_at ?z))
    :effect (and (stored ?i ?z) (not (holding ?i)) (handempty)))

  (:action hand
    :parameters (?i - item ?p - person)
    :precondition (and (holding ?i) (exists (?z - zone) (and (works_in ?p ?z) (robot_at ?z))))
    :effect (and (has ?p ?i) (not (holding ?i)) (handempty)))

  (:action scan
    :parameters (?i - item)
    :precondition (or (holding ?i) (exists (?z - zone) (and (stored ?i ?z) (robot_at ?z))))
    :effect (scanned ?i))

  (:action charge
    :parameters ()
    :precondition (exists (?z - zone) (and (charger ?z) (robot_at ?z)))
    :effect (charged)))
