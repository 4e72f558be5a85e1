"""A list in one argument becomes one task per member: "bring me the mug and the book" is two bringings.

The robot has one arm and does one thing after another, so a list of things to
bring, rooms to go to or devices to switch is a sequence of tasks, each with one
member of the list in place of the whole; the logic program plans them in order
like any compound instruction.  Without this the list reaches the rules as one
argument whose head names its first member, and the rest is silently dropped.

Members are found from the words and spaCy's parse only: a conjunction of the
catalogue's ``[coordination]`` (not "or": a choice is not a list) inside one
argument, with commas before it ("the mug, the plate and the book"), or between
two arguments the parser gave the same role ("switch on [the tv] and [the lamp]").
Where the argument extractor stopped at the first member, the argument-type
predictor (which tags roles with no task given) may still cover the list: its
span of the same role that runs on past a conjunction widens the argument
("find [my keys and my phone]"), and its span of that role after the argument,
with only a conjunction and adverbs between, is one more member even with no
verb of its own ("go to the kitchen and then [to the bedroom]").
Every member must hold a noun or pronoun (a list of things, not "come and see");
a member keeps the argument's role and confidence, and its own semantic head.
A second clause said without its verb is a task of its own: "put the mug in the
sink and the plate on the table" (the plate takes the mug's role in it), "take the
mug from the table and the book from the desk" (the extractor's second Theme and
its own phrase, the Source).  Between two members may stand another task said wholly
there, a relative clause: "bring me the book which is on the table and the mug".  Two
things a copula asks each with its state are two members, each with its state: "is the
tv on and the lamp off", and "is [the radio] on and the tv off" where the extractor took
the first thing alone; so are two things a statement says each in its state or place, the
copula said once: "[the tv] is [on] and the radio off", "[the mug] is [in the kitchen] and
the book on the table".
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Sequence

from ..tasks import Argument, ParsedInstruction, Task
from . import features as F

Span = tuple[int, int]
#: (start, end, role) of an argument-type span: the predictor's roles with no task given.
TypeSpan = tuple[int, int, str]


def split_lists(parsed: ParsedInstruction, doc, conjunctions: frozenset[str],
                types: Callable[[], Sequence[TypeSpan]] = lambda: (),
                exclusions: frozenset[str] = frozenset()) -> ParsedInstruction:
    """The instruction with every task whose argument is a list replaced by one task per member.

    ``types`` gives the argument-type spans; it is called only when some conjunction lies
    outside every argument and is not followed by another task's verb (a list the argument
    extractor cut short), since the predictor costs as much again as the rest of the parse.
    A list after one of ``exclusions`` in an argument ("all the devices except the tv and the
    radio") says what is not meant: it stays in the argument, which the rules read; so does an
    argument the extractor started at such a word, right after another (:func:`_exclusion_joined`).
    """
    joining = conjunctions | exclusions
    if not any(w.lower() in joining or w == "," for w in parsed.tokens):  # no list can be here: the common case
        return parsed
    joins = _joiner(doc, conjunctions)
    taken = [(a.start, a.end) for t in parsed.tasks for a in t.arguments if a.start >= 0]
    lus = {t.lu_start for t in parsed.tasks if t.lu_start >= 0}
    taken += [(t.lu_start, t.lu_end) for t in parsed.tasks if t.lu_start >= 0]
    led = any(_led_by_conjunction(a, doc, joins) for t in parsed.tasks for a in t.arguments)
    cut = any(_led_by_exclusion(a, parsed.tokens, exclusions) or _ending_in_exclusion(a, parsed.tokens, exclusions)
              for t in parsed.tasks for a in t.arguments)
    spans = types() if led or _loose_conjunction(doc, conjunctions, taken, lus) else ()
    extents = [_extent(t) for t in parsed.tasks]
    tasks: list[Task] = []
    for k, task in enumerate(parsed.tasks):
        others = extents[:k] + extents[k + 1:]  # the other tasks' words, as the parser said them
        task = _exclusion_joined(task, doc, parsed.tokens, exclusions) if cut else task
        task = _before_next_verb(task, lus, doc, parsed.tokens, joins)
        task = _trailing_joined(task, doc, parsed.tokens, joins)
        task = _clause_member(task, others, taken, doc, parsed.tokens, joins)
        task = _gapped_member(task, taken, doc, parsed.tokens, joins)
        task = _copular_pair(task, taken, doc, parsed.tokens, joins)
        task = _copular_statement(task, taken, doc, parsed.tokens, joins)
        task = _conjunct_split(task, doc, parsed.tokens, spans, joins) if led else task
        task = _loose_first_object(task, doc, parsed.tokens, taken, joins)
        task = _gapped_objects(task, doc, parsed.tokens, taken, joins)
        task = _with_type_spans(task, doc, parsed.tokens, spans, taken, joins)
        task = _loose_gapped(task, doc, parsed.tokens, spans, taken, joins)
        task = _with_exclusions(task, doc, parsed.tokens, joins, exclusions)
        task = _inner_clause(task, doc, parsed.tokens, joins)
        task = _clauses_in_one(task, doc, parsed.tokens, joins, types)
        tasks += [m for c in _clauses(task, doc, parsed.tokens, joins)
                  for m in _per_member(c, doc, parsed.tokens, joins, exclusions, others)]
    return dataclasses.replace(parsed, tasks=tasks) if tasks != parsed.tasks else parsed


def _led_by_conjunction(arg: Argument, doc, joins) -> bool:
    """An argument that starts with the conjunction of a list: the extractor cut the list before it."""
    return 0 <= arg.start < arg.end - 1 and _conjunction_at(doc, joins, arg.start)


def _trailing_joined(task: Task, doc, words: Sequence[str], joins) -> Task:
    """The task with an argument the extractor ended at a list's conjunction or comma, another right after
    it, made two members of the first's role ("take [the mug that is on the table and] [the book]", the book
    tagged a Source; "bring me [the book ,] [the pen and the notebook]", a Goal): a list's conjunction joins
    what stands on either side of it, and no HuRIC argument ends in one or in a comma."""
    args = list(task.arguments)
    for a in sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start):
        last = a.end - 1
        nxt = next((b for b in args if b.start == a.end and b.role != a.role), None)
        if (nxt is None or last <= a.start or not joins(last) or doc[last].pos_ not in ("CCONJ", "PUNCT")
                or not F.names_something(doc, nxt.start, nxt.end)):
            continue
        args = [p for p in args if p is not a and p is not nxt] + [
            _respan(a, doc, words, (a.start, last)), dataclasses.replace(nxt, role=a.role)]
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def _before_next_verb(task: Task, lus: set[int], doc, words: Sequence[str], joins) -> Task:
    """The task with an argument the extractor ran on over a conjunction and another task's verb ended at the
    conjunction ("bring me [the book which is on the table and open the fridge]": the fridge is the next
    task's)."""
    args = list(task.arguments)
    for i, a in enumerate(args):
        if a.start < 0:
            continue
        cut = next((j for j in range(a.start + 1, a.end - 1) if j + 1 in lus and _conjunction_at(doc, joins, j)), None)
        if cut is not None:
            args[i] = _respan(a, doc, words, (a.start, cut))
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def _clause_member(task: Task, others: Sequence[Span], taken: Sequence[Span], doc, words: Sequence[str],
                   joins) -> Task:
    """The task with the words after a clause said right after one of its arguments and a conjunction, that
    no argument and no verb took (``taken``), as one more argument of that role ("bring me [the book] [which is
    on the coffee table] and the mug": the mug, which neither tagger reads, was dropped); ``others``: the other
    tasks' extents."""
    for a in (a for a in task.arguments if a.start >= 0):
        for start, end in others:
            if start != a.end or not _conjunction_at(doc, joins, end):
                continue
            stop = _untaken_end(doc, taken, end + 1)
            if stop > end + 1 and doc[end + 1].pos_ != "VERB" and F.names_something(doc, end + 1, stop):
                return dataclasses.replace(task, arguments=[*task.arguments, _respan(a, doc, words, (end + 1, stop))])
    return task


def _gapped_member(task: Task, taken: Sequence[Span], doc, words: Sequence[str], joins) -> Task:
    """The task with the words between a conjunction right after its arguments and another of its arguments,
    that no argument and no verb took, as one more argument of the first argument's role, when other arguments
    stand between that one and the conjunction ("bring [the remote] [to alice] and the newspaper [to me]": the
    newspaper, which the extractor left out, was dropped and the remote brought to the speaker), or where the first
    argument ends in a phrase parallel to the other (:func:`_parallel_phrase`); :func:`_clauses` then makes the
    second clause its own task."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    for prev, nxt in zip(said, said[1:]):
        j = prev.end
        if nxt.start <= j + 1 or not _conjunction_at(doc, joins, j):
            continue
        if any(s < nxt.start and j < e for s, e in taken) or any(t.pos_ == "VERB" for t in doc[j + 1:nxt.start]):
            continue
        if not F.names_something(doc, j + 1, nxt.start):
            continue
        member = _respan(said[0], doc, words, (j + 1, nxt.start))
        if prev is not said[0]:
            return dataclasses.replace(task, arguments=[*task.arguments, member])
        parts = _parallel_phrase(prev, nxt, doc, words)
        if parts:
            return dataclasses.replace(task, arguments=[a for a in task.arguments if a is not prev] + parts + [member])
    return task


def _copular_pair(task: Task, taken: Sequence[Span], doc, words: Sequence[str], joins) -> Task:
    """The task of a copula ("is", "are") whose last argument is followed by words naming nothing, a conjunction,
    and a noun phrase with words after it, none of them taken, with those words in two members of the argument's
    role: "is [the radio] on and the tv off", the extractor's Theme "the radio" alone, is "the radio on" and "the tv
    off", as "is the tv on and the lamp off" is when the extractor takes it all; each is asked with its state (the
    radio's had been said of it alone, the tv's not at all)."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    if not said or task.lu_start < 0 or doc[task.lu_start].pos_ != "AUX":
        return task
    last = said[-1]
    j = next((i for i in range(last.end, len(doc)) if _conjunction_at(doc, joins, i)), None)
    if j is None or j == last.end or F.names_something(doc, last.end, j):
        return task
    stop = _untaken_end(doc, taken, j + 1)
    if (any(s < j + 1 and last.end < e for s, e in taken) or stop < j + 3 or not F.names_something(doc, j + 1, stop)
            or any(t.pos_ in ("VERB", "AUX") for t in doc[last.end:stop])):
        return task
    first, second = _respan(last, doc, words, (last.start, j)), _respan(last, doc, words, (j + 1, stop))
    return dataclasses.replace(task, arguments=[a for a in task.arguments if a is not last] + [first, second])


