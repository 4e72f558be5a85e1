"""Typed ASP facts for a parsed instruction, the dialogue's hints and the configuration.

User words become clingo ``String`` symbols built with clingo's symbol API and
are handed to the program through the backend, so an instruction full of ASP
syntax (quotes, ``:-``, ``#show``, ``%``) is read as words, never as rules.
The fact schema is documented at the top of ``rules/world.lp``.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass
from typing import Iterable, Iterator

import clingo

from .. import catalogue
from ..kb.fluents import symbol_builder
from ..outcome import Hints
from ..tasks import Argument, ParsedInstruction, Task
from .prune import key as prune_key

_WORD = re.compile(r"[^\W_]+(?:'[^\W_]+)?|\d+", re.UNICODE)

#: The predicates of the facts this module gives the program (whatever their arity): what
#: depends on them is decided per instruction, the rest once per world (program.py).
INPUT_PREDICATES = frozenset({"task", "reading", "lu", "lu_word", "words", "head", "ngram", "lemma_gram", "confidence",
                              "hint_ref", "hint_frame", "option", "said", "arg_at", "lu_at",
                              "region_phrase", "phrase_part", "cut", "earlier", "numeral", "one_gram",
                              "unattended", "attribute", "predicated", "conditioned", "was_at",
                              "done_before", "stated", "copy_group"})

#: The longest n-gram of the whole instruction given as ``said/3`` (longer labels are rare).
SAID_MAX = 4

#: The parts of speech of the words before a head that describe the thing (spaCy tags lower-cased
#: "green mug" PROPN PROPN as often as ADJ NOUN).
DESCRIBING = frozenset({"ADJ", "NOUN", "PROPN"})
#: ... and of a word said last, after a noun of the argument, that says something of the thing ("the milk
#: cold" of "is the milk cold", "the door locked"): an adjective or a participle.
PREDICATING = frozenset({"ADJ", "VERB"})
#: The parts of speech of the word such a word follows ("the oven hot": spaCy's "oven" an adjective; "it cold") ...
NOUNS = frozenset({"NOUN", "PROPN", "ADJ", "PRON"})
#: ... and of every word before it: a plain noun phrase ("a bedroom with one bed and two night stands" says
#: nothing of a bedroom, spaCy's "stands" a verb).
NOUN_PHRASE = frozenset({"DET", "NUM", "PRON"}) | DESCRIBING
#: ... and of the nouns a pronoun head determines ("which people", "what food").
DETERMINED = frozenset({"NOUN", "PROPN"})

#: Where an argument's words came from (the ``Src`` column of ``words/4``).
INSTRUCTION = clingo.Function("instruction")
DIALOGUE = clingo.Function("dialogue")
#: The role of the words after a cut (world.lp names it by the reading's templates.lp recut/3).
AFTER = clingo.Function("after")


#: A fact before it is a symbol: its predicate's name, then its arguments (``str`` a quoted string).
Spec = tuple


def fact(name: str, *args: clingo.Symbol | str | int) -> clingo.Symbol:
    """A fact whose Python ``str`` arguments become quoted clingo strings.

    Built with the KB's C-API symbol builder: an instruction has hundreds of facts, and
    clingo's public constructors were most of the time spent making them.
    """
    build = symbol_builder()
    return build.function(name, [_term(a, build) for a in args])


#: strings and numbers made into symbols, by value (clingo keeps every symbol made anyway; the
#: words of instructions and small numbers recur, and each symbol made costs a foreign call)
_STRINGS: dict[str, clingo.Symbol] = {}
_NUMBERS: dict[int, clingo.Symbol] = {}
_MEMO_LIMIT = 100_000


def _term(value: clingo.Symbol | str | int, build=None) -> clingo.Symbol:
    kind = type(value)
    if kind is str:
        sym = _STRINGS.get(value)
        if sym is None:
            sym = _remember(_STRINGS, value, (build or symbol_builder()).string(value))
        return sym
    if kind is int:
        sym = _NUMBERS.get(value)
        if sym is None:
            sym = _remember(_NUMBERS, value, (build or symbol_builder()).number(value))
        return sym
    if isinstance(value, clingo.Symbol):
        return value
    if isinstance(value, bool):
        raise TypeError("booleans are not ASP terms")
    if isinstance(value, int):
        return (build or symbol_builder()).number(value)
    return (build or symbol_builder()).string(value)


def _remember(memo: dict, value: object, sym: clingo.Symbol) -> clingo.Symbol:
    if len(memo) >= _MEMO_LIMIT:
        memo.clear()
    memo[value] = sym
    return sym


def permille(p: float) -> int:
    """Weights as integers: clingo aggregates work on integers."""
    return max(0, min(1000, round(float(p) * 1000)))


def words_of(text: str) -> list[str]:
    return [w.lower() for w in _WORD.findall(text)]


def ngrams(words: list[str], heads: set[str]) -> Iterator[tuple[str, int, int]]:
    """Every contiguous n-gram (also run together), its length and whether it contains a head word.

    With no head known (a reply typed in the dialogue), every n-gram counts as
    containing it, so the longest label match still wins.
    """
    for i in range(len(words)):
        for j in range(i + 1, len(words) + 1):
            gram = words[i:j]
            has_head = not heads or any(w in heads for w in gram)
            for spelling in spellings(gram):
                yield spelling, j - i, int(has_head)


def spellings(gram: list[str]) -> Iterator[str]:
    """The ways a label may be written for these words: as said, run together ("cell phone" names a
    "cellphone") and without hyphens ("bath-tub" names a "bathtub").  One list for the tasks'
    arguments and for the words said around them, so an antecedent matches the same labels either way."""
    joined = " ".join(gram)
    yield joined
    if len(gram) > 1:
        yield "".join(gram)
    if "-" in joined:
        yield joined.replace("-", "")


def _span_words(arg: Argument, parsed: ParsedInstruction) -> tuple[list[str], list[str]]:
    """The argument's words and lemmas: from its token span if known, else from its text."""
    if 0 <= arg.start < arg.end <= len(parsed.tokens):
        toks = [t.lower() for t in parsed.tokens[arg.start:arg.end]]
        lems = [l.lower() for l in parsed.lemmas[arg.start:arg.end]] if len(parsed.lemmas) == len(parsed.tokens) else []
        return toks, lems
    return words_of(arg.text), []


