"""Token, predicate and sentence features for the taggers, all read off a spaCy Doc.

The paper's features are the word, its lemma, the words around it, and the
part of speech and dependency of the word and its context.  On top of these
the taggers get what HuRIC's errors showed was missing: the dependency head,
the path up to the governing verb, word shape, and lexicon features saying
which catalogue frames a word (or a multi-word unit such as "pick up") can
evoke.  Nothing lexical is written here: every word a feature tests comes from
the sentence itself or from ``frames/catalogue.toml``.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Sequence

from .. import catalogue

Features = dict[str, Any]
#: Universal POS tags of words that can carry a task (a verb, or the copula of "there is").
VERBAL = frozenset({"VERB", "AUX"})
#: Universal POS tags of words that name things (used to find the semantic head of a span).
NOMINAL = frozenset({"NOUN", "PROPN", "PRON", "NUM"})


def names_something(doc, start: int, end: int) -> bool:
    """Whether the words start..end hold a noun, a name, a pronoun or a number, or end in an adjective
    after a determiner: spaCy's small pipeline tags "remote" in "the book and the remote" an adjective."""
    if any(doc[i].pos_ in NOMINAL for i in range(start, end)):
        return True
    last = end - 1
    return last > start and doc[last].pos_ == "ADJ" and any(doc[i].pos_ == "DET" for i in range(start, last))


#: Universal POS tags of words that only introduce a phrase ("to" the kitchen, "the" mug).
FUNCTIONAL = frozenset({"ADP", "SCONJ", "PART", "DET", "AUX", "CCONJ"})
#: spaCy's dependency labels of a clause's own subject (the expletive "there" too), and of an auxiliary
SUBJECTS = ("nsubj", "nsubjpass", "expl")
AUXILIARIES = ("aux", "auxpass")
#: spaCy's labels of a clause hanging on a verb, as its complement or as an adverbial ("tell me if ...", "check if ...")
CLAUSAL = ("ccomp", "advcl")
#: spaCy's fine-grained tag of a verb's base form, which a command has
IMPERATIVE = "VB"
WINDOW = 2


@lru_cache(maxsize=1)
def lexicon() -> dict[tuple[str, ...], frozenset[str]]:
    """Lemma sequences of the catalogue's lexical units and the frames each can evoke."""
    units: dict[tuple[str, ...], set[str]] = {}
    for name, info in catalogue.frames().items():
        for unit in info.lexical_units:
            key = tuple(unit.lower().split())
            if key:
                units.setdefault(key, set()).add(name)
    return {k: frozenset(v) for k, v in units.items()}


def lexicon_matches(lemmas: Sequence[str]) -> list[list[tuple[str, str]]]:
    """Per token, the (B/I, frame) pairs of lexical units matching at that token."""
    marks: list[list[tuple[str, str]]] = [[] for _ in lemmas]
    for unit, frames in lexicon().items():
        n = len(unit)
        for i in range(len(lemmas) - n + 1):
            if tuple(lemmas[i:i + n]) == unit:
                for k in range(n):
                    marks[i + k] += [("B" if k == 0 else "I", f) for f in sorted(frames)]
    return marks


def unit_extent(lemmas: Sequence[str], start: int, end: int, frame: str) -> tuple[int, int]:
    """Widen a detected span to the catalogue's multi-word unit of that frame it is part of ("pick" -> "pick up")."""
    best = (start, end)
    for unit, frames in lexicon().items():
        n = len(unit)
        if n < 2 or frame not in frames:
            continue
        for i in range(max(0, start - n + 1), min(end, len(lemmas) - n + 1)):
            if tuple(lemmas[i:i + n]) == unit:
                cand = (min(start, i), max(end, i + n))
                if cand[1] - cand[0] > best[1] - best[0]:
                    best = cand
    return best


def enclosing_unit(doc, lemmas: Sequence[str], start: int, end: int) -> tuple[frozenset[str], int, int] | None:
    """The catalogue's longest multi-word unit that holds the span and is one verb with it, with its frames.

    "let go", "go along (with them)": the unit, not its verb alone, says what is meant.  A word
    the unit adds must belong to the verb: not a modal ("you can find it": the verb is "find"),
    not a preposition with an object of its own ("go along the corridor": a path).
    """
    best = None
    for unit, frames in lexicon().items():
        n = len(unit)
        if n < 2 or (best and n <= best[2] - best[1]):
            continue
        for i in range(max(0, end - n), min(start, len(lemmas) - n) + 1):
            if tuple(lemmas[i:i + n]) != unit:
                continue
            added = [doc[j] for j in range(i, i + n) if not start <= j < end]
            if added and not any(t.tag_ == "MD" or (t.pos_ == "ADP" and any(c.dep_ == "pobj" for c in t.children))
                                 for t in added):
                best = (frames, i, i + n)
    return best


