"""The solve API on the example world: statuses, plans, final states, questions, notes.

The parser's output is built by hand (build.instruction); every plan is replayed
on rules/domain.pddl by unified-planning (checking.solve_checked).
"""

from __future__ import annotations

import dataclasses

import pytest

from build import W, instruction as I
from checking import solve_checked
from tcar_asp.logic.solver import SolveOptions, solve
from tcar_asp.outcome import Hints


def fl(name: str, *local: str) -> tuple[str, tuple[str, ...]]:
    return name, tuple(a if a in ("on", "off", "open", "closed") else W + a for a in local)


def acts(out) -> list[tuple[str, ...]]:
    return [(s.action, *(a.split("#")[-1] for a in s.args)) for s in out.plan]


BRING_BOOK = I("Bring me the book.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the book", "book")}))
TAKE_AND_BRING = I("Take the mug and bring it to me.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
                   ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")}))
PUT_IT = I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"), "Goal": ("on the bookshelf", "bookshelf")}))


# ---- the conformance scenarios, at the API ----

def test_turn_on_the_tv(world):
    out = solve_checked(I("Turn on the tv.", ("Change_operational_state", "Turn",
                                              {"Operational_state": ("on", "on"), "Device": ("the tv", "tv")})), world)
    assert out.status == "planned"
    assert acts(out) == [("move", "tv"), ("switch_on", "tv")]
    assert fl("current_state", "tv", "on") in out.final_state
    assert fl("current_state", "tv", "off") not in out.final_state
    assert out.tasks[0].entities["Device"] == W + "tv"


def test_bring_me_the_book(world):
    out = solve_checked(BRING_BOOK, world)
    assert out.status == "planned"
    assert fl("hasobject", "user", "book") in out.final_state
    assert fl("hasobject", "coffee_table", "book") not in out.final_state
    assert out.tasks[0].entities == {"Theme": W + "book", "Beneficiary": W + "user", "Source": W + "coffee_table"}
    assert acts(out)[-1] == ("hand", "book", "user")


def test_take_the_mug_and_bring_it_to_me(world):
    out = solve_checked(TAKE_AND_BRING, world)
    assert out.status == "planned"
    assert out.tasks[1].entities["Theme"] == W + "mug"
    assert acts(out)[:2] == [("move", "kitchen_table"), ("pick", "mug", "kitchen_table")]
    assert fl("hasobject", "user", "mug") in out.final_state
    assert not any(name == "holds" for name, _ in out.final_state)


TWO_TO_ROOMS = I("Bring the remote to the kitchen and the book to the bedroom.",
                 ("Bringing", "Bring", {"Theme": ("the remote", "remote"), "Goal": ("to the kitchen", "kitchen")}),
                 ("Bringing", "Bring", {"Theme": ("the book", "book"), "Goal": ("to the bedroom", "bedroom")}))


def test_what_a_task_made_so_stays_so_while_later_tasks_are_done(world):
    out = solve_checked(TWO_TO_ROOMS, world)
    assert out.status == "planned"
    # set down in the kitchen, not in the living room where the book is fetched from
    assert any(name == "hasobject" and args[1] == W + "remote" and args[0] in (W + "kitchen", W + "kitchen_table",
                                                                               W + "counter")
               for name, args in out.final_state)
    assert fl("holds", "book") in out.final_state and fl("at_robot", "bedroom") in out.final_state
    # a later task that moves the thing itself is not held back by it
    again = I("Bring the remote to the kitchen and put it on the nightstand.",
              ("Bringing", "Bring", {"Theme": ("the remote", "remote"), "Goal": ("to the kitchen", "kitchen")}),
              ("Placing", "put", {"Theme": ("it", "it"), "Goal": ("on the nightstand", "nightstand")}))
    out = solve_checked(again, world)
    assert out.status == "planned"
    assert fl("hasobject", "nightstand", "remote") in out.final_state
    # ... and so does a state asked for: the fridge, closed already, is closed again once the coke is out
    out = solve_checked(I("Close the fridge and bring me the coke.",
                          ("Closure", "Close", {"Container_portal": ("the fridge", "fridge")}),
                          ("Bringing", "bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")})), world)
    assert out.status == "planned"
    assert fl("current_state", "fridge", "closed") in out.final_state and fl("hasobject", "user", "coke") in out.final_state
    assert ("close", "fridge") in acts(out)
    assert not any(n.startswith("Nothing to do") for n in out.notes)  # it is not: the plan closes it again


