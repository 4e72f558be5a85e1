"""Taught composite tasks: clingo facts in the user's rules folder, written atomically."""

import clingo

from tcar_asp import config
from tcar_asp.dialogue.taught import TaughtTasks, request_key
from tcar_asp.tasks import Argument, Task


def test_remember_and_look_up_by_the_request_words():
    store = TaughtTasks()
    assert store.path.parent == config.user_rules_dir()
    store.remember("Please set the table!", "Put the plate on the table. Then bring me the mug",
                   [Task("Placing", "put", 0.9, [Argument("Theme", "the plate")]), Task("Bringing", "bring", 0.9)])
    found = TaughtTasks().lookup("can you set the table")
    assert found is not None and found.name == "set the table"
    assert found.steps == ("Put the plate on the table.", "Then bring me the mug")
    assert found.frames == ("Placing", "Bringing")
    assert TaughtTasks().lookup("set the tables") is None


def test_user_words_stay_strings_in_asp():
    store = TaughtTasks()
    nasty = 'say "hi". :- a. #show b/0. % c'
    store.remember(nasty, 'bring me the "mug" :- x.')
    ctl = clingo.Control(["--warn=none"])
    ctl.load(str(store.path))
    ctl.ground([("base", [])])
    names = {a.symbol.arguments[0].string for a in ctl.symbolic_atoms.by_signature("composite", 3)}
    assert names == {request_key(nasty)}
    assert TaughtTasks().lookup(nasty).steps == ('bring me the "mug" :- x.',)


def test_a_second_lesson_keeps_the_first_and_replaces_its_own_name():
    store = TaughtTasks()
    store.remember("tidy up", "take the mug", [Task("Taking", "take", 0.9)])
    store.remember("set the table", "put the plate on the table")
    store.remember("set the table", "put the mug on the table")
    known = TaughtTasks().load()
    assert set(known) == {"tidy up", "set the table"}
    assert known["set the table"].steps == ("put the mug on the table",)
    assert known["tidy up"].frames == ("Taking",)
    assert not [p for p in store.path.parent.iterdir() if p.name.endswith(".tmp")]
