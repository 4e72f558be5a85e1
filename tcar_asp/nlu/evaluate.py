"""``tcar-asp eval nlu``: span-level scores of the three models on HuRIC.

Two protocols: the paper's 80:20 split (fixed seed) and K-fold
cross-validation by command (mean and standard deviation over folds).  Each
model is trained only on the training part; its c1/c2 are tuned by
cross-validation inside that part.  A unit is counted correct only when it
matches the gold unit exactly (micro-averaged over the sentences of a fold):

- task type: (lexical-unit span, frame);
- arguments: (lexical-unit span, frame, role, argument span) - an argument
  counts only if it is attached to the right frame instance, so with
  predicted frames a wrongly labelled or missed frame loses its arguments
  (end to end); with gold frames the extractor is given HuRIC's frames;
- arguments by head: as above with the argument's semantic-head token in
  place of its span (HuRIC's semanticHead; the span's own head when absent);
- argument type: (role, span), no frames; where two frames' elements
  overlap, the first frame's element is the reference (see gold.py);
- sentence frames exact: the share of commands whose whole sequence of
  (lexical-unit span, frame) is right.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from typing import Sequence

from ..corpus import load_corpus
from ..corpus.model import Command
from ..errors import InputError
from ..figures import png_path, pyplot, save_png
from . import features as F
from .gold import gold_frames, sentence_elements
from .parser import Parser
from .pipeline import docs_from_words
from .tagging import folds, prf

METRICS = ("task_type", "argument_gold_frames", "argument_predicted_frames",
           "argument_head_predicted_frames", "argument_type")
#: Extra, more lenient score: arguments attached to the right lexical unit, whatever its frame label.
LENIENT = "argument_predicted_lu"


@dataclass
class Result:
    """Gold and predicted units of one command, per metric."""

    group: str
    gold: dict[str, Counter] = field(default_factory=dict)
    pred: dict[str, Counter] = field(default_factory=dict)
    exact: bool = False
    errors: list[str] = field(default_factory=list)


def evaluate_command(parser: Parser, command: Command, doc) -> Result:
    gold = gold_frames(command)
    pred = parser.frames(doc)
    res = Result(command.group)
    res.gold["task_type"] = Counter((f.start, f.end, f.name) for f in gold)
    res.pred["task_type"] = Counter((p.start, p.end, p.name) for p in pred)
    res.exact = [(f.start, f.end, f.name) for f in gold] == [(p.start, p.end, p.name) for p in pred]

    gold_lus = [f.lu for f in gold]
    pred_lus = [p.lu for p in pred]
    g_args, g_heads, given = Counter(), Counter(), Counter()
    for f in gold:
        for e in f.elements:
            g_args[(f.start, f.end, f.name, e.role, e.start, e.end)] += 1
            head = e.head if e.head >= 0 else F.semantic_head(doc, e.start, e.end)
            g_heads[(f.start, f.end, f.name, e.role, head)] += 1
        for s, e, role, _ in parser.arguments(doc, f.lu, f.name, gold_lus):
            given[(f.start, f.end, f.name, role, s, e)] += 1
    p_args, p_heads = Counter(), Counter()
    for p in pred:
        for s, e, role, _ in parser.arguments(doc, p.lu, p.name, pred_lus):
            p_args[(p.start, p.end, p.name, role, s, e)] += 1
            p_heads[(p.start, p.end, p.name, role, F.semantic_head(doc, s, e))] += 1
    res.gold["argument_gold_frames"], res.pred["argument_gold_frames"] = g_args, given
    res.gold["argument_predicted_frames"], res.pred["argument_predicted_frames"] = g_args, p_args
    res.gold["argument_head_predicted_frames"], res.pred["argument_head_predicted_frames"] = g_heads, p_heads
    res.gold[LENIENT] = Counter({(k[0], k[1]) + k[3:]: n for k, n in g_args.items()})
    res.pred[LENIENT] = Counter({(k[0], k[1]) + k[3:]: n for k, n in p_args.items()})
    res.gold["argument_type"] = Counter((e.start, e.end, e.role) for e in sentence_elements(gold))
    res.pred["argument_type"] = Counter((s, e, role) for s, e, role, _ in parser.element_spans(doc))
    words = [t.lower_ for t in doc]
    for s, e, name in sorted(res.gold["task_type"] - res.pred["task_type"]):
        got = [p.name for p in pred if p.lu == (s, e)]
        res.errors.append(f"task {name}->{got[0] if got else 'missed'}: {' '.join(words)} [{' '.join(words[s:e])}]")
    return res


def scores(results: Sequence[Result]) -> dict[str, dict[str, float]]:
    out = {}
    for metric in METRICS + (LENIENT,):
        g = p = c = 0
        for r in results:
            g += sum(r.gold[metric].values())
            p += sum(r.pred[metric].values())
            c += sum((r.gold[metric] & r.pred[metric]).values())
        out[metric] = prf(g, p, c)
    out["sentence_frames_exact"] = sum(r.exact for r in results) / len(results) if results else 0.0
    return out


#: What went wrong with an argument the end-to-end extractor missed or added, checked in this order:
#: its frame instance (lexical-unit span) has no counterpart on the other side, or one with another
#: frame; or, on a right frame, a span of the other side has the same words with another role,
#: overlaps it with the same role, overlaps it with another role, or none does.
ERROR_CLASSES = ("frame unmatched", "wrong frame", "role", "boundary", "boundary and role", "no overlap")


def argument_errors(results: Sequence[Result]) -> dict[str, dict[str, int]]:
    """The end-to-end argument errors (missed: gold not predicted; spurious: predicted not gold) by class.

    Where the extractor's shortfall lies decides what could mend it: a frame label costs
    all of its task's arguments, a boundary is a span decision, a role a classifier's.
    """
    metric = "argument_predicted_frames"
    out = {"missed": Counter(), "spurious": Counter()}
    for r in results:
        gold, pred = r.gold[metric], r.pred[metric]
        gold_lus = {(s, e): f for s, e, f in r.gold["task_type"]}
        pred_lus = {(s, e): f for s, e, f in r.pred["task_type"]}
        for kind, errors, other, lus in (("missed", gold - pred, pred, pred_lus),
                                         ("spurious", pred - gold, gold, gold_lus)):
            for key, n in errors.items():
                out[kind][_error_class(key, other, lus)] += n
    return {kind: {c: counts[c] for c in ERROR_CLASSES if counts[c]} for kind, counts in out.items()}


def _error_class(key: tuple, other: Counter, lus: dict[tuple[int, int], str]) -> str:
    """``key`` (lu start, lu end, frame, role, start, end) against the units of the other side."""
    frame = lus.get(key[:2])
    if frame is None:
        return ERROR_CLASSES[0]
    if frame != key[2]:
        return ERROR_CLASSES[1]
    same = [k for k in other if k[:3] == key[:3]]
    overlapping = [k for k in same if k[4] < key[5] and key[4] < k[5]]
    if any(k[4:] == key[4:] for k in same):
        return ERROR_CLASSES[2]
    if any(k[3] == key[3] for k in overlapping):
        return ERROR_CLASSES[3]
    return ERROR_CLASSES[4] if overlapping else ERROR_CLASSES[5]


def run_fold(train: Sequence[Command], test: Sequence[Command], seed: int, tune: bool = True,
             progress: bool = False) -> list[Result]:
    parser = Parser.train(train, progress=progress, tune=tune, seed=seed)
    docs = docs_from_words([c.words for c in test])
    return [evaluate_command(parser, c, d) for c, d in zip(test, docs)]


def split_protocol(commands: list[Command], seed: int, tune: bool = True,
                   progress: bool = False) -> tuple[dict, list[Result]]:
    order = list(range(len(commands)))
    random.Random(seed).shuffle(order)
    n_test = round(0.2 * len(commands))
    test = [commands[i] for i in sorted(order[:n_test])]
    train = [commands[i] for i in sorted(order[n_test:])]
    results = run_fold(train, test, seed, tune, progress)
    return scores(results), results


def check_folds(k: int, n: int | None = None) -> None:
    """Refuse a fold count the cross-validation cannot use, before minutes of training are spent.

    Without ``n`` (the number of commands) only the lower bound is checked, so a
    caller can refuse it before loading the corpus.
    """
    if k < 2:
        raise InputError(f"--folds must be at least 2 (got {k})")
    if n is not None and k > n:
        raise InputError(f"--folds must be at most the number of commands ({n})")


def fold_splits(commands: list[Command], k: int, seed: int) -> list[tuple[list[Command], list[Command]]]:
    """The (training, test) commands of each of ``k`` folds by command, in the corpus's order."""
    splits = []
    for held in folds(len(commands), k, seed):
        held_set = set(held)
        splits.append(([c for i, c in enumerate(commands) if i not in held_set], [commands[i] for i in held]))
    return splits


