"""A list in one argument becomes one task per member (tcar_asp/nlu/coordination.py), with the real parser."""

from __future__ import annotations

import pytest

from tcar_asp.nlu.coordination import split_lists
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.tasks import Argument, ParsedInstruction, Task


def _roles(parsed, role):
    return [(t.frame, t.argument(role).text if t.argument(role) else None) for t in parsed.tasks]


def test_a_list_of_things_to_bring_is_one_bringing_each(parser):
    parsed = parser.parse("bring me the mug and the book")
    assert [t.argument("Theme").text for t in parsed.tasks] == ["the mug", "the book"]
    assert [t.argument("Theme").head for t in parsed.tasks] == ["mug", "book"]
    assert len({t.frame for t in parsed.tasks}) == 1
    assert all(t.argument("Beneficiary") is not None for t in parsed.tasks)  # the other arguments are kept


def test_a_member_whose_noun_spacy_tags_an_adjective_is_still_a_member(parser):
    """spaCy's small pipeline tags "remote" an adjective here: the list was one Theme, the remote dropped."""
    parsed = parser.parse("bring me the book and the remote")
    assert [t.argument("Theme").text for t in parsed.tasks] == ["the book", "the remote"]


def test_arguments_of_one_role_joined_by_a_conjunction_are_members(parser):
    parsed = parser.parse("switch on the tv and the lamp")
    assert [t.argument("Device").text for t in parsed.tasks] == ["the tv", "the lamp"]


def test_a_list_the_extractor_cut_short_is_widened_by_the_argument_types(parser):
    parsed = parser.parse("find my keys and my phone")
    assert [t.argument("Sought_entity").text for t in parsed.tasks] == ["my keys", "my phone"]


def test_a_member_with_no_verb_of_its_own_follows_the_argument_it_continues(parser):
    parsed = parser.parse("go to the kitchen and then to the bedroom")
    assert [t.argument("Goal").head for t in parsed.tasks] == ["kitchen", "bedroom"]
    assert len({t.frame for t in parsed.tasks}) == 1


def test_a_choice_is_not_a_list(parser):
    parsed = parser.parse("bring me the mug or the book")
    assert len(parsed.tasks) == 1


def test_clauses_joined_by_and_are_left_to_the_parser(parser):
    parsed = parser.parse("take the mug and bring it to me")
    assert [t.frame for t in parsed.tasks] == ["Taking", "Bringing"]


@pytest.mark.parametrize("text, span, expected", [
    ("bring the mug, the plate and the book", (1, 9), ["the mug", "the plate", "the book"]),
    ("come and see", (0, 3), ["come and see"]),  # members must name something
    # the conjunction joins what the person wears, inside a phrase that modifies the head
    ("follow the person with the blonde hair and the black pants", (1, 11),
     ["the person with the blonde hair and the black pants"]),
    # two things each said with its state, spaCy's head the second's noun: one question was asked of the tv only
    ("is the door closed and the tv on", (1, 8), ["the door closed", "the tv on"]),
    # ... the conjunction on the copula, outside the span, which both members share: one question, of the tv twice
    ("is the tv on and the lamp off", (1, 8), ["the tv on", "the lamp off"]),
])
def test_members_within_one_span(text, span, expected):
    doc, words = doc_from_text(text)
    arg = Argument("Theme", " ".join(words[span[0]:span[1]]), span[0], span[1], head=words[span[0]])
    task = Task("Bringing", words[0], 0.9, [arg], lu_start=0, lu_end=1)
    parsed = split_lists(ParsedInstruction(text, list(words), [task]), doc, frozenset({"and"}))
    assert [t.argument("Theme").text for t in parsed.tasks] == expected


def test_a_list_after_an_exclusion_word_stays_in_its_argument(parser):
    """"all the devices except the tv and the radio": the list says what is not meant, one argument for
    the rules, not a task for the radio; a list without one is still split."""
    parsed = parser.parse("switch on all the devices except the tv and the radio")
    assert len(parsed.tasks) == 1
    assert [a.text for a in parsed.tasks[0].arguments if a.role == "Device"] == [
        "all the devices except the tv and the radio"]
    assert len(parser.parse("switch on the tv and the radio").tasks) == 2


def test_an_argument_the_extractor_starts_at_an_exclusion_word_joins_the_one_before(parser):
    """"put [all the mugs] [except the red mug and the blue mug in the sink]", as the extractor cuts it: the
    mugs not meant join the Theme, "in the sink" stays the Goal; with no phrase after them, all of it joins
    ("bring me all the mugs [except the red mug]", a Source to the extractor)."""
    for text, goal in (("put all the mugs except the red mug and the blue mug in the sink", "in the sink"),
                       ("put all the mugs except the red mug in the sink", "in the sink")):
        tasks = parser.parse(text).tasks
        assert len(tasks) == 1, text
        assert tasks[0].argument("Theme").text == text[4:text.index(" in the sink")], text
        assert tasks[0].argument("Goal").text == goal, text
    (task,) = parser.parse("bring me all the mugs except the red mug").tasks
    assert task.argument("Theme").text == "all the mugs except the red mug" and task.argument("Source") is None


