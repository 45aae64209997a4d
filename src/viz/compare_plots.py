#!/usr/bin/env python3
"""Figures of `armswing compare`: a walk's arms against people, PNG.

  compare_plots.py COMPARE_JSON RUN_DIR --out OUTDIR

  arm_ranges.png   each arm joint's steady-state range (shoulder flexion, abduction, humeral
                   rotation, elbow flexion; left and right) as a bar against the human band, and
                   where each joint sits (its smallest to largest angle) with the elbow's band
  arm_vs_hip.png   each arm's shoulder flexion over one steady stride (the middle one, left heel
                   strike to left heel strike) against the opposite hip's flexion, with a human's
                   curves (Falisse et al. 2019, 1.32 m/s; the opposite hip is the recorded hip half
                   a stride later)

COMPARE_JSON is the compare.json armswing wrote (rows with id, value, low, high); RUN_DIR the walk's
run directory (summary.json, timeseries.csv). Angles in degrees, signs as the timeseries columns.
Prints nothing on success; bad input prints one line naming it and exits with status 2.
"""

import argparse
import json
import os
import sys
import textwrap

from plots import EXIT_BAD_INPUT, LEFT, RIGHT, InputError, load_walk, make_outdir, np, plt  # noqa: E402
from stride_plots import HUMAN_GAIT_CSV, STRIDE_PCT, read_human_columns, steady_strides, stride_curves  # noqa: E402

# The joints of arm_ranges: (compare.json id stem, summary.json key of the arm's extent, label).
ARM_JOINTS = [
    ("shoulder_flex_range", "shoulder_flex_deg", "shoulder flexion"),
    ("shoulder_abd_range", "shoulder_abd_deg", "shoulder abduction"),
    ("shoulder_rot_range", "shoulder_rot_deg", "humeral rotation"),
    ("elbow_flex_range", "elbow_flex_deg", "elbow flexion"),
]
SIDES = (("left", LEFT), ("right", RIGHT))
BAND_COLOUR = "tab:green"
HUMAN_COLOUR = "0.35"


# Reads a JSON file, naming it on any problem.
def read_json(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise InputError(f"no {what} '{path}'") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"cannot read {what} '{path}': {exc}") from None


# The rows of compare.json by id.
def rows_by_id(compare, path):
    try:
        return {row["id"]: row for row in compare["rows"]}
    except (KeyError, TypeError):
        raise InputError(f"'{path}' is not an armswing compare.json (no rows with ids)") from None


# Draws a band [low, high] (an open end drawn to the axis' edge) behind a group of bars at x.
def draw_band(ax, x, low, high, top, label):
    lo = 0.0 if low is None else low
    hi = top if high is None else high
    ax.fill_between([x - 0.42, x + 0.42], [lo, lo], [hi, hi], color=BAND_COLOUR, alpha=0.18, lw=0,
                    label=label)


# Panel (a): the ranges as bars against their bands.
def draw_ranges(ax, rows):
    values = [[(rows.get(f"{stem}_{side}") or {}).get("value") for side, _ in SIDES] for stem, _, _ in ARM_JOINTS]
    highs = [(rows.get(f"{stem}_left") or {}).get("high") for stem, _, _ in ARM_JOINTS]
    finite = [v for pair in values for v in pair if v is not None] + [h for h in highs if h is not None]
    top = 1.15 * max(finite + [1.0])
    band_label = "human band (issue 12)"
    for i, (stem, _, _) in enumerate(ARM_JOINTS):
        ref = rows.get(f"{stem}_left")
        if ref and (ref.get("low") is not None or ref.get("high") is not None):
            draw_band(ax, i, ref.get("low"), ref.get("high"), top, band_label)
            band_label = None
        for k, (side, colour) in enumerate(SIDES):
            v = values[i][k]
            x = i + (k - 0.5) * 0.34
            if v is None:
                ax.text(x, 0.02 * top, "n/a", ha="center", fontsize=8, color=colour)
                continue
            ax.bar(x, v, width=0.3, color=colour, label=f"{side} arm" if i == 0 else None)
            verdict = (rows.get(f"{stem}_{side}") or {}).get("verdict", "")
            ax.annotate(f"{v:.1f}°" + ("" if verdict == "inside" else "\n" + verdict), (x, v), xytext=(0, 2),
                        textcoords="offset points", ha="center", va="bottom", fontsize=7.5)
    ax.set_xticks(range(len(ARM_JOINTS)), [label for _, _, label in ARM_JOINTS])
    ax.set_ylim(0, top)
    ax.set_ylabel("steady-state range, max − min (°)")
    ax.set_title("(a) ranges against the human bands", fontsize=10, loc="left")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(True, axis="y", lw=0.4, alpha=0.5)


# Panel (b): each joint's smallest to largest angle, with the elbow's band (5 … 45°).
def draw_extents(ax, summary, rows):
    arms = (summary.get("steady_state") or {}).get("arms") or {}
    elbow_lo = (rows.get("elbow_flex_min_left") or {}).get("low")
    elbow_hi = (rows.get("elbow_flex_max_left") or {}).get("high")
    if elbow_lo is not None or elbow_hi is not None:
        i = len(ARM_JOINTS) - 1
        lo = elbow_lo if elbow_lo is not None else 0.0
        hi = elbow_hi if elbow_hi is not None else 180.0
        ax.fill_between([i - 0.42, i + 0.42], [lo, lo], [hi, hi], color=BAND_COLOUR, alpha=0.18, lw=0,
                        label="elbow stays within (issue 12)")
    for i, (_, key, _) in enumerate(ARM_JOINTS):
        for k, (side, colour) in enumerate(SIDES):
            extent = (arms.get(side) or {}).get(key) or {}
            lo, hi = extent.get("min"), extent.get("max")
            if lo is None or hi is None:
                continue
            x = i + (k - 0.5) * 0.34
            ax.bar(x, hi - lo, bottom=lo, width=0.3, color=colour, label=f"{side} arm" if i == 0 else None)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xticks(range(len(ARM_JOINTS)), [label for _, _, label in ARM_JOINTS])
    ax.set_ylabel("steady-state angle, min … max (°)\nflexion, abduction, internal rotation +")
    ax.set_title("(b) where each joint sits", fontsize=10, loc="left")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(True, axis="y", lw=0.4, alpha=0.5)


