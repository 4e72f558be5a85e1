"""A question about what someone has reads as asking where the thing is, the one who has it its place.

"what are you holding", "do you have the mug", "who has the newspaper":
HuRIC has no question of this shape, so the task tagger finds no task in it
(or reads a command in the verb, as "hold" evokes grasping), and the robot
asked "Is this task similar to bringing?".  A thing someone has is where
they are, in their hand (the world's ``holds``), so the question is the one
the rules already answer for "what is in your hand" or "is the newspaper
with bob": the catalogue's ``[possession]`` names the verbs, the frame and
the two roles, the thing and the holder.  The grammar says it is a question
and not a command ("hold the mug", "can you carry the book"): the verb heads
the sentence and either a wh-word is its subject or object ("what do you
have", "who has the newspaper"), or an auxiliary "do" or "be", no modal,
comes before its subject ("do you have the mug", "are you holding the mug").
spaCy's small pipeline misparses some lower-case questions: "what is alice holding" has "alice" the
participle's compound, "what is bob holding" the participle a noun, the subject of "is", and "bob" its
compound; the name right before the participle is the holder there too.
The reading is the grammar's, not a tagger's guess, so it is not offered to
the user for confirmation; a wh-word holder ("who has") is left unsaid, so
the rules answer where the thing is, with whom if anyone has it.  A condition
("if you have the mug, put it on the table") asks the same question, of the
world as the tasks said before it leave it (rules/report.lp ``asked_later/1``).
"""

from __future__ import annotations

import dataclasses
from typing import Callable

from ..catalogue import Possession
from ..tasks import Argument, ParsedInstruction, Task
from .conditional import marked_by

_SUBJECTS = ("nsubj", "npadvmod")  # spaCy's small model makes "bob" in "is bob holding the newspaper" npadvmod
_OBJECTS = ("dobj",)
_ASKING = ("do", "be")  # the auxiliaries that ask; a modal requests ("can you hold the mug")


def read_possession(parsed: ParsedInstruction, doc, possession: Possession | None,
                    argument: Callable[[int, int, str, float], Argument],
                    conditions: frozenset[str] = frozenset()) -> ParsedInstruction:
    """The instruction with each question of what someone has as the catalogue's frame, in place of a task
    the tagger read in its verb; a clause one of ``conditions`` leads asks it too ("if you have the mug, ...":
    nlu/conditional.py)."""
    if possession is None:
        return parsed
    tasks = list(parsed.tasks)
    for verb in doc:
        found = _question(verb, possession.verbs, conditions)
        if found is None:
            continue
        holder, thing = found
        args = [argument(thing.left_edge.i, thing.right_edge.i + 1, possession.thing, 1.0)]
        if not holder.tag_.startswith("W"):
            args.append(argument(*_holder_span(holder, thing, verb), possession.holder, 1.0))
        task = Task(frame=possession.frame, lexical_unit=verb.text, confidence=1.0,
                    arguments=sorted(args, key=lambda a: a.start), lu_start=verb.i, lu_end=verb.i + 1)
        asked = {verb.i, holder.head.i} if verb.dep_ == "acl" else {verb.i}  # and the copula the participle's
        asked |= {verb.head.i} if verb.dep_ == "nsubj" else set()  # ... or the copula the "noun" is the subject of
        tasks = [t for t in tasks if not any(t.lu_start <= i < t.lu_end for i in asked)]
        tasks = sorted([*tasks, task], key=lambda t: t.lu_start)
    return parsed if tasks == parsed.tasks else dataclasses.replace(parsed, tasks=tasks)


def _holder_span(holder, thing, verb) -> tuple[int, int]:
    """The holder's words: its phrase, without a wh-word or a participle spaCy hung on it ("what does [bob] have",
    "is [the robot] holding the mug")."""
    start = holder.i if holder.left_edge.i <= thing.i < holder.i else holder.left_edge.i
    end = verb.i if holder.i < verb.i <= holder.right_edge.i else holder.right_edge.i + 1
    return start, end


