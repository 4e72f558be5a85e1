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
#: Universal POS tags of words that only introduce a phrase ("to" the kitchen, "the" mug).
FUNCTIONAL = frozenset({"ADP", "SCONJ", "PART", "DET", "AUX", "CCONJ"})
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


def _lemma(tok) -> str:
    return (tok.lemma_ or tok.lower_).lower()


def governing_verb(tok):
    """The nearest verbal ancestor (or the token itself), and the dependency labels climbed to reach it."""
    path = []
    cur = tok
    while cur.pos_ not in VERBAL and cur.head is not cur:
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


def _descendants(tok, within: range | None = None):
    return [t for t in tok.subtree if t is not tok and (within is None or t.i in within)]


def span_root(doc, start: int, end: int):
    """The token of doc[start:end] whose head lies outside the span."""
    return doc[start:end].root


def semantic_head(doc, start: int, end: int) -> int:
    """The token that carries a span's meaning ("kitchen" in "to the kitchen"), HuRIC's semanticHead.

    The syntactic root of the span is taken, and while it is a function word
    (a preposition, a determiner) the walk goes down to its nominal dependent.
    """
    within = range(start, end)
    cur = span_root(doc, start, end)
    seen = set()
    while cur.pos_ in FUNCTIONAL and cur.i not in seen:
        seen.add(cur.i)
        children = [c for c in cur.children if c.i in within]
        if not children:
            break
        children.sort(key=lambda c: (c.pos_ not in NOMINAL, -c.i))
        cur = children[0]
    return cur.i


def predicate_features(doc, base: list[Features], lu: tuple[int, int], frame: str,
                       predicates: Sequence[tuple[int, int]]) -> list[Features]:
    """Token features relative to one frame instance (target), the standard SRL setup.

    ``predicates`` are all frame-evoking spans of the sentence, so a token can
    tell whether another predicate is closer to it than the target.
    """
    start, end = lu
    target = span_root(doc, start, end)
    starts = sorted({p[0] for p in predicates} | {start})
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
    f["lu.head"] = _lemma(root.head) if root.head is not root else "ROOT"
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