def cv_protocol(commands: list[Command], k: int, seed: int, tune: bool = True,
                progress: bool = True) -> tuple[dict, list[Result]]:
    from tqdm import tqdm

    per_fold, pooled = [], []
    for train, test in tqdm(fold_splits(commands, k, seed), desc=f"{k}-fold cross-validation", unit="fold",
                            disable=not progress):
        results = run_fold(train, test, seed, tune)
        per_fold.append(scores(results))
        pooled += results
    summary: dict = {}
    for metric in METRICS + (LENIENT,):
        vals = {m: [f[metric][m] for f in per_fold] for m in ("precision", "recall", "f1")}
        summary[metric] = {m: statistics.fmean(v) for m, v in vals.items()}
        summary[metric]["f1_std"] = statistics.stdev(vals["f1"]) if len(vals["f1"]) > 1 else 0.0
        summary[metric]["f1_folds"] = vals["f1"]
    exact = [f["sentence_frames_exact"] for f in per_fold]
    summary["sentence_frames_exact"] = statistics.fmean(exact)
    summary["sentence_frames_exact_std"] = statistics.stdev(exact) if len(exact) > 1 else 0.0
    summary["folds"] = k
    return summary, pooled


def per_group(results: Sequence[Result]) -> dict[str, dict]:
    by_group: dict[str, list[Result]] = defaultdict(list)
    for r in results:
        by_group[r.group].append(r)
    out = {}
    for group in sorted(by_group):
        s = scores(by_group[group])
        out[group] = {"commands": len(by_group[group]), **{m: s[m]["f1"] for m in METRICS},
                      "sentence_frames_exact": s["sentence_frames_exact"]}
    return out