def argument_facts(k: int, role: str | clingo.Symbol, src: clingo.Symbol, text: str, words: list[str],
                   lemmas: list[str], head: str, confidence: float) -> Iterator[Spec]:
    """words/4, head/4, ngram/6, lemma_gram/4 and confidence/3 facts of one argument."""
    head = head.lower().strip()
    heads = {head} if head else ({words[-1]} if words else set())
    if head and lemmas and head in words:  # the head's lemma, by position
        heads.add(lemmas[words.index(head)])
    elif head and lemmas and head in lemmas:
        heads.add(words[lemmas.index(head)])
    yield ("words", k, role, src, " ".join(text.lower().split()))
    for h in sorted(heads):
        yield ("head", k, role, src, h)
    grams = set(ngrams(words, heads if head else set()))
    said = {gram for gram, _, _ in grams}
    if lemmas and lemmas != words:
        grams |= set(ngrams(lemmas, heads if head else set()))
    for gram, n, has_head in sorted(grams):
        yield ("ngram", k, role, src, gram, n, has_head)
    for gram in sorted({gram for gram, _, _ in grams} - said):  # "glass" of "the glasses", not said
        yield ("lemma_gram", k, role, src, gram)
    yield ("confidence", k, role, permille(confidence))


def task_facts(k: int, task: Task, parsed: ParsedInstruction) -> Iterator[Spec]:
    yield ("task", k)
    readings: dict[str, float] = {task.frame: task.confidence}
    for frame, p in task.alternatives:
        readings[frame] = max(p, readings.get(frame, 0.0))
    for frame, p in readings.items():
        yield ("reading", k, frame, permille(p))
    lu = " ".join(task.lexical_unit.lower().split())
    yield ("lu", k, lu)
    if 0 <= task.lu_start < task.lu_end:
        yield ("lu_at", k, task.lu_start, task.lu_end)
    for w in words_of(lu):
        yield ("lu_word", k, w)
    for arg in task.arguments:
        src = DIALOGUE if arg.source == "dialogue" else INSTRUCTION
        yield from _span_facts(k, arg.role, src, arg, parsed)
        if arg.source == "instruction" and 0 <= arg.start < arg.end:
            yield ("arg_at", k, arg.role, arg.start)


