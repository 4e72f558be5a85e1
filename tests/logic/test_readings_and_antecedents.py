"""Which frame reading the logic keeps, antecedents said outside the tasks' arguments, and the
templates' smaller readings ("put down", "move away from", a side as a location).

The parser's output is built by hand (build.instruction) on the bundled house.
"""

from __future__ import annotations

from build import W, instruction as I
from checking import solve_checked
from tcar_asp.kb.semantic_map import find_command, world_from_command
from tcar_asp.logic.solver import solve


def acts(out) -> list[tuple[str, ...]]:
    return [(s.action, *(a.split("#")[-1] for a in s.args)) for s in out.plan]


def test_a_pronoun_takes_a_noun_said_outside_every_task(world):
    # "the remote" is no argument of any task, yet it is what "it" means
    text = I("I lost the remote, can you bring it to me?",
             ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")}))
    out = solve_checked(text, world)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "remote"
    # the nearest noun before the pronoun that suits the slot: not the sofa (no object), nor the robot
    text = I("The remote is on the sofa, you can bring it to me.",
             ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")}))
    assert solve(text, world).tasks[0].entities["Theme"] == W + "remote"


def test_an_antecedent_said_outside_the_tasks_is_spelled_as_an_argument_would_be(world):
    # "night-stand" names the "nightstand" inside an argument; said before the task, it must as well
    text = I("The nightstand is free, put the book there.",
             ("Placing", "put", {"Theme": ("the book", "book"), "Goal": ("there", "there")}))
    text.tokens[1] = text.lemmas[1] = "night-stand"
    out = solve_checked(text, world)
    assert out.status == "planned" and out.tasks[0].entities["Goal"] == W + "nightstand"


def test_an_earlier_task_argument_still_comes_first(world):
    text = I("The book is nice. Take the mug and bring it to me.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
             ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")}))
    assert solve(text, world).tasks[1].entities["Theme"] == W + "mug"


def test_the_pronouns_own_words_name_its_referent(world):
    text = I("Bring me the keys, they are on one of the nightstands.",
             ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the keys", "keys")}),
             ("Being_located", "are", {"Theme": ("they", "they"), "Location": ("on one of the nightstands", "one")}))
    text.lemmas = [w[:-1] if w == "nightstands" else w for w in text.lemmas]
    out = solve(text, world)
    assert out.tasks[1].entities["Location"] == W + "nightstand"


def test_a_confident_reading_is_not_traded_for_an_unlikely_one(world):
    # Placing needs a question (where?); an unlikely Taking reading could be done at once, but is not meant
    text = I("Put the book.", ("Placing", "Put", {"Theme": ("the book", "book")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.95, [("Taking", 0.03)]
    out = solve(text, world)
    assert out.tasks[0].frame == "Placing" and out.status == "needs_input" and out.question.role == "Goal"
    # ruled out by the world (this world has no washing machine): not a reading that only leaves those words out
    # (world.lp far_fetched/2; the taking picked the book up), but what is wrong with the words
    text = I("Put the book in the washing machine.", ("Placing", "Put", {
        "Theme": ("the book", "book"), "Goal": ("in the washing machine", "machine")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.95, [("Taking", 0.03)]
    out = solve(text, world)
    assert (out.tasks[0].frame, out.status) == ("Placing", "infeasible"), out.explanation
    assert out.explanation == "There is no machine in this world."  # (the head the hand-built parse gives)


def test_a_reading_already_true_stays_unless_another_is_as_likely(world):
    # the robot holds nothing: "drop the book" is already the case, not a reason to pick it up
    text = I("Drop the book.", ("Releasing", "Drop", {"Theme": ("the book", "book")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.88, [("Taking", 0.03)]
    out = solve(text, world)
    assert out.tasks[0].frame == "Releasing" and out.status == "planned" and out.plan == []


def test_a_reading_that_holds_only_by_a_default_gives_way_to_a_close_complete_one(world):
    # "take the mug", Bringing 0.53 / Taking 0.46: bringing it holds only if the speaker is taken as
    # the recipient, which nobody said; taking it needs no default
    text = I("Take the mug.", ("Bringing", "Take", {"Theme": ("the mug", "mug")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.53, [("Taking", 0.46)]
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Taking" and out.status == "planned"
    assert acts(out)[-1][0] == "pick" and ("holds", (W + "mug",)) in [(n, tuple(a)) for n, a in out.final_state]
    # a third of the Bringing's weight is enough ("take my wristwatch": Bringing 0.73 / Taking 0.27)
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.72, [("Taking", 0.26)]
    assert solve_checked(text, world).tasks[0].frame == "Taking"
    # a far less likely Taking does not undo a confident Bringing: the mug is brought to the speaker
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.9, [("Taking", 0.08)]
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Bringing" and acts(out)[-1][0] == "hand"
    # a recipient said is no default: the Bringing stays however close the Taking
    text = I("Take the mug to me.", ("Bringing", "Take", {"Theme": ("the mug", "mug"), "Beneficiary": ("to me", "me")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.53, [("Taking", 0.46)]
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Bringing" and acts(out)[-1][0] == "hand"


def test_an_unsupported_frame_is_refused_with_its_reason(world):
    text = I("Plug the lamp.", ("Attaching", "Plug", {"Item": ("the lamp", "lamp")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.9, [("Bringing", 0.05)]
    out = solve(text, world)
    assert out.status == "infeasible" and "plug" in out.explanation


def test_put_down_lets_go_of_the_theme(world):
    text = I("Take the book and put it down.", ("Taking", "Take", {"Theme": ("the book", "book")}),
             ("Placing", "put", {"Theme": ("it", "it"), "Area": ("down", "down")}))
    out = solve_checked(text, world)
    assert out.status == "planned" and acts(out)[-1][0] == "put"
    assert not any(name == "holds" for name, _ in out.final_state)
    # the parser often takes "down" for the goal; no place is called so, the words still say where
    said_as_goal = I("Take the book and put it down.", ("Taking", "Take", {"Theme": ("the book", "book")}),
                     ("Placing", "put", {"Theme": ("it", "it"), "Goal": ("down", "down")}))
    assert acts(solve_checked(said_as_goal, world)) == acts(out)


def test_moving_away_from_a_place(world):
    text = I("Go to the fridge and move away from the fridge.",
             ("Motion", "Go", {"Goal": ("to the fridge", "fridge")}),
             ("Motion", "move", {"Source": ("away from the fridge", "fridge")}))
    out = solve_checked(text, world)
    assert out.status == "planned" and acts(out)[0] == ("move", "fridge") and len(out.plan) == 2
    assert ("at_robot", (W + "fridge",)) not in out.final_state


def test_a_pronoun_s_antecedent_named_by_its_primary_name_is_that_one_and_a_which_question_says_its_word(world):
    two = world.copy()
    two.update('INSERT DATA { w:red_mug a tcar:Object ; rdfs:label "red mug" ; skos:altLabel "mug", "cup" ; '
               'tcar:at w:sofa }')
    bring = ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")})
    # "the mug" is the one called so, as it would be as the slot's own words
    out = solve_checked(I("The mug is dirty, bring it to me.", bring), two)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "mug", out.question
    # "the cup" names both: the question asks about the cup, not about "it"
    out = solve(I("The cup is dirty, bring it to me.", bring), two)
    assert out.status == "needs_input" and out.question.kind == "which"
    assert out.question.head == "cup" and out.question.text.startswith("Which cup do you mean"), out.question.text


def test_people_a_which_question_offers_are_named_as_people(world):
    friends = world.copy()
    friends.update('INSERT DATA { w:carol a tcar:Person ; rdfs:label "Carol" ; skos:altLabel "friend" ; '
                   'tcar:inRoom w:kitchen . w:alice skos:altLabel "friend" . }')
    out = solve(I("Go to my friend.", ("Motion", "Go", {"Goal": ("to my friend", "friend")})), friends)
    assert out.status == "needs_input" and out.question.kind == "which"
    assert sorted(out.question.candidates) == [W + "alice", W + "carol"]
    assert out.question.name_classes[W + "alice"] == "person"
    from tcar_asp.dialogue.referents import describe, which_question
    assert which_question(friends, "friend", out.question.candidates, out.question.name_classes) == \
        "Which friend do you mean: Alice in the kitchen or Carol in the kitchen?"
    # a person at a piece of furniture is at it, not on it
    assert describe(friends, [W + "user"], {W + "user": "speaker"})[0].description == "you at the sofa"


def test_a_side_is_a_location_said(world):
    text = I("The sofa is on the left side.", ("Being_located", "is", {
        "Theme": ("the sofa", "sofa"), "Location": ("on the left side", "side")}))
    out = solve(text, world)
    assert out.status == "answered" and out.tasks[0].entities["Location"] == "left"


def test_a_recipient_after_its_marker_word_that_the_parser_missed(world):
    # HuRIC only says "give me the X": the parser gives no Recipient for "to Alice"
    for theme in ("the remote", "the remote to Alice"):
        text = I("Give the remote to Alice.", ("Giving", "Give", {"Theme": (theme, "remote")}))
        out = solve_checked(text, world)
        assert out.tasks[0].entities == {"Theme": W + "remote", "Recipient": W + "alice"}
        assert acts(out)[-1] == ("hand", "remote", "alice")
    # a Recipient the parser gave stays; a place after "to" is no recipient (the speaker default holds)
    text = I("Give me the remote.", ("Giving", "Give", {"Recipient": ("me", "me"), "Theme": ("the remote", "remote")}))
    assert solve(text, world).tasks[0].entities["Recipient"] == W + "user"
    text = I("Give the remote to the kitchen.", ("Giving", "Give", {"Theme": ("the remote", "remote")}))
    assert solve(text, world).tasks[0].entities["Recipient"] == W + "user"


def test_a_person_brought_something_after_to_that_the_parser_missed(world):
    text = I("Bring the remote to Alice and then go to the bedroom.", ("Bringing", "Bring", {"Theme": ("the remote", "remote")}),
             ("Motion", "go", {"Goal": ("to the bedroom", "bedroom")}))
    out = solve_checked(text, world)
    assert out.tasks[0].entities["Beneficiary"] == W + "alice", out.tasks[0].entities
    assert ("hand", "remote", "alice") in acts(out) and acts(out)[-1] == ("move", "bedroom")
    assert not any("for you" in n for n in out.notes), out.notes
    # the found argument is reported with its words, as the parser's are
    found = out.tasks[0].argument("Beneficiary")
    assert (found.text, found.start, found.end) == ("to Alice", 3, 5)
    # a Goal the parser gave keeps the slot: no person after "to" is sought
    text = I("Bring the remote to the kitchen.", ("Bringing", "Bring", {"Theme": ("the remote", "remote"),
                                                                       "Goal": ("to the kitchen", "kitchen")}))
    assert solve_checked(text, world).tasks[0].entities["Goal"] == W + "kitchen"


def test_a_person_pronoun_without_antecedent_is_asked_about_not_taken_for_the_speaker(world):
    for text in (I("Give her the remote.", ("Giving", "Give", {"Recipient": ("her", "her"),
                                                                "Theme": ("the remote", "remote")})),
                 I("Give the remote to her.", ("Giving", "Give", {"Theme": ("the remote", "remote")}))):
        out = solve(text, world)
        assert out.status == "needs_input" and out.question.role == "Recipient"
    # nor is a person said with a word that names no one
    out = solve(I("Bring the remote to someone.", ("Bringing", "Bring", {"Theme": ("the remote", "remote"),
                                                                        "Goal": ("to someone", "someone")})), world)
    assert out.status == "needs_input" and out.question.text == "Who should I bring the remote to?", out.question
    # named before it, the person is the antecedent
    text = I("Alice is tired, give the remote to her.", ("Giving", "give", {"Theme": ("the remote", "remote")}))
    assert solve_checked(text, world).tasks[0].entities["Recipient"] == W + "alice"


def test_a_direction_taken_for_the_goal_is_still_a_move_that_way(world):
    # the parser often reads "go back" with Goal 'back'; no place is called so, but the words are a direction
    said_as_goal = solve_checked(I("please go back", ("Motion", "go", {"Goal": ("back", "back")})), world)
    said_as_direction = solve_checked(I("please go back", ("Motion", "go", {"Direction": ("back", "back")})), world)
    assert said_as_goal.status == "planned", said_as_goal.explanation
    assert acts(said_as_goal) == acts(said_as_direction) == [("go", "around")]


def test_a_literal_the_parser_left_out_right_after_the_verb_is_still_its_argument(world):
    # "turn left" with no Direction (a fold parser's reading): the word after the verb is a direction
    out = solve_checked(I("turn left", ("Change_direction", "turn", {})), world)
    said = solve_checked(I("turn left", ("Change_direction", "turn", {"Direction": ("left", "left")})), world)
    assert out.status == "planned" and acts(out) == acts(said) == [("turn", "left")]


def test_a_state_said_where_a_thing_would_go_switches_it(world):
    # "put the tv on", read as a Placing with Goal 'on': no place is called so, the words say a state
    text = I("put the tv on", ("Placing", "put", {"Theme": ("the tv", "tv"), "Goal": ("on", "on")}))
    text.tasks[0].confidence, text.tasks[0].alternatives = 0.92, [("Closure", 0.07)]
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Change_operational_state" and acts(out) == [("move", "tv"), ("switch_on", "tv")]
    # a place said after "on" is still where it goes
    mug = I("put the mug on the table", ("Placing", "put", {"Theme": ("the mug", "mug"), "Goal": ("on the table", "table")}))
    assert solve_checked(mug, world).tasks[0].frame == "Placing"


def test_opening_a_device_that_cannot_be_opened_switches_it(world):
    # "open the tv", read as a Closure: the tv is a device and nothing to open, so it is switched on
    text = I("open the tv", ("Closure", "open", {"Containing_object": ("the tv", "tv")}))
    out = solve_checked(text, world)
    assert out.tasks[0].frame == "Change_operational_state" and acts(out) == [("move", "tv"), ("switch_on", "tv")]
    # what can be opened is opened
    fridge = I("open the fridge", ("Closure", "open", {"Containing_object": ("the fridge", "fridge")}))
    out = solve_checked(fridge, world)
    assert out.tasks[0].frame == "Closure" and acts(out) == [("move", "fridge"), ("open", "fridge")]


def test_a_position_said_where_blinds_would_go_opens_or_closes_them():
    # "put the blinds all the way down/up", read as a Placing: blinds are not picked up, the words' head
    # is their position (HuRIC 3368's map, whose blinds are closed)
    world = world_from_command(find_command("3368"))
    done = {}
    for way in ("down", "up"):
        text = I(f"robot can you put the blinds all the way {way}",
                 ("Placing", "put", {"Theme": ("the blinds", "blinds"), "Goal": (f"all the way {way}", way)}))
        out = solve_checked(text, world)
        assert out.status == "planned" and out.tasks[0].frame == "Closure", (way, out.status, out.explanation)
        done[way] = (out.tasks[0].entities["Theme"].split("#")[-1], acts(out))
    blinds = done["up"][0]
    assert done == {"down": (blinds, []), "up": (blinds, [("move", blinds), ("open", blinds)])}


def test_over_alone_where_a_thing_is_brought_is_the_speaker(world):
    # "bring over the coke" with 'over' read as the Goal: no place is called so, it means here
    text = I("bring over the coke", ("Bringing", "bring", {"Goal": ("over", "over"), "Theme": ("the coke", "coke")}))
    out = solve_checked(text, world)
    assert out.status == "planned" and acts(out)[-1] == ("hand", "coke", "user")
    # 'over' with a place after it is still that place
    text = I("bring the coke over the sofa",
             ("Bringing", "bring", {"Theme": ("the coke", "coke"), "Goal": ("over the sofa", "sofa")}))
    assert solve_checked(text, world).tasks[0].entities["Goal"] == W + "sofa"
