#!/usr/bin/env python3
"""The taggers' learning curve on HuRIC: the scores of `eval nlu` against the size of the training set.

Issue 2 asks for 0.92 end to end (arguments given the predicted frames); the
features, tuning and oracles screened in docs/nlu-eval.md moved it by at most
0.003-0.01.  This curve asks the other question: does the score still rise with
more annotated commands, and how steeply?

Protocol (printed with the numbers): K-fold cross-validation by command over
the bundled corpus (`tcar_asp.nlu.evaluate.fold_splits`, partition seed --seed); each
training fold is cut to each share by a seeded sample (the same seed), the test
fold is kept whole; scores are pooled over the test folds (micro-averaged, as
`evaluate.scores` counts them). Untuned c1/c2 by default (the screens'
baseline; share 1.0 reproduces it); --tune tunes them inside each training
fold, as `eval nlu` does, at about three times the cost.

    python3 benchmarks/nlu_learning_curve.py                        # shares 0.25 0.5 0.75 1, about 10 min on one core
    python3 benchmarks/nlu_learning_curve.py --shares 0.5 1 --json --plot curve.png
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time

from tqdm import tqdm

from tcar_asp.corpus import load_corpus
from tcar_asp.errors import InputError
from tcar_asp.figures import png_path, pyplot, save_png
from tcar_asp.nlu.evaluate import PLOTTED_ONE_LINE, check_folds, fold_splits, run_fold, scores


def curve_point(commands: list, share: float, k: int, seed: int, tune: bool) -> dict:
    """Pooled scores of K folds whose training parts are cut to ``share``."""
    pooled, sizes = [], []
    start = time.process_time()
    for train, test in tqdm(fold_splits(commands, k, seed), desc=f"share {share:g}", unit="fold", leave=False):
        if share < 1:
            train = random.Random(seed).sample(train, round(share * len(train)))
        sizes.append(len(train))
        pooled += run_fold(train, test, seed, tune)
    f1 = {metric: round(value["f1"], 4) for metric, value in scores(pooled).items() if isinstance(value, dict)}
    return {"share": share, "train_commands": round(sum(sizes) / len(sizes)),
            "cpu_seconds": round(time.process_time() - start), "f1": f1}


def slope_per_doubling(points: list[dict], metric: str) -> float | None:
    """The gain of ``metric`` per doubling of the training set between the two largest shares."""
    if len(points) < 2:
        return None
    a, b = points[-2], points[-1]
    return (b["f1"][metric] - a["f1"][metric]) / math.log2(b["train_commands"] / a["train_commands"])


def plot(points: list[dict], path, protocol: str) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    xs = [p["train_commands"] for p in points]
    for metric, label in PLOTTED_ONE_LINE.items():
        ax.plot(xs, [p["f1"][metric] for p in points], marker="o", label=label)
    ax.set_xscale("log", base=2)
    ax.set_xticks(xs, [str(x) for x in xs])
    ax.set_xlabel("training commands per fold (log scale)")
    ax.set_ylabel("F1, pooled over the test folds")
    ax.set_title(f"Learning curve on HuRIC ({protocol})", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, frameon=False)
    fig.tight_layout()
    save_png(fig, path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shares", type=float, nargs="+", default=[0.25, 0.5, 0.75, 1.0])
    ap.add_argument("--folds", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tune", action="store_true", help="tune c1/c2 inside each training fold (as eval nlu)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--plot", metavar="FILE.png")
    args = ap.parse_args(argv)
    if any(not 0 < s <= 1 for s in args.shares):
        print("nlu_learning_curve: each share must be in (0, 1]", file=sys.stderr)
        return 2
    try:
        path = png_path(args.plot) if args.plot else None
        commands = load_corpus()
        check_folds(args.folds, len(commands))
    except InputError as err:
        print(f"nlu_learning_curve: {err}", file=sys.stderr)
        return 2
    protocol = f"{args.folds}-fold CV by command, seed {args.seed}, c1/c2 {'tuned' if args.tune else 'untuned'}"
    points = [curve_point(commands, s, args.folds, args.seed, args.tune) for s in sorted(args.shares)]
    if args.json:
        print(json.dumps({"folds": args.folds, "seed": args.seed, "tuned": args.tune, "points": points}, indent=1))
    else:
        print(protocol + ", pooled F1")
        print("share  train  " + "  ".join(f"{label:>22}" for label in PLOTTED_ONE_LINE.values()) + "  cpu s")
        for p in points:
            print(f"{p['share']:5.2f}  {p['train_commands']:5d}  "
                  + "  ".join(f"{p['f1'][m]:22.3f}" for m in PLOTTED_ONE_LINE) + f"  {p['cpu_seconds']:5d}")
        gain = slope_per_doubling(points, "argument_predicted_frames")
        if gain is not None:
            print(f"arguments (predicted frames) per doubling between the two largest shares: {gain:+.3f}")
    if path:
        try:
            plot(points, path, protocol)
        except InputError as err:  # the folder went away or the disk filled during the run
            print(f"nlu_learning_curve: {err}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