def test_a_thing_brought_to_the_room_it_is_in_stays_where_it_is(world):
    # the mug is on the kitchen table: nothing to do, not picked up and carried about the kitchen
    to_kitchen = ("Bringing", "Bring", {"Theme": ("the mug", "mug"), "Goal": ("to the kitchen", "kitchen")})
    out = solve_checked(I("Bring the mug to the kitchen.", to_kitchen), world)
    assert out.status == "planned" and out.plan == []
    assert out.notes == ["That is already the case."]
    # ... of one task among several: the others are done
    out = solve_checked(I("Bring the book to the kitchen and the mug to the kitchen.",
                          ("Bringing", "Bring", {"Theme": ("the book", "book"), "Goal": ("to the kitchen", "kitchen")}),
                          to_kitchen), world)
    assert out.status == "planned"
    assert ("pick", "book", "coffee_table") in acts(out) and not any(s[1:2] == ("mug",) for s in acts(out))
    assert "Nothing to do for the mug: that is already the case." in out.notes
    # ... but once an earlier task has taken it out of the room, it is brought back
    out = solve_checked(I("Take the mug to the bedroom and then bring it to the kitchen.",
                          ("Bringing", "Take", {"Theme": ("the mug", "mug"), "Goal": ("to the bedroom", "bedroom")}),
                          ("Bringing", "bring", {"Theme": ("it", "it"), "Goal": ("to the kitchen", "kitchen")})), world)
    assert out.status == "planned"
    assert fl("holds", "mug") in out.final_state and fl("at_robot", "kitchen") in out.final_state
    assert ("move", "bedroom") in acts(out)


def test_bring_me_the_coke_opens_the_fridge(world):
    out = solve_checked(I("Bring me the coke.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"),
                                                                      "Theme": ("the coke", "coke")})), world)
    assert out.status == "planned"
    steps = acts(out)
    assert steps.index(("open", "fridge")) < steps.index(("pick", "coke", "fridge"))
    assert fl("hasobject", "user", "coke") in out.final_state
    assert fl("current_state", "fridge", "open") in out.final_state


def test_where_is_the_remote(world):
    out = solve(I("Where is the remote?", ("Being_located", "is", {"Theme": ("the remote", "remote")})), world)
    assert out.status == "answered"
    assert out.answer == "The remote is on the sofa in the living room."
    assert out.plan == []


def test_a_state_asked_as_a_location_is_answered_from_the_world(world):
    # the parser reads "is the tv on?" as Being_located with the Location "on": a state, not a place
    def asked(text: str, theme: str, state: str) -> str:
        out = solve(I(text, ("Being_located", "Is", {"Theme": (f"the {theme}", theme), "Location": (state, state)})),
                    world)
        assert out.status == "answered" and out.plan == []
        return out.answer
    assert asked("Is the tv on?", "tv", "on") == "No, the tv is not on."
    assert asked("Is the tv off?", "tv", "off") == "Yes, the tv is off."
    # ... so a check that holds one ("check if the tv is on") is no longer "There is no on in this world"
    out = solve_checked(I("Check if the tv is on.", ("Inspecting", "Check", {"Ground": ("the tv", "tv"),
                                                                            "Desired_state": ("is on", "on")}),
                          ("Being_located", "is", {"Theme": ("the tv", "tv"), "Location": ("on", "on")})), world)
    assert out.status == "planned" and out.answer == "No, the tv is not on."