def _copular_statement(task: Task, taken: Sequence[Span], doc, words: Sequence[str], joins) -> Task:
    """The task of a copula said between two arguments and followed by a conjunction and a noun phrase with words
    after it, none of them taken, with those in one more argument of each role: "[the tv] is [on] and the radio off"
    is also the radio and "off", which :func:`_clauses` makes a task of its own (the radio had been dropped)."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    if len(said) != 2 or task.lu_start < 0 or doc[task.lu_start].pos_ != "AUX":
        return task
    subject, state = said
    j = state.end
    if subject.end != task.lu_start or state.start != task.lu_end or not _conjunction_at(doc, joins, j):
        return task
    stop = _untaken_end(doc, taken, j + 1)
    nouns = [i for i in range(j + 1, stop) if doc[i].pos_ in ("NOUN", "PROPN", "PRON")]
    if not nouns or any(t.pos_ in ("VERB", "AUX") for t in doc[j + 1:stop]):
        return task
    k = nouns[-1] + 1
    if k >= stop or not F.names_something(doc, j + 1, k):
        return task
    return dataclasses.replace(task, arguments=[*task.arguments, _respan(subject, doc, words, (j + 1, k)),
                                                _respan(state, doc, words, (k, stop))])


def _inner_clause(task: Task, doc, words: Sequence[str], joins) -> Task:
    """The task with a prepositional argument that runs on over a conjunction into a second clause, a noun phrase
    and a phrase with its own preposition ("give [the mug] [to bob and the book to alice]"), cut at the
    conjunction: the noun phrase after it takes the role of the noun-phrase argument right before, with the
    phrase, so that :func:`_clauses` makes the second clause its own task ("take [the mug] [to bob and the book
    to alice]" had brought the mug to Bob and then the mug again, to "the book to alice")."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    for prev, arg in zip(said, said[1:]):
        if (prev.end != arg.start or prev.role == arg.role or doc[arg.start].pos_ != "ADP"
                or doc[prev.start].pos_ == "ADP"):
            continue
        marker = doc[arg.start].lower_
        for j in range(arg.start + 2, arg.end - 2):
            if not _conjunction_at(doc, joins, j):
                continue
            again = _second_clause(doc, j, arg.end, marker)
            if again is None:
                continue
            first = _respan(arg, doc, words, (arg.start, j))
            second = dataclasses.replace(_respan(arg, doc, words, (j + 1, arg.end)), role=prev.role)
            return dataclasses.replace(task, arguments=[a for a in task.arguments if a is not arg] + [first, second])
    return task