@dataclass(frozen=True)
class Region:
    """An argument and the one said right after it, if any: where the world may move the boundary."""

    first: Argument
    next: Argument | None
    end: int
    #: the phrases after the first argument's head that lie in no other such phrase, and the phrase that ends
    #: each of those: (start, end, head, marker)
    phrases: tuple[tuple[int, int, int, str], ...]


def regions(task: Task, parsed: ParsedInstruction) -> Iterator[Region]:
    said = sorted((a for a in task.arguments
                   if a.source == "instruction" and 0 <= a.start < a.end <= len(parsed.tokens)), key=lambda a: a.start)
    for i, first in enumerate(said):
        head = _head_at(first, parsed)
        nxt = said[i + 1] if i + 1 < len(said) and said[i + 1].start == first.end else None
        end = nxt.end if nxt else first.end
        inner = [p for p in parsed.phrases if head < p[0] and p[1] <= end]
        top = [p for p in inner if not any(q != p and q[0] <= p[0] and p[1] <= q[1] for q in inner)]
        # and, for each of them, the outermost phrase ending it ("on the table [on the couch]": the parse
        # hangs it on the table, the world may say it is where the thing goes)
        last = [min(ends) for q in top if (ends := [p for p in inner if q[0] < p[0] and p[1] == q[1]])]
        yield Region(first, nxt, end, tuple(sorted(top + last)))


def cut_facts(k: int, task: Task, parsed: ParsedInstruction) -> Iterator[Spec]:
    """Where each argument's words might end instead: at a prepositional phrase after its head.

    In each region, each of its phrases may be the first of the words that say
    where the thing should go, or the region's end may be (the second argument
    said where the thing is).  For each such cut that is not the parser's own:
    cut(K, Role, X, Next, B) (B: the parser's cut) and the words before it (Role, source cut(Role, X))
    and after it (role ``after``); and region_phrase/5 (phrase_part/5 for the
    phrases inside each) for the rules to test against the world (world.lp).  Only syntax here: which roles
    may be cut, and where, is the rules' to say.
    """
    for region in regions(task, parsed):
        first = region.first
        for top in region.phrases:
            for p in [q for q in parsed.phrases if top[0] <= q[0] and q[1] <= top[1]]:
                for w in sorted({parsed.tokens[p[2]].lower(), *(parsed.lemmas[p[2]:p[2] + 1] if parsed.lemmas else [])}):
                    yield ("region_phrase" if p == top else "phrase_part", k, first.role, top[0], p[3], w.lower())
        for x in sorted({*(p[0] for p in region.phrases), region.end} - {first.end}):
            src = clingo.Function("cut", [clingo.String(first.role), clingo.Number(x)])
            yield ("cut", k, first.role, x, region.next.role if region.next else "", first.end)
            yield from _span_facts(k, first.role, src, _piece(first, x, parsed), parsed)
            if x < region.end:
                yield from _span_facts(k, AFTER, src, _after(region, x, parsed), parsed)


def recut_arguments(task: Task, parsed: ParsedInstruction, cuts: dict[str, int],
                    moved: dict[str, int], starts: dict[str, int] | None = None) -> list[Argument]:
    """The task's arguments with the boundaries the rules moved (cut_at/3; moved/3: the role of the words after;
    starts_at/3: an argument whose words start at a later phrase, those before it another argument's)."""
    args = list(task.arguments)
    for region in regions(task, parsed):
        start = (starts or {}).get(region.first.role)
        if start is not None:
            args = [_rest(region, start, parsed) if a is region.first else a for a in args]
        x = cuts.get(region.first.role)
        if x is None:
            continue
        args = [a for a in args if a is not region.first and a is not region.next]
        args.append(_piece(region.first, x, parsed))
        role = next((r for r, at in moved.items() if at == x), None)
        if role is not None and x < region.end:
            args.append(dataclasses.replace(_after(region, x, parsed), role=role))
    return sorted(args, key=lambda a: (a.start < 0, a.start))


def _piece(first: Argument, x: int, parsed: ParsedInstruction) -> Argument:
    return dataclasses.replace(first, text=" ".join(parsed.tokens[first.start:x]), end=x)


def _rest(region: Region, x: int, parsed: ParsedInstruction) -> Argument:
    """The region's first argument from the phrase at ``x`` on."""
    first = region.first
    return dataclasses.replace(first, text=" ".join(parsed.tokens[x:first.end]), start=x,
                               head=_phrase_head(region, x, parsed))