def test_a_state_said_with_a_place_or_read_into_a_category_is_the_state_asked(world):
    # "are the lights on in the bedroom?": the state before the place is what is asked, not where the lamp is
    out = solve_checked(I("Is the light on in the bedroom?", ("Being_located", "Is", {
        "Theme": ("the light", "light"), "Location": ("on in the bedroom", "bedroom")})), world)
    assert out.answer == "Yes, the lamp is on.", out.answer
    # ... while a place said with "on" is still a place ("No, the lamp is in the bedroom.")
    out = solve_checked(I("Is the lamp on the sofa?", ("Being_located", "Is", {
        "Theme": ("the lamp", "lamp"), "Location": ("on the sofa", "sofa")})), world)
    assert out.answer == "No, the lamp is in the bedroom.", out.answer
    # "is the fridge closed?" read as Being_in_category with the state in the category: not "the hallway is not
    # a fridge" (the item inferred as the robot's place)
    out = solve_checked(I("Is the fridge closed?", ("Being_in_category", "is", {
        "Category": ("the fridge closed", "fridge")})), world)
    assert out.status == "answered" and out.answer == "Yes, the fridge is closed.", out.answer


def test_who_asks_for_the_people_there(world):
    def who(place: str) -> str:
        out = solve_checked(I(f"Who is in the {place}?", ("Being_located", "is", {
            "Theme": ("who", "who"), "Location": (f"in the {place}", place)})), world)
        assert out.status == "answered", out.explanation
        return out.answer
    assert who("kitchen") == "Alice is in the kitchen."
    assert who("bedroom") == "Nobody is in the bedroom."
    assert who("living room") == "Nobody but you is in the living room."  # the speaker is on the sofa there


def test_a_question_says_the_task_s_verb_in_its_base_form(world):
    parsed = I("Is the door closed?", ("Closure", "closed", {"Agent": ("the door", "door")}))
    parsed.lemmas[3] = "close"  # spaCy's lemma of the verb
    out = solve(parsed, world)
    assert out.status == "needs_input"
    assert out.question.text == "What should I close?", out.question.text


def test_absent_object_is_infeasible(world):
    out = solve(I("Bring me the umbrella.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"),
                                                                  "Theme": ("the umbrella", "umbrella")})), world)
    assert out.status == "infeasible"
    assert "umbrella" in out.explanation and out.plan == []


def test_pronoun_without_antecedent_asks_then_plans_with_the_answer(world):
    out = solve(PUT_IT, world)
    assert out.status == "needs_input"
    assert out.question.kind == "missing" and (out.question.task, out.question.role) == (0, "Theme")
    assert out.question.text == "What should I put on the bookshelf?"
    out = solve_checked(PUT_IT, world, Hints(arguments={(0, "Theme"): "the keys"}))
    assert out.status == "planned"
    assert fl("hasobject", "bookshelf", "keys") in out.final_state
    assert out.tasks[0].entities["Theme"] == W + "keys"
    assert out.tasks[0].argument("Theme").text == "the keys"


def test_something_is_asked_about_in_the_robots_voice(world):
    # "something" names nothing: a question, not "There is no something"; the speaker's "me" is asked
    # back as "you"
    for said, words in (("Bring me something.", "me"), ("Bring something to me.", "to me")):
        out = solve(I(said, ("Bringing", "Bring", {"Beneficiary": (words, "me"), "Theme": ("something", "something")})),
                    world)
        assert out.status == "needs_input" and (out.question.task, out.question.role) == (0, "Theme")
        assert out.question.text == ("What should I bring you?" if words == "me" else "What should I bring to you?")
    # ... in the verb said, whatever the frame's usual one ("take it to the kitchen" asked "What should I bring ...")
    out = solve(I("Take something to the kitchen.", ("Bringing", "Take", {"Theme": ("something", "something"),
                                                                         "Goal": ("to the kitchen", "kitchen")})),
                world)
    assert out.question.text == "What should I take to the kitchen?"
    out = solve(I("Take me something.", ("Bringing", "Take", {"Beneficiary": ("me", "me"),
                                                             "Theme": ("something", "something")})), world)
    assert out.question.text == "What should I bring you?"  # not "take you"
    out = solve_checked(I("Bring me something.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"),
                                                                      "Theme": ("something", "something")})),
                        world, Hints(arguments={(0, "Theme"): "the keys"}))
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "keys"