def _second_clause(doc, j: int, end: int, marker: str) -> int | None:
    """Where, after the conjunction at ``j`` and before ``end``, a clause's phrase with the preposition ``marker``
    starts, a noun phrase before it ("and [the book] to alice"); None if none does. Only the noun phrase must
    name something: spaCy may tag "alice" a verb after "to"."""
    again = next((k for k in range(j + 2, end - 1) if doc[k].lower_ == marker), None)
    return again if again is not None and F.names_something(doc, j + 1, again) else None


def _clauses_in_one(task: Task, doc, words: Sequence[str], joins, types: Callable[[], Sequence[TypeSpan]]) -> Task:
    """The task with one argument that holds two clauses, each a noun phrase and a phrase with the same
    preposition ("give [the mug to bob and the book to alice]"), as four arguments: the noun phrases keep its
    role, the phrases take the one the argument-type predictor gives the first (asked only for such an
    argument), so that :func:`_clauses` makes the second clause its own task. Without another role for the
    phrase the argument stays ("the book on the table and the pen on the desk" may be two things)."""
    for arg in task.arguments:
        if arg.start < 0 or doc[arg.start].pos_ == "ADP":
            continue
        for j in range(arg.start + 3, arg.end - 3):
            if not _conjunction_at(doc, joins, j):
                continue
            first = next((i for i in range(arg.start + 1, j - 1) if doc[i].pos_ == "ADP"), None)
            if first is None or not F.names_something(doc, arg.start, first):
                continue
            again = _second_clause(doc, j, arg.end, doc[first].lower_)
            if again is None:
                continue
            role = next((r for s, e, r in types() if s == first and r != arg.role), None)
            if role is None:
                return task
            parts = [(arg.start, first, arg.role), (first, j, role), (j + 1, again, arg.role), (again, arg.end, role)]
            pieces = [dataclasses.replace(_respan(arg, doc, words, (s, e)), role=r) for s, e, r in parts]
            return dataclasses.replace(task, arguments=[a for a in task.arguments if a is not arg] + pieces)
    return task