def _after(region: Region, x: int, parsed: ParsedInstruction) -> Argument:
    return Argument("", " ".join(parsed.tokens[x:region.end]), x, region.end, _phrase_head(region, x, parsed),
                    region.first.confidence)


def _phrase_head(region: Region, x: int, parsed: ParsedInstruction) -> str:
    """The head word of the region's phrase that starts at ``x``."""
    return parsed.tokens[next(p[2] for p in region.phrases if p[0] == x)].lower()


def _head_at(arg: Argument, parsed: ParsedInstruction) -> int:
    """The position of an argument's head word in its span (its last word when the head is not in it)."""
    span = [t.lower() for t in parsed.tokens[arg.start:arg.end]]
    lemmas = [l.lower() for l in parsed.lemmas[arg.start:arg.end]]
    for row in (span, lemmas):
        if arg.head in row:
            return arg.start + row.index(arg.head)
    return arg.end - 1


def _span_facts(k: int, role: str | clingo.Symbol, src: clingo.Symbol, arg: Argument,
                parsed: ParsedInstruction) -> Iterator[Spec]:
    """argument_facts of an argument's own words (a task's, or a piece of one cut by the rules) as ``role``."""
    words, lemmas = _span_words(arg, parsed)
    if not (len(parsed.tags) == len(parsed.tokens) and 0 <= arg.start < arg.end <= len(parsed.tokens)):
        yield from argument_facts(k, role, src, arg.text, words, lemmas, arg.head, arg.confidence)
        return
    head = _head_at(arg, parsed)
    last = arg.end - 1
    predicated = last > arg.start and parsed.tags[last] in PREDICATING and parsed.tags[last - 1] in NOUNS and \
        all(tag in NOUN_PHRASE for tag in parsed.tags[arg.start:last])
    thing = arg.head
    if predicated and head == last:  # "is the dishwasher hot", spaCy's head "hot": the thing is the dishwasher
        head, thing = last - 1, parsed.lemmas[last - 1].lower()
    noun = _noun_after(parsed, head, arg.end)
    if noun is not None:  # "which people are in the kitchen", spaCy's head "which": the thing is people
        head, thing = noun, parsed.lemmas[noun].lower()
    yield from argument_facts(k, role, src, arg.text, words, lemmas, thing, arg.confidence)
    for p in range(arg.start, head):  # "the green mug": what the world must know of the thing to tell it
        if parsed.tags[p] in DESCRIBING:
            yield ("attribute", k, role, src, parsed.tokens[p].lower())
    if predicated:
        yield ("predicated", k, role, src, parsed.tokens[last].lower(), " ".join(parsed.tokens[arg.start:last]))


def _noun_after(parsed: ParsedInstruction, head: int, end: int) -> int | None:
    """The last of the nouns right after a pronoun head that determines them ("which people", "what food"), if any."""
    if parsed.tags[head] != "PRON" or head + 1 >= end or parsed.tags[head + 1] not in DETERMINED:
        return None
    noun = head + 1
    while noun + 1 < end and parsed.tags[noun + 1] in DETERMINED:
        noun += 1
    return noun


def _said_grams(parsed: ParsedInstruction, read_as: dict[int, str] | None = None) -> list[tuple[int, int, str]]:
    """(P, N, "w..") for the instruction's word and lemma n-grams of at most SAID_MAX words, the words at
    ``read_as``'s positions read as it says (then only the n-grams over one of them)."""
    read_as = read_as or {}
    rows = [[read_as.get(i, t.lower()) for i, t in enumerate(parsed.tokens)]]
    if len(parsed.lemmas) == len(parsed.tokens):
        rows.append([read_as.get(i, l.lower()) for i, l in enumerate(parsed.lemmas)])
    grams = set()
    for row in rows:
        for i in range(len(row)):
            for n in range(1, min(SAID_MAX, len(row) - i) + 1):
                if not read_as or any(i <= j < i + n for j in read_as):
                    grams.update((i, n, spelling) for spelling in spellings(row[i:i + n]))
    return sorted(grams)