def test_a_measure_names_no_place_to_go(world):
    # "a little bit" says how far, not where: not "There is no bit", the direction is where it goes
    out = solve_checked(I("Move a little bit to the right.", ("Motion", "Move", {
        "Goal": ("a little bit", "bit"), "Direction": ("to the right", "right")})), world)
    assert out.status == "planned", out.explanation
    assert [(s.action, s.args) for s in out.plan] == [("go", ["right"])]



def test_a_phrase_s_first_words_say_which_element_it_is(world):
    # the parser's role is wrong, the phrase's first words are not: "let go [of it]" is the thing let go
    # of, not where it goes (templates.lp lead_role/3); "move [away from the hallway]" is where to leave
    out = solve_checked(I("Take the mug and let go of it.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
                          ("Releasing", "let go", {"Goal": ("of it", "it")})), world)
    assert out.status == "planned", (out.explanation, out.question)
    assert acts(out)[-1] == ("put", "mug", "kitchen_table")
    assert [(a.role, a.text) for a in out.tasks[1].arguments] == [("Theme", "of it")]
    assert out.tasks[1].entities == {"Theme": W + "mug"}
    out = solve_checked(I("Move away from the hallway.", ("Motion", "Move", {
        "Direction": ("away from the hallway", "hallway")})), world)
    assert out.status == "planned", (out.explanation, out.question)
    assert len(out.plan) == 1 and out.plan[0].action == "move"
    assert fl("at_robot", "hallway") not in out.final_state
    assert out.tasks[0].entities == {"Source": W + "hallway"}


def test_words_no_argument_took_fill_a_required_slot_left_empty(world):
    # the parser tagged no Sought_entity in "find the remote which is on the sofa": the words after the verb
    # that no argument took name one thing that suits the slot, so the robot looks for it instead of asking
    out = solve_checked(I("Find the remote which is on the sofa.", ("Locating", "Find", {}),
                          ("Being_located", "is", {"Theme": ("which", "which"), "Location": ("on the sofa", "sofa")})),
                        world)
    assert out.status == "planned", (out.explanation, out.question)
    assert acts(out) == [("move", "sofa"), ("find", "remote")]
    assert out.tasks[0].entities == {"Sought_entity": W + "remote"}
    # words naming nothing leave the question
    out = solve(I("Find it please.", ("Locating", "Find", {})), world)
    assert out.status == "needs_input" and out.question.role == "Sought_entity"


def test_a_place_said_with_no_word_for_where_says_nothing_of_where(world):
    # the parser's Location "facing the other way" has no "on", "in", ... and names nothing: the question is
    # whether there is such a thing at all, answered from the world, not "There is no way in this world"
    out = solve_checked(I("There is a remote facing the other way.", ("Being_located", "is", {
        "Theme": ("a remote", "remote"), "Location": ("facing the other way", "facing")})), world)
    assert out.status == "answered", out.explanation
    assert out.tasks[0].entities == {"Theme": W + "remote"}
    # a place said with its preposition is still asked about
    out = solve_checked(I("Is the remote on the bookshelf?", ("Being_located", "Is", {
        "Theme": ("the remote", "remote"), "Location": ("on the bookshelf", "bookshelf")})), world)
    assert out.status == "answered" and out.tasks[0].entities["Location"] == W + "bookshelf"
    assert out.answer == "No, the remote is on the sofa in the living room.", out.answer
    assert out.notes == []  # not "I'll take it from there": nothing is taken


