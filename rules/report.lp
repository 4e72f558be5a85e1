% =============================================================================
% report.lp -- what the robot says: the status, the pending question, the
% explanation of an infeasible or not understood request, notes (Algorithm 1
% corrections, inferred arguments) and answers to informational requests.
% Messages are keys with arguments; the wording is in frames/questions.toml
% ([explanations], [notes], [answers], [missing], [which], [names]).
% Arguments: e(IRI) an individual (named as [names] says), w("words") words,
% frame(F) a task type, reason(F) the catalogue's reason for an unsupported frame.
% =============================================================================

#program base.

% ---- problems of the chosen readings ----
problem(K, no_such, (w(W),))       :- chosen(K, F), error(K, F, no_such(S)), told_head(K, F, S, W),
                                      not property_asked(K, F, S, _).
% ... but asked for after a query word, of something named, a word naming nothing is a property the world has
% no word for ("what color is the mug": "I do not know the color of the mug.", not "There is no color ...")
property_asked(K, F, S, W) :- chosen(K, F), frame_kind(F, informational), error(K, F, no_such(S)),
                              fills(K, F, S, Role), arg_at(K, Role, P), said(P, 1, Q), query_word(Q),
                              told_head(K, F, S, W), val(K, F, S2, _), S2 != S.
problem(K, property, (w(W), e(E))) :- property_asked(K, F, S, W), E = #min { E2 : val(K, F, S2, E2), S2 != S },
                                      not dimension_told(K).
% ... unless it is a dimension of the qualities names say (language.lp dimension_word/2) and the thing's name says
% one ("what colour is the red mug?": "The red mug is red.")
dimension_said(K, E, Q) :- property_asked(K, F, S, W), dimension_word(W, D), val(K, F, S2, E), S2 != S,
                           label_word(E, Q), quality_word(Q, D).