def _parallel_phrase(first: Argument, nxt: Argument, doc, words: Sequence[str]) -> list[Argument]:
    """The first argument as a noun phrase and a phrase of ``nxt``'s role, where its own phrase starts with the
    preposition ``nxt`` starts with ("give [the remote to alice] and the newspaper [to me]": the extractor ran the
    first clause's recipient into its theme); [] otherwise ("the book on the table and the pen to me" stays)."""
    parts = _noun_then_phrase(first, first.role, nxt.role, doc, words)
    if not parts or nxt.role == first.role or doc[nxt.start].pos_ != "ADP":
        return []
    return parts if doc[parts[1].start].lower_ == doc[nxt.start].lower_ else []


def _conjunct_split(task: Task, doc, words: Sequence[str], types: Sequence[TypeSpan], joins) -> Task:
    """The task with an argument the extractor started at a list's conjunction, right after an argument,
    made the list's next member, of that argument's role ("put [the mug] [and the book on the table]"):
    the member is the conjunct spaCy coordinates with the argument's head, and a prepositional phrase
    after it takes the role the argument-type predictor gives those words, when that is another role
    ("on the table": the Goal), else stays in the member."""
    args = list(task.arguments)
    for a in sorted((a for a in task.arguments if _led_by_conjunction(a, doc, joins)), key=lambda a: a.start):
        prev = right_before(args, a)
        if prev is None:
            continue
        conj = next((t for t in doc[a.start + 1:a.end] if t.dep_ == "conj" and _conjoined_with(t, prev, task)), None)
        if conj is None:
            continue
        prep = next((c for c in conj.children if c.dep_ == "prep" and c.i > conj.i and c.right_edge.i == a.end - 1),
                    None)
        end = prep.i if prep is not None else a.end
        role = next((r for s, e, r in types if s <= end and a.end <= e and r != prev.role), None)
        if role is None:
            end = a.end  # no other role for the phrase: it stays in the member
        member = _respan(prev, doc, words, (a.start + 1, end))
        rest = [_respan(dataclasses.replace(a, role=role), doc, words, (end, a.end))] if end < a.end else []
        args = [p for p in args if p is not a] + [member] + rest
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def _conjoined_with(tok, prev: Argument, task: Task) -> bool:
    """Whether spaCy coordinates ``tok`` with the argument's head, or, a noun, with the task's verb where it should
    have with the argument ("put [the plate] [and the glass on the dining table]": "glass" a conjunct of "put")."""
    if prev.start <= tok.head.i < prev.end:
        return True
    return tok.pos_ in F.NOMINAL and task.lu_start <= tok.head.i < task.lu_end


def right_before(args: Sequence[Argument], arg: Argument) -> Argument | None:
    """The argument that ends where ``arg`` starts, if one does."""
    return next((p for p in args if p.start >= 0 and p.end == arg.start), None)


def _led_by_exclusion(arg: Argument, words: Sequence[str], exclusions: frozenset[str]) -> bool:
    """An argument that starts with an exclusion word: the extractor cut what it excludes from before it."""
    return 0 <= arg.start < arg.end - 1 and words[arg.start].lower() in exclusions


def _ending_in_exclusion(arg: Argument, words: Sequence[str], exclusions: frozenset[str]) -> bool:
    """An argument whose last word is an exclusion word ("bring me [the book, not] [the remote]"): the
    extractor cut what it excludes off after it."""
    return 0 <= arg.start < arg.end - 1 and words[arg.end - 1].lower() in exclusions


