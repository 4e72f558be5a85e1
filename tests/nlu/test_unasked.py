"""Tasks the instruction does not ask for are dropped (tcar_asp/nlu/unasked.py), and multi-word units of the
catalogue settle their frame (features.enclosing_unit, used by the parser's frame readings)."""

from __future__ import annotations

from tcar_asp import catalogue
from tcar_asp.nlu import features as F
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.unasked import drop_unasked
from tcar_asp.tasks import ParsedInstruction, Task


def _kept(text: str, *units: tuple[str, str]) -> list[str]:
    """The frames left of tasks (frame, verb) placed at their verbs' first occurrence."""
    doc, words = doc_from_text(text)
    tasks = [Task(frame, verb, 0.9, [], words.index(verb), words.index(verb) + 1) for frame, verb in units]
    parsed = drop_unasked(ParsedInstruction(text, list(words), tasks), doc, catalogue.speaker_subjects(),
                          catalogue.reason_words())
    return [t.frame for t in parsed.tasks]


def test_the_speakers_own_action_is_no_task_for_the_robot():
    assert catalogue.speaker_subjects() >= {"i", "we"}
    assert _kept("i want to go to sleep turn off the light",
                 ("Motion", "go"), ("Change_operational_state", "turn")) == ["Change_operational_state"]
    assert _kept("we need to go to the kitchen , bring me the mug", ("Motion", "go"), ("Bringing", "bring")) == ["Bringing"]


def test_a_task_asked_of_someone_else_or_alone_stays():
    # "you" is the one who goes (the subject of "go"; the object of "like")
    assert _kept("i want you to go to the kitchen and open the door",
                 ("Motion", "go"), ("Closure", "open")) == ["Motion", "Closure"]
    assert _kept("i would like you to bring me the mug and open the fridge",
                 ("Bringing", "bring"), ("Closure", "open")) == ["Bringing", "Closure"]
    # alone, the wish is all there is to act on
    assert _kept("i want to go to the kitchen", ("Motion", "go")) == ["Motion"]


def test_a_state_said_in_the_passive_is_no_task():
    assert _kept("check whether the lights in the bathroom are switched off",
                 ("Inspecting", "check"), ("Change_operational_state", "switched")) == ["Inspecting"]
    assert _kept("switch off the lights", ("Change_operational_state", "switch")) == ["Change_operational_state"]


def test_a_clause_saying_why_is_no_task():
    """"switch off the lamp because it is on" had answered "Yes, the lamp is on." as if asked."""
    assert "because" in catalogue.reason_words()
    assert _kept("switch off the lamp because it is on",
                 ("Change_operational_state", "switch"), ("Being_located", "is")) == ["Change_operational_state"]
    # a condition is a question the task waits on, and stays
    assert _kept("switch off the lamp if it is on",
                 ("Change_operational_state", "switch"), ("Being_located", "is")) == [
        "Change_operational_state", "Being_located"]


def _unit(text: str, verb: str):
    doc, words = doc_from_text(text)
    i = words.index(verb)
    found = F.enclosing_unit(doc, [t.lemma_.lower() for t in doc], i, i + 1)
    return (sorted(found[0]), " ".join(words[found[1]:found[2]])) if found else None


def test_a_multi_word_unit_holding_the_verb_names_the_frame():
    assert _unit("let go of the pack of beer", "go") == (["Releasing"], "let go")
    assert _unit("go along with them", "go") == (["Cotheme"], "go along")
    # a preposition with its own object is a path, a modal is no part of the verb
    assert _unit("go along the corridor", "go") is None
    assert _unit("you can find it on the table", "find") is None


def test_the_parser_reads_the_unit_not_its_verb(parser):
    assert [(t.frame, t.lexical_unit) for t in parser.parse("let go of the bottle").tasks] == [("Releasing", "let go")]


def _reading(text: str, verb: str, dist: dict[str, float], learned=frozenset()) -> dict[str, float]:
    from tcar_asp.nlu.parser import _unit_reading

    doc, words = doc_from_text(text)
    i = words.index(verb)
    return _unit_reading(doc, [t.lemma_.lower() for t in doc], i, i + 1, dist, frozenset(u for u, _ in learned),
                         learned)


LEARNED = frozenset({(("watch",), "Perception_active"), (("reach",), "Arriving"), (("reach",), "Motion"),
                     (("take",), "Taking")})


def test_a_frame_the_catalogue_lists_for_the_unit_goes_first():
    # "watch" is Perception_active's in the catalogue: the taggers' switching reading becomes the alternative
    watch = {"Change_operational_state": 0.6, "Closure": 0.2, "Perception_active": 0.001}
    got = _reading("watch the tv with me", "watch", watch, LEARNED)
    assert got == {"Perception_active": 0.6, "Closure": 0.2, "Change_operational_state": 0.001}
    # ... only for a unit the training data has: a verb never seen is the dialogue's to ask about
    assert _reading("watch the tv with me", "watch", watch) == watch
    # of the unit's frames ("reach": Arriving, Motion), the one the taggers rate higher
    got = _reading("reach the dining room", "reach", {"Taking": 0.47, "Arriving": 0.31, "Motion": 0.07}, LEARNED)
    assert max(got, key=got.get) == "Arriving" and got["Taking"] == 0.31
    # a top frame the catalogue lists, or a word it does not list, stays
    take = {"Bringing": 0.7, "Taking": 0.3}
    assert _reading("take the mug", "take", take, LEARNED) == take
    assert _reading("gather the cups", "gather", {"Bringing": 0.4, "Locating": 0.3}, LEARNED) == {"Bringing": 0.4,
                                                                                                 "Locating": 0.3}
    # ... and so does a reading the training data has for the unit ("open the cold water": switching)
    opened = {"Change_operational_state": 0.8, "Closure": 0.15}
    assert _reading("open the cold water", "open", opened, frozenset({(("open",), "Change_operational_state")})) == opened
    flipped = _reading("open the cold water", "open", opened, frozenset({(("open",), "Closure")}))
    assert max(flipped, key=flipped.get) == "Closure"


def test_an_argument_ends_before_a_clause_saying_why(parser):
    """parser._reason_verbs: "close the window since i am cold" had the Container_portal "the window since i am
    cold"; the reason's verb, no task, ends it as a task's clause does."""
    tasks = parser.parse("close the window since i am cold").tasks
    assert [(t.frame, [(a.role, a.text) for a in t.arguments]) for t in tasks] == [
        ("Closure", [("Container_portal", "the window")])]
    tasks = parser.parse("switch off the lamp because it is on").tasks
    assert [t.frame for t in tasks] == ["Change_operational_state"]