def test_a_place_said_of_a_thing_is_confirmed_or_denied_with_where_it_is(world):
    def asked(text: str, theme: str, location: str) -> str:
        out = solve_checked(I(text, ("Being_located", "Is", {"Theme": (f"the {theme}", theme),
                                                             "Location": (location, location.split()[-1])})), world)
        assert out.status == "answered" and out.plan == [], out.explanation
        return out.answer
    assert asked("Is the remote on the sofa?", "remote", "on the sofa") == \
        "Yes, the remote is on the sofa in the living room."
    assert asked("Is the remote in the living room?", "remote", "in the living room") == \
        "Yes, the remote is on the sofa in the living room."
    assert asked("Is the remote in the kitchen?", "remote", "in the kitchen") == \
        "No, the remote is on the sofa in the living room."


def test_what_to_put_or_give_unsaid_is_what_the_robot_holds(world):
    holding = world.copy()
    holding.update("DELETE { w:remote tcar:at ?p } INSERT { w:robot tcar:holds w:remote } WHERE { w:remote tcar:at ?p }")
    out = solve_checked(I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"),
                                                                        "Goal": ("on the bookshelf", "bookshelf")})),
                        holding)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "remote", out.question
    assert acts(out)[-1] == ("put", "remote", "bookshelf")
    assert out.notes == ["I take it you mean the remote, which I am holding."]
    out = solve_checked(I("Give it to Alice.", ("Giving", "Give", {"Theme": ("it", "it"), "Recipient": ("to Alice", "Alice")})),
                        holding)
    assert out.status == "planned" and acts(out)[-1] == ("hand", "remote", "alice"), out.question
    # holding nothing, the robot asks
    out = solve(I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"),
                                                                "Goal": ("on the bookshelf", "bookshelf")})), world)
    assert out.status == "needs_input" and out.question.role == "Theme"


def test_a_thing_the_world_has_nowhere_is_answered_not_an_internal_error(world):
    lost = world.copy()
    lost.update("DELETE WHERE { w:remote tcar:at ?p }")
    for text, args in (("Where is the remote?", {}), ("Is the remote on the sofa?", {"Location": ("on the sofa", "sofa")})):
        out = solve(I(text, ("Being_located", "is", {"Theme": ("the remote", "remote"), **args})), lost)
        assert out.status == "answered" and out.answer == "I do not know where the remote is.", out.answer

# ---- Algorithm 1, grounding, readings ----

def test_wrong_source_is_corrected_by_the_world(world):
    out = solve_checked(I("Take the mug from the counter.", ("Taking", "Take", {
        "Theme": ("the mug", "mug"), "Source": ("from the counter", "counter")})), world)
    assert out.status == "planned"
    assert acts(out) == [("move", "kitchen_table"), ("pick", "mug", "kitchen_table")]
    assert any("kitchen table" in n and "counter" in n for n in out.notes)


def test_static_templates_take_the_assumption_as_it_is(world):
    wrong = I("Take the mug from the counter.", ("Taking", "Take", {
        "Theme": ("the mug", "mug"), "Source": ("from the counter", "counter")}))
    out = solve(wrong, world, options=SolveOptions(use_world_context=False))
    assert acts(out) == [("move", "counter"), ("pick", "mug", "counter")]
    # no inference from the world either: the source is asked for
    out = solve(I("Take the mug.", ("Taking", "Take", {"Theme": ("the mug", "mug")})), world,
                options=SolveOptions(use_world_context=False))
    assert out.status == "needs_input" and out.question.role == "Source"


def test_without_coreference_it_is_missing(world):
    out = solve(TAKE_AND_BRING, world, options=SolveOptions(resolve_pronouns=False))
    assert out.status == "needs_input"
    assert (out.question.task, out.question.role) == (1, "Theme")


