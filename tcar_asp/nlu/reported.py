"""A question a verb reports is read as the question said directly.

"tell me if the fridge is open", "tell me what you are holding", "can you tell me whether alice has the
book": HuRIC has no question said inside another verb's clause, so the task tagger finds no task in the
clause, and the robot asked "Is this task similar to bringing?" (or, after another task, left the question
out).  The questions said directly ("is the fridge open", "what are you holding", "does alice have the
book") the parser reads, with its own readers of their shapes (nlu/asked_state.py, nlu/possessed.py).  So
the clause is said again as that question, in the words it has: the auxiliary before the subject ("is the
fridge open"), after the wh-phrase that opens it ("what are you holding"); a verb with no auxiliary takes the
catalogue's word for "do" ("whether alice has the book": "does alice have the book"); the catalogue's marks
("if", "whether") are left out, and a wh-word that is the subject keeps the clause's order ("who has the
newspaper").  The parser reads that question, and each of its tasks is put back on the clause's words: a
span of the direct question becomes the words of the clause from the first of its words to the last (the
copula of "the fridge is open" inside, which the rules read as they read "the fridge open").

The direct question's tasks take the place of any the tagger read in the clause (it read a closing in
"let me know if the door is closed") and in the reporting verb, which is no task.  Only the clause of a verb
the catalogue's ``[reported]`` names is read so ("tell", "know"; or of a verb whose clausal complement that
verb is, where spaCy hangs the clause on it: "let me know if ...").
"""

from __future__ import annotations

import dataclasses
from typing import Callable

from ..catalogue import Reported
from ..tasks import Argument, ParsedInstruction, Task
from .features import AUXILIARIES, CLAUSAL, SUBJECTS


def read_reported(parsed: ParsedInstruction, doc, reported: Reported | None,
                  parse_words: Callable[[list[str]], ParsedInstruction]) -> ParsedInstruction:
    """The instruction with the tasks of each question a reporting verb's clause asks, read as said directly by
    ``parse_words`` (the parser on a list of words), in place of any task read in the reporting verb."""
    if reported is None or len(doc) != len(parsed.tokens):
        return parsed
    tasks = list(parsed.tasks)
    for clause in doc:
        reporter = _reporter(clause, reported.verbs)
        if reporter is None:
            continue
        direct = _direct(clause, reported)
        if direct is None:
            continue
        words, origin = direct
        asked = parse_words(words).tasks
        if not asked:
            continue
        tasks = [t for t in tasks if not (t.lu_start <= reporter.i < t.lu_end or
                                          clause.left_edge.i <= t.lu_start <= clause.right_edge.i)]
        tasks = sorted([*tasks, *(_put_back(t, origin, parsed.tokens) for t in asked)], key=lambda t: t.lu_start)
    return parsed if tasks == parsed.tasks else dataclasses.replace(parsed, tasks=tasks)


def _reporter(clause, verbs: frozenset[str]):
    """The reporting verb whose clause ``clause`` heads ("tell" of "tell me if ..."), or None."""
    if clause.dep_ not in CLAUSAL:
        return None
    host = clause.head
    if host.lemma_.lower() in verbs and host.i < clause.i:
        return host
    # "let me know if the door is closed": spaCy hangs the clause on "let", whose complement is "know"
    return next((c for c in host.children if c.dep_ == "ccomp" and c.lemma_.lower() in verbs and c.i < clause.i),
                None)


def _direct(clause, reported: Reported) -> tuple[list[str], list[int]] | None:
    """The words of the clause said as a direct question, and the clause's position each of them stands for;
    None where the clause asks nothing (no mark, no wh-word) or has no subject to put the auxiliary before."""
    own = [t for t in clause.subtree if not (t.dep_ == "mark" and t.head.i == clause.i)]
    marked = any(c.dep_ == "mark" and c.lower_ in reported.marks for c in clause.children)
    opener = own[0] if own else None
    wh = opener is not None and opener.tag_.startswith("W")
    if not (marked or wh) or (marked and wh):
        return None
    subject = next((c for c in clause.children if c.dep_ in SUBJECTS and c.i < clause.i), None)
    if subject is None:
        return None
    if wh and opener.i >= subject.left_edge.i:  # the wh-word is (in) the subject: said in the clause's order
        return [t.text for t in own], [t.i for t in own]
    lead = [t for t in own if t.i < subject.left_edge.i]  # the wh-phrase, or nothing
    rest = [t for t in own if t.i >= subject.left_edge.i]
    auxiliary = _auxiliary(clause, subject)
    if auxiliary is not None:
        rest = [t for t in rest if t.i != auxiliary.i]
        order = [*lead, auxiliary, *rest]
        return [t.text for t in order], [t.i for t in order]
    do = reported.do.get(clause.tag_)
    if do is None:
        return None
    words = [t.text for t in lead] + [do] + [clause.lemma_ if t.i == clause.i else t.text for t in rest]
    return words, [t.i for t in lead] + [clause.i] + [t.i for t in rest]


def _auxiliary(clause, subject):
    """The word that goes before the subject in the question: the copula heading the clause ("the fridge is
    open"), or the clause's first auxiliary after its subject ("you are holding"); None for a verb without one."""
    if clause.lemma_.lower() == "be" and clause.i > subject.i:
        return clause
    return next((c for c in clause.children if c.dep_ in AUXILIARIES and subject.i < c.i < clause.i), None)


def _put_back(task: Task, origin: list[int], tokens: list[str]) -> Task:
    """A task of the direct question on the clause's own words (``origin``: the position each word stands for)."""
    start, end = _span(task.lu_start, task.lu_end, origin)
    args = [_argument(a, origin, tokens) for a in task.arguments]
    return dataclasses.replace(task, lexical_unit=" ".join(tokens[start:end]), lu_start=start, lu_end=end,
                               arguments=sorted(args, key=lambda a: a.start))


def _argument(arg: Argument, origin: list[int], tokens: list[str]) -> Argument:
    if not 0 <= arg.start < arg.end:
        return arg
    start, end = _span(arg.start, arg.end, origin)
    return dataclasses.replace(arg, text=" ".join(tokens[start:end]), start=start, end=end)


def _span(start: int, end: int, origin: list[int]) -> tuple[int, int]:
    """The clause's words from the first to the last that the direct question's words ``start:end`` stand for."""
    said = [origin[i] for i in range(start, end)]
    return min(said), max(said) + 1