def _exclusion_joined(task: Task, doc, words: Sequence[str], exclusions: frozenset[str]) -> Task:
    """The task with an argument the extractor started at an exclusion word, right after another argument,
    joined to that one ("put [all the mugs] [except the red mug in the sink]": the red mug is no Goal but
    a mug not meant); a prepositional phrase ending it, hung inside it ("in the sink"), stays an argument
    of the role the extractor gave, which it must have seen there (the argument-type predictor, asked,
    gives the whole span that role too). So is one right after an argument that ends in an exclusion word
    ("bring me [the book, not] [the remote]")."""
    args = list(task.arguments)
    for a in sorted((a for a in task.arguments if _led_by_exclusion(a, words, exclusions)), key=lambda a: a.start):
        prev = right_before(args, a)
        if prev is None:
            continue
        end = next((t.i for t in doc[a.start + 2:a.end]
                    if t.dep_ == "prep" and t.right_edge.i == a.end - 1 and a.start <= t.head.i < t.i), a.end)
        args = rejoined(args, prev, a, end, doc, words, head=prev.head)
    for prev in sorted((a for a in args if _ending_in_exclusion(a, words, exclusions)), key=lambda a: a.start):
        cut = next((b for b in args if b.start == prev.end), None)
        if cut is not None:
            args = rejoined(args, prev, cut, cut.end, doc, words, head=prev.head)
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def rejoined(args: Sequence[Argument], prev: Argument, cut: Argument, end: int, doc, words: Sequence[str],
             head: str | None = None) -> list[Argument]:
    """The arguments with ``cut``'s words before ``end`` given back to ``prev``, the argument it was cut off
    (with ``head`` as its head if given, else the joined words' own), the rest of ``cut`` kept in its role."""
    joined = _respan(prev, doc, words, (prev.start, end))
    if head is not None:
        joined = dataclasses.replace(joined, head=head)
    rest = [_respan(cut, doc, words, (end, cut.end))] if end < cut.end else []
    return [p for p in args if p is not cut and p is not prev] + [joined] + rest


def _excluding(arg: Argument, words: Sequence[str], exclusions: frozenset[str]) -> int | None:
    """Where in the argument an exclusion word stands, if one does (not as its first word)."""
    return next((i for i in range(arg.start + 1, arg.end) if words[i].lower() in exclusions), None)


def _with_exclusions(task: Task, doc, words: Sequence[str], joins, exclusions: frozenset[str]) -> Task:
    """The task with an argument that excludes ("all the devices except the tv") joined to the arguments of
    its role the extractor cut off after it ("and the radio"): they continue what it excludes."""
    args = list(task.arguments)
    for role in dict.fromkeys(a.role for a in args):
        same = sorted((a for a in args if a.role == role and a.start >= 0), key=lambda a: a.start)
        if len(same) < 2 or _excluding(same[0], words, exclusions) is None:
            continue
        if _adjacent_members(same, joins, doc):
            whole = dataclasses.replace(_respan(same[0], doc, words, (same[0].start, same[-1].end)),
                                        head=same[0].head)
            args = [a for a in args if a not in same] + [whole]
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def _with_type_spans(task: Task, doc, words: Sequence[str], types: Sequence[TypeSpan],
                     taken: list[Span], joins) -> Task:
    """The task with its arguments widened to, or followed by, the argument-type spans that continue a list."""
    args = list(task.arguments)
    for i, a in enumerate(args):
        if a.start < 0:
            continue
        for start, end, role in types:
            if role != a.role:
                continue
            if (start <= a.start and end > a.end and any(joins(j) for j in range(a.end, end))
                    and not any(b.role != a.role and a.end <= b.start < end for b in args)):
                args[i] = _respan(a, doc, words, (a.start, end))  # the list the extractor cut short (over no other)
            elif (start >= a.end and _only_joining(doc, a.end, start, joins)
                  and not any(s < end and start < e for s, e in taken)):
                args.append(_respan(a, doc, words, (start, end)))  # one more member, with no verb of its own
    # an argument the widened one now holds ("switch on [the tv] and [the lamp]") is one of its members
    args = [a for a in args if not any(b is not a and b.role == a.role and b.start <= a.start and a.end <= b.end
                                       and (b.start, b.end) != (a.start, a.end) for b in args)]
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


#: the parts of speech of a noun phrase no argument took ("bob", "the cook"), and of its head
_PHRASE = frozenset({"DET", "ADJ", "NOUN", "PROPN", "PRON", "NUM"})
_HEADS = frozenset({"NOUN", "PROPN", "PRON"})