def test_a_table_cannot_be_grasped(world):
    out = solve(I("Take the table.", ("Taking", "Take", {"Theme": ("the table", "table")})), world)
    assert out.status == "infeasible"
    assert out.explanation.startswith("A table cannot be grasped")


def test_longest_label_wins(world):
    out = solve_checked(I("Go to the kitchen table.", ("Motion", "Go", {"Goal": ("to the kitchen table", "table")})), world)
    assert out.status == "planned" and acts(out) == [("move", "kitchen_table")]


def test_several_matches_make_a_which_question(world):
    go = I("Go to the table.", ("Motion", "Go", {"Goal": ("to the table", "table")}))
    out = solve(go, world)
    assert out.status == "needs_input" and out.question.kind == "which"
    assert sorted(out.question.candidates) == [W + "coffee_table", W + "kitchen_table"]
    out = solve_checked(go, world, Hints(referents={(0, "Goal"): W + "coffee_table"}))
    assert acts(out) == [("move", "coffee_table")]  # the hallway links the living room


def test_the_rest_of_the_instruction_disambiguates(world):
    by_source = I("Take the book from the table.", ("Taking", "Take", {
        "Theme": ("the book", "book"), "Source": ("from the table", "table")}))
    out = solve_checked(by_source, world)
    assert out.status == "planned" and out.tasks[0].entities["Source"] == W + "coffee_table"
    by_modifier = I("Go to the table in the kitchen.", ("Motion", "Go", {"Goal": ("to the table in the kitchen", "table")}))
    out = solve_checked(by_modifier, world)
    assert out.status == "planned" and acts(out) == [("move", "kitchen_table")]


def test_the_world_chooses_between_frame_readings(world):
    # Bringing the mug to where it already is makes no sense here: Taking wins despite 0.6/0.4
    text = I("Take the mug to the kitchen table.", ("Bringing", "Take", {
        "Theme": ("the mug", "mug"), "Goal": ("to the kitchen table", "table")}, [("Bringing", 0.6), ("Taking", 0.4)]))
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Taking"
    assert fl("holds", "mug") in out.final_state
    # a confirmed frame (a hint) is taken as it is
    out = solve(text, world, Hints(frames={0: "Bringing"}))
    assert out.tasks[0].frame == "Bringing" and out.plan == []


def test_asp_syntax_in_words_is_read_as_words(world):
    nasty = 'the "x". :- #show %* book'
    out = solve_checked(I(f"Bring me {nasty}", ("Bringing", "Bring", {"Beneficiary": ("me", "me"),
                                                                     "Theme": (nasty, "book")})), world)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "book"
    hint = 'foo". bar :- #show. % "'
    out = solve(PUT_IT, world, Hints(arguments={(0, "Theme"): hint}))
    assert out.status == "infeasible" and out.tasks[0].argument("Theme").text == hint


def test_unknown_and_unsupported_frames(world):
    out = solve(I("Dance.", ("Dancing", "Dance", {})), world)
    assert out.status == "not_understood"
    out = solve(I("Plug the lamp.", ("Attaching", "Plug", {"Item": ("the lamp", "lamp")})), world)
    assert out.status == "infeasible" and "plug" in out.explanation


def test_no_plan_within_the_horizon(world):
    coke = I("Bring me the coke.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")}))
    out = solve(coke, world, options=SolveOptions(task_horizon=3))
    assert out.status == "infeasible" and "3 steps" in out.explanation


def test_no_plan_within_the_steps_of_the_whole_request(world):
    """Each task fits its own bound, but the tasks before the last use up the request's: the explanation says so."""
    steps = len(solve(TAKE_AND_BRING, world).plan)
    out = solve(TAKE_AND_BRING, world, options=SolveOptions(horizon=steps - 1))
    assert out.status == "infeasible" and out.plan == []
    assert f"at most {steps - 1} steps" in out.explanation and "task 2 of 2" in out.explanation
    assert "bringing" in out.explanation