def test_what_not_leads_stays_in_the_argument_it_contrasts_with(parser):
    """"the mug and not the book" is one Theme, not two members; "[the book, not] [the remote]", as the
    extractor cuts it, and "[the red mug] [not the blue one]" are one Theme each, no Source or Goal."""
    for text, theme in (("take the mug and not the book", "the mug and not the book"),
                        ("bring me the book, not the remote", "the book , not the remote"),
                        ("bring me the red mug not the blue one", "the red mug not the blue one")):
        (task,) = parser.parse(text).tasks
        assert task.argument("Theme").text == theme, text
        assert {a.role for a in task.arguments} <= {"Theme", "Beneficiary"}, (text, task.arguments)


def test_a_phrase_run_on_into_a_second_clause_is_cut_at_the_conjunction(parser):
    """"take [the mug] [to bob and the book to alice]", as the extractor tags it: two clauses, the book for
    Alice (it had been a second task bringing the mug to "the book to alice")."""
    first, second = parser.parse("take the mug to bob and the book to alice").tasks
    assert (first.argument("Theme").text, first.argument("Goal").text) == ("the mug", "to bob")
    assert second.argument("Theme").text.startswith("the book"), second.arguments
    # a list of goals with no noun phrase before a second preposition stays a list
    assert [t.argument("Goal").text for t in parser.parse("go to the kitchen and the bedroom").tasks] == [
        "to the kitchen", "the bedroom"]


def test_two_clauses_in_one_argument_are_two_tasks(parser):
    """"give [the mug to bob and the book to alice]", one Theme to the extractor: two tasks, each a thing and a
    phrase of the role the argument-type predictor reads in "to bob" (the robot had asked which Bob, Alice or
    Bob)."""
    first, second = parser.parse("give the mug to bob and the book to alice").tasks
    assert (first.argument("Theme").text, second.argument("Theme").text) == ("the mug", "the book")
    (role,) = {a.role for a in first.arguments} - {"Theme"}
    assert (first.argument(role).text, second.argument(role).text) == ("to bob", "to alice")


def test_an_argument_the_extractor_starts_at_the_conjunction_is_the_next_member(parser):
    """"put [the mug] [and the book on the table]", as the extractor cuts it: the book is the list's second
    member and "on the table" where both go (the argument-type predictor's role for those words)."""
    for text, themes, goal in (("put the mug and the book on the table", ["the mug", "the book"], "on the table"),
                               ("put the mug and the book in the sink", ["the mug", "the book"], "in the sink"),
                               # spaCy coordinates "glass" with the verb, not with "plate" (_conjoined_with)
                               ("put the plate and the glass on the dining table", ["the plate", "the glass"],
                                "on the dining table")):
        tasks = parser.parse(text).tasks
        assert [t.argument("Theme").text for t in tasks] == themes, text
        assert [t.argument("Goal").text if t.argument("Goal") else None for t in tasks] == [goal, goal], text


def test_an_argument_the_extractor_ends_at_the_conjunction_and_the_next_are_members(parser):
    """"take [the mug that is on the coffee table and] [the book]", the book tagged a Source: two Themes,
    one Taking each (the book was something "the book cannot take part in" as a Source)."""
    tasks = parser.parse("take the mug that is on the coffee table and the book").tasks
    assert [(t.frame, t.argument("Theme").text) for t in tasks if t.argument("Theme") and t.frame == "Taking"] == [
        ("Taking", "the mug that is on the coffee table"), ("Taking", "the book")]
    assert not any(t.argument("Source") for t in tasks)


def test_the_words_after_a_trailing_conjunction_are_the_next_member():
    """A hand-built cut ("bring [the mug and] [the book]", the book a Goal): the conjunction joins the two,
    the book takes the first's role, and each is one task."""
    words = ["bring", "the", "mug", "and", "the", "book"]
    doc, _ = doc_from_text(" ".join(words))
    task = Task("Bringing", "bring", 1.0, [Argument("Theme", "the mug and", 1, 4, "mug", 1.0),
                                           Argument("Goal", "the book", 4, 6, "book", 1.0)], lu_start=0, lu_end=1)
    out = split_lists(ParsedInstruction(" ".join(words), words, [task]), doc, frozenset({"and"}))
    assert [[(a.role, a.text) for a in t.arguments] for t in out.tasks] == [[("Theme", "the mug")], [("Theme", "the book")]]