def _lemma(tok) -> str:
    return (tok.lemma_ or tok.lower_).lower()


def governing_verb(tok):
    """The nearest verbal ancestor (or the token itself), and the dependency labels climbed to reach it."""
    path = []
    cur = tok
    while cur.pos_ not in VERBAL and cur.head.i != cur.i:
        path.append(cur.dep_)
        cur = cur.head
    return cur, path


def dep_path(a, b, limit: int = 4) -> str:
    """The dependency path from token a to token b ("det^dobj^" = up twice, "prep_pobj_" = down)."""
    up_a = [a] + list(a.ancestors)
    up_b = [b] + list(b.ancestors)
    ids_b = {t.i: n for n, t in enumerate(up_b)}
    for n, t in enumerate(up_a):
        if t.i in ids_b:
            ups = [x.dep_ for x in up_a[:n]]
            downs = [x.dep_ for x in reversed(up_b[:ids_b[t.i]])]
            if len(ups) + len(downs) > limit:
                return f"long{len(ups)}/{len(downs)}"
            return "".join(u + "^" for u in ups) + "".join(d + "_" for d in downs)
    return "none"


def _bucket(d: int) -> str:
    s = "-" if d < 0 else "+"
    d = abs(d)
    return f"{s}{d}" if d <= 3 else f"{s}4-5" if d <= 5 else f"{s}far"


def token_features(doc) -> list[Features]:
    """The features of every token that do not depend on a predicate (memoized per Doc)."""
    cached = doc.user_data.get("tcar_features")
    if cached is not None:
        return cached
    lemmas = [_lemma(t) for t in doc]
    lex = lexicon_matches(lemmas)
    feats: list[Features] = []
    for tok in doc:
        i = tok.i
        f: Features = {
            "bias": 1.0, "w": tok.lower_, "lemma": lemmas[i], "shape": tok.shape_, "suf3": tok.lower_[-3:],
            "pos": tok.pos_, "tag": tok.tag_, "dep": tok.dep_,
            "head.lemma": _lemma(tok.head), "head.pos": tok.head.pos_, "dep|head": f"{tok.dep_}|{_lemma(tok.head)}",
            "head.dist": _bucket(tok.head.i - i),
        }
        if i == 0:
            f["BOS"] = 1.0
        if i == len(doc) - 1:
            f["EOS"] = 1.0
        for off in range(-WINDOW, WINDOW + 1):
            j = i + off
            if off == 0 or not 0 <= j < len(doc):
                continue
            o = doc[j]
            f[f"{off}:w"] = o.lower_
            f[f"{off}:lemma"] = lemmas[j]
            f[f"{off}:pos"] = o.pos_
            f[f"{off}:dep"] = o.dep_
        if i > 0:
            f["-1|0:w"] = f"{doc[i - 1].lower_}|{tok.lower_}"
            f["-1|0:pos"] = f"{doc[i - 1].pos_}|{tok.pos_}"
        if i < len(doc) - 1:
            f["0|+1:w"] = f"{tok.lower_}|{doc[i + 1].lower_}"
            f["0|+1:pos"] = f"{tok.pos_}|{doc[i + 1].pos_}"
        verb, path = governing_verb(tok)
        f["gov.lemma"] = _lemma(verb)
        f["gov.path"] = "/".join(path[:3]) or "self"
        f["gov.dist"] = _bucket(verb.i - i)
        for bi, frame in lex[i]:
            f[f"lex.{bi}:{frame}"] = 1.0
        if lex[i]:
            f["lexset"] = "|".join(sorted({fr for _, fr in lex[i]}))
        for _, frame in lex[verb.i]:
            f[f"gov.lex:{frame}"] = 1.0
        for ch in tok.children:
            f[f"child:{ch.dep_}"] = 1.0
            f[f"child:{ch.dep_}|{_lemma(ch)}"] = 1.0
        feats.append(f)
    doc.user_data["tcar_features"] = feats
    return feats


