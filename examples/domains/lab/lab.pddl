; PDDL semantics of the `lab` example domain (lab.yaml): a mobile assistant robot in a biology lab.
; One action per domain action, same name, the same entity parameters in order (tell's message, free
; text, has no PDDL action: the state does not follow speech). Every step but go_to happens in the room
; of its thing. Objects and the initial state come from lab.yaml. Written for the CAS project, MIT licence.
(define (domain lab)
  (:requirements :strips :typing :equality :existential-preconditions :conditional-effects)
  (:types room item machine person - object)
  (:predicates
    (robot_at ?r - room)                 ; the robot is in room ?r
    (handempty)                          ; the robot holds nothing
    (holding ?i - item)
    (item_in ?i - item ?r - room)        ; ?i lies in room ?r
    (inside ?i - item ?m - machine)      ; ?i was put into machine ?m
    (has ?p - person ?i - item)          ; ?i was handed to ?p
    (running ?m - machine)
    ; static facts
    (machine_in ?m - machine ?r - room)
    (person_in ?p - person ?r - room))

  (:action go_to
    :parameters (?to - room)
    :precondition (and)
    :effect (and (forall (?r - room) (when (not (= ?r ?to)) (not (robot_at ?r)))) (robot_at ?to)))

  (:action pick
    :parameters (?i - item)
    :precondition (and (handempty) (exists (?r - room) (and (item_in ?i ?r) (robot_at ?r))))
    :effect (and (holding ?i) (not (handempty)) (forall (?r - room) (not (item_in ?i ?r)))))

  (:action put_in
    :parameters (?i - item ?m - machine)
    :precondition (and (holding ?i) (exists (?r - room) (and (machine_in ?m ?r) (robot_at ?r))))
    :effect (and (inside ?i ?m) (not (holding ?i)) (handempty)))

  (:action hand_over
    :parameters (?i - item ?p - person)
    :precondition (and (holding ?i) (exists (?r - room) (and (person_in ?p ?r) (robot_at ?r))))
    :effect (and (has ?p ?i) (not (holding ?i)) (handempty)))

  (:action start
    :parameters (?m - machine)
    :precondition (exists (?r - room) (and (machine_in ?m ?r) (robot_at ?r)))
    :effect (running ?m))

  (:action stop
    :parameters (?m - machine)
    :precondition (exists (?r - room) (and (machine_in ?m ?r) (robot_at ?r)))
    :effect (not (running ?m))))
