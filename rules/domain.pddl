; The robot's actions in PDDL: the twin of rules/domain.lp, for PDDL planners and
; plan validation.  tests/logic/test_pddl.py checks that both give plans of the
; same length on sample problems, and replays clingo's plans against these effects.
; An action whose ASP twin takes fewer arguments is named ASPNAME or ASPNAME__VARIANT;
; the ASP arguments are, in order, a subsequence of the PDDL parameters.
; Helper fluents that ASP derives instead of storing: handempty (no holds),
; accessible/inaccessible (an openable is open or not), not_on (a device is not on).
; Opening and switching, like finding, need the robot near the thing: next to it
; (__here), next to what it is on (__at) or holding it (__held).
(define (domain tcar-home)
  (:requirements :strips)
  (:constants s_on s_off s_open s_closed)
  (:predicates
    (at_robot ?p) (holds ?o) (hasobject ?h ?o) (current_state ?d ?s)
    (handempty) (accessible ?h) (inaccessible ?h) (not_on ?d)
    (found ?x) (seen ?x) (inspected ?x) (following ?x) (turned ?d) (moved ?d)
    (reach ?p ?q) (is_object ?o) (is_support ?h) (is_surface ?h) (is_person ?h)
    (is_openable ?d) (is_device ?d) (is_target ?x) (is_direction ?d) (is_heading ?d))

  (:action move
    :parameters (?from ?to)
    :precondition (and (at_robot ?from) (reach ?from ?to))
    :effect (and (at_robot ?to) (not (at_robot ?from))))

  (:action pick
    :parameters (?o ?h)
    :precondition (and (is_object ?o) (is_support ?h) (at_robot ?h) (hasobject ?h ?o) (handempty) (accessible ?h))
    :effect (and (holds ?o) (not (hasobject ?h ?o)) (not (handempty))))

  (:action put
    :parameters (?o ?h)
    :precondition (and (is_object ?o) (is_surface ?h) (at_robot ?h) (holds ?o) (accessible ?h))
    :effect (and (hasobject ?h ?o) (not (holds ?o)) (handempty)))

  (:action hand
    :parameters (?o ?h)
    :precondition (and (is_object ?o) (is_person ?h) (at_robot ?h) (holds ?o))
    :effect (and (hasobject ?h ?o) (not (holds ?o)) (handempty)))

  (:action open__here
    :parameters (?d)
    :precondition (and (is_openable ?d) (at_robot ?d) (inaccessible ?d))
    :effect (and (accessible ?d) (not (inaccessible ?d))
                 (current_state ?d s_open) (not (current_state ?d s_closed))))
  (:action open__at
    :parameters (?d ?h)
    :precondition (and (is_openable ?d) (at_robot ?h) (hasobject ?h ?d) (inaccessible ?d))
    :effect (and (accessible ?d) (not (inaccessible ?d))
                 (current_state ?d s_open) (not (current_state ?d s_closed))))
  (:action open__held
    :parameters (?d)
    :precondition (and (is_openable ?d) (holds ?d) (inaccessible ?d))
    :effect (and (accessible ?d) (not (inaccessible ?d))
                 (current_state ?d s_open) (not (current_state ?d s_closed))))

  (:action close__here
    :parameters (?d)
    :precondition (and (is_openable ?d) (at_robot ?d) (accessible ?d))
    :effect (and (inaccessible ?d) (not (accessible ?d))
                 (current_state ?d s_closed) (not (current_state ?d s_open))))
  (:action close__at
    :parameters (?d ?h)
    :precondition (and (is_openable ?d) (at_robot ?h) (hasobject ?h ?d) (accessible ?d))
    :effect (and (inaccessible ?d) (not (accessible ?d))
                 (current_state ?d s_closed) (not (current_state ?d s_open))))
  (:action close__held
    :parameters (?d)
    :precondition (and (is_openable ?d) (holds ?d) (accessible ?d))
    :effect (and (inaccessible ?d) (not (accessible ?d))
                 (current_state ?d s_closed) (not (current_state ?d s_open))))

  (:action switch_on__here
    :parameters (?d)
    :precondition (and (is_device ?d) (at_robot ?d) (not_on ?d))
    :effect (and (current_state ?d s_on) (not (current_state ?d s_off)) (not (not_on ?d))))
  (:action switch_on__at
    :parameters (?d ?h)
    :precondition (and (is_device ?d) (at_robot ?h) (hasobject ?h ?d) (not_on ?d))
    :effect (and (current_state ?d s_on) (not (current_state ?d s_off)) (not (not_on ?d))))
  (:action switch_on__held
    :parameters (?d)
    :precondition (and (is_device ?d) (holds ?d) (not_on ?d))
    :effect (and (current_state ?d s_on) (not (current_state ?d s_off)) (not (not_on ?d))))

  (:action switch_off__here
    :parameters (?d)
    :precondition (and (is_device ?d) (at_robot ?d) (current_state ?d s_on))
    :effect (and (current_state ?d s_off) (not (current_state ?d s_on)) (not_on ?d)))
  (:action switch_off__at
    :parameters (?d ?h)
    :precondition (and (is_device ?d) (at_robot ?h) (hasobject ?h ?d) (current_state ?d s_on))
    :effect (and (current_state ?d s_off) (not (current_state ?d s_on)) (not_on ?d)))
  (:action switch_off__held
    :parameters (?d)
    :precondition (and (is_device ?d) (holds ?d) (current_state ?d s_on))
    :effect (and (current_state ?d s_off) (not (current_state ?d s_on)) (not_on ?d)))

  (:action find__here
    :parameters (?x)
    :precondition (and (is_target ?x) (at_robot ?x))
    :effect (found ?x))
  (:action find__at
    :parameters (?x ?h)
    :precondition (and (is_target ?x) (at_robot ?h) (hasobject ?h ?x))
    :effect (found ?x))
  (:action find__held
    :parameters (?x)
    :precondition (and (is_target ?x) (holds ?x))
    :effect (found ?x))

  (:action look_at__here
    :parameters (?x)
    :precondition (and (is_target ?x) (at_robot ?x))
    :effect (seen ?x))
  (:action look_at__at
    :parameters (?x ?h)
    :precondition (and (is_target ?x) (at_robot ?h) (hasobject ?h ?x))
    :effect (seen ?x))
  (:action look_at__held
    :parameters (?x)
    :precondition (and (is_target ?x) (holds ?x))
    :effect (seen ?x))

  (:action inspect__here
    :parameters (?x)
    :precondition (and (is_target ?x) (at_robot ?x))
    :effect (inspected ?x))
  (:action inspect__at
    :parameters (?x ?h)
    :precondition (and (is_target ?x) (at_robot ?h) (hasobject ?h ?x))
    :effect (inspected ?x))
  (:action inspect__held
    :parameters (?x)
    :precondition (and (is_target ?x) (holds ?x))
    :effect (inspected ?x))

  (:action follow
    :parameters (?h)
    :precondition (and (is_person ?h) (at_robot ?h))
    :effect (following ?h))

  (:action turn
    :parameters (?d)
    :precondition (is_direction ?d)
    :effect (turned ?d))

  (:action go
    :parameters (?d)
    :precondition (is_heading ?d)
    :effect (moved ?d))
)