def said_facts(parsed: ParsedInstruction) -> Iterator[Spec]:
    """said(P, N, "w..") for the instruction's word and lemma n-grams: the antecedents a pronoun
    may take beyond the tasks' arguments ("i lost my ring ... can you search for it")."""
    for i, n, gram in _said_grams(parsed):
        yield ("said", i, n, gram)


#: The largest numeral given its value (clingo's integers are 32-bit).
NUMERAL_MAX = 10 ** 6


def numeral_facts(parsed: ParsedInstruction) -> Iterator[Spec]:
    """numeral("12", 12) for each word of digits: what a count says, which no word list can hold."""
    for word in sorted({t for t in parsed.tokens if t.isascii() and t.isdigit()}):
        if int(word) <= NUMERAL_MAX:
            yield ("numeral", word, int(word))


def hint_facts(hints: Hints) -> Iterator[Spec]:
    for (k, role), text in sorted(hints.arguments.items()):
        yield from argument_facts(k, role, DIALOGUE, text, words_of(text), [], "", 1.0)
    for (k, role), iri in sorted(hints.referents.items()):
        yield ("hint_ref", k, role, iri)
    for k, frame in sorted(hints.frames.items()):
        yield ("hint_frame", k, frame)
    for rank, iri in enumerate(hints.earlier):
        yield ("earlier", iri, rank)
    for thing, holder in hints.moved:
        yield ("was_at", thing, holder)
    for k, group in sorted(hints.copy_groups.items()):
        yield ("copy_group", k, group)
    for k in sorted(hints.done_before):
        yield ("done_before", k)


def option_facts(world_context: bool, coreference: bool) -> Iterator[Spec]:
    if world_context:
        yield ("option", clingo.Function("world_context"))
    if coreference:
        yield ("option", clingo.Function("coreference"))


class FactSet:
    """An instruction's facts twice, made from the same values: as clingo symbols (for the
    Control) and as the rows prune.py reads (which it would otherwise parse back from the
    symbols' text, a tenth of a solve)."""

    def __init__(self, specs: Iterable[Spec] = ()):
        self.symbols: list[clingo.Symbol] = []
        self.rows: list[tuple[str, tuple]] = []
        self._keys: dict[int, tuple[clingo.Symbol, object]] = {}
        self.extend(specs)

    def extend(self, specs: Iterable[Spec]) -> None:
        """One pass over each spec's arguments makes both: a solve's facts are a few hundred."""
        build, keys, strings, numbers = symbol_builder(), self._keys, _STRINGS, _NUMBERS
        symbols, rows = self.symbols, self.rows
        for spec in specs:
            terms, row = [], []
            for a in spec[1:]:
                kind = type(a)
                if kind is str or kind is int:
                    sym = (strings if kind is str else numbers).get(a)
                    terms.append(sym if sym is not None else _term(a, build))
                    row.append(a)
                    continue
                terms.append(_term(a, build))
                known = keys.get(id(a))  # the same few symbols recur (instruction, a cut's source)
                if known is None or known[0] is not a:
                    known = keys[id(a)] = (a, prune_key(a))
                row.append(known[1])
            symbols.append(build.function(spec[0], terms))
            rows.append((spec[0], tuple(row)))

    def __iter__(self) -> Iterator[clingo.Symbol]:
        return iter(self.symbols)


#: Universal tags of a head that stands for no noun: "two of the mugs", "all of them".
_NO_NOUN = frozenset({"NUM", "DET", "PRON"})


def standing_for(parsed: ParsedInstruction, one_words: frozenset[str]) -> dict[int, str]:
    """Token position -> the noun (a lemma) a word of ``one_words`` there stands for: the head of the
    nearest argument before it of the same role or holding it ("the red mug and the blue one": mug), else the
    last noun before it in its own argument."""
    if not one_words or not any(t.lower() in one_words for t in parsed.tokens):
        return {}
    args = [a for t in parsed.tasks for a in t.arguments if a.source == "instruction" and 0 <= a.start < a.end]
    tags = parsed.tags if len(parsed.tags) == len(parsed.tokens) else [""] * len(parsed.tokens)
    heads = [(j, a) for a in args if (j := _head_at(a, parsed)) < len(parsed.lemmas)
             and parsed.tokens[j].lower() not in one_words and tags[j] not in _NO_NOUN]
    out = {}
    for i, token in enumerate(parsed.tokens):
        if token.lower() not in one_words:
            continue
        roles = {a.role for a in args if a.start <= i < a.end}
        before = [(j, a) for j, a in heads if j < i and (a.role in roles or a.start <= i < a.end)]
        if before:
            out[i] = parsed.lemmas[max(before, key=lambda h: h[0])[0]].lower()
        elif nouns := [j for a in args if a.start <= i < a.end for j in range(a.start, i) if tags[j] == "NOUN"]:
            out[i] = parsed.lemmas[nouns[-1]].lower()  # "one of the mugs except the red one": its own noun
    return out


