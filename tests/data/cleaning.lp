% A task type the bundled rules do not know: wiping a piece of furniture (tests/test_extending.py,
% tests/test_corpus_examples.py; the user guide's "Extending tcar-asp to a new domain" shows it).
#program base.
frame_kind("Cleaning", action).
slot_role("Cleaning", target, "Location", 1).
slot_ok("Cleaning", target, furniture).
slot_kind("Cleaning", target, place).
required("Cleaning", target).
goal(K, "Cleaning", done(wiped, F)) :- value(K, "Cleaning", target, F).
action(wipe(F)) :- rel_place(F), isa(F, furniture).

#program step(t).
poss(wipe(F), t) :- action(wipe(F)), holds(at_robot(F), t-1).
holds(done(wiped, F), t) :- occurs(wipe(F), t).