def fig_arm_ranges(compare, rows, summary):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), layout="constrained")
    draw_ranges(axes[0], rows)
    draw_extents(axes[1], summary, rows)
    fig.suptitle(f"{compare.get('run_dir', '')}: arm joints over the steady state against people")
    return fig


# The human's arm and hip flexion over a stride (mean, deg), or {} when the file is absent.
def read_human_arm_hip(path=HUMAN_GAIT_CSV):
    table = read_human_columns(("arm_flex", "hip_flexion"), path)
    if table is None:
        return {}
    pct, columns = table
    return {name: (lambda shift, mean=mean: np.interp((STRIDE_PCT + shift) % 100.0, pct, mean, period=100.0))
            for name, (mean, _) in columns.items()}


# One panel: an arm's shoulder flexion and the opposite hip's over the stride, model and human.
def draw_arm_hip(ax, walk, stride, side, corr):
    arm, hip = ("shoulder_flex_l", "hip_flex_r") if side == "left" else ("shoulder_flex_r", "hip_flex_l")
    colour = LEFT if side == "left" else RIGHT
    human = read_human_arm_hip()
    if human:
        # The human stride starts at the recorded side's heel strike: that side's arm is the left
        # arm here, the opposite hip is the recorded hip half a stride later; the right arm is the
        # recorded arm half a stride later, its opposite hip the recorded hip.
        arm_shift, hip_shift = (0.0, 50.0) if side == "left" else (50.0, 0.0)
        ax.plot(STRIDE_PCT, human["arm_flex"](arm_shift), color=HUMAN_COLOUR, lw=1.3,
                label="human shoulder flexion (Falisse et al. 2019, 1.32 m/s)")
        ax.plot(STRIDE_PCT, human["hip_flexion"](hip_shift), color=HUMAN_COLOUR, lw=1.3, ls="--",
                label="human opposite hip flexion")
    if stride is not None:
        ax.plot(STRIDE_PCT, stride_curves(walk, arm, [stride])[0], color=colour, lw=2.0,
                label=f"armswing {side} shoulder flexion ({arm})")
        ax.plot(STRIDE_PCT, stride_curves(walk, hip, [stride])[0], color=colour, lw=1.6, ls="--",
                label=f"armswing opposite hip flexion ({hip})")
    corr_text = "n/a" if corr is None else f"{corr:+.2f}"
    ax.set_title(f"{side} arm against the opposite hip; steady-state correlation r = {corr_text} "
                 f"(people: r ≈ 0.9)", fontsize=10, loc="left")
    ax.set_ylabel("flexion (°), forward +")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, borderaxespad=0.0)


def fig_arm_vs_hip(compare, rows, run_dir):
    note, walk, stride = "", None, None
    try:
        walk = load_walk(run_dir)
        strides = steady_strides(walk)
        if strides:
            stride = strides[len(strides) // 2]
        else:
            note = "no complete steady-state stride (left heel strike to heel strike within steps 3 … N−2)"
    except InputError as exc:
        note = f"no armswing curves: {exc}"
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(11, 7), layout="constrained")
    for ax, side in zip(axes, ("left", "right")):
        draw_arm_hip(ax, walk, stride, side, (rows.get(f"corr_opposite_hip_{side}") or {}).get("value"))
    axes[1].set_xlabel("% of the stride (left heel strike to left heel strike)"
                       + ("" if stride is None else f"; armswing: the middle steady stride, "
                          f"t = {walk.time[stride[0]]:.2f} … {walk.time[stride[1]]:.2f} s"))
    axes[1].set_xlim(0, 100)
    if note:
        axes[0].text(0.5, 0.5, textwrap.fill(note, 80), transform=axes[0].transAxes, ha="center", va="center", fontsize=9,
                     color="tab:red", bbox={"facecolor": "white", "edgecolor": "tab:red", "alpha": 0.9})
    fig.suptitle(f"{compare.get('run_dir', '')}: shoulder flexion over one stride against the opposite hip")
    return fig


# Writes a figure as OUTDIR/NAME.png; returns its path.
def save_png(fig, outdir, name):
    path = os.path.join(outdir, f"{name}.png")
    try:
        fig.savefig(path, dpi=150, metadata={"Software": None})
    except OSError as exc:
        raise InputError(f"cannot write '{path}': {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("compare_json", metavar="COMPARE_JSON", help="compare.json written by armswing compare")
    p.add_argument("run_dir", metavar="RUN_DIR", help="the walk's run directory")
    p.add_argument("--out", metavar="OUTDIR", required=True, help="output directory")
    args = p.parse_args(argv)
    try:
        compare = read_json(args.compare_json, "compare.json")
        rows = rows_by_id(compare, args.compare_json)
        summary = read_json(os.path.join(args.run_dir, "summary.json"), "summary.json")
        outdir = make_outdir(args.out)
        save_png(fig_arm_ranges(compare, rows, summary), outdir, "arm_ranges")
        save_png(fig_arm_vs_hip(compare, rows, args.run_dir), outdir, "arm_vs_hip")
    except InputError as exc:
        print(f"compare_plots.py: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