def _fronted_wh(verb, holder):
    """The wh-word said first, before the subject, in the verb's clause, where spaCy's small pipeline hung it on
    another word than the verb ("what" on "bob" in "what does bob have", on "is" in "what is the robot holding")."""
    first = next(iter(verb.subtree))
    return first if first.tag_.startswith("W") and first.i < holder.i else None


def _object_of_the_next(verb):
    """The thing of "if you have the mug put it on the table", where spaCy (no comma) makes "the mug" the subject
    of "put", the clausal complement of "have" (or the verb "have" hangs on: "if alice has the book bring it to me"):
    that clause's subject said right after the verb; None otherwise."""
    clauses = [c for c in verb.children if c.dep_ == "ccomp" and c.i > verb.i]
    clauses += [verb.head] if verb.head.i > verb.i else []
    return next((s for c in clauses for s in c.children if s.dep_ in _SUBJECTS and s.left_edge.i == verb.i + 1), None)


def _participle_question(verb):
    """(holder, thing) of "is the robot holding the mug", where spaCy makes the copula the root and the participle
    a modifier of its subject; None otherwise."""
    holder, thing = verb.head, next((c for c in verb.children if c.dep_ in _OBJECTS), None)
    copula = holder.head
    if (verb.dep_ != "acl" or verb.tag_ != "VBG" or holder.dep_ not in _SUBJECTS or thing is None
            or copula.dep_ != "ROOT" or copula.lemma_.lower() != "be" or copula.i > holder.i):
        return None
    return holder, thing


def _nominal_participle(word, verbs: frozenset[str]):
    """(holder, thing) of "what is bob holding", where spaCy's small pipeline makes the participle a noun, the subject
    of "is", and the name its compound; None otherwise. The participle is a verb's with "-ing" ("holding", "having")."""
    copula = word.head
    if word.tag_ != "NN" or word.dep_ != "nsubj" or copula.dep_ != "ROOT" or copula.lemma_.lower() != "be":
        return None
    if word.lower_ not in {f"{v}ing" for v in verbs} | {f"{v.removesuffix('e')}ing" for v in verbs}:
        return None
    holder = _compound_before(word)
    thing = next((c for c in copula.children if c.tag_.startswith("W") and c.i < copula.i), None)
    return (holder, thing) if holder is not None and thing is not None else None


def _compound_before(verb):
    """The name right before the verb that spaCy hung on it as a compound ("what is [alice] holding"), or None."""
    return next((c for c in verb.children if c.dep_ == "compound" and c.i == verb.i - 1), None)


def _question(verb, verbs: frozenset[str], conditions: frozenset[str]):
    """(holder, thing) of a question asking what someone has, with ``verb`` its verb; None if it is not one."""
    if verb.lemma_.lower() not in verbs:
        return _nominal_participle(verb, verbs)
    condition = marked_by(verb, conditions)
    if verb.dep_ == "acl" and not condition:
        return _participle_question(verb)
    if verb.dep_ != "ROOT" and not condition:
        return None
    holder = next((c for c in verb.children if c.dep_ in _SUBJECTS and c.i < verb.i), None)
    if holder is None:  # ... or of the auxiliary before it ("what is the robot holding": "robot" hangs on "is")
        holder = next((s for c in verb.children if c.pos_ == "AUX" and c.i < verb.i
                       for s in c.children if s.dep_ in _SUBJECTS), None)
    if holder is None and verb.tag_ == "VBG":  # ... or a name made the participle's compound ("what is alice holding")
        holder = _compound_before(verb)
    thing = next((c for c in verb.children if c.dep_ in _OBJECTS), None)
    if thing is None and holder is not None:  # a wh-word before the subject spaCy hung elsewhere in the clause
        thing = _fronted_wh(verb, holder)
    if thing is None and condition:  # ... or the object made the subject of the next clause, said with no comma
        thing = _object_of_the_next(verb)
    if holder is None or thing is None:
        return None
    if condition:
        return holder, thing
    asked = holder.tag_.startswith("W") or thing.tag_.startswith("W")
    inverted = any(c.dep_ == "aux" and c.lemma_.lower() in _ASKING and c.tag_ != "MD" and c.i < holder.i
                   for c in verb.children)
    return (holder, thing) if asked or inverted else None