def register_eval(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("nlu", help="precision, recall and F1 of the three taggers on HuRIC")
    p.add_argument("--folds", type=int, default=10, help="folds of the cross-validation (default 10)")
    p.add_argument("--seed", type=int, default=0, help="seed of the split and of the folds (default 0)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--errors", action="store_true", help="list the task-type errors of the cross-validation")
    p.add_argument("--limit", type=int, default=0, metavar="N",
                   help="evaluate on a seeded sample of N commands only (a quick smoke run)")
    p.add_argument("--plot", metavar="FILE.png",
                   help="draw the scores (each fold's too), the groups and the argument errors into FILE.png")
    p.set_defaults(func=cmd_eval_nlu)


def cmd_eval_nlu(args: argparse.Namespace) -> int:
    check_folds(args.folds)
    plot_path = png_path(args.plot) if args.plot else None  # refused before ten minutes of training
    commands = load_corpus()
    if args.limit:
        if args.limit < 2 * args.folds:
            raise InputError(f"--limit must be at least twice --folds (got {args.limit})")
        commands = [commands[i] for i in sorted(random.Random(args.seed).sample(range(len(commands)),
                                                                                min(args.limit, len(commands))))]
    check_folds(args.folds, len(commands))
    docs_from_words([c.words for c in commands])  # analyse once; the analysis is not trained on HuRIC
    split, _ = split_protocol(commands, args.seed, progress=True)
    cv, pooled = cv_protocol(commands, args.folds, args.seed)
    groups = per_group(pooled)
    split.update({"seed": args.seed, "test_share": 0.2, "commands": len(commands)})
    cv["seed"] = args.seed
    cv["groups"] = groups
    cv["argument_errors"] = argument_errors(pooled)
    if args.json:
        print(json.dumps({"split": split, "cv": cv}, indent=2))
    else:
        _print_report(split, cv, groups, args)
    if plot_path is not None:
        plot(split, cv, plot_path)
    if args.errors:
        for r in pooled:
            for e in r.errors:
                print(e, file=sys.stderr if args.json else sys.stdout)
    return 0


def _print_report(split: dict, cv: dict, groups: dict, args: argparse.Namespace) -> None:
    names = {"task_type": "task type predictor", "argument_gold_frames": "argument extractor (gold frames)",
             "argument_predicted_frames": "argument extractor (predicted frames)",
             "argument_head_predicted_frames": "argument heads (predicted frames)",
             "argument_type": "argument type predictor",
             LENIENT: "arguments on the right LU (any frame)"}
    print(f"HuRIC, span-level exact match, micro-averaged; seed {args.seed}")
    print(f"\n{'model':<42}{'80:20 split':>22}{f'{args.folds}-fold CV (mean)':>30}")
    print(f"{'':<42}{'P':>7}{'R':>7}{'F1':>8}{'P':>8}{'R':>7}{'F1':>7}{'sd':>7}")
    for m, label in names.items():
        s, c = split[m], cv[m]
        print(f"{label:<42}{s['precision']:>7.3f}{s['recall']:>7.3f}{s['f1']:>8.3f}"
              f"{c['precision']:>8.3f}{c['recall']:>7.3f}{c['f1']:>7.3f}{c['f1_std']:>7.3f}")
    print(f"{'commands with every frame right':<42}{split['sentence_frames_exact']:>22.3f}"
          f"{cv['sentence_frames_exact']:>23.3f}{cv['sentence_frames_exact_std']:>7.3f}")
    print(f"\nargument errors, predicted frames (pooled over the {args.folds} test folds):")
    for kind, counts in cv["argument_errors"].items():
        print(f"  {kind:<10}" + ", ".join(f"{c} {n}" for c, n in counts.items()))
    print(f"\nper group (F1 over the {args.folds}-fold test predictions):")
    print(f"{'group':<12}{'cmds':>6}{'task':>7}{'arg|gold':>10}{'arg|pred':>10}{'head':>7}{'type':>7}{'exact':>7}")
    for g, s in groups.items():
        print(f"{g:<12}{s['commands']:>6}{s['task_type']:>7.3f}{s['argument_gold_frames']:>10.3f}"
              f"{s['argument_predicted_frames']:>10.3f}{s['argument_head_predicted_frames']:>7.3f}"
              f"{s['argument_type']:>7.3f}{s['sentence_frames_exact']:>7.3f}")


#: The scores drawn, with their labels on the figure.
PLOTTED = {"task_type": "task type", "argument_gold_frames": "arguments\n(gold frames)",
           "argument_predicted_frames": "arguments\n(pred. frames)",
           "argument_head_predicted_frames": "heads\n(pred. frames)", "argument_type": "argument\ntypes"}
#: The same labels on one line, for legends and text tables.
PLOTTED_ONE_LINE = {metric: label.replace("\n", " ") for metric, label in PLOTTED.items()}


def plot(split: dict, cv: dict, path) -> None:
    """Three panels: each score under both protocols with every fold's F1 as a dot, the groups, the errors.

    The dots show what a mean and a standard deviation hide: how far one fold,
    like the paper's one split, can land from the others.
    """
    plt = pyplot()
    fig, (scores_ax, groups_ax, errors_ax) = plt.subplots(1, 3, figsize=(17, 4.8),
                                                          gridspec_kw={"width_ratios": [5, 6, 3]})
    xs = range(len(PLOTTED))
    scores_ax.bar([x - 0.2 for x in xs], [split[m]["f1"] for m in PLOTTED], 0.4, label="80:20 split")
    scores_ax.bar([x + 0.2 for x in xs], [cv[m]["f1"] for m in PLOTTED], 0.4,
                  yerr=[cv[m]["f1_std"] for m in PLOTTED], capsize=3, label=f"{cv['folds']}-fold CV (mean, sd)")
    for x, m in zip(xs, PLOTTED):
        folds_f1 = cv[m].get("f1_folds", [])
        scores_ax.scatter([x + 0.2] * len(folds_f1), folds_f1, s=9, color="black", zorder=3)
    scores_ax.set_xticks(list(xs), list(PLOTTED.values()), fontsize=8)
    scores_ax.set_ylabel("F1 (span-level exact match)")
    scores_ax.set_title(f"The three models (dots: each fold; seed {cv.get('seed', 0)})", fontsize=10)
    groups = cv.get("groups", {})
    shown = [m for m in PLOTTED if m != "argument_head_predicted_frames"]
    width = 0.8 / len(shown)
    for n, m in enumerate(shown):
        offset = (n - (len(shown) - 1) / 2) * width
        groups_ax.bar([i + offset for i in range(len(groups))], [g[m] for g in groups.values()], width,
                      label=PLOTTED_ONE_LINE[m])
    groups_ax.set_xticks(range(len(groups)), [f"{g}\n({s['commands']})" for g, s in groups.items()], fontsize=8)
    groups_ax.set_title("Per group, over the test folds (commands)", fontsize=10)
    for ax in (scores_ax, groups_ax):
        ax.set_ylim(0, 1.12)
        ax.set_yticks([i / 5 for i in range(6)])
        ax.grid(axis="y", alpha=0.3)
        ax.legend(loc="upper left", fontsize=7, ncol=2, frameon=False)
    errors = cv.get("argument_errors", {})
    classes = [c for c in ERROR_CLASSES if any(c in counts for counts in errors.values())]
    for n, kind in enumerate(("missed", "spurious")):
        errors_ax.barh([i + (n - 0.5) * 0.4 for i in range(len(classes))],
                       [errors.get(kind, {}).get(c, 0) for c in classes], 0.4, label=kind)
    errors_ax.set_yticks(range(len(classes)), classes, fontsize=8)
    errors_ax.invert_yaxis()
    errors_ax.set_xlabel("arguments")
    errors_ax.set_title("End-to-end argument errors by class", fontsize=10)
    errors_ax.legend(fontsize=7, frameon=False)
    fig.tight_layout()
    save_png(fig, path)