def span_root(doc, start: int, end: int):
    """The token of doc[start:end] whose head lies outside the span."""
    return doc[start:end].root


def semantic_head(doc, start: int, end: int) -> int:
    """The token that carries a span's meaning ("kitchen" in "to the kitchen"), HuRIC's semanticHead.

    The syntactic root of the span is taken, and while it is a function word
    (a preposition, a determiner) the walk goes down to its nominal dependent.
    A span spaCy splits into several subtrees ("the tv in the living room" with
    the "in" phrase attached to the verb) is headed by its first subtree that
    leads to a nominal: the thing, not the place it is said to be in (on the
    HuRIC corpus this agrees with the annotated head 6 times more, and never less).
    """
    within = range(start, end)
    for root in roots(doc, start, end):
        head = _down_to_content(root, within)
        if head.pos_ in NOMINAL or (head.pos_ == "ADJ" and head.dep_ in _NOMINAL_DEPS):
            return head.i
    return _down_to_content(span_root(doc, start, end), within).i


#: Dependencies only a noun phrase takes: a word tagged an adjective in one is its noun ("take [the remote] off
#: the sofa", "remote" an ADJ and the verb's object), not a word before the noun that heads the next phrase.
_NOMINAL_DEPS = frozenset({"dobj", "nsubj", "nsubjpass", "pobj", "attr", "dative", "appos", "conj"})


def phrases(doc) -> list[tuple[int, int, int, str]]:
    """The prepositional phrases of the sentence: (start, end, semantic head, marker words), in word order.

    A phrase is a preposition's subtree, from the adverb it completes when that
    comes right before it ("next to the sink": marker "next to"), or a particle and
    the lone word spaCy reads as its infinitive (:func:`_lone_infinitive`).  The rules
    (world.lp, where a theme's words end) decide with the world whether a
    phrase after a thing says where the thing is or where it should go.
    """
    out = []
    for t in doc:
        if _lone_infinitive(t):
            out.append((t.i, t.i + 2, t.i + 1, t.lower_))
            continue
        if t.pos_ != "ADP" or not any(c.i > t.i for c in t.children):
            continue
        start = t.left_edge.i
        if t.head.i == t.i - 1 and t.head.pos_ in ("ADV", "ADJ") and t.dep_ == "prep":
            start = min(start, t.head.i)
        end = t.right_edge.i + 1
        out.append((start, end, semantic_head(doc, t.i, end), " ".join(w.lower_ for w in doc[start:t.i + 1])))
    return sorted(set(out))


def _lone_infinitive(t) -> bool:
    """A particle and the one word after it that spaCy reads as an infinitive with nothing of its own:
    in HuRIC always a place or a person misread ("take the screwdriver to daniele", "bring mug to bedroom")."""
    head = t.head
    return (t.pos_ == "PART" and t.dep_ == "aux" and head.i == t.i + 1 and head.dep_ in ("acl", "xcomp")
            and all(c.i == t.i for c in head.children))


def roots(doc, start: int, end: int) -> list:
    """The tokens of doc[start:end] whose head lies outside it, in word order."""
    return [t for t in doc[start:end] if t.head.i == t.i or not start <= t.head.i < end]


def _down_to_content(cur, within: range):
    """From a function word down to its (nominal, rightmost) dependent inside the span."""
    seen = set()
    while cur.pos_ in FUNCTIONAL and cur.i not in seen:
        seen.add(cur.i)
        children = [c for c in cur.children if c.i in within]
        if not children:
            break
        children.sort(key=lambda c: (c.pos_ not in NOMINAL, -c.i))
        cur = children[0]
    return cur


def constituent(tok, anchor):
    """The dependent of ``anchor`` whose subtree holds ``tok`` (None outside it): the phrase a role fills."""
    cur = tok
    while cur.head.i != cur.i:
        if cur.head.i == anchor.i:
            return cur
        cur = cur.head
    return None


