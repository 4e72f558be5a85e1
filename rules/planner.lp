% =============================================================================
% planner.lp -- the goal test of incremental planning (clingo's incmode scheme).
% The driver plans task by task: it assumes current(K) for the task being planned
% (and the active/1 steps, query/1 of the horizon: every switch is assumed true or
% false at each solve), keeps the plan found for the earlier tasks (as assumptions)
% and raises the horizon t until the query(t) constraint can be met: each task's
% plan is the shortest one given the state the earlier tasks' plans led to.
% =============================================================================

#program base.
#external current(K) : task(K).
plan_task(K) :- act(K).
#show plan_task/1.

#program check(t).
#external query(t).
:- query(t), current(K), goal(K, G), not holds(G, t).
:- query(t), current(K), goal_not(K, G), holds(G, t).
% what an earlier task left in a room, or the state it set (world.lp stay_put/2), is still so when the current
% task's plan ends
:- query(t), current(K), stay_put(K, object_in(O, R)), not object_in(O, R, t).
:- query(t), current(K), stay_put(K, current_state(D, S)), not holds(current_state(D, S), t).
