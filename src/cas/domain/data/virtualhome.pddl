; PDDL semantics of the `virtualhome` domain (virtualhome.yaml, generated from the VirtualHome
; ActivityPrograms vocabulary). Same action names and entity parameters as the domain; an action whose
; optional parameters are left out in a program changes nothing. Objects and the initial state come from
; the domain's entities and each program's `initstate` (through `pddl.fact_map` in virtualhome.yaml).
; Written for the CAS project, MIT licence. The semantics are deliberately coarse: where VirtualHome's own
; simulator tracks detailed physics, this tracks where the agent is, what it holds, what is open, on,
; plugged in, where things are put, what was cleaned or consumed, and which objects were used.
;
; Where the agent is: `robot_at` the object it went to (or the room), `agent_in` the room it is in, which
; is the room of what it went to (the room itself or the room the object is `location`ed in; the dataset
; loader derives a location for what is inside or on something located); walking to something whose room
; is unknown (a body part) keeps the room.
; Walking stands the agent up and ends what it faced; `find` ends what it faced and keeps it seated
; (VirtualHome's simulator finds only what is close to a seated agent). `grab` records what the object
; was on (or else inside) so that `put_obj_back` puts it back there, and lifts what was on or in it out
; of the scene with it (VirtualHome's rule: the water in a glass one picks up is no longer placed). Pouring a liquid that is not in a
; container (`liquid`: water) empties the hand; pouring from a bottle keeps the bottle in hand.
;
; "reach ?x": the agent is at ?x, at something ?x is inside or on, or in the room ?x is located in (at
; the room or anywhere in it: the simulator keeps the agent close to what it passed in the room).
(define (domain virtualhome)
  (:requirements :strips :typing :equality :negative-preconditions :disjunctive-preconditions
                 :quantified-preconditions :conditional-effects)
  (:types room - object)
  (:predicates
    (robot_at ?x - object) (agent_in ?r - room) (facing ?x - object) (holding ?x - object)
    (inside ?x - object ?y - object) (on ?x - object ?y - object) (location ?x - object ?r - room)
    (is_open ?x - object) (is_on ?x - object) (plugged ?x - object)
    (sitting_on ?x - object) (lying_on ?x - object) (asleep)
    (wearing ?x - object) (returned ?x - object) (dropped ?x - object)
    (grabbed_from_on ?x - object ?y - object) (grabbed_from_inside ?x - object ?y - object) (liquid ?x - object)
    (cleaned ?x - object) (consumed ?x - object) (used ?x - object)
    (folded ?x - object) (covered ?x - object) (wrapped ?x - object) (cut_up ?x - object) (broken ?x - object))

  (:action walk
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y))) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action run
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y))) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action enter
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y))) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action crawl
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y))) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action find
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action climb
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (robot_at ?y)))) (robot_at ?x) (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y))) (forall (?y - object) (not (facing ?y)))
             (forall (?r - room) (when (or (= ?x ?r) (location ?x ?r)) (agent_in ?r))) (forall (?r - room) (when (exists (?q - room) (or (= ?x ?q) (location ?x ?q))) (not (agent_in ?r))))))

  (:action leave
    :parameters (?x - object)
    :precondition (and)
    :effect (not (robot_at ?x)))

  (:action turn_to
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (facing ?y)))) (facing ?x)))

  (:action look_at
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (facing ?y)))) (facing ?x)))

  (:action point_at
    :parameters (?x - object)
    :precondition (and)
    :effect (and (forall (?y - object) (when (not (= ?y ?x)) (not (facing ?y)))) (facing ?x)))

  (:action grab
    :parameters (?x - object)
    :precondition (and (not (holding ?x)) (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r)))))
    :effect (and (holding ?x) (forall (?y - object) (not (inside ?x ?y))) (forall (?y - object) (not (on ?x ?y)))
             (forall (?y - object) (not (inside ?y ?x))) (forall (?y - object) (not (on ?y ?x)))
             (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))
             (forall (?y - object) (when (on ?x ?y) (grabbed_from_on ?x ?y)))
             (forall (?y - object) (when (and (inside ?x ?y) (not (exists (?z - object) (on ?x ?z)))) (grabbed_from_inside ?x ?y)))))

  (:action put_back
    :parameters (?x - object ?t - object)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (on ?x ?t) (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))))

  (:action put_in
    :parameters (?x - object ?t - object)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (inside ?x ?t) (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))))

  (:action put_obj_back
    :parameters (?x - object)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (returned ?x)
             (forall (?y - object) (when (grabbed_from_on ?x ?y) (on ?x ?y)))
             (forall (?y - object) (when (grabbed_from_inside ?x ?y) (inside ?x ?y)))
             (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))))

  (:action drop
    :parameters (?x - object)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (dropped ?x) (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))))

  (:action throw
    :parameters (?x - object)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (dropped ?x) (forall (?y - object) (not (grabbed_from_on ?x ?y))) (forall (?y - object) (not (grabbed_from_inside ?x ?y)))))

  (:action put_on
    :parameters (?x - object)
    :precondition (and)
    :effect (and (not (holding ?x)) (wearing ?x)))

  (:action put_off
    :parameters (?x - object)
    :precondition (and)
    :effect (not (wearing ?x)))

  (:action open
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (is_open ?x))

  (:action close
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (not (is_open ?x)))

  (:action switch_on
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (is_on ?x))

  (:action switch_off
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (not (is_on ?x)))

  (:action plug_in
    :parameters (?x - object)
    :precondition (and)
    :effect (plugged ?x))

  (:action plug_out
    :parameters (?x - object)
    :precondition (and)
    :effect (not (plugged ?x)))

  (:action sit
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (and (sitting_on ?x) (forall (?y - object) (not (lying_on ?y)))))

  (:action lie
    :parameters (?x - object)
    :precondition (or (robot_at ?x) (exists (?y - object) (and (robot_at ?y) (or (inside ?x ?y) (on ?x ?y)))) (exists (?r - room) (and (or (robot_at ?r) (agent_in ?r)) (location ?x ?r))))
    :effect (and (lying_on ?x) (forall (?y - object) (not (sitting_on ?y)))))

  (:action stand_up
    :parameters ()
    :precondition (and)
    :effect (and (forall (?y - object) (not (sitting_on ?y))) (forall (?y - object) (not (lying_on ?y)))))

  (:action sleep
    :parameters ()
    :precondition (and)
    :effect (asleep))

  (:action wake_up
    :parameters ()
    :precondition (and)
    :effect (not (asleep)))

  (:action wash
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action rinse
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action scrub
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action wipe
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action brush
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action vacuum
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action sweep
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action soak
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action flush
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action shave
    :parameters (?x - object)
    :precondition (and)
    :effect (cleaned ?x))

  (:action eat
    :parameters (?x - object)
    :precondition (and)
    :effect (consumed ?x))

  (:action drink
    :parameters (?x - object)
    :precondition (and)
    :effect (consumed ?x))

  (:action pour
    :parameters (?x - object ?t - object)
    :precondition (and)
    :effect (and (inside ?x ?t) (when (liquid ?x) (not (holding ?x)))))

  (:action fold
    :parameters (?x - object)
    :precondition (and)
    :effect (folded ?x))

  (:action unfold
    :parameters (?x - object)
    :precondition (and)
    :effect (not (folded ?x)))

  (:action cover
    :parameters (?x - object)
    :precondition (and)
    :effect (covered ?x))

  (:action uncover
    :parameters (?x - object)
    :precondition (and)
    :effect (not (covered ?x)))

  (:action wrap
    :parameters (?x - object)
    :precondition (and)
    :effect (wrapped ?x))

  (:action unwrap
    :parameters (?x - object)
    :precondition (and)
    :effect (not (wrapped ?x)))

  (:action cut
    :parameters (?x - object)
    :precondition (and)
    :effect (cut_up ?x))

  (:action break
    :parameters (?x - object)
    :precondition (and)
    :effect (broken ?x))

  (:action stir
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action shake
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action squeeze
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action spread
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action sew
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action push
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action pull
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action touch
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action type
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action dial
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action call
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action text
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action knock
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action play
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action read
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action write
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action watch
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action greet
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action talk
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action spit
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))

  (:action stretch
    :parameters (?x - object)
    :precondition (and)
    :effect (used ?x))
)