def test_an_argument_the_extractor_ends_at_a_comma_and_the_next_are_members(parser):
    """"bring me [the book ,] [the pen and the notebook]", the rest tagged a Goal: three Bringings."""
    tasks = parser.parse("bring me the book, the pen and the notebook").tasks
    assert [(t.argument("Theme").text, t.argument("Goal")) for t in tasks] == [
        ("the book", None), ("the pen", None), ("the notebook", None)]


def test_a_second_clause_without_its_verb_has_its_own_theme(parser):
    """"put the mug in the sink and the plate on the table": the Goal's list's second member was "the plate on
    the table", the mug put there too; the plate is the second Placing's Theme (coordination.py _gapped)."""
    tasks = parser.parse("put the mug in the sink and the plate on the table").tasks
    assert [(t.argument("Theme").text, t.argument("Goal").text) for t in tasks] == [
        ("the mug", "in the sink"), ("the plate", "on the table")]
    # a list of places alone keeps the one theme
    tasks = parser.parse("put the mug in the sink and on the table").tasks
    assert {t.argument("Theme").text for t in tasks} == {"the mug"}


def test_a_task_said_twice_without_its_second_verb_is_two_tasks(parser):
    """"take the mug from the table and the book from the desk": the extractor gives one Taking two Themes
    with the Source between; each Theme is a task, the second's own phrase its Source (coordination.py
    _clauses), words before both shared."""
    tasks = parser.parse("take the mug from the table and the book from the desk").tasks
    assert [(t.argument("Theme").text, t.argument("Source").text) for t in tasks] == [
        ("the mug", "from the table"), ("the book", "from the desk")]
    tasks = parser.parse("bring me the mug from the kitchen table and the book from the coffee table").tasks
    assert [(t.argument("Beneficiary").text, t.argument("Theme").text, t.argument("Source").text) for t in tasks] == [
        ("me", "the mug", "from the kitchen table"), ("me", "the book", "from the coffee table")]


def test_words_after_a_clause_and_a_conjunction_are_the_next_member(parser):
    """"bring me [the book] which is on the coffee table and the mug": neither tagger reads "the mug", which
    was dropped; it is the Theme's next member (coordination.py _clause_member), the clause between them."""
    tasks = parser.parse("bring me the book which is on the coffee table and the mug").tasks
    assert [t.argument("Theme").text for t in tasks if t.frame == "Bringing"] == ["the book", "the mug"]
    assert [t.frame for t in tasks].count("Being_located") == 1


def test_an_argument_ends_before_a_conjunction_and_the_next_task_s_verb(parser):
    """The extractor ran the Theme on over "and open the fridge" (coordination.py _before_next_verb)."""
    tasks = parser.parse("bring me the book which is on the coffee table and open the fridge").tasks
    assert tasks[0].argument("Theme").text == "the book which is on the coffee table"
    assert [t.frame for t in tasks][-1] == "Closure"


def test_a_task_around_a_second_argument_is_no_clause_between_members():
    """HuRIC 3042 under cross-validation: the Bringing of "bring the beers here and put them on the table next
    to the couch" has Goals "here" and "to the couch", the second inside the Placing; no list (it was two
    Bringings, the second to the couch, once another task's words could stand between members)."""
    words = "bring the beers here and put them on the table next to the couch".split()
    doc, _ = doc_from_text(" ".join(words))
    bring = Task("Bringing", "bring", 1.0, [Argument("Theme", "the beers", 1, 3, "beers", 1.0),
                                            Argument("Goal", "here", 3, 4, "here", 1.0),
                                            Argument("Goal", "to the couch", 11, 14, "couch", 1.0)], lu_start=0, lu_end=1)
    put = Task("Placing", "put", 1.0, [Argument("Theme", "them", 6, 7, "them", 1.0),
                                       Argument("Goal", "on the table next to the couch", 7, 14, "table", 1.0)],
               lu_start=5, lu_end=6)
    out = split_lists(ParsedInstruction(" ".join(words), words, [bring, put]), doc, frozenset({"and"}))
    assert [t.frame for t in out.tasks] == ["Bringing", "Placing"]


def test_a_list_joined_by_a_comma_alone_is_split(parser):
    """"bring me the mug, the book": no conjunction, so the splitter had returned at once (Theme "the mug ,",
    Goal "the book")."""
    tasks = parser.parse("bring me the mug, the book").tasks
    assert [t.argument("Theme").text for t in tasks] == ["the mug", "the book"]


