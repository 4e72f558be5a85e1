% =============================================================================
% domain.lp -- the robot: its places, primitive actions, preconditions, effects
% and inertia.  Multi-shot parts as in clingo's incmode examples:
%   base     static knowledge and the initial state holds(F, 0)
%   step(t)  one action at step t and its effects
%   check(t) (planner.lp) the goal of the current task at step t
%
% Fluents (the paper's names, with _ for -):
%   at_robot(P)            the robot is next to place P (near_device(D) is at_robot(D))
%   holds(O)               the robot has object O in its one hand
%   hasobject(H, O)        object O is on/in furniture H or in person H's hand
%   current_state(D, S)    device/openable D is "on"/"off"/"open"/"closed"
%   done(Kind, X)          an observation or behaviour was carried out, or a move in a
%                          direction X ("go forward": done(moved, "forward")) (markers;
%                          not written back to the world)
% Every action has a twin in rules/domain.pddl; tests/logic/test_pddl.py keeps
% them giving plans of the same length.
% =============================================================================

#program base.

% The vocabulary's subclass axioms, in case the world file does not carry them.
isa(E, furniture) :- isa(E, container).
isa(E, openable)  :- isa(E, container).
isa(E, person)    :- isa(E, speaker).

% The states each kind of thing can be in (the vocabulary's tcar:state): what "what is open?" asks of
% (report.lp every_state/2).
state_class("open", openable). state_class("closed", openable).
state_class("on", device).     state_class("off", device).

% Places the robot can be next to.
place(P) :- isa(P, room).
place(P) :- isa(P, furniture).
place(P) :- isa(P, device), not isa(P, object).
place(P) :- isa(P, openable), not isa(P, object).
place(P) :- isa(P, person).

% Holders: where an object can be, besides the robot's hand.  Objects are put
% on furniture or down in a room; a person is handed them.
surface(H) :- isa(H, furniture).
surface(H) :- isa(H, room).
support(H) :- surface(H).
support(H) :- isa(H, person).

% The room of a place; a person is in the room they are in, or by the place they are at.
room_of(R, R) :- isa(R, room).
room_of(P, R) :- in_room(P, R), place(P), not isa(P, room).
room_of(H, R) :- isa(H, person), not in_room(H, _), person_at(H, P), P != H, in_room(P, R).
room_of(H, R) :- isa(H, person), not in_room(H, _), person_at(H, R), isa(R, room).

% Rooms the robot moves between: tcar:connectedTo, or all rooms if no room is connected.
some_connection :- connected(_, _).
link(R1, R2) :- connected(R1, R2).
link(R1, R2) :- isa(R1, room), isa(R2, room), R1 != R2, not some_connection.

% One move goes to a place in the same room or in a linked room (rooms on the way
% are places too: kitchen table -> hallway -> sofa).  Only relevant places (world.lp).
reach(P, Q) :- rel_place(P), rel_place(Q), P != Q, room_of(P, R), room_of(Q, R).
reach(P, Q) :- rel_place(P), rel_place(Q), room_of(P, R1), room_of(Q, R2), link(R1, R2).
% The robot may start next to something outside every room (a place no room knows).
reach(P, Q) :- init_state(at_robot(P)), not room_of(P, _), rel_place(Q), P != Q.

% Openables must be open before the robot picks from or puts into them.
closed_at(H, 0) :- isa(H, openable), rel_place(H), not holds(current_state(H, "open"), 0).

% ---- the actions over relevant individuals (rel_* come from world.lp) ----
action(move(P))        :- rel_place(P).
action(pick(O, H))     :- rel_obj(O), rel_place(H), support(H).
action(put(O, H))      :- rel_obj(O), rel_place(H), surface(H).
action(hand(O, H))     :- rel_obj(O), rel_place(H), isa(H, person).
% things one opens or switches: places, and objects (a bottle, a laptop) the robot is near
rel_thing(X) :- rel_place(X).
rel_thing(X) :- rel_obj(X).
action(open(D))        :- rel_thing(D), isa(D, openable).
action(close(D))       :- rel_thing(D), isa(D, openable).
action(switch_on(D))   :- rel_thing(D), isa(D, device).
action(switch_off(D))  :- rel_thing(D), isa(D, device).
action(find(X))        :- rel_target(X).
action(look_at(X))     :- rel_target(X).
action(inspect(X))     :- rel_target(X).
action(follow(H))      :- rel_place(H), isa(H, person).
action(turn(D))        :- rel_direction(D).
action(go(D))          :- rel_heading(D).

holds(F, 0) :- init_state(F), rel_fluent(F).
holding(0) :- holds(holds(_), 0).

% Near X: next to it, next to what holds it, or holding it.
near(X, T) :- holds(at_robot(X), T).
near(X, T) :- holds(at_robot(H), T), holds(hasobject(H, X), T).
near(X, T) :- holds(holds(X), T).

#program step(t).
% The driver grounds steps in chunks and activates those up to the horizon tried:
% one action at each active step, none after.
#external active(t).
{ occurs(A, t) : action(A) } 1.
acted(t) :- occurs(_, t).
:- active(t), not acted(t).
:- occurs(_, t), not active(t).

% ---- preconditions (on the state at t-1) ----
poss(move(P), t)       :- action(move(P)), holds(at_robot(Q), t-1), reach(Q, P).
poss(pick(O, H), t)    :- action(pick(O, H)), holds(at_robot(H), t-1), holds(hasobject(H, O), t-1),
                          not holding(t-1), not closed_at(H, t-1).
poss(put(O, H), t)     :- action(put(O, H)), holds(at_robot(H), t-1), holds(holds(O), t-1),
                          not closed_at(H, t-1).
poss(hand(O, H), t)    :- action(hand(O, H)), holds(at_robot(H), t-1), holds(holds(O), t-1).
poss(open(D), t)       :- action(open(D)), near(D, t-1), not holds(current_state(D, "open"), t-1).
poss(close(D), t)      :- action(close(D)), near(D, t-1), holds(current_state(D, "open"), t-1).
poss(switch_on(D), t)  :- action(switch_on(D)), near(D, t-1), not holds(current_state(D, "on"), t-1).
poss(switch_off(D), t) :- action(switch_off(D)), near(D, t-1), holds(current_state(D, "on"), t-1).
poss(find(X), t)       :- action(find(X)), near(X, t-1).
poss(look_at(X), t)    :- action(look_at(X)), near(X, t-1).
poss(inspect(X), t)    :- action(inspect(X)), near(X, t-1).
poss(follow(H), t)     :- action(follow(H)), holds(at_robot(H), t-1).
poss(turn(D), t)       :- action(turn(D)).
poss(go(D), t)         :- action(go(D)).
:- occurs(A, t), not poss(A, t).

% ---- effects ----
holds(at_robot(P), t)             :- occurs(move(P), t).
holds(holds(O), t)                :- occurs(pick(O, _), t).
holds(hasobject(H, O), t)         :- occurs(put(O, H), t).
holds(hasobject(H, O), t)         :- occurs(hand(O, H), t).
holds(current_state(D, "open"), t)   :- occurs(open(D), t).
holds(current_state(D, "closed"), t) :- occurs(close(D), t).
holds(current_state(D, "on"), t)     :- occurs(switch_on(D), t).
holds(current_state(D, "off"), t)    :- occurs(switch_off(D), t).
holds(done(found, X), t)          :- occurs(find(X), t).
holds(done(seen, X), t)           :- occurs(look_at(X), t).
holds(done(inspected, X), t)      :- occurs(inspect(X), t).
holds(done(following, H), t)      :- occurs(follow(H), t).
holds(done(turned, D), t)         :- occurs(turn(D), t).
holds(done(moved, D), t)          :- occurs(go(D), t).

% What an action makes false (functional laws: one place, one holder, one state).
ends(at_robot(Q), t)          :- occurs(move(_), t), holds(at_robot(Q), t-1).
ends(hasobject(H, O), t)      :- occurs(pick(O, H), t).
ends(holds(O), t)             :- occurs(put(O, _), t).
ends(holds(O), t)             :- occurs(hand(O, _), t).
ends(current_state(D, S), t)  :- occurs(open(D), t), holds(current_state(D, S), t-1).
ends(current_state(D, S), t)  :- occurs(close(D), t), holds(current_state(D, S), t-1).
ends(current_state(D, S), t)  :- occurs(switch_on(D), t), holds(current_state(D, S), t-1).
ends(current_state(D, S), t)  :- occurs(switch_off(D), t), holds(current_state(D, S), t-1).

% Inertia.
holds(F, t) :- holds(F, t-1), not ends(F, t).

holding(t) :- holds(holds(_), t).
closed_at(H, t) :- isa(H, openable), rel_place(H), not holds(current_state(H, "open"), t).
near(X, t) :- holds(at_robot(X), t).
near(X, t) :- holds(at_robot(H), t), holds(hasobject(H, X), t).
near(X, t) :- holds(holds(X), t).

% Which room an object is in, on a holder there or in the robot's hand (derived, not inert: planner.lp stay_put/2).
object_in(O, R, t) :- holds(hasobject(H, O), t), rel_obj(O), room_of(H, R).
object_in(O, R, t) :- holds(holds(O), t), holds(at_robot(P), t), room_of(P, R).

% The state after each step, for the driver (markers are not world state).
marker(done(K, X), t) :- holds(done(K, X), t).
#show occurs/2.
#show state(F, t) : holds(F, t), not marker(F, t).
