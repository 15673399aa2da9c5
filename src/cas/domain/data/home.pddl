; PDDL semantics of the `home` domain (home.yaml): one action per domain action, same name, same
; entity parameters in the same order (free-text parameters such as say's speech are dropped).
; Types mirror home.yaml's type tree; objects and the initial state are generated from home.yaml
; (entities, and `pddl.init`) by cas.domain.pddl. Written for the CAS project, MIT licence.
;
; Undoing actions (close, deactivate) do not require the state they undo, so that a program that closes
; a door nobody opened gets no filled-in open first.
; "reach ?x" (used in several preconditions) reads: the robot is at ?x, or at the room ?x is in.
(define (domain home)
  (:requirements :strips :typing :equality :negative-preconditions :disjunctive-preconditions
                 :quantified-preconditions :conditional-effects)
  (:types room furniture appliance vehicle - location
          location item person story - object)
  (:predicates
    (robot_at ?x - object)                 ; the robot is at / next to ?x
    (item_at ?i - item ?l - location)      ; ?i lies at ?l
    (holding ?i - item)                    ; the robot holds ?i
    (has ?p - person ?i - item)            ; person ?p has ?i (delivered to them)
    (is_open ?x - object)
    (is_on ?x - object)
    (found ?x - object)                    ; the robot searched for and found ?x
    (informed ?p - person)                 ; the robot said something to ?p
    (announced ?r - room)                  ; the robot said something aloud in room ?r
    (asked ?p - person)                    ; the robot asked ?p something
    (told ?p - person ?s - story)          ; the robot told ?p the story ?s
    (story_told ?s - story)
    (cleaned ?x - location)
    ; static facts (never changed by an action; not part of the compared state)
    (in_room ?x - object ?r - room)
    (openable ?x - object)
    (switchable ?x - object))

  (:action move_to
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x)))

  (:action approach
    :parameters (?p - person)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?p)) (not (robot_at ?y)))) (robot_at ?p)))

  (:action find
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (found ?x)))

  (:action grab
    :parameters (?i - item)
    :precondition (and (not (holding ?i))
                       (exists (?l - location)
                         (and (item_at ?i ?l)
                              (or (not (openable ?l)) (is_open ?l))
                              (or (robot_at ?i) (robot_at ?l)
                                  (exists (?r - room) (and (in_room ?l ?r) (robot_at ?r)))))))
    :effect (and (holding ?i) (forall (?l - location) (not (item_at ?i ?l)))))

  (:action place
    :parameters (?i - item ?l - location)
    :precondition (and (holding ?i)
                       (or (not (openable ?l)) (is_open ?l))
                       (or (robot_at ?l) (exists (?r - room) (and (in_room ?l ?r) (robot_at ?r)))))
    :effect (and (not (holding ?i)) (item_at ?i ?l)))

  (:action deliver
    :parameters (?i - item ?x - object)
    :precondition (holding ?i)
    :effect (and (not (holding ?i))
                 (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x)
                 (forall (?l - location) (when (= ?x ?l) (item_at ?i ?l)))
                 (forall (?p - person) (when (= ?x ?p) (has ?p ?i)))))

  (:action receive
    :parameters (?i - item)
    :precondition (and (not (holding ?i))
                       (or (exists (?p - person) (and (robot_at ?p) (has ?p ?i)))   ; handed over by its holder
                           (exists (?l - location)                               ; or handed where it lies
                             (and (item_at ?i ?l)
                                  (or (not (openable ?l)) (is_open ?l))
                                  (or (robot_at ?i) (robot_at ?l)
                                      (exists (?r - room) (and (in_room ?l ?r) (robot_at ?r))))))))
    :effect (and (holding ?i)
                 (forall (?l - location) (not (item_at ?i ?l)))
                 (forall (?p - person) (not (has ?p ?i)))))

  (:action open
    :parameters (?x - object)
    :precondition (and (openable ?x) (not (is_open ?x))
                       (or (robot_at ?x) (exists (?r - room) (and (in_room ?x ?r) (robot_at ?r)))))
    :effect (is_open ?x))

  (:action close
    :parameters (?x - object)
    :precondition (and (openable ?x)
                       (or (robot_at ?x) (exists (?r - room) (and (in_room ?x ?r) (robot_at ?r)))))
    :effect (not (is_open ?x)))

  (:action activate
    :parameters (?x - object)
    :precondition (and (switchable ?x) (not (is_on ?x)))
    :effect (is_on ?x))

  (:action deactivate
    :parameters (?x - object)
    :precondition (switchable ?x)
    :effect (not (is_on ?x)))

  (:action say
    :parameters ()
    :precondition (and)
    :effect (and (forall (?p - person) (when (robot_at ?p) (informed ?p)))
                 (forall (?r - room) (when (robot_at ?r) (announced ?r)))))

  (:action ask
    :parameters ()
    :precondition (and)
    :effect (forall (?p - person) (when (robot_at ?p) (asked ?p))))

  (:action tell
    :parameters (?s - story)
    :precondition (and)
    :effect (and (story_told ?s) (forall (?p - person) (when (robot_at ?p) (told ?p ?s)))))

  (:action vacuum
    :parameters (?r - room)
    :precondition (robot_at ?r)
    :effect (cleaned ?r))

  (:action wipe
    :parameters (?f - furniture)
    :precondition (or (robot_at ?f) (exists (?r - room) (and (in_room ?f ?r) (robot_at ?r))))
    :effect (cleaned ?f))

  (:action wait
    :parameters ()
    :precondition (and)
    :effect (and)))