def constituent_features(tok, anchor, lemmas: Sequence[str], prefix: str, frame: str = "") -> Features:
    """Which phrase of ``anchor`` the token lies in, what introduces it, and whether it starts or ends it."""
    c = constituent(tok, anchor)
    if c is None:
        return {f"{prefix}.none": 1.0}
    first = lemmas[c.left_edge.i]
    f: Features = {f"{prefix}.dep": c.dep_, f"{prefix}.lemma": lemmas[c.i], f"{prefix}.first": first,
                   f"{prefix}.dep|first": f"{c.dep_}|{first}"}
    if tok.i == c.left_edge.i:
        f[f"{prefix}.left"] = 1.0
    if tok.i == c.right_edge.i:
        f[f"{prefix}.right"] = 1.0
    if tok.i == c.i:
        f[f"{prefix}.is_head"] = 1.0
    if frame:
        f[f"{prefix}.frame|dep|first"] = f"{frame}|{c.dep_}|{first}"
        f[f"{prefix}.frame|lemma"] = f"{frame}|{lemmas[c.i]}"
    if tok.i == c.left_edge.i:
        f.update(_junction_features(tok, c, anchor, lemmas, prefix, frame))
    return f


def _junction_features(tok, c, anchor, lemmas: Sequence[str], prefix: str, frame: str) -> Features:
    """At the first word of a phrase of ``anchor``: which phrase it follows, and how many like it came before.

    Whether "in the kitchen" after "the book on the table" is its own argument
    or part of the one before depends on the pair of phrases meeting there
    (object then preposition, preposition then preposition) and their first
    words, more than on either phrase alone.
    """
    doc = tok.doc
    prev = constituent(doc[tok.i - 1], anchor) if tok.i > 0 else None
    left = f"{prev.dep_}|{lemmas[prev.left_edge.i]}" if prev is not None else (
        "anchor" if tok.i > 0 and doc[tok.i - 1].i == anchor.i else "none")
    same = sum(1 for ch in anchor.children if ch.dep_ == c.dep_ and ch.i < c.i and (ch.i > anchor.i) == (c.i > anchor.i))
    join = f"{left.split('|')[0]}>{c.dep_}"
    f: Features = {f"{prefix}.join": join, f"{prefix}.join|first": f"{join}|{lemmas[tok.i]}",
                   f"{prefix}.firsts": f"{left}>{lemmas[tok.i]}", f"{prefix}.nth": str(min(same, 2))}
    if frame:
        f[f"{prefix}.frame|join|first"] = f"{frame}|{join}|{lemmas[tok.i]}"
        f[f"{prefix}.frame|firsts"] = f"{frame}|{left}>{lemmas[tok.i]}"
        f[f"{prefix}.frame|nth|first"] = f"{frame}|{min(same, 2)}|{lemmas[tok.i]}"
    return f


def predicate_features(doc, base: list[Features], lu: tuple[int, int], frame: str,
                       predicates: Sequence[tuple[int, int]]) -> list[Features]:
    """Token features relative to one frame instance (target), the standard SRL setup.

    ``predicates`` are all frame-evoking spans of the sentence, so a token can
    tell whether another predicate is closer to it than the target.
    """
    start, end = lu
    target = span_root(doc, start, end)
    starts = sorted({p[0] for p in predicates} | {start})
    lemmas = [b["lemma"] for b in base]
    out = []
    for tok, f in zip(doc, base):
        i = tok.i
        g = dict(f)
        rel = "in" if start <= i < end else "before" if i < start else "after"
        dist = _bucket(i - start if i < start else i - (end - 1) if i >= end else 0)
        path = dep_path(tok, target)
        verb, _ = governing_verb(tok)
        between = sum(1 for s in starts if min(i, start) < s < max(i, start + 1) and s != start)
        g.update({
            "frame": frame, "rel": rel, "rel.dist": dist, "path": path,
            "frame|rel": f"{frame}|{rel}", "frame|path": f"{frame}|{path}",
            "frame|dep|rel": f"{frame}|{tok.dep_}|{rel}", "frame|w": f"{frame}|{tok.lower_}",
            "frame|head.lemma": f"{frame}|{_lemma(tok.head)}",
            "gov.is_target": float(start <= verb.i < end),
            "preds_between": str(min(between, 2)),
            "in_target_subtree": float(any(a.i == target.i for a in tok.ancestors)),
        })
        if rel != "in":
            g["frame|rel|w"] = f"{frame}|{rel}|{tok.lower_}"
            g.update(constituent_features(tok, target, lemmas, "const", frame))
        out.append(g)
    return out