dimension_told(K) :- dimension_said(K, _, _).
answer(K, in_state_which, (e(E), w(Q))) :- dimension_said(K, E, Q).
% ... and a quality said of a thing that the world keeps no word for (world.lp untold_state/5: "is the milk cold":
% "I do not know whether the milk is cold."), the thing as said, whichever of those its words fit is meant
untold_asked(K, T, W) :- chosen(K, F), untold_state(K, F, _, W, T).
problem(K, untold_state, (w(T), w(W))) :- untold_asked(K, T, W), not untold_of(K, _, W).
% ... of a pronoun, what it stands for ("is it cold", after "bring me the coke": "I do not know whether the coke is
% cold.", where it said where the coke is)
untold_of(K, E, W) :- chosen(K, F), untold_state(K, F, S, W, _), pron(K, F, S, _), chosen_value(K, S, E).
problem(K, untold_state, (e(E), w(W))) :- untold_of(K, E, W).
% the head as the person said it ("there are no scissors"), not its lemma, where the words have it
said_head(K, F, S, W) :- slot_head(K, F, S, W), not slot_lemma_gram(K, F, S, W).
told_head(K, F, S, W) :- said_head(K, F, S, _), W = #min { W2 : said_head(K, F, S, W2) }.
told_head(K, F, S, W) :- main_head(K, F, S, W), not said_head(K, F, S, _).
problem(K, Key, (e(E), w(W)))      :- chosen(K, F), error(K, F, wrong_kind(S, E)), kind_key(K, F, S, Key),
                                      kind_word(K, F, S, W), not person_kind(K, F, S).
kind_key(K, F, S, Key) :- error(K, F, wrong_kind(S, _)), kind_message(F, S, Key), not inside_goal(K, F, S).
% ... a goal said as inside what cannot hold things is said so ("put the book in the oven": "I cannot put things in
% the oven.", language.lp inside_marker/1)
inside_goal(K, F, S) :- error(K, F, wrong_kind(S, _)), kind_message(F, S, not_support), slot_led_by(K, F, S, M),
                        inside_marker(M).
kind_key(K, F, S, not_inside) :- inside_goal(K, F, S).
% ... but a person is no kind of thing: "Alice is a person; I can only pick up objects.", not "An alice ..."
person_kind(K, F, S) :- error(K, F, wrong_kind(S, E)), kind_message(F, S, not_graspable), isa(E, person).
problem(K, a_person, (e(E),)) :- chosen(K, F), error(K, F, wrong_kind(S, E)), person_kind(K, F, S).
problem(K, wrong_kind, (e(E), w(W), frame(F))) :- chosen(K, F), error(K, F, wrong_kind(S, E)),
                                      not kind_message(F, S, _), kind_word(K, F, S, W).
% "a table cannot be grasped": the word said, or for a pronoun a name of what it refers to
kind_word(K, F, S, W) :- error(K, F, wrong_kind(S, _)), lexical(K, F, S), main_head(K, F, S, W),
                         not portal_side(K, F, S).
% (of a portal said after the thing's name, the thing: "An oven cannot be opened or closed.", world.lp portal_of/4)
kind_word(K, F, S, W) :- error(K, F, wrong_kind(S, E)), portal_of(K, F, S, E),
                         W = #min { L : slot_ngram(K, F, S, L, _, 0), label(E, L) }.
kind_word(K, F, S, W) :- error(K, F, wrong_kind(S, E)), not lexical(K, F, S), name(E, _), W = #min { L : name(E, L) }.
kind_word(K, F, S, W) :- error(K, F, wrong_kind(S, E)), not lexical(K, F, S), not name(E, _), W = #min { L : label(E, L) }.
problem(K, unsupported, (frame(F), reason(F))) :- chosen(K, F), error(K, F, unsupported).
problem(K, unlocated, (e(O),)) :- act(K), goal(K, G), mentions(G, O), isa(O, object),
                                  not init_state(hasobject(_, O)), not init_state(holds(O)).
problem(K, static_conflict, (e(O),)) :- static_conflict(O), task(K), K = #min { K2 : assumed(K2, _) }.
% a world with no robot (CONTRACT.md: one per world) has no one to act: said of the first task to act, not as
% "I found no plan within the horizon"; what is asked about is still answered
some_robot :- isa(_, robot).
problem(K, no_robot, ()) :- act(K), not some_robot, K = #min { K2 : act(K2) }.
% ... none of a task the speaker said not to do (world.lp negated/1): "do not bring me the umbrella" is no
% reason to refuse
open_problem(K, Key, Args) :- problem(K, Key, Args), not negated(K), not done_before(K).
% (nor of one done already, the driver's done_before/1: the world given is the one it left)
unknown(K) :- chosen(K, F), not known(F).
unknown(K) :- task(K), not chosen(K, _).

kind_message(F, theme, not_graspable)    :- slot_ok(F, theme, object).
kind_message(F, device, not_device)      :- slot(F, device).
kind_message(F, container, not_openable) :- slot(F, container).
kind_message(F, cotheme, not_person)     :- slot(F, cotheme).
kind_message("Giving", recipient, not_person).
kind_message("Placing", goal, not_support).
kind_message("Releasing", goal, not_support).

% ---- questions: a missing required slot, or a referent matching several individuals ----
ask_role(K, F, S, Role) :- missing(K, F, S), slot_role(F, S, Role, P),
                           P = #min { P2 : slot_role(F, S, _, P2) }.
asking(K, missing, Role) :- chosen(K, F), ask_role(K, F, S, Role), not negated(K).
asking(K, which, Role) :- chosen(K, F), ambiguous(K, F, S), fills(K, F, S, Role), not negated(K).
candidate(K, Role, E) :- chosen(K, F), ambiguous(K, F, S), fills(K, F, S, Role), cand(K, F, S, E).
% several named by words no argument took (world.lp loose_several/3): asked of the slot's first role
loose_which(K, F, S, Role) :- chosen(K, F), loose_several(K, F, S), slot_role(F, S, Role, P),
                              P = #min { P2 : slot_role(F, S, _, P2) }.
asking(K, which, Role) :- loose_which(K, _, _, Role), not negated(K).
candidate(K, Role, E) :- loose_which(K, F, S, Role), loose_fit(K, F, S, E).
% a slot whose words mean every individual they fit (world.lp every/3): the task once for each of them, as
% the driver copies it (solver.py) and solves again, each copy's slot settled as a which-answer would be
each_of(K, Role, E) :- chosen(K, F), every(K, F, S), fills(K, F, S, Role), meant(K, F, S, E),
                       not asked_which(K, F, S), not one_to_hold(K, F, S).
% ... and each place an indefinite thing's words name inside them, where they name several ("is there anything on
% the table", three tables: world.lp inner_place/4), answered in turn as "what is on the table" is
each_of(K, Role, H) :- chosen(K, F), inner_place(K, F, S, H), #count { H2 : inner_place(K, F, S, H2) } > 1,
                       located_pair(F, S, L), slot_role(F, L, Role, P), P = #min { P2 : slot_role(F, L, _, P2) }.
% ... but of things the task ends holding (templates.lp held_goal/2), more than the robot's one hand holds ("take the
% mugs", "take everything from the counter"), which one is asked, where it took each in turn and put it down
% somewhere to take the next; not where a later task takes them up ("take all the mugs and put them in the sink")
one_to_hold(K, F, S) :- chosen(K, F), every(K, F, S), held_goal(F, S), #count { E : meant(K, F, S, E) } > 1,
                        not every_pron(_, _, _, K, F, S).
asking(K, which, Role) :- one_to_hold(K, F, S), fills(K, F, S, Role), not negated(K).
candidate(K, Role, E) :- one_to_hold(K, F, S), fills(K, F, S, Role), every_cand(K, F, S, E).
note(K, one_hand, ()) :- one_to_hold(K, _, _), not negated(K).
% (asked of one: "Which one do you mean", not "Which mugs" or "Which everything")
which_word(K, Role, "one") :- question(K, which, Role), one_to_hold(K, F, S), fills(K, F, S, Role).
% ... and of two tasks one right after the other that each end holding a thing ("take the apple and the bread",
% "take the mug and grab the book"), that the robot cannot hold both, where it took the first and put it down again
% to take the second
held_value(K, E) :- chosen(K, F), held_goal(F, S), chosen_value(K, S, E), not negated(K).
held_pair(K, E1, E2) :- held_value(K, E1), held_value(K + 1, E2), E1 != E2.
% ... nor take a thing right before a task that carries another one somewhere ("take the mug and bring me the
% book"), where it took the mug and put it back to bring the book
carried_value(K, E) :- chosen(K, F), goal(K, F, hasobject(H, E)), not init(hasobject(H, E)), not negated(K).
held_pair(K, E1, E2) :- held_value(K, E1), carried_value(K + 1, E2), E1 != E2.
problem(K + 1, one_hand, (e(E1), e(E2))) :- held_pair(K, E1, E2), K = #min { K2 : held_pair(K2, _, _) }.
% ... and a plural pronoun taking them up (world.lp every_pron/6): each of them that suits its slot, done
% with the earlier task's copy of the same individual (each_with: K with K2, the task before it)
each_of(K, Role, E) :- chosen(K, F), every_pron(K, F, S, K2, F2, S2), fills(K, F, S, Role),
                       meant(K2, F2, S2, E), slot_ok(F, S, C), isa(E, C).
each_with(K, K2) :- chosen(K, F), every_pron(K, F, _, K2, _, _), K2 = K - 1.
% a number said that is not how many the words fit ("bring me two mugs", three in the world): which the robot
% chose, or that there are fewer. Said by the pass that counted: the copies' pass has each slot settled and
% counts nothing (solver.py keeps these notes)
n_fit(K, F, S, M) :- chosen(K, F), counted(K, F, S, _), n_every(K, F, S, M), M > 0, not one_to_hold(K, F, S).
count_case(K, F, S, chose)    :- n_fit(K, F, S, M), counted(K, F, S, N), M > N.
count_case(K, F, S, fewer)    :- n_fit(K, F, S, M), counted(K, F, S, N), 1 < M, M < N.
count_case(K, F, S, only_one) :- n_fit(K, F, S, 1), counted(K, F, S, _).
count_meant(K, F, S, E) :- count_case(K, F, S, Key), Key != only_one, meant(K, F, S, E).
count_meant(K, F, S, E) :- count_case(K, F, S, only_one), every_cand(K, F, S, E).
counted_number(M) :- n_fit(_, _, _, M).
counted_number(N) :- count_asked(K, F, S), n_every(K, F, S, N).
count_said(M, W) :- counted_number(M), count_word(W, M).
count_said(M, M) :- counted_number(M), not count_word(_, M).
% the word for them as said ("There are three mugs"), of one its lemma ("There is only one book"); when the
% count is the head, the first word after it said in the plural ("two of the mugs": "There are three mugs"),
% found by its position, so only where the instruction's words are known (said/3); none when there is none
count_noun(K, F, S, Key, H) :- count_case(K, F, S, Key), Key != only_one, plural_head(K, F, S), told_head(K, F, S, H).
count_noun(K, F, S, only_one, H) :- count_case(K, F, S, only_one), plural_head(K, F, S), main_head(K, F, S, H).
plural_after(K, F, S, P, W, L) :- count_case(K, F, S, _), not plural_head(K, F, S), slot_span(K, F, S, A, B),
                                  A < P, P < B, said(P, 1, W), said(P, 1, L), W != L, slot_lemma_gram(K, F, S, L),
                                  slot_ngram(K, F, S, W, 1, _), not slot_lemma_gram(K, F, S, W).
first_plural(K, F, S, P) :- plural_after(K, F, S, _, _, _), P = #min { P2 : plural_after(K, F, S, P2, _, _) }.
count_noun(K, F, S, Key, W) :- count_case(K, F, S, Key), Key != only_one, first_plural(K, F, S, P),
                               plural_after(K, F, S, P, W, _).
count_noun(K, F, S, only_one, L) :- count_case(K, F, S, only_one), first_plural(K, F, S, P),
                                    plural_after(K, F, S, P, _, L).
count_note(K, Key, (e(E), w(C), w(H))) :- count_case(K, F, S, Key), count_meant(K, F, S, E), n_fit(K, F, S, M),
                                          count_said(M, C), count_noun(K, F, S, Key, H).
count_note(K, Key, (e(E), w(C))) :- count_case(K, F, S, Key), count_meant(K, F, S, E), n_fit(K, F, S, M),
                                    count_said(M, C), not count_noun(K, F, S, Key, _).

% ---- conditions (the driver's conditioned/2: "switch off the lamp if it is on", "if bob is in the kitchen, bring
% him the mug"): a task is done only where the world says yes to the question its condition asks; where an answer
% denies it, or none tells (denies/1), the task is not done (unmet/1, world.lp negated/1) and the robot says the
% answer and that it does nothing for the task (withheld/1: the driver's note). A condition met is not answered: the
% plan says it. (The condition is asked of the world as the tasks before it leave it, as any question is: asked_later/1.)
condition(K, K2) :- conditioned(P, Q), lu_at(K, P, _), lu_at(K2, Q, _), K != K2, kind(K, informational),
                    not copied_apart(K, K2).
% (a condition copied with the task it conditions, one copy each of several individuals, is that copy's alone: the
% driver's copy_group/2, world.lp every_ante/6)
copied_apart(K, K2) :- copy_group(K, G), copy_group(K2, G2), G != G2.
denies(no). denies(not_in_state). denies(other_quality). denies(untold_state). denies(unknown_place).
denies(is_not_a). denies(nothing_at). denies(nobody_at). denies(only_speaker_at). denies(holding_nothing).
denies(none_in_state). denies(none_at). denies(nothing_in_state).
denied(K) :- condition(K, _), answer(K, A, _), denies(A).
denied(K) :- condition(K, _), not answer(K, _, _).
unmet(K2) :- condition(K, K2), denied(K).
met_condition(K) :- condition(K, _), not denied(K).
withheld(K) :- unmet(K), kind(K, action).
% A question said after a task the robot acts for ("take the mug and tell me where it is", "open the fridge and if it
% is open take the coke") asks of the world as that task leaves it, not as the instruction finds it: the driver
% (solver.py _staged) solves the instruction again in the state the plan reaches there, the tasks before it done
% (done_before/1), and takes the question's answer, and all after it, from that solve. A relative clause asks nothing;
% a condition is asked where the first task it is the condition of is reached ("switch off the lamp if it is on": before
% switching it off).
asked_at(K, K) :- asks(K), not relative_clause(K), not condition(K, _), not stated_task(K).
asks(K) :- kind(K, informational).
% (but not a statement, the driver's stated/1: "bring me my aspirin, it is in one of the drawers" says where it is now;
% asked after the bringing, it had been answered "No, the aspirin is with you.")
stated_task(K) :- lu_at(K, P, _), stated(P).
% (and a task that finds out what it answers: "switch off the oven and check if it is off")
asks(K) :- answer(K, _, _).
asked_at(K, A) :- condition(K, _), A = #min { K2 : condition(K, K2); K }.
asked_later(A) :- asked_at(_, A), act(K2), K2 < A, not done_before(K2).
#show asked_later/1.

% ---- the status: not understood > infeasible > a question > answered/planned ----
no_task :- not task(_).
status(not_understood) :- no_task.
status(not_understood) :- unknown(_).
status(infeasible)     :- not no_task, not unknown(_), open_problem(_, _, _).
status(needs_input)    :- not no_task, not unknown(_), not open_problem(_, _, _), asking(_, _, _).
status(answered)       :- not no_task, not unknown(_), not open_problem(_, _, _), not asking(_, _, _), not act(_),
                          not declined(_), not halting(_), not withheld(_).
% (a task not to be done is planned: nothing to do for it, as for one whose goal already holds)
status(planned)        :- not no_task, not unknown(_), not open_problem(_, _, _), not asking(_, _, _), act(_).
status(planned)        :- not no_task, not unknown(_), not open_problem(_, _, _), not asking(_, _, _), declined(_).
status(planned)        :- not no_task, not unknown(_), not open_problem(_, _, _), not asking(_, _, _), halting(_).
status(planned)        :- not no_task, not unknown(_), not open_problem(_, _, _), not asking(_, _, _), withheld(_).

explain(0, no_task, ()) :- no_task.
explain(K, unknown_task, (frame(F),)) :- unknown(K), chosen(K, F).
explain(K, unknown_task, (frame(F),)) :- unknown(K), not chosen(K, _), reading(K, F, W),
                                         W = #max { W2 : reading(K, _, W2) }.
explain(K, Key, Args) :- open_problem(K, Key, Args), not unknown(_).
% the first question only (task order, then role)
first_ask(K) :- asking(K, _, _), K = #min { K2 : asking(K2, _, _) }.
% (of its questions, one of the thing itself first: "take out" asks "What should I take out?", not "Who should I take it
% to?", the roles' names in order)
thing_asked(K, Role) :- asking(K, missing, Role), chosen(K, F), ask_role(K, F, S, Role), slot_kind(F, S, thing).
ask_rank(K, Role, 0) :- thing_asked(K, Role).
ask_rank(K, Role, 1) :- asking(K, _, Role), not thing_asked(K, Role).
first_rank(K, N) :- first_ask(K), N = #min { N2 : ask_rank(K, _, N2) }.
question(K, Kind, Role) :- first_ask(K), first_rank(K, N), asking(K, Kind, Role), ask_rank(K, Role, N),
                           Role = #min { R : asking(K, _, R), ask_rank(K, R, N) }.
question_candidate(K, Role, E) :- question(K, which, Role), candidate(K, Role, E).
% the word a which-question asks about: a pronoun's antecedent as said ("the cup is dirty, put it in the
% sink": "Which cup do you mean", not "Which it"); else the argument's own head (the driver's default)
which_asked(K, F, S, Role) :- question(K, which, Role), chosen(K, F), fills(K, F, S, Role), not one_to_hold(K, F, S).
which_word(K, Role, W) :- which_asked(K, F, S, Role), said_near(K, F, S, End),
                          said_cand(K, F, S, _, P, N), P + N = End, W = #min { W2 : said(P, N, W2) }.
% ... or, where no name holds the head, the words that named the candidates ("go to the left of the table":
% "Which table do you mean", not "Which left")
which_word(K, Role, W) :- which_asked(K, F, S, Role), best_side(K, F, S, N),
                          W = #min { W2 : side_match(K, F, S, E, N), slot_ngram(K, F, S, W2, N, 0), label(E, W2) }.
% ... or the words no argument took that named them
which_word(K, Role, W) :- question(K, which, Role), loose_which(K, F, S, Role),
                          W = #min { W2 : loose_fit(K, F, S, E), loose_named(P, N, E), said(P, N, W2), label(E, W2) }.
#show which_word/3.

% ---- notes: corrections (Algorithm 1) and what the world told ----
prep(H, "in")   :- isa(H, container).
prep(H, "on")   :- isa(H, furniture), not isa(H, container).
prep(H, "in")   :- isa(H, room).
prep(H, "with") :- isa(H, person).
prep(H, "at")   :- place(H), not isa(H, furniture), not isa(H, room), not isa(H, person).

% the instruction placed the theme where the world says it is not
said_at(K, O, P) :- chosen(K, F), located_pair(F, T, S), val(K, F, S, P), value(K, F, T, O), spoken(K, F, S).
% (a frame that only asks where a thing is answers it instead: report's place_said/3)
% (said as what a task takes the thing from, "I'll take it from there"; else only where it is: "find the keys
% on the sofa" is no taking)
taken_from(F) :- infer_holder(F, _, _).
wrong_key(K, wrong_place) :- chosen(K, F), taken_from(F).
wrong_key(K, wrong_place_seen) :- chosen(K, F), not taken_from(F).
% (of a slot: what the task takes is taken from where it is; of anything else, only where it is: "bring the book to
% alice in the living room")
slot_key(F, S, wrong_place) :- infer_holder(F, _, S).
slot_key(F, S, wrong_place_seen) :- slot(F, S), not infer_holder(F, _, S).
note(K, Key, (e(O), w(Q), e(H), w(R), e(P))) :-
    said_at(K, O, P), not located(O, P), chosen(K, F), not frame_kind(F, informational), world_place(O, H),
    prep(H, Q), prep(P, R), option(world_context), not touched(K, obj(O)), located_pair(F, T, _),
    value(K, F, T, O), slot_key(F, T, Key).
% ... or in the words of the slot itself ("switch off the light [in the kitchen]", "open the fridge [in the
% bedroom]"), after the thing's name: no individual those words name is there (world.lp would have chosen
% it), so the one named is still meant, and the speaker is told where it is.  Only a phrase that puts the
% thing in, on or at a place (language.lp within_marker/1) and the longest name in it, of one place.
slot_extent(K, F, S, A, B) :- slot_span(K, F, S, A, B).
slot_extent(K, F, S, A, X) :- fills(K, F, S, Role), use(K, Role, cut(Role, X), Role), arg_at(K, Role, A).
said_within(K, F, S, P, N, W) :- chosen(K, F), slot_extent(K, F, S, A, B), said(X, 1, M), within_marker(M),
                                 A < X, X < P, P + N <= B, said(P, N, W), label(H, W), place(H).
inner_within(K, F, S, P, N) :- said_within(K, F, S, P, N, _), said_within(K, F, S, P2, N2, _), P2 <= P,
                               P + N <= P2 + N2, N2 > N.
place_in_words(K, F, S, W) :- said_within(K, F, S, P, N, W), not inner_within(K, F, S, P, N).
placed_right(K, F, S, W) :- place_in_words(K, F, S, W), value(K, F, S, E), label(H, W), located(E, H).
wrong_said(K, F, S, E, P) :- place_in_words(K, F, S, W), not placed_right(K, F, S, W), value(K, F, S, E),
                             label(P, W), could_be_at(E, P), #count { P2 : label(P2, W), place(P2) } = 1,
                             option(world_context).
% (a place that could hold it: a thing anywhere, furniture and devices in a room, a person also by furniture;
% "put the book on the sofa in the sink" says nothing wrong of the sofa)
could_be_at(E, P) :- isa(E, object), place(P), value(_, _, _, E).
could_be_at(E, P) :- place(E), not isa(E, room), not isa(E, object), isa(P, room), value(_, _, _, E).
could_be_at(E, P) :- isa(E, person), isa(P, furniture), value(_, _, _, E).
% (where it is: what holds it, else its room)
world_place(E, H) :- init(hasobject(H, E)).
world_place(E, R) :- room_of(E, R), not init(hasobject(_, E)), not isa(E, room).
note(K, Key, (e(O), w(Q), e(H), w(R), e(P))) :- wrong_said(K, F, S, O, P), not frame_kind(F, informational),
                                                world_place(O, H), prep(H, Q), prep(P, R), not touched(K, obj(O)),
                                                slot_key(F, S, Key).
% a command verb said with the tasks' own that evokes none of them (the driver's unattended/2: "go to the bathroom
% and wash the towel", a washing no task type knows): left out, which the speaker is told with the latest task
% said before it; not a verb that stands for that task (language.lp pro_verb/1: "and do it slowly")
unattended_after(P, K) :- unattended(P, V, _), not pro_verb(V), lu_at(K, Q, _), Q < P.
note(K, unattended, (w(W),)) :- unattended(P, _, W), unattended_after(P, K), not unattended_after(P, K + 1).
note(K, assumed_at, (e(O), w(R), e(P))) :-
    said_at(K, O, P), assumed(K, hasobject(P, O)), init_state(hasobject(P, O)), not init(hasobject(P, O)),
    prep(P, R), option(world_context).
% (not of a task already done: "bring the notebook and the pen to the desk" said "Nothing to do for the notebook:
% that is already the case." and then "The notebook is on the desk.")
note(K, found_at, (e(O), w(Q), e(H))) :-
    chosen(K, F), inferred(K, F, S, H), infer_holder(F, S, T), value(K, F, T, O), prep(H, Q),
    not touched(K, obj(O)), not clause_wrong(_, O, _), not wrong_said(K, _, _, O, _), not pointless(K, F),
    not one_to_hold(K, F, _).
% (the speaker inferred, not a place a list's last member goes to: "take the apple, the bread and the knife to
% the dining table" said "I take it the apple is for you.")
note(K, for_speaker, (e(O),)) :- chosen(K, F), inferred(K, F, S, U), isa(U, speaker), infer_speaker(F, S),
                                 value(K, F, theme, O).
% a stop said alone (world.lp halting/1): the plan is empty of it, and the robot says it stops
note(K, halting, ()) :- halting(K).
% a thing put by a device that stands on nothing (templates.lp near_ok/3): set down in its room, which the robot says
note(K, put_by, (e(O), e(R), e(G))) :- chosen(K, F), near_ok(F, S, _), value(K, F, S, G), value(K, F, theme, O),
                                       goal(K, F, hasobject(R, O)), isa(R, room), not surface(G).
% ... and a thing put on, in or by another thing, which is no place to put things (templates.lp: where that one is),
% which the robot says: "put the apple on the plate" had put it in the kitchen cabinet unsaid
note(K, put_with, (e(O), w(Q), e(H), e(G))) :- chosen(K, F), near_ok(F, S, _), value(K, F, S, G), value(K, F, theme, O),
                                              isa(G, object), goal(K, F, hasobject(H, O)), init(hasobject(H, G)),
                                              prep(H, Q).
% ... and said so where the place is a clause's ("put the book where the mug is", world.lp where_is/5)
note(K, put_with, (e(T), w(Q), e(H), e(O))) :- where_is(K, F, _, O, H), H != O, value(K, F, theme, T), prep(H, Q).
% (a person's place is the person: "bring the book where alice is")
note(K, to_person, (e(T), e(O))) :- where_is(K, F, _, O, O), value(K, F, theme, T).
note(K, held, (e(O),)) :- chosen(K, F), inferred(K, F, S, O), infer_held(F, S).
% one of several the words fit, the only one the task is still to be done for (world.lp one_to_do/3)
note(K, to_do_for, (e(E), e(D))) :- chosen(K, F), one_to_do(K, F, S), to_do_for(K, F, S, E),
                                    D = #min { D2 : done_for(K, F, S, D2) }.
note(K, already, ()) :- act(K), status(planned), chosen(K, F), pointless(K, F), K = 0, not task(1),
                        not not_held(K, _).
% ... and of several whose goals all hold, none said so of its own for a task before or after it changes the same
% ("bring the plate to the kitchen and put it in the cabinet", the plate in the kitchen cabinet: nothing was said)
all_held :- status(planned), act(_), not some_unmet.
some_unmet :- act(K), chosen(K, F), unmet(K, F).
note(0, already, ()) :- all_held, task(1), not already_of(_, _, _), not not_held(_, _).
% ... of a thing to let go that the robot does not hold, that and where the thing is ("drop the keys", the keys on
% the nightstand: "I am not holding the keys; they are on the nightstand.")
% (a letting go with nowhere to put it: "put the milk back", the milk in the fridge, is already the case)
not_held(K, O) :- act(K), status(planned), chosen(K, F), pointless(K, F), assume(K, F, holds(O)),
                  contradicted(K, holds(O)), not goal(K, F, _), option(world_context).
note(K, not_held, (e(O), w(Q), e(H))) :- not_held(K, O), world_place(O, H), prep(H, Q).
% ... of one task among several, said with what it concerns ("close all the doors", one of them closed)
% (what tells it from the other tasks of its frame, a list's member, if any: "put all the mugs on the table" is
% nothing to do for the red mug, not for the table; "bring the book to the kitchen and bring the mug to the
% kitchen", the mug there, for the mug; else the thing it is done with, not where)
% (not of one whose goal a later task's plan changes: "close the fridge and bring me the coke", the fridge opened
% for the coke and closed again; "bring the mug to the kitchen and put it on the dining table")
already_of(K, S, E) :- act(K), status(planned), chosen(K, F), pointless(K, F), task(1), required(F, S),
                       val(K, F, S, E), not changed_later(K), not not_held(K, _).
changed_later(K) :- goal_key(K, Ky), changes(K2, Ky), K2 > K.
told_apart(K, S) :- already_of(K, S, E), chosen(K, F), chosen(K2, F), K2 != K, chosen_value(K2, S, E2), E2 != E.
some_told_apart(K) :- told_apart(K, _).
named_of(K, S, E) :- already_of(K, S, E), told_apart(K, S).
named_of(K, S, E) :- already_of(K, S, E), not some_told_apart(K).
thing_of(K, E) :- named_of(K, S, E), chosen(K, F), slot_kind(F, S, thing).
some_thing_of(K) :- thing_of(K, _).
already_of(K, E) :- thing_of(K, E).
already_of(K, E) :- named_of(K, _, E), not some_thing_of(K).
note(K, already_one, (e(E),)) :- already_of(K, _), E = #min { E2 : already_of(K, E2) }.

% ---- answers to informational frames ----
% a relative clause: an informational task whose argument is a relative word said in or right after another
% task's argument ("bring me the mug [that is on the table]", "look for the keys [which are on the
% nightstand]"): it says which thing is meant (world.lp grounds the thing by it), and gets no answer
relative_of(K, K2) :- chosen(K, F), frame_kind(F, informational), fills(K, F, _, Role),
                       relative_after(K, Role, K2, _).
relative_clause(K) :- relative_of(K, _).
relative_clause(K) :- where_clause(K, _, _, _).
% "is the radio on?": the location said is a state (templates.lp literal_fallback/3), answered yes or no
state_asked(K, E, V) :- chosen(K, "Being_located"), chosen_value(K, theme, E), chosen_value(K, location, V),
                        literal_word(state, _, V).
% "is the tv on?" read with the state in the theme ("the tv on") and no location: a device's state (also where the
% state word is the words' head: "is the kitchen window open" answered "The kitchen window is in the kitchen.")
state_asked(K, E, V) :- chosen(K, "Being_located"), chosen_value(K, theme, E), not location_said(K),
                        slot_ngram(K, "Being_located", theme, W, 1, _), literal_word(state, W, V),
                        init(current_state(E, _)).
location_said(K) :- chosen(K, "Being_located"), chosen_value(K, location, _).
% ... and each state of a choice said as the location ("is the radio on or off": "The radio is off.", below, where it
% said "Yes, the radio is off.", the first state word taken for the location)
state_asked(K, E, V) :- chosen(K, "Being_located"), chosen_value(K, theme, E), location_said(K),
                        lit(K, "Being_located", location, V), literal_word(state, _, V),
                        slot_ngram(K, "Being_located", location, W, 1, _), choice_word(W).
% "are the lights on in the bedroom?": a state word starts the location said, a place after it
state_asked(K, E, V) :- chosen(K, "Being_located"), chosen_value(K, theme, E),
                        fills(K, "Being_located", location, Role), arg_at(K, Role, P), said(P, 1, W),
                        literal_word(state, W, V), said(P + 1, 1, M), place_marker(M), init(current_state(E, _)).
% "is the fridge closed?" read as whether something is in a category, the state among the words of one of its
% slots ("the fridge closed"): the state of the device those words name
state_asked(K, E, V) :- chosen(K, "Being_in_category"), category_state(K, S, V), chosen_value(K, S, E),
                        init(current_state(E, _)).
% ... or the state all the category's words, the thing the item's ("if the bedroom door is closed, open it": the
% parser's Item "the bedroom door", Category "closed"; it had answered "No, the bedroom door is not a close.")
state_asked(K, E, V) :- chosen(K, "Being_in_category"), slot_words(K, "Being_in_category", category, W),
                        literal_word(state, W, V), chosen_value(K, item, E), init(current_state(E, _)).
% ... and one a check is to see ("check if the oven is off"), said with the plan that goes to look
state_asked(K, E, V) :- chosen(K, "Inspecting"), act(K), chosen_value(K, ground, E), chosen_value(K, state, V),
                        init(current_state(E, _)).
% ... also said right after the ground, or a word later, where the parser left it out of the task ("check whether
% the fridge is closed", the parser's Ground "the fridge" alone: inspected, and nothing said)
state_asked(K, E, V) :- chosen(K, "Inspecting"), act(K), chosen_value(K, ground, E), not chosen_value(K, state, _),
                        state_after(K, "Inspecting", ground, V), init(current_state(E, _)).
state_after(K, F, S, V) :- chosen(K, F), state_said_after(K, F, S, V).
% ... and so asked of a thing where the parser left the state out ("are all the doors closed", the parser's Theme
% "the doors" and Location "all": "The bathroom door is in the bathroom." had answered where each door is)
state_asked(K, E, V) :- chosen(K, "Being_located"), chosen_value(K, theme, E), not location_said(K),
                        state_after(K, "Being_located", theme, V), init(current_state(E, _)).
% "what is open?", "what is switched on?": everything that can be in the state said (domain.lp state_class/2),
% whose facts enter the Control only once asked for (expand/1 of the class)
every_state(K, V) :- chosen(K, "Being_in_category"), queried(K, "Being_in_category", item),
                     category_state(K, category, V).
every_state(K, V) :- chosen(K, "Being_located"), queried(K, "Being_located", theme), chosen_value(K, location, V),
                     literal_word(state, _, V).
expand(C) :- every_state(_, V), state_class(V, C).
state_asked(K, E, V) :- every_state(K, V), state_class(V, C), isa(E, C), init(current_state(E, _)).
% ... and "which door is open?" (world.lp asks_which/4): which of them are, not whether each is (one task for
% all of them, not a copy each: each_of/3)
which_slot(K, F, S, V) :- chosen(K, F), asks_which(K, F, S, V).
state_which(K) :- every_state(K, _).
state_which(K) :- which_slot(K, _, _, _).
% ... and a choice of states asked of one thing ("is the fridge open or closed?": "The fridge is closed.", where it
% said "Yes, the fridge is closed. No, the fridge is not open.")
state_which(K) :- state_asked(K, E, V1), state_asked(K, E, V2), V1 < V2, chosen(K, F), slot_ngram(K, F, _, W, 1, _),
                  choice_word(W).
state_asked(K, E, V) :- which_slot(K, F, S, V), meant(K, F, S, E), init(current_state(E, _)).
state_asked(K, E, V) :- which_slot(K, _, S, V), chosen_value(K, S, E), init(current_state(E, _)).
answer(K, in_state, (e(E), w(V)))     :- state_asked(K, E, V), init(current_state(E, V)), not state_which(K).
answer(K, not_in_state, (e(E), w(V))) :- state_asked(K, E, V), not init(current_state(E, V)), not state_which(K).
answer(K, in_state_which, (e(E), w(V))) :- state_which(K), state_asked(K, E, V), init(current_state(E, V)).
some_in_state(K) :- answer(K, in_state_which, _).
% ... the one that is, what the words asked for (the output's entity; "close it" next closes it)
entity(K, Role, E) :- which_slot(K, F, S, V), fills(K, F, S, Role), answer(K, in_state_which, (e(E), w(V))),
                      #count { E2 : answer(K, in_state_which, (e(E2), _)) } = 1.
% ... or that none is: "No door is open." (the head's lemma: "which doors are closed?" too), "Nothing is on."
which_noun(K, W) :- which_slot(K, F, S, _), slot_head(K, F, S, W), slot_lemma_gram(K, F, S, W).
which_noun(K, W) :- which_slot(K, F, S, _), told_head(K, F, S, W), not plural_head(K, F, S).
answer(K, none_in_state, (w(W), w(V))) :- which_slot(K, _, _, V), not some_in_state(K), which_noun(K, W).
% ... and how many of them are, when that is asked ("how many doors are open?": "Two doors are open." before
% them; of one, only which)
count_in_state(K, N) :- which_slot(K, F, S, V), slot_ngram(K, F, S, W, _, _), count_question(W),
                        N = #count { E : answer(K, in_state_which, (e(E), w(V))) }.
counted_number(N) :- count_in_state(_, N).
answer(K, how_many_in_state, (w(C), w(H), w(V))) :- count_in_state(K, N), N > 1, count_said(N, C),
                                                    which_slot(K, F, S, V), told_head(K, F, S, H).
answer(K, nothing_in_state, (w(V),)) :- every_state(K, V), not some_in_state(K).
answer_theme(K, E) :- chosen(K, "Being_located"), chosen_value(K, theme, E), not state_asked(K, E, _),
                      not empty_asked(K, E), not quality_asked(K, E, _).
where_answer(K, located, (e(E), w(Q), e(H), e(R))) :- answer_theme(K, E), init(hasobject(H, E)), isa(H, furniture),
                                                prep(H, Q), in_room(H, R).
where_answer(K, located_at, (e(E), w(Q), e(H))) :- answer_theme(K, E), init(hasobject(H, E)), prep(H, Q),
                                                   not in_room(H, _).
where_answer(K, with_person, (e(E), e(H))) :- answer_theme(K, E), init(hasobject(H, E)), isa(H, person).
where_answer(K, with_robot, (e(E),)) :- answer_theme(K, E), init(holds(E)).
% the robot is in a room, with a person, or at a place ("I am in the hallway", "I am with Alice", "I am at
% the kitchen table")
robot_prep(P, "in")   :- isa(P, room).
robot_prep(P, "with") :- isa(P, person).
robot_prep(P, "at")   :- place(P), not isa(P, room), not isa(P, person).
where_answer(K, robot_place, (w(Q), e(P))) :- answer_theme(K, E), isa(E, robot), init(at_robot(P)), robot_prep(P, Q).
% a person is by a place, not on it or in it as a thing would be: "Bob is at the dining table"
where_answer(K, person_at, (e(E), w("at"), e(P), e(R))) :- answer_theme(K, E), person_at(E, P), P != R,
                                                     room_of(P, R), not isa(P, room).
where_answer(K, in_room, (e(E), e(R))) :- answer_theme(K, E), in_room(E, R), not person_at(E, _),
                                   not isa(E, robot).
where_answer(K, in_room, (e(E), e(R))) :- answer_theme(K, E), person_at(E, R), isa(R, room).
where_answer(K, is_room, (e(E),)) :- answer_theme(K, E), isa(E, room), not next_rooms(K).
% ... asked of one room alone ("where is the kitchen?", not each room "how many rooms are there" asks of), the rooms
% next to it, where the world says which rooms connect (CONTRACT.md tcar:connectedTo): "The kitchen is next to the
% dining room and the hallway.", where it said "The kitchen is a room."
next_rooms(K) :- answer_theme(K, E), isa(E, room), connected(E, _), lu_at(K, Q, _),
                 #count { K2 : lu_at(K2, Q, _) } = 1.
where_answer(K, next_room, (e(N), e(E))) :- next_rooms(K), answer_theme(K, E), connected(E, N).
answered(K) :- where_answer(K, Key, _), Key != unknown_place.
where_answer(K, unknown_place, (e(E),)) :- answer_theme(K, E), not answered(K).
% "is the book in the kitchen?", "there is a mug in the living room": a place said of the theme is
% confirmed or denied, with where the theme is ("No, the book is on the coffee table in the living room.")
% (a thing the world has nowhere is neither: "I do not know where ... is")
place_said(K, E, P) :- answer_theme(K, E), chosen_value(K, location, P), not queried(K, "Being_located", theme).
% ... also in the theme's own words ("is bob in the dining room", spaCy's "bob" an adjective and the words the
% parser's Category: templates.lp), where no location is said
place_said(K, E, P) :- answer_theme(K, E), not location_said(K), wrong_said(K, _, theme, E, P).
place_said(K, E, P) :- answer_theme(K, E), not location_said(K), place_in_words(K, F, theme, W),
                       placed_right(K, F, theme, W), label(P, W), located(E, P).
% ... a relative clause the world contradicts ("bring me the mug [that is on the sofa]") is corrected as a
% place said wrongly is (Algorithm 1), and the thing is taken from where it is
clause_wrong(K, O, P) :- relative_clause(K), place_said(K, O, P), not located(O, P), option(world_context).
note(K, Key, (e(O), w(Q), e(H), w(R), e(P))) :- clause_wrong(K, O, P), init(hasobject(H, O)), prep(H, Q),
                                                prep(P, R), relative_of(K, K2), wrong_key(K2, Key).
confirmed(K) :- place_said(K, _, _), answered(K).
% "how many mugs are there?": how many individuals the words fit, said before where each is (the driver keeps
% the counting pass's count_answer/3, as its count notes: the copies' pass counts nothing)
count_asked(K, F, S) :- chosen(K, F), frame_kind(F, informational), count_said_in(K, F, S),
                        n_every(K, F, S, N), N > 0, not asks_which(K, F, S, _).
count_answer(K, how_many, (w(C), w(H))) :- count_asked(K, F, S), n_every(K, F, S, N), N > 1, count_said(N, C),
                                           told_head(K, F, S, H), not none_at_place(K, F, S).
count_answer(K, how_many_one, (w(H),)) :- count_asked(K, F, S), n_every(K, F, S, 1), one_word(K, F, S, H),
                                         not none_at_place(K, F, S).
% (none of them at the place said: no count of all of them, the copies' "No mug is in the bathroom." says it)
some_at_place(K, F, S) :- count_asked(K, F, S), located_pair(F, S, L), chosen_value(K, L, P), every_cand(K, F, S, E),
                          located(E, P).
none_at_place(K, F, S) :- count_asked(K, F, S), located_pair(F, S, L), chosen_value(K, L, _),
                          not some_at_place(K, F, S).
one_word(K, F, S, H) :- count_asked(K, F, S), singular_head(K, F, S, H).
singular_head(K, F, S, H) :- main_head(K, F, S, W), singular_of(W, H).
singular_head(K, F, S, H) :- main_head(K, F, S, H), not singular_of(H, _).
#show count_answer/3.
answer(K, Key, Args) :- where_answer(K, Key, Args), not confirmed(K).
answer(K, yes, (m(Key, Args),)) :- where_answer(K, Key, Args), confirmed(K), place_said(K, E, P), located(E, P),
                                   not which_theme(K).
answer(K, no, (m(Key, Args),)) :- where_answer(K, Key, Args), confirmed(K), place_said(K, E, P), not located(E, P),
                                  not which_theme(K).
% "which mugs are in the kitchen?", "what drinks are in the fridge?": a which-word before the theme asks which of
% them are there, not whether each is: those there are said where they are, the others not ("Yes, the coke is in
% the fridge ..." had been said of each), and that none is, once for all the copies of the question ("No mug is in
% the bathroom.", not "No, the mug is ..." of each); so does "how many", after the count ("how many things are on
% the counter?": "There are three things. The apple, the bread and the knife are on the counter in the kitchen.",
% where each had been "Yes, the apple is on the counter ..."; with none there, no count of those elsewhere)
which_theme(K) :- chosen(K, "Being_located"), which_start(K, "Being_located", theme),
                  not queried(K, "Being_located", theme).
answer(K, Key, Args) :- where_answer(K, Key, Args), confirmed(K), which_theme(K), place_said(K, E, P), located(E, P).
which_found(Q) :- which_theme(K), lu_at(K, Q, _), place_said(K, E, P), located(E, P).
which_none(K) :- which_theme(K), confirmed(K), lu_at(K, Q, _), not which_found(Q),
                 K = #min { K2 : which_theme(K2), lu_at(K2, Q, _) }.
answer(K, none_at, (w(W), w(Q), e(H))) :- which_none(K), place_said(K, _, H), prep(H, Q),
                                          singular_head(K, "Being_located", theme, W), not which_but_speaker(K, H).
% ... of people, the speaker there ("what people are in the living room?": "Nobody but you is in the living room.")
which_but_speaker(K, H) :- which_none(K), place_said(K, _, H), singular_head(K, "Being_located", theme, W),
                           class_word(W, person), isa(U, speaker), located(U, H).
answer(K, only_speaker_at, (w(Q), e(H))) :- which_but_speaker(K, H), prep(H, Q).
% "what is on the kitchen table?", "what is in the kitchen?" (world.lp queried/3): what the world has
% there.  What a place holds enters the Control only once asked for: expand/1 has the driver solve
% again with the facts of the individuals around it (solver.py), which the first pass does not have.
contents_asked(K, H) :- chosen(K, "Being_located"), queried(K, "Being_located", theme),
                        chosen_value(K, location, H).
% ... and whether a place is empty ("is the fridge empty?", the parser's theme "the fridge empty": language.lp
% emptiness_word/1), answered by what is there ("There is nothing in the fridge.", not where the fridge is)
empty_asked(K, H) :- chosen(K, F), ends_empty(K, F, T), located_pair(F, T, _), chosen_value(K, T, H), place(H).
contents_asked(K, H) :- empty_asked(K, H).
contents_asked(K, R) :- chosen(K, "Inspecting"), seen_asked(K), chosen_value(K, ground, R).
expand(H) :- contents_asked(_, H).
% ... and every individual of a class said with words for every one of it ("switch off all the devices":
% world.lp every_cand/4), whose facts enter only once asked for: expand(Class), a class constant
expand(C) :- class_said(_, _, _, C).
% "who is in the kitchen?": the query word asks for people (language.lp query_kind/2), the speaker aside
people_asked(K) :- contents_asked(K, _), main_head(K, "Being_located", theme, W), query_kind(W, person).
things_asked(K, H) :- contents_asked(K, H), not people_asked(K).
% ... and asked of the whole home, which the world names nothing by ("who is in the house?", language.lp
% everywhere_word/1; "is there anyone in the house?", world.lp home_inside/3): each person, where they are, as for
% "where is everybody" (it had said "I cannot tell." and "What are you looking for?")
home_people_asked(K) :- chosen(K, "Being_located"), queried(K, "Being_located", theme),
                        main_head(K, "Being_located", theme, W), query_kind(W, person),
                        main_head(K, "Being_located", location, H), everywhere_word(H), not label(_, H).
home_people_asked(K) :- home_inside(K, "Being_located", theme).
answer_theme(K, P) :- home_people_asked(K), isa(P, person), not isa(P, speaker).
content(H, O) :- things_asked(_, H), init(hasobject(H, O)).
% ... and what the robot holds ("what is in your hand?": world.lp robot_slot/3)
content(H, O) :- things_asked(_, H), isa(H, robot), init(holds(O)).
answer(K, with_robot, (e(O),)) :- things_asked(K, H), isa(H, robot), content(H, O).
answer(K, holding_nothing, ()) :- things_asked(K, H), isa(H, robot), not content(H, _).
content(H, E) :- things_asked(_, H), isa(H, room), in_room(E, H), not init(hasobject(_, E)), not isa(E, person),
                 not isa(E, robot).
answer(K, located_at, (e(O), w(Q), e(H))) :- things_asked(K, H), content(H, O), prep(H, Q), not isa(H, room),
                                              not isa(H, robot), not near_asked(K, H).
answer(K, in_room, (e(E), e(H))) :- things_asked(K, H), content(H, E), isa(H, room).
answer(K, nothing_at, (w(Q), e(H))) :- things_asked(K, H), not content(H, _), prep(H, Q), not near_asked(K, H).
% ... but next to a place that holds nothing, what else is in its room, where a thing put by it goes ("what is next
% to the tv?": "The bookshelf, ... are in the living room, where the tv is.", not "There is nothing at the tv."), and
% next to a container, whose things are in it, not next to it ("what is next to the fridge?", not "The coke, the
% juice, the milk and the yogurt are in the fridge.")
near_asked(K, H) :- things_asked(K, H), not isa(H, room), near_said(K, "Being_located", location), beside_room(H).
beside_room(H) :- things_asked(_, H), not content(H, _).
beside_room(H) :- things_asked(_, H), isa(H, container).
expand(R) :- near_asked(_, H), in_room(H, R).
answer(K, near_room, (e(E), e(R), e(H))) :- near_asked(K, H), in_room(H, R), in_room(E, R), E != H,
                                            not isa(E, person), not isa(E, robot), not init(hasobject(_, E)).
present(K, H, P) :- people_asked(K), contents_asked(K, H), isa(P, person), not isa(P, speaker), located(P, H).
answer(K, in_room, (e(P), e(H))) :- present(K, H, P), isa(H, room).
answer(K, located_at, (e(P), w("at"), e(H))) :- present(K, H, P), not isa(H, room).
no_one_present(K, H) :- people_asked(K), contents_asked(K, H), not present(K, H, _).
answer(K, nobody_at, (w(Q), e(H))) :- no_one_present(K, H), prep(H, Q), not speaker_at(H).
% ... but the speaker, who is there ("who is in the living room?", asked from the sofa)
speaker_at(H) :- no_one_present(_, H), isa(U, speaker), located(U, H).
answer(K, only_speaker_at, (w(Q), e(H))) :- no_one_present(K, H), prep(H, Q), speaker_at(H).

category_item(K, E, C) :- chosen(K, "Being_in_category"), chosen_value(K, item, E), chosen_value(K, category, C),
                          not state_asked(K, _, _), not quality_asked(K, _, _).
in_category(K) :- category_item(K, E, C), label(E, C).
in_category(K) :- category_item(K, E, C), isa(E, Cl), class_word(C, Cl).
in_category(K) :- category_item(K, E, E).
% the category said as words, or the name of the individual it is
category_word(K, C) :- category_item(K, _, C), not label(C, _).
category_word(K, W) :- category_item(K, _, C), label(C, _), W = #min { L : label(C, L) }.
answer(K, is_a, (e(E), w(W))) :- category_item(K, E, _), in_category(K), category_word(K, W).
answer(K, is_not_a, (e(E), w(W))) :- category_item(K, E, _), not in_category(K), category_word(K, W).

% ---- a quality a name says, asked of a thing (world.lp quality_said/4): "Yes, the red mug is red.", another of the
% same dimension its name says ("is the blue mug red?": "No, the blue mug is blue."), or that none is known ("is the
% book red?": "I do not know whether the book is red.") ----
quality_asked(K, E, W) :- chosen(K, F), quality_said(K, F, T, W), chosen_value(K, T, E).
whether_quality(K, E, W) :- quality_asked(K, E, W), not which_quality(K).
has_quality(E, D) :- label_word(E, W), quality_word(W, D).
answer(K, in_state, (e(E), w(W))) :- whether_quality(K, E, W), label_word(E, W).
answer(K, other_quality, (e(E), w(W2))) :- whether_quality(K, E, W), quality_word(W, D), not label_word(E, W),
                                           label_word(E, W2), quality_word(W2, D).
untold_quality(K, E, W) :- whether_quality(K, E, W), quality_word(W, D), not has_quality(E, D).
% ... which of them have it ("which mug is red?": "The red mug is red.", or "No mug is red."), and what has ("what is
% red?", the parser's Item "what": every individual whose name says it, or "Nothing is red.")
which_quality(K) :- chosen(K, F), quality_which(K, F, _, _).
quality_asked(K, E, W) :- chosen(K, F), quality_which(K, F, T, W), meant(K, F, T, E).
answer(K, in_state_which, (e(E), w(W))) :- which_quality(K), quality_asked(K, E, W), label_word(E, W).
some_in_state(K) :- which_quality(K), quality_asked(K, E, W), label_word(E, W).
answer(K, none_in_state, (w(H), w(W))) :- which_quality(K), not some_in_state(K), chosen(K, F),
                                          quality_which(K, F, T, W), singular_head(K, F, T, H).
every_quality(K, W) :- chosen(K, "Being_in_category"), queried(K, "Being_in_category", item),
                       quality_slot(K, "Being_in_category", category), slot_words(K, "Being_in_category", category, W).
answer(K, in_state_which, (e(E), w(W))) :- every_quality(K, W), label_word(E, W).
answer(K, nothing_in_state, (w(W),)) :- every_quality(K, W), not label_word(_, W).
% (said as an answer where another copy of the question has one: "is the mug red?", three mugs, "... I do not know
% whether the mug is red.", not the whole question infeasible)
told_quality_at(Q) :- quality_asked(K, E, _), not untold_quality(K, E, _), lu_at(K, Q, _).
problem(K, untold_state, (e(E), w(W))) :- untold_quality(K, E, W), lu_at(K, Q, _), not told_quality_at(Q).
answer(K, untold_state, (e(E), w(W))) :- untold_quality(K, E, W), lu_at(K, Q, _), told_quality_at(Q).

% ---- how to name individuals the messages mention ----
name_class(E, speaker) :- isa(E, speaker).
name_class(E, person)  :- isa(E, person), not isa(E, speaker).
name_class(E, self)    :- isa(E, robot).

% ---- the individuals the tasks' arguments denote (Outcome.tasks[k].entities) ----
entity(K, Role, V) :- chosen(K, F), fills(K, F, S, Role), value(K, F, S, V).
entity(K, Role, V) :- chosen(K, F), inferred(K, F, S, V), slot_role(F, S, Role, P),
                      P = #min { P2 : slot_role(F, S, _, P2) }.

#show entity/3.
% the arguments the rules found in the words where the parser gave none (world.lp found_span/4)
found_arg(K, Role, A, B) :- chosen(K, F), found_span(K, Role, A, B), fills(K, F, _, Role).
#show found_arg/4.
% where the world moved the end of a theme's words, and which role took the rest (world.lp cut_at/3, moved/3)
#show cut_at/3.
#show moved/3.
% ... and where an argument's words start instead, those before it another's (world.lp companion_led/3)
starts_at(K, Role, X) :- companion_led(K, Role, X).
#show starts_at/3.
% the element a phrase's first words made an argument, in the reading chosen (world.lp led/4)
reroled(K, Role, R2) :- chosen(K, F), led(K, F, Role, R2).
% ... and the person taken somewhere, in the reading that goes there with them ("take [me] to the kitchen": the
% Cotheme, not also the Theme; world.lp escorted_person/7)
reroled(K, Role, R2) :- chosen(K, F2), escorted_person(K, F, F2, R2, _, _, _), escorted_reading(F, Role, F2, R2, _).
#show reroled/3.
#show status/1.
#show chosen/2.
#show question/3.
#show question_candidate/3.
#show each_of/3.
#show each_with/2.
#show count_note/3.
#show declined/1.
#show withheld/1.
#show explain/3.
% (none of a task not done: "do not take the coke" said where the coke is before it said it would not take it)
#show note(K, Key, Args) : note(K, Key, Args), not unmet(K), not declined(K).
#show answer(K, Key, Args) : answer(K, Key, Args), not relative_clause(K), not untold_asked(K, _, _),
                             not met_condition(K), not unmet(K).
#show expand/1.
#show name_class/2.
#show act/1.
% the world's fluents planning carries; the driver keeps the others as the world has them
carried(F) :- rel_fluent(F).
carried(B) :- overridden(B).
#show carried/1.
#show state(F, 0) : holds(F, 0).