def _loose_first_object(task: Task, doc, words: Sequence[str], taken: list[Span], joins) -> Task:
    """The task with the noun phrase no argument took between a conjunction and an argument, where they are a second
    clause of two objects said without the verb: "give [alice] [the mug] and bob [the book]", the extractor's
    Recipient, Theme and Theme (it had asked "Which alice do you mean", the second Theme read as "the mug and bob"). The
    phrase takes the role of the first object before it, which :func:`_clauses` then reads as the second clause's."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    for first, second, third in zip(said, said[1:], said[2:]):
        if (first.end != second.start or first.role == second.role or third.role != second.role
                or doc[first.start].pos_ == "ADP" or not _conjunction_at(doc, joins, second.end)):
            continue
        loose = range(second.end + 1, third.start)
        if (not loose or any(s <= i < e for i in loose for s, e in taken)
                or any(doc[i].pos_ not in _PHRASE for i in loose) or doc[loose[-1]].pos_ not in _HEADS):
            continue
        phrase = _respan(first, doc, words, (loose[0], loose[-1] + 1))
        return dataclasses.replace(task, arguments=[*task.arguments, phrase])
    return task


def _gapped_objects(task: Task, doc, words: Sequence[str], taken: list[Span], joins) -> Task:
    """The task with a second clause of two objects said without the verb, which no argument took, as two more
    arguments of the first clause's objects' roles: "give [alice] [the newspaper] and bob the remote", where the
    extractor stopped at the conjunction (the argument-type predictor's Theme "bob the remote" had been given to
    Alice). spaCy's tree marks the clause: the first object after the conjunction is coordinated with the verb or
    with an object before, and the second is its own object, ending where the untaken words do."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    if task.lu_start < 0 or len(said) < 2:
        return task
    first, second = said[-2], said[-1]
    j = second.end
    if (first.end != second.start or first.role == second.role or doc[first.start].pos_ == "ADP"
            or not _conjunction_at(doc, joins, j)):
        return task
    stop = _untaken_end(doc, taken, j + 1)
    near = {task.lu_start, *range(first.start, second.end)}
    for tok in doc[j + 1:stop]:
        obj = next((c for c in tok.children if c.dep_ == "dobj" and c.i > tok.i and c.right_edge.i < stop), None)
        if tok.dep_ != "conj" or tok.head.i not in near or tok.pos_ not in _HEADS or obj is None:
            continue
        cut = obj.left_edge.i
        if (any(doc[i].pos_ not in _PHRASE for i in range(j + 1, cut))
                or not F.names_something(doc, cut, obj.right_edge.i + 1)):
            return task
        return dataclasses.replace(task, arguments=[*task.arguments, _respan(first, doc, words, (j + 1, cut)),
                                                    _respan(second, doc, words, (cut, obj.right_edge.i + 1))])
    return task


def _loose_gapped(task: Task, doc, words: Sequence[str], types: Sequence[TypeSpan], taken: list[Span], joins) -> Task:
    """The task with the words after its arguments that no argument took, where they are a gapped second clause: a
    phrase, a conjunction, then a phrase of the argument-type predictor led by the same preposition ("give [the mug]
    to alice and [the book] [to bob]", the extractor's Giving only "the mug"): one argument of that phrase's role
    over all of them, which the list splitter then reads as two clauses (:func:`_members_within`, :func:`_gapped`)."""
    said = [a for a in task.arguments if a.start >= 0]
    if not said or not types:
        return task
    start = max(a.end for a in said)
    if task.lu_end > start or start >= len(doc) or doc[start].pos_ not in ("ADP", "PART"):
        return task
    end = _untaken_end(doc, taken, start)
    conjunction = next((j for j in range(start + 1, end) if joins(j)), None)
    if conjunction is None:
        return task
    marker = doc[start].lower_
    span = next(((s, e, role) for s, e, role in types
                 if conjunction < s and e <= end and doc[s].lower_ == marker and doc[s].pos_ == "ADP"), None)
    if span is None or any(a.role == span[2] for a in said):
        return task
    loose = dataclasses.replace(said[-1], role=span[2], confidence=min(a.confidence for a in said))
    return dataclasses.replace(task, arguments=[*task.arguments, _respan(loose, doc, words, (start, span[1]))])


def _loose_conjunction(doc, conjunctions: frozenset[str], taken: list[Span], lus: set[int]) -> bool:
    """A conjunction in no argument and no lexical unit whose next word (past adverbs) starts no task."""
    for i, tok in enumerate(doc):
        if tok.lower_ not in conjunctions or any(s <= i < e for s, e in taken):
            continue
        j = i + 1
        while j < len(doc) and doc[j].pos_ == "ADV":
            j += 1
        if j < len(doc) and j not in lus:
            return True
    return False


def _only_joining(doc, start: int, end: int, joins) -> bool:
    """Between two members: a conjunction, and besides it only commas and adverbs ("and then")."""
    between = range(start, end)
    return (any(_conjunction_at(doc, joins, i) for i in between)
            and all(joins(i) or doc[i].pos_ == "ADV" for i in between))