# ---- one task of every frame the robot acts on ----

FRAMES = [
    (("Placing", "Put", {"Theme": ("the mug", "mug"), "Goal": ("on the counter", "counter")}), fl("hasobject", "counter", "mug")),
    (("Motion", "Go", {"Goal": ("to the kitchen", "kitchen")}), fl("at_robot", "kitchen")),
    (("Closure", "Close", {"Containing_object": ("the bedroom door", "door")}), fl("current_state", "bedroom_door", "closed")),
    (("Closure", "Open", {"Containing_object": ("the fridge", "fridge")}), fl("current_state", "fridge", "open")),
    (("Giving", "Give", {"Theme": ("the remote", "remote"), "Recipient": ("to Alice", "alice")}), fl("hasobject", "alice", "remote")),
    (("Taking", "Take", {"Theme": ("the keys", "keys")}), fl("holds", "keys")),
    (("Manipulation", "Grasp", {"Entity": ("the coke", "coke")}), fl("holds", "coke")),
    (("Arriving", "Enter", {"Goal": ("the bedroom", "bedroom")}), fl("at_robot", "bedroom")),
    (("Locating", "Find", {"Sought_entity": ("the keys", "keys")}), fl("at_robot", "nightstand")),
    (("Inspecting", "Check", {"Ground": ("the bedroom", "bedroom")}), fl("at_robot", "bedroom")),
    (("Perception_active", "Look", {"Phenomenon": ("at the tv", "tv")}), fl("at_robot", "tv")),
    (("Cotheme", "Follow", {"Cotheme": ("me", "me")}), fl("at_robot", "user")),
    (("Change_operational_state", "Switch", {"Device": ("the lamp", "lamp"), "Operational_state": ("off", "off")}),
     fl("current_state", "lamp", "off")),
    (("Bringing", "Bring", {"Theme": ("the book", "book"), "Goal": ("to the kitchen", "kitchen")}), fl("holds", "book")),
]


@pytest.mark.parametrize("task,expected", FRAMES, ids=[f"{t[0]}-{t[1]}" for t, _ in FRAMES])
def test_every_action_frame(world, task, expected):
    out = solve_checked(I(task[1] + " ...", task), world)
    assert out.status == "planned", out.explanation or out.question
    assert out.plan and expected in out.final_state


def test_turn_and_release(world):
    out = solve_checked(I("Turn left.", ("Change_direction", "Turn", {"Direction": ("left", "left")})), world)
    assert acts(out) == [("turn", "left")]
    out = solve_checked(I("Take the mug and drop it.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
                          ("Releasing", "drop", {"Theme": ("it", "it")})), world)
    assert out.status == "planned" and acts(out)[-1] == ("put", "mug", "kitchen_table")
    assert fl("hasobject", "kitchen_table", "mug") in out.final_state
    # a thing to let go that the robot does not hold: it says so and where the thing is, not "That is already the
    # case." (report.lp not_held/2)
    out = solve_checked(I("Drop the keys.", ("Releasing", "Drop", {"Theme": ("the keys", "keys")})), world)
    assert (out.status, out.plan, out.notes) == ("planned", [], ["I am not holding the keys; they are on the nightstand."])


def test_a_motion_with_no_goal_leads_into_the_next_task(world):
    # "go and take the mug": the next task goes where it must; a lone "go" still asks where
    out = solve_checked(I("Go and take the mug.", ("Motion", "Go", {}), ("Taking", "take", {"Theme": ("the mug", "mug")})),
                        world)
    assert out.status == "planned", out.question
    assert acts(out) == [("move", "kitchen_table"), ("pick", "mug", "kitchen_table")]
    out = solve(I("Go.", ("Motion", "Go", {})), world)
    assert out.status == "needs_input" and out.question.role == "Goal"