def sentence_features(doc, base: list[Features], lu: tuple[int, int],
                      predicates: Sequence[tuple[int, int]]) -> Features:
    """Features of a whole sentence around one frame-evoking span, for choosing its frame.

    What tells "take the mug to the kitchen" (carry) from "take the mug from the
    table" (pick up) lies outside the verb: its prepositional dependents, an
    indirect object, what is said after it and the other predicates.
    """
    start, end = lu
    root = span_root(doc, start, end)
    lemmas = [b["lemma"] for b in base]
    lu_lemma = " ".join(lemmas[start:end])
    f: Features = {"bias": 1.0, "lu": lu_lemma, "lu.pos": root.pos_, "lu.dep": root.dep_, "lu.tag": root.tag_}
    for bi_frame in (k for k in base[start] if k.startswith("lex.")):
        f[bi_frame] = 1.0
        f[f"lu|{bi_frame}"] = lu_lemma
    f["lu.head"] = _lemma(root.head) if root.head.i != root.i else "ROOT"
    for side, j in (("prev", start - 1), ("next", end)):
        if 0 <= j < len(doc):
            f[f"{side}.lemma"] = lemmas[j]
            f[f"{side}.pos"] = doc[j].pos_
    for ch in root.children:
        f[f"ch:{ch.dep_}"] = 1.0
        f[f"ch:{ch.dep_}|{lemmas[ch.i]}"] = 1.0
        f[f"lu|ch:{ch.dep_}|{lemmas[ch.i]}"] = f"{lu_lemma}"
        for gch in ch.children:
            f[f"gch:{ch.dep_}/{gch.dep_}"] = 1.0
            f[f"gch:{ch.dep_}|{lemmas[ch.i]}/{gch.dep_}|{lemmas[gch.i]}"] = 1.0
            f[f"gch:{gch.dep_}|{lemmas[gch.i]}"] = 1.0
    for tok in doc[end:]:
        f[f"after:{lemmas[tok.i]}"] = 1.0
    for tok in doc[:start]:
        f[f"before:{lemmas[tok.i]}"] = 1.0
    others = [p for p in predicates if p != lu]
    f["n_preds"] = str(min(len(others) + 1, 3))
    f["pred_index"] = str(sum(1 for p in others if p[0] < start))
    for p in others:
        side = "before" if p[0] < start else "after"
        f[f"pred.{side}:{' '.join(lemmas[p[0]:p[1]])}"] = 1.0
    return f


def argument_type_features(doc, base: list[Features]) -> list[Features]:
    """Token features for tagging roles with no frame given: the governing verb stands in for it."""
    lemmas = [b["lemma"] for b in base]
    out = []
    for tok, f in zip(doc, base):
        verb, _ = governing_verb(tok)
        g = dict(f)
        rel = "self" if verb.i == tok.i else "before" if tok.i < verb.i else "after"
        gl = f["gov.lemma"]
        g.update({"gov.rel": rel, "gov|dep": f"{gl}|{tok.dep_}", "gov|w": f"{gl}|{tok.lower_}",
                  "gov|rel": f"{gl}|{rel}", "gov|path": f"{gl}|{f['gov.path']}",
                  "path.verb": dep_path(tok, verb)})
        if verb.i != tok.i:
            g.update(constituent_features(tok, verb, lemmas, "vconst", gl))
        out.append(g)
    return out