def unattended_facts(parsed: ParsedInstruction) -> Iterator[Spec]:
    """unattended(P, "lemma", "words") for the command verbs said alongside the tasks that evoke none, with the
    words from the verb on (nlu/unattended.py)."""
    lemmas = parsed.lemmas if len(parsed.lemmas) == len(parsed.tokens) else parsed.tokens
    for start, end in parsed.unattended:
        if 0 <= start < end <= len(parsed.tokens):
            yield ("unattended", start, lemmas[start].lower(), " ".join(parsed.tokens[start:end]).lower())


def condition_facts(parsed: ParsedInstruction) -> Iterator[Spec]:
    """conditioned(P, Q): the task whose verb is said from token P is the condition of the one said from Q
    (nlu/conditional.py); stated(P): the task whose verb is said from P is said as a statement (nlu/stated.py)."""
    for p, q in parsed.conditions:
        yield ("conditioned", p, q)
    for p in parsed.statements:
        yield ("stated", p)


def one_facts(parsed: ParsedInstruction) -> Iterator[Spec]:
    """one_gram(K, Role, instruction, "w..", N) and said(P, N, "w..") for the n-grams over a one-word read as the
    noun it stands for (:func:`standing_for`): the rules take "the blue one" for the blue mug where those words
    name it, and "except the red one" as excluding the red mug; where they name nothing, "one" stays a pronoun."""
    standing = standing_for(parsed, catalogue.one_words())
    if not standing:
        return
    grams = _said_grams(parsed, standing)
    for p, n, gram in grams:
        yield ("said", p, n, gram)
    for k, task in enumerate(parsed.tasks):
        for arg in task.arguments:
            if arg.source == "instruction" and 0 <= arg.start < arg.end:
                for p, n, gram in grams:
                    if arg.start <= p and p + n <= arg.end:
                        yield ("one_gram", k, arg.role, INSTRUCTION, gram, n)


def instruction_facts(parsed: ParsedInstruction, hints: Hints | None, world_context: bool = True,
                      coreference: bool = True) -> FactSet:
    """All facts describing one instruction, its hints and the configuration."""
    out = FactSet()
    for k, task in enumerate(parsed.tasks):
        out.extend(task_facts(k, task, parsed))
        if world_context:  # only the world decides where a thing's words end
            out.extend(cut_facts(k, task, parsed))
    if coreference:  # only pronoun resolution reads them
        out.extend(said_facts(parsed))
        out.extend(one_facts(parsed))
    out.extend(numeral_facts(parsed))
    out.extend(unattended_facts(parsed))
    out.extend(condition_facts(parsed))
    if hints:
        out.extend(hint_facts(hints))
    out.extend(option_facts(world_context, coreference))
    return out


def add_facts(ctl: clingo.Control, facts: Iterable[clingo.Symbol]) -> None:
    """Ground facts through the backend: symbols, never program text.

    Through clingo's own cffi binding (as the KB's symbol builder), with the buffers made
    once: the public ``add_atom`` and ``add_rule`` allocate their arguments anew for each
    fact, and a solve adds a few hundred.  A call that fails is made again through the
    public API, so clingo raises its own error.
    """
    with ctl.backend() as backend:
        try:
            from clingo._internal import _ffi, _lib  # clingo >= 5.5

            rep, add_atom, add_rule = backend._rep, _lib.clingo_backend_add_atom, _lib.clingo_backend_rule
            p_sym, head, null = _ffi.new("clingo_symbol_t*"), _ffi.new("clingo_atom_t[1]"), _ffi.NULL
        except (ImportError, AttributeError):
            rep = None
        for sym in facts:
            if rep is not None:
                p_sym[0] = sym._rep
                if add_atom(rep, p_sym, head) and add_rule(rep, False, head, 1, null, 0):
                    continue
            backend.add_rule([backend.add_atom(sym)])
