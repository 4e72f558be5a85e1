% =============================================================================
% pddl.lp -- the PDDL view of a planned instruction (tcar_asp/logic/pddl.py).
% Grounded after planning, only by the exporter: the facts of rules/domain.pddl
% at every step, the static facts of the relevant individuals, each task's goal.
%   pddl_fact(T, Name, Args)   fluent Name(Args) true at step T
%   pddl_static(Name, Args)    static fact
%   pddl_goal(K, Name, Args)   goal of task K
%   pddl_kept(K, T, Name, Args) at step T, what keeps a thing an earlier task left in a room there, or the
%                              state it set (planner.lp stay_put/2, a disjunction STRIPS has not: the
%                              exporter adds the facts of the step task K's plan ends at to its goal)
% =============================================================================

#program pddl.
pddl_value("on", s_on).  pddl_value("off", s_off).
pddl_value("open", s_open).  pddl_value("closed", s_closed).

fl(F) :- holds(F, _).
fl(G) :- goal(_, G).
pddl_of(at_robot(P), at_robot, (P,))               :- fl(at_robot(P)).
pddl_of(holds(O), holds, (O,))                     :- fl(holds(O)).
pddl_of(hasobject(H, O), hasobject, (H, O))        :- fl(hasobject(H, O)).
pddl_of(current_state(D, S), current_state, (D, C)) :- fl(current_state(D, S)), pddl_value(S, C).
pddl_of(done(K, X), K, (X,))                        :- fl(done(K, X)).

pddl_time(T) :- holds(_, T).
pddl_fact(T, N, A) :- holds(F, T), pddl_of(F, N, A).
pddl_fact(T, handempty, ()) :- pddl_time(T), not holding(T).
pddl_fact(T, accessible, (H,)) :- pddl_time(T), rel_place(H), support(H), not isa(H, openable).
pddl_fact(T, accessible, (H,)) :- pddl_time(T), rel_thing(H), isa(H, openable), holds(current_state(H, "open"), T).
pddl_fact(T, inaccessible, (H,)) :- pddl_time(T), rel_thing(H), isa(H, openable),
                                    not holds(current_state(H, "open"), T).
pddl_fact(T, not_on, (D,)) :- pddl_time(T), rel_thing(D), isa(D, device), not holds(current_state(D, "on"), T).

pddl_static(reach, (P, Q)) :- reach(P, Q).
pddl_static(is_object, (O,)) :- rel_obj(O).
pddl_static(is_support, (H,)) :- rel_place(H), support(H).
pddl_static(is_surface, (H,)) :- rel_place(H), surface(H).
pddl_static(is_person, (H,)) :- rel_place(H), isa(H, person).
pddl_static(is_openable, (D,)) :- rel_thing(D), isa(D, openable).
pddl_static(is_device, (D,)) :- rel_thing(D), isa(D, device).
pddl_static(is_target, (X,)) :- rel_target(X).
pddl_static(is_direction, (D,)) :- rel_direction(D).
pddl_static(is_heading, (D,)) :- rel_heading(D).

pddl_goal(K, N, A) :- goal(K, G), pddl_of(G, N, A).
% letting go of the one object held empties the hand
pddl_goal(K, handempty, ()) :- goal_not(K, holds(_)).

pddl_kept(K, T, hasobject, (H, O)) :- stay_put(K, object_in(O, R)), holds(hasobject(H, O), T), room_of(H, R).
pddl_kept(K, T, holds, (O,)) :- stay_put(K, object_in(O, R)), holds(holds(O), T), holds(at_robot(P), T),
                                room_of(P, R).
pddl_kept(K, T, at_robot, (P,)) :- stay_put(K, object_in(O, R)), holds(holds(O), T), holds(at_robot(P), T),
                                   room_of(P, R).
pddl_kept(K, T, N, A) :- stay_put(K, current_state(D, S)), holds(current_state(D, S), T),
                        pddl_of(current_state(D, S), N, A).

#show pddl_fact/3.
#show pddl_kept/4.
#show pddl_static/2.
#show pddl_goal/3.