def role_features(doc, base: list[Features], start: int, end: int, anchor_span: tuple[int, int],
                  frame: str = "") -> Features:
    """Features of one argument span for choosing its role, relative to its predicate.

    ``anchor_span`` is the frame's lexical unit, or (with no frame) the span's
    governing verb; the role then depends on that verb's lemma and the frames
    the catalogue lets it evoke.
    """
    lemmas = [b["lemma"] for b in base]
    anchor = span_root(doc, *anchor_span)
    root = span_root(doc, start, end)
    head = semantic_head(doc, start, end)
    first = lemmas[start]
    rel = "before" if end <= anchor_span[0] else "after" if start >= anchor_span[1] else "in"
    c = constituent(root, anchor)
    cdep = c.dep_ if c is not None else "none"
    path = dep_path(root, anchor)
    alemma = " ".join(lemmas[anchor_span[0]:anchor_span[1]])
    f: Features = {
        "bias": 1.0, "first": first, "first.pos": doc[start].pos_, "head": lemmas[head],
        "head.pos": doc[head].pos_, "root.dep": root.dep_, "root": lemmas[root.i], "last": lemmas[end - 1],
        "len": _bucket(end - start), "rel": rel, "path": path, "const.dep": cdep,
        "const.dep|first": f"{cdep}|{first}", "dist": _bucket(start - anchor_span[1] if rel == "after"
                                                             else anchor_span[0] - end),
        "anchor": alemma, "anchor|first": f"{alemma}|{first}", "anchor|rel": f"{alemma}|{rel}",
        "anchor|const": f"{alemma}|{cdep}", "anchor|head": f"{alemma}|{lemmas[head]}",
        "first|head": f"{first}|{lemmas[head]}",
    }
    if not frame:  # with no frame, the span's words and the verb's other dependents stand in for it
        for k in range(start, end):
            f[f"bow:{lemmas[k]}"] = 1.0
        for ch in anchor.children:
            if not start <= ch.i < end:
                f[f"sibling:{ch.dep_}"] = 1.0
        f["anchor|first|head"] = f"{alemma}|{first}|{lemmas[head]}"
        f["anchor|root.dep"] = f"{alemma}|{root.dep_}"
    if start > 0:
        f["prev"] = lemmas[start - 1]
    if end < len(doc):
        f["next"] = lemmas[end]
    contexts = [frame] if frame else sorted({k.split(":", 1)[1] for k in base[anchor.i] if k.startswith("lex.")})
    for fr in contexts:
        for key in ("first", "head", "rel", "path", "const.dep", "const.dep|first", "root.dep", "first.pos"):
            f[f"{fr}|{key}"] = f[key]
        f[f"{fr}|rel|first"] = f"{rel}|{first}"
        f[f"{fr}|rel|const"] = f"{rel}|{cdep}"
    return f


def phrase_boundaries(doc, anchor_span: tuple[int, int], start: int, end: int) -> list[int]:
    """Tokens of start+1..end-1 that open another dependent of the predicate than the token before them."""
    anchor = span_root(doc, *anchor_span)
    out = []
    for b in range(start + 1, end):
        c = constituent(doc[b], anchor)
        if c is not None and b == c.left_edge.i:
            prev = constituent(doc[b - 1], anchor)
            if prev is not None and prev.i != c.i:
                out.append(b)
    return out


def boundary_features(doc, base: list[Features], b: int, anchor_span: tuple[int, int], frame: str) -> Features:
    """Features of a point between two phrases of a predicate, for telling one argument from two.

    "follow [me] [very fast]" and "bring [the book] [on the table in the kitchen]"
    split where "take [the box on the table]" does not: what decides is the
    frame, the two phrases' dependencies and first words, and what each
    preposition attaches to.
    """
    lemmas = [x["lemma"] for x in base]
    anchor = span_root(doc, *anchor_span)
    left, right = constituent(doc[b - 1], anchor), constituent(doc[b], anchor)
    alemma = " ".join(lemmas[anchor_span[0]:anchor_span[1]])
    lfirst, rfirst = lemmas[left.left_edge.i], lemmas[b]
    f: Features = {
        "bias": 1.0, "deps": f"{left.dep_}>{right.dep_}", "l.first": lfirst, "r.first": rfirst,
        "l.head": lemmas[left.i], "r.head": lemmas[right.i], "r.pos": doc[b].pos_, "l.last.pos": doc[b - 1].pos_,
        "firsts": f"{lfirst}>{rfirst}", "deps|r.first": f"{left.dep_}>{right.dep_}|{rfirst}",
        "frame": frame, "frame|deps": f"{frame}|{left.dep_}>{right.dep_}", "frame|r.first": f"{frame}|{rfirst}",
        "frame|deps|r.first": f"{frame}|{left.dep_}>{right.dep_}|{rfirst}", "frame|l.first": f"{frame}|{lfirst}",
        "anchor|r.first": f"{alemma}|{rfirst}", "anchor|deps": f"{alemma}|{left.dep_}>{right.dep_}",
        "side": "before" if b <= anchor_span[0] else "after",
        "l.len": _bucket(left.right_edge.i - left.left_edge.i + 1),
        "r.len": _bucket(right.right_edge.i - right.left_edge.i + 1),
    }
    earlier = sum(1 for ch in anchor.children if ch.dep_ == right.dep_ and anchor.i < ch.i < right.i)
    f["r.earlier_same"] = str(min(earlier, 2))
    f["frame|r.first|earlier"] = f"{frame}|{rfirst}|{min(earlier, 2)}"
    return f
