#!/usr/bin/env python3
"""Figures of `armswing study`: each measure of the table against each varied key, PNG.

  study_plots.py STUDY_JSON --out OUTDIR

  <measure>.png   one panel per varied key (grid and sampled keys): the measure of every point
                  against that key's value; finished points as dots, points that fell, failed or
                  did not run as red crosses (at the bottom of the panel, labelled, when they have
                  no value of the measure)

STUDY_JSON is the study.json armswing wrote (grid, sample, points). Numeric values of a key are
placed on a numeric axis, others (e.g. body.sex) in the order they first appear.
Prints nothing on success; bad input prints one line naming it and exits with status 2; a missing
matplotlib is an error (exit 1), never a silent skip.
"""

import argparse
import json
import os
import sys

EXIT_BAD_INPUT = 2

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as exc:  # loud: the caller reports the figures as failed
    print(f"study_plots.py: cannot import matplotlib ({exc}); apt-get install python3-matplotlib", file=sys.stderr)
    sys.exit(1)

# Columns of a row that are no measures.
NOT_MEASURES = {"point", "status", "reason"}


def number(text):
    """The float of a key's value text, or None when it is not a number."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def positions(values):
    """x positions of the values (numbers, else category indices) and the category labels (or None)."""
    nums = [number(v) for v in values]
    if all(n is not None for n in nums):
        return nums, None
    labels = list(dict.fromkeys(values))
    return [labels.index(v) for v in values], labels


def measures(points, keys):
    """The numeric columns of the rows, in the order they first appear."""
    found = {}
    for row in points:
        for k, v in row.items():
            if k in NOT_MEASURES or k in keys or isinstance(v, bool):
                continue
            if isinstance(v, (int, float)) or v is None:
                found.setdefault(k, False)
                found[k] = found[k] or isinstance(v, (int, float))
    return [k for k, has_number in found.items() if has_number]


def draw(measure, points, keys, outdir):
    """Writes outdir/<measure>.png: one panel per varied key."""
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys), 3.4), squeeze=False)
    for ax, key in zip(axes[0], keys):
        xs, labels = positions([row.get(key) for row in points])
        ys = [row.get(measure) for row in points]
        ok = [(x, y) for x, y, r in zip(xs, ys, points) if r["status"] == "finished" and y is not None]
        bad = [(x, y, r["status"]) for x, y, r in zip(xs, ys, points) if r["status"] != "finished"]
        if ok:
            ax.plot([p[0] for p in ok], [p[1] for p in ok], "o", color="tab:blue", label="finished")
        valued = [y for y in ys if y is not None]
        floor = min(valued) if valued else 0.0
        for i, (x, y, status) in enumerate(bad):
            ax.plot(x, floor if y is None else y, "x", color="tab:red", markersize=9, mew=2,
                    label="fell / failed" if i == 0 else None)
            if y is None:
                ax.annotate(status, (x, floor), textcoords="offset points", xytext=(4, 4), color="tab:red", fontsize=8)
        if labels is not None:
            ax.set_xticks(range(len(labels)), labels)
        ax.set_xlabel(key)
        ax.set_ylabel(measure)
        ax.grid(alpha=0.3)
        if ok or bad:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, measure.replace("/", "_") + ".png"), dpi=80)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study_json")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    try:
        with open(args.study_json) as f:
            study = json.load(f)
        points = study["points"]
        keys = [g["key"] for g in study["grid"]] + [s["key"] for s in study["sample"]]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        print(f"study_plots.py: {args.study_json} is not a study.json of armswing ({exc})", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not points or not keys:
        print(f"study_plots.py: {args.study_json} has no points or no varied keys", file=sys.stderr)
        return EXIT_BAD_INPUT
    os.makedirs(args.out, exist_ok=True)
    for measure in measures(points, keys):
        draw(measure, points, keys, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
