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
plan_task(K) :- act(K), not done_before(K).
% (a task an earlier stage of the solve planned, the driver's done_before/1, is done: the world given is the one it
% left, where a question said after it is asked: report.lp asked_later/1)
#show plan_task/1.
% what a task the speaker said not to do would bring about (world.lp declined/1), all of it, no plan brings about:
% "don't open the fridge, just bring me the milk" is no plan that opens it; "take the mug but don't bring it to
% the kitchen" may take it, not leave it there. The driver plans once more without this (obeying false) only to
% tell that the prohibition is what stops the plan.
#external obeying.
forbidden(K, G) :- declined(K), chosen(K, F), goal(K, F, G).
forbidden_not(K, G) :- declined(K), chosen(K, F), goal_not(K, F, G).
said_not(K) :- forbidden(K, _).
said_not(K) :- forbidden_not(K, _).
#show said_not/1.

#program check(t).
#external query(t).
:- query(t), current(K), goal(K, G), not holds(G, t).
:- query(t), current(K), goal_not(K, G), holds(G, t).
% what an earlier task left in a room, or the state it set (world.lp stay_put/2), is still so when the current
% task's plan ends
:- query(t), current(K), stay_put(K, object_in(O, R)), not object_in(O, R, t).
:- query(t), current(K), stay_put(K, current_state(D, S)), not holds(current_state(D, S), t).
% (what is so already may stay so: only a step that brings it about is forbidden)
brought_about(K, t) :- said_not(K), holds(G, t) : forbidden(K, G); not holds(G, t) : forbidden_not(K, G).
:- obeying, brought_about(K, t), not brought_about(K, t - 1), t > 0.