def _per_member(task: Task, doc, words: Sequence[str], joins, exclusions: frozenset[str] = frozenset(),
                others: Sequence[Span] = ()) -> list[Task]:
    """One task per member of the first argument (in spoken order) that is a list; the task itself if none is
    (``others``: the other tasks' extents; one said wholly between two members may stand there)."""
    args = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    for role in dict.fromkeys(a.role for a in args):
        same = [a for a in args if a.role == role]
        members = [m for a in (_adjacent_members(same, joins, doc, others) if len(same) > 1 else same)
                   for m in (_members_within(a, doc, words, joins, _excluding(a, words, exclusions)) or [a])]
        if len(members) > 1:
            rest = [a for a in task.arguments if a.role != role]
            return [dataclasses.replace(task, arguments=_gapped(task, rest, members, m, doc, words)) for m in members]
    return [task]


def _clauses(task: Task, doc, words: Sequence[str], joins) -> list[Task]:
    """The task, or the two clauses of one said twice with the verb left out of the second: an argument of a
    role it already has right after a conjunction, only arguments of other roles between the two ("take
    [the mug] [from the table] and [the book from the desk]"). The second takes the words before, shared
    ("bring [me] ..."); where the earlier arguments between end in a prepositional phrase, the second's own
    prepositional phrase takes that one's role ("from the desk": the Source)."""
    said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
    for a2 in said:
        j = a2.start - 1
        a1 = next((a for a in said if a.role == a2.role and a.end <= j), None)
        if a1 is None or not _conjunction_at(doc, joins, j):
            continue
        mids = [a for a in said if a1.end <= a.start and a.end <= j]
        if (not mids or any(a.role == a2.role for a in mids) or not _next_to(a1, mids[0], task, doc)
                or mids[-1].end != j or any(x.end != y.start for x, y in zip(mids, mids[1:]))):
            continue
        shared = [a for a in task.arguments if a.start < a1.start]
        after = [a for a in said if a.start > a2.start]
        own = [a2]
        if doc[mids[-1].start].pos_ == "ADP" and not any(a.role == mids[-1].role for a in after):
            own = _noun_then_phrase(a2, a2.role, mids[-1].role, doc, words) or own
        return [dataclasses.replace(task, arguments=shared + [a1] + mids),
                dataclasses.replace(task, arguments=shared + own + after)]
    return [task]


def _next_to(a: Argument, b: Argument, task: Task, doc) -> bool:
    """Whether ``b`` is said right after ``a``, or right after the task's copula said right after ``a`` ("[the tv]
    is [on]")."""
    return b.start == a.end or (a.end == task.lu_start and b.start == task.lu_end
                                and doc[task.lu_start].pos_ == "AUX")


def _noun_then_phrase(arg: Argument, noun_role: str, phrase_role: str, doc, words: Sequence[str]) -> list[Argument]:
    """An argument that is a noun phrase and then a prepositional phrase ("the plate on the table") as two,
    of the roles given; [] if it is not one."""
    cut = next((i for i in range(arg.start + 1, arg.end) if doc[i].pos_ == "ADP"), None)
    if cut is None or doc[arg.start].pos_ == "ADP" or not F.names_something(doc, arg.start, cut):
        return []
    return [_respan(dataclasses.replace(arg, role=noun_role), doc, words, (arg.start, cut)),
            _respan(dataclasses.replace(arg, role=phrase_role), doc, words, (cut, arg.end))]


def _gapped(task: Task, rest: list[Argument], members: list[Argument], member: Argument, doc,
            words: Sequence[str]) -> list[Argument]:
    """A member's task's arguments: the others and the member, or, where the list's first member is a
    prepositional phrase right after another argument (or after a copula right after it) and this one a noun
    phrase and then a prepositional phrase, that noun phrase in the other's place ("put [the mug] [in the sink]
    and [the plate on the table]": the plate goes on the table, the verb left out of the second clause; "[the
    mug] is [in the kitchen] and [the book on the table]")."""
    first = members[0]
    before = next((a for a in rest if a.start >= 0 and _next_to(a, first, task, doc) and doc[a.start].pos_ != "ADP"),
                  None)
    prepositional = doc[first.start].pos_ == "ADP" or _repeated_marker(doc, (first.start, first.end),
                                                                        [(m.start, m.end) for m in members[1:]])
    if member is first or before is None or not prepositional:
        return rest + [member]
    parts = _noun_then_phrase(member, before.role, member.role, doc, words)
    return [a for a in rest if a is not before] + parts if parts else rest + [member]


def _untaken_end(doc, taken: Sequence[Span], start: int) -> int:
    """Where the words from ``start`` that no argument and no verb took (``taken``) end."""
    return next((i for i in range(start, len(doc)) if any(s <= i < e for s, e in taken)), len(doc))


def _conjunction_at(doc, joins, i: int) -> bool:
    """Whether token i is a list's conjunction ("and"), not a comma: where one clause or member ends and the next begins."""
    return 0 <= i < len(doc) and joins(i) and doc[i].pos_ == "CCONJ"


def _joiner(doc, conjunctions: frozenset[str]) -> Callable[[int], bool]:
    """Whether token i joins two members: a listed conjunction, or a comma."""
    def joins(i: int) -> bool:
        tok = doc[i]
        return tok.lower_ in conjunctions or (tok.text == "," and tok.pos_ == "PUNCT")
    return joins