def test_words_after_a_conjunction_no_argument_took_before_another_argument_are_a_second_clause(parser):
    """"bring [the remote] [to alice] and the newspaper [to me]": the extractor tags no argument over "the
    newspaper", and "to me" is a Beneficiary, not a second Goal; the remote went to the speaker and the newspaper
    nowhere (coordination._gapped_member)."""
    tasks = parser.parse("bring the remote to alice and the newspaper to me").tasks
    assert [t.argument("Theme").text for t in tasks] == ["the remote", "the newspaper"]
    assert [(a.role, a.text) for a in tasks[1].arguments if a.role != "Theme"] == [("Beneficiary", "to me")]
    assert tasks[0].argument("Beneficiary") is None and tasks[0].argument("Goal").text == "to alice"


def test_a_first_argument_ending_in_a_phrase_parallel_to_the_second_clause_s_is_cut_there(parser):
    """"give [the remote to alice] and the newspaper [to me]": the extractor ran the first clause's recipient into its
    theme; the robot handed the remote to the speaker and dropped the newspaper (coordination._parallel_phrase)."""
    tasks = parser.parse("give the remote to alice and the newspaper to me").tasks
    assert [(t.argument("Theme").text, t.argument("Recipient").text) for t in tasks] == [
        ("the remote", "to alice"), ("the newspaper", "to me")]


@pytest.mark.parametrize("text, span, expected", [
    # the extractor's Theme "the radio" alone: "on and the tv off" in no argument, the tv not asked about
    ("is the radio on and the tv off", (1, 3), ["the radio on", "the tv off"]),
    ("is the radio on", (1, 3), ["the radio"]),  # no conjunction
    ("is the radio on and the tv", (1, 3), ["the radio on", "the tv"]),
])
def test_a_copula_s_last_argument_and_words_after_a_conjunction_no_argument_took_are_two_members(text, span,
                                                                                                  expected):
    doc, words = doc_from_text(text)
    arg = Argument("Theme", " ".join(words[span[0]:span[1]]), span[0], span[1], head=words[span[1] - 1])
    task = Task("Being_located", words[0], 0.5, [arg], lu_start=0, lu_end=1)
    parsed = split_lists(ParsedInstruction(text, list(words), [task]), doc, frozenset({"and"}))
    assert [t.argument("Theme").text for t in parsed.tasks] == expected


def test_an_action_s_argument_and_words_after_a_conjunction_are_not_made_members():
    """Only a copula's: "turn [the tv] on and the radio off" is the parser's two tasks, and what an action's words
    after its argument are is the extractor's to say."""
    doc, words = doc_from_text("take the mug out and the book")
    task = Task("Taking", "take", 0.9, [Argument("Theme", "the mug", 1, 3, "mug", 1.0)], lu_start=0, lu_end=1)
    parsed = split_lists(ParsedInstruction("take the mug out and the book", list(words), [task]), doc,
                         frozenset({"and"}))
    assert [t.argument("Theme").text for t in parsed.tasks] == ["the mug"]


@pytest.mark.parametrize("text, pairs", [
    # the words after the conjunction in no argument: the radio dropped (coordination.py _copular_statement)
    ("the tv is on and the radio off", [("the tv", "on"), ("the radio", "off")]),
    # the Location's list "in the kitchen" and "the book on the table": the mug was on the table too (_gapped)
    ("the mug is in the kitchen and the book on the table", [("the mug", "in the kitchen"),
                                                            ("the book", "on the table")]),
])
def test_a_statement_said_again_without_its_copula_is_two_tasks(parser, text, pairs):
    tasks = parser.parse(text).tasks
    assert [(t.argument("Theme").text, t.argument("Location").text) for t in tasks] == pairs


def test_a_copula_s_statement_with_nothing_after_the_conjunction_s_noun_is_left_alone():
    """"[the mug] is [on the table] and the plate": no words after the plate for its own Location."""
    doc, words = doc_from_text("the mug is on the table and the plate")
    task = Task("Being_located", "is", 0.9, [Argument("Theme", "the mug", 0, 2, "mug", 1.0),
                                             Argument("Location", "on the table", 3, 6, "table", 1.0)],
                lu_start=2, lu_end=3)
    parsed = split_lists(ParsedInstruction(" ".join(words), list(words), [task]), doc, frozenset({"and"}))
    assert [t.argument("Theme").text for t in parsed.tasks] == ["the mug"]


@pytest.mark.parametrize("text", ["give alice the newspaper and bob the remote", "bring alice the newspaper and bob the remote"])
def test_a_second_clause_of_two_objects_no_argument_took_is_a_task_of_its_own(parser, text):
    """The extractor stopped at the conjunction; the argument-type predictor's Theme "bob the remote" had been given
    to Alice (coordination._gapped_objects)."""
    tasks = parser.parse(text).tasks
    assert [[a.text for a in sorted(t.arguments, key=lambda a: a.start)] for t in tasks] == [
        ["alice", "the newspaper"], ["bob", "the remote"]]
    assert [a.role for a in tasks[1].arguments] == [a.role for a in tasks[0].arguments]