def test_compound_instruction_carries_the_state(world):
    five = I("Turn off the lamp, bring me the book, take the mug, put it on the counter and turn on the tv.",
             ("Change_operational_state", "Turn", {"Operational_state": ("off", "off"), "Device": ("the lamp", "lamp")}),
             ("Bringing", "bring", {"Beneficiary": ("me", "me"), "Theme": ("the book", "book")}),
             ("Taking", "take", {"Theme": ("the mug", "mug")}),
             ("Placing", "put", {"Theme": ("it", "it"), "Goal": ("on the counter", "counter")}),
             ("Change_operational_state", "turn", {"Operational_state": ("on", "on"), "Device": ("the tv", "tv")}))
    out = solve_checked(five, world)
    assert out.status == "planned"
    for f in (fl("current_state", "lamp", "off"), fl("hasobject", "user", "book"),
              fl("hasobject", "counter", "mug"), fl("current_state", "tv", "on"), fl("at_robot", "tv")):
        assert f in out.final_state


def test_irrelevant_objects_do_not_change_the_plan(world):
    from rdflib import Literal, Namespace, RDF, RDFS
    base = solve(BRING_BOOK, world)
    T, H = Namespace("https://w3id.org/tcar-asp/vocab#"), Namespace(W)
    for i in range(200):
        o = H[f"thing{i}"]
        world.graph.add((o, RDF.type, T.Object))
        world.graph.add((o, RDFS.label, Literal(f"thing {i}")))
        world.graph.add((o, T.at, H.counter))
    big = solve(BRING_BOOK, world)
    assert acts(big) == acts(base)
    assert fl("hasobject", "counter", "thing7") in big.final_state  # untouched fluents stay


def test_a_task_meant_for_each_of_several_is_copied_with_its_hints():
    """one_task_each: task 0 once per individual, each copy's role settled on its own; the hints of a task
    follow it (to every copy), those of later tasks move to their new index."""
    from tcar_asp.logic.solver import one_task_each

    parsed = TAKE_AND_BRING
    hints = Hints(arguments={(1, "Beneficiary"): "me"}, referents={(0, "Source"): W + "table"},
                  frames={0: "Taking", 1: "Bringing"})
    out, moved = one_task_each(parsed, hints, {0: ("Theme", [W + "mug", W + "cup"])})
    assert [t.frame for t in out.tasks] == ["Taking", "Taking", "Bringing"]
    assert moved.referents == {(0, "Source"): W + "table", (1, "Source"): W + "table",
                               (0, "Theme"): W + "mug", (1, "Theme"): W + "cup"}
    assert moved.arguments == {(2, "Beneficiary"): "me"}
    assert moved.frames == {0: "Taking", 1: "Taking", 2: "Bringing"}
    assert parsed.tasks == TAKE_AND_BRING.tasks and len(parsed.tasks) == 2  # the instruction given is unchanged


def test_a_command_verb_no_task_evokes_is_left_out_and_said_to_be(world):
    """"go to the kitchen and wash the mug": the tagger knows no washing, and the robot went to the kitchen
    saying nothing of the mug; the parser's unattended words now make a note (report.lp unattended_after/2)."""
    parsed = I("go to the kitchen and wash the mug", ("Motion", "go", {"Goal": ("to the kitchen", "kitchen")}))
    out = solve(dataclasses.replace(parsed, unattended=[(5, 8)]), world)
    assert [s.action for s in out.plan] == ["move"] and out.status == "planned"
    assert out.notes == ["I do not know how to wash the mug, so I have left that out."]
    # a verb that stands for the task said before it is none left out (language.lp pro_verb/1)
    parsed = I("follow alice and do it slowly", ("Cotheme", "follow", {"Cotheme": ("alice", "alice")}))
    assert solve(dataclasses.replace(parsed, unattended=[(3, 6)]), world).notes == []