def _adjacent_members(same: list[Argument], joins, doc, others: Sequence[Span] = ()) -> list[Argument]:
    """Arguments of one role with nothing but joining words (a conjunction, commas, "then") between them, and
    the words of another task said wholly between them ("the book [which is on the table] and the mug", not
    "here [and put them on the table next] to the couch", where the second is inside the other task)."""
    for a, b in zip(same, same[1:]):
        between = range(a.end, b.start)
        inside = {i for s, e in others if a.end <= s and e <= b.start for i in range(s, e)}
        if not between or not all(joins(i) or doc[i].pos_ == "ADV" or i in inside for i in between):
            return []
    return same


def _extent(task: Task) -> Span:
    """From the first to the last word of the task's verb and of its arguments said ((0, 0) if none is)."""
    spans = [(a.start, a.end) for a in task.arguments if a.start >= 0]
    spans += [(task.lu_start, task.lu_end)] if task.lu_start >= 0 else []
    return (min(s for s, _ in spans), max(e for _, e in spans)) if spans else (0, 0)


def _members_within(arg: Argument, doc, words: Sequence[str], joins, excluding: int | None = None) -> list[Argument]:
    """The members of a list inside one argument span, or [] when it is not one.

    The list is the span's head and what is coordinated with it, not a phrase that
    modifies the head: "the person with the blonde hair and the black pants" is one
    person (the conjunction joins what the person wears).  A cut is taken when spaCy
    attaches it to the head or to a conjunct of it, or when no preposition lies between
    the head and it (spaCy's small model often hangs a list's conjunction elsewhere), or
    when it hangs on a word before it and the head comes after it: two things each said
    with its state ("is [the door closed] and [the tv on]", the head "tv"), or on a word outside
    the span, as the word before it does: both members' words hang on what they share ("is [the tv
    on] and [the lamp off]", "and" and "on" on "is"; not "this is [a bedroom with one bed and two night
    stands]", "bed" in the first).
    """
    head = F.semantic_head(doc, arg.start, arg.end)
    chain = _conjuncts(doc[head], range(arg.start, arg.end))
    last = arg.end - 1 if excluding is None else excluding  # a list after "except" is what is not meant
    if excluding is not None and joins(excluding - 1):
        last = excluding - 1  # ... and so is a member "and not", ", not" leads ("the mug and not the book")
    cuts = [i for i in range(arg.start + 1, last)
            if joins(i) and doc[i].dep_ in ("cc", "punct")
            and (doc[i].head.i in chain or (i > head and not any(doc[j].pos_ == "ADP" for j in range(head + 1, i)))
                 or arg.start <= doc[i].head.i < i < head or _each_on_its_own(doc, arg, i))]
    if not any(doc[i].dep_ == "cc" for i in cuts):
        return []
    spans, start = [], arg.start
    for i in cuts + [arg.end]:
        if i > start:
            spans.append((start, i))
        start = i + 1
    if len(spans) < 2 or not all(F.names_something(doc, *s) or _repeated_marker(doc, s, spans[k + 1:])
                                 for k, s in enumerate(spans)):
        return []
    return [_respan(arg, doc, words, s) for s in spans]


def _repeated_marker(doc, span: Span, later: Sequence[Span]) -> bool:
    """Whether a member's first word is a preposition a later member says again inside it, the gapped shape
    ("bring the mug [to alice] and [the book to bob]"): the member is that preposition's phrase, whatever spaCy
    made of its words (the small pipeline tags a lower-case name after "to" a verb, and "to" its particle)."""
    word = doc[span[0]].lower_
    return span[1] - span[0] > 1 and any(doc[j].pos_ == "ADP" and doc[j].lower_ == word
                                         for s, e in later for j in range(s + 1, e))


def _each_on_its_own(doc, arg: Argument, i: int) -> bool:
    """Whether the conjunction at i and the word before it both hang on a word outside the argument."""
    return not any(arg.start <= doc[j].head.i < arg.end for j in (i - 1, i))


def _conjuncts(head, within: range) -> set[int]:
    """The head and, through spaCy's ``conj`` links inside the span, every member coordinated with it."""
    found, todo = {head.i}, [head]
    while todo:
        for child in todo.pop().children:
            if child.dep_ == "conj" and child.i in within and child.i not in found:
                found.add(child.i)
                todo.append(child)
    return found


def _respan(arg: Argument, doc, words: Sequence[str], span: Span) -> Argument:
    """The argument over other words, with their semantic head: a list's member, or a span put back together."""
    start, end = span
    head = F.semantic_head(doc, start, end)
    return dataclasses.replace(arg, text=" ".join(words[start:end]), start=start, end=end,
                               head=words[head].lower())
