"""The leg joints over one stride, for plots.py: knee flexion, ankle flexion and foot pitch of the
left leg from heel strike to heel strike (mean over the steady-state strides, time in % of the
stride) against a human's curves, with both feet's planned contact phases as bars below.

A stride starts where contact_l goes from none to heel, flat or toe (the left foot's touchdown);
it is steady when every row of it lies in steps 3 … N−2 (the summary's steady state). Human
curves: data/human_gait_1p32mps.csv (Falisse et al. 2019, MIT licence beside it), whose
knee_angle is negative in flexion (drawn as knee flexion = −knee_angle) and whose ankle_angle is
positive in dorsiflexion, as armswing's. Angles in degrees.
"""

import csv
import os

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.patches import Patch

HUMAN_GAIT_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                              "human_gait_1p32mps.csv")
HUMAN_LABEL = "human, 1.32 m/s (Falisse et al. 2019), mean ± SD"
CONTACT_PHASES = ("none", "heel", "flat", "toe")
CONTACT_COLOUR = {"none": "0.88", "heel": "tab:orange", "flat": "tab:green", "toe": "tab:purple"}
STRIDE_PCT = np.linspace(0.0, 100.0, 101)  # the stride's time axis, % of heel strike to heel strike
FIRST_STEADY_STEP = 3
MODEL_COLOUR = "tab:blue"
# The panels: (timeseries column, y label, human column and its sign, textbook marks).
LEG_PANELS = [
    ("knee_flex_l", "knee flexion (°)\nflexion +", ("knee_angle", -1.0),
     [(12, 15, 20, "loading response 15-20°"), (72, 55, 65, "swing peak ≈ 60°")]),
    ("ankle_flex_l", "ankle flexion (°)\ndorsiflexion +", ("ankle_angle", 1.0),
     [(62, -20, -15, "toe-off: 15-20° plantarflexed")]),
    ("foot_l_pitch", "foot pitch to the floor (°)\ntoe up +", None,
     [(0, 15, 25, "initial contact: heel first,\nsole 15-25° toe up"), (100, 15, 25, None)]),
]


# The human data set's gait-cycle axis (%) and, per column stem of `names`, its mean and SD (deg)
# at those points; None when the file is absent or unreadable.
def read_human_columns(names, path=HUMAN_GAIT_CSV):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        pct = np.array([float(r["gait_cycle_pct"]) for r in rows])
        return pct, {name: (np.array([float(r[f"{name}_mean_deg"]) for r in rows]),
                            np.array([float(r[f"{name}_sd_deg"]) for r in rows])) for name in names}
    except (OSError, KeyError, ValueError, csv.Error):
        return None


# The human curves: column -> (mean, sd) over STRIDE_PCT, or {} when the file is absent or unreadable.
def read_human_gait(path=HUMAN_GAIT_CSV):
    table = read_human_columns(("knee_angle", "ankle_angle"), path)
    if table is None:
        return {}
    pct, columns = table
    return {name: (np.interp(STRIDE_PCT, pct, mean), np.interp(STRIDE_PCT, pct, sd))
            for name, (mean, sd) in columns.items()}


# Row indices where the left foot touches down (contact_l: none → heel, flat or toe).
def heel_strikes(contact):
    on = contact != "none"
    return np.nonzero(on[1:] & ~on[:-1])[0] + 1


# The planned number of steps N: summary.json, else config.yaml, else the rest index − 1.
def planned_steps(walk):
    for value in (walk.summary.get("steps_planned"), walk.config.get("gait.steps")):
        try:
            return int(value)
        except (TypeError, ValueError):
            pass
    return int(np.nanmax(walk["step"])) - 1


# The steady-state strides as (first row, end row) pairs, heel strike to the next heel strike.
def steady_strides(walk):
    contact = walk.text.get("contact_l")
    if contact is None:
        return []
    last_step = planned_steps(walk) - 2
    step = walk["step"]
    strikes = heel_strikes(contact)
    return [(a, b) for a, b in zip(strikes[:-1], strikes[1:])
            if step[a:b].min() >= FIRST_STEADY_STEP and step[a:b].max() <= last_step]


# A column over each stride resampled to STRIDE_PCT: one row per stride.
def stride_curves(walk, column, strides):
    t = walk.time
    out = []
    for a, b in strides:
        pct = 100.0 * (t[a:b + 1] - t[a]) / (t[b] - t[a])
        out.append(np.interp(STRIDE_PCT, pct, walk[column][a:b + 1]))
    return np.array(out)


# The most common contact phase of a foot at each STRIDE_PCT point over the strides.
def stride_contacts(walk, column, strides):
    t = walk.time
    votes = np.zeros((len(CONTACT_PHASES), len(STRIDE_PCT)))
    for a, b in strides:
        pct = 100.0 * (t[a:b] - t[a]) / (t[b] - t[a])
        idx = np.clip(np.searchsorted(pct, STRIDE_PCT, side="right") - 1, 0, b - a - 1)
        phases = walk.text[column][a:b][idx]
        for k, name in enumerate(CONTACT_PHASES):
            votes[k] += phases == name
    return [CONTACT_PHASES[k] for k in votes.argmax(axis=0)]


# Draws one angle panel: the model's mean (and its strides faintly), the human curve, textbook marks.
def draw_leg_panel(ax, walk, strides, human, panel):
    column, ylabel, human_col, marks = panel
    if human_col and human_col[0] in human:
        mean, sd = human[human_col[0]]
        sign = human_col[1]
        label = HUMAN_LABEL + (f"; knee flexion = −{human_col[0]}" if sign < 0
                               else f"; {human_col[0]} (dorsiflexion +, as here)")
        ax.fill_between(STRIDE_PCT, sign * mean - sd, sign * mean + sd, color="0.6", alpha=0.3, lw=0)
        ax.plot(STRIDE_PCT, sign * mean, color="0.25", lw=1.6, ls="--", label=label)
    for pct, lo, hi, text in marks:
        ax.errorbar([pct], [(lo + hi) / 2], yerr=[[(hi - lo) / 2]], fmt="none", ecolor="tab:brown",
                    elinewidth=2.5, capsize=4, label=None)
        if text:
            ax.annotate(text, (pct, hi), xytext=(4, 3), textcoords="offset points", fontsize=7,
                        color="tab:brown", ha="right" if pct > 80 else "left")
    if strides and column in walk.data:
        curves = stride_curves(walk, column, strides)
        for c in curves:
            ax.plot(STRIDE_PCT, c, color=MODEL_COLOUR, lw=0.6, alpha=0.3)
        ax.plot(STRIDE_PCT, curves.mean(axis=0), color=MODEL_COLOUR, lw=2.0,
                label=f"armswing, left leg, mean of {len(strides)} steady stride(s)")
    ax.errorbar([], [], yerr=[], fmt="none", ecolor="tab:brown", elinewidth=2.5,
                label="textbook range" + ("" if human_col else " (the human data set has no foot pitch)"))
    ax.set_ylabel(ylabel)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, borderaxespad=0.0)


# Draws both feet's contact phases over the stride as coloured bars.
def draw_contact_bars(ax, walk, strides):
    for row, (column, name) in enumerate((("contact_l", "left"), ("contact_r", "right"))):
        if not strides or column not in walk.text:
            continue
        phases = stride_contacts(walk, column, strides)
        start = 0
        for i in range(1, len(phases) + 1):
            if i == len(phases) or phases[i] != phases[start]:
                x1 = STRIDE_PCT[min(i, len(phases) - 1)]
                ax.broken_barh([(STRIDE_PCT[start], x1 - STRIDE_PCT[start])], (1 - row - 0.4, 0.8),
                               facecolors=CONTACT_COLOUR[phases[start]], edgecolor="0.3", lw=0.5)
                start = i
    ax.set_yticks([1, 0], ["left foot", "right foot"])
    ax.set_ylim(-0.6, 1.6)
    ax.set_xlabel("% of the left stride (left heel strike to left heel strike)")
    ax.legend(handles=[Patch(facecolor=CONTACT_COLOUR[p], edgecolor="0.3", label=f"contact: {p}")
                       for p in CONTACT_PHASES],
              loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, borderaxespad=0.0)


# Why a walk shows no strides, in words ('' when it has some).
def no_stride_note(walk, strides):
    if strides:
        return ""
    if "contact_l" not in walk.text:
        return "this timeseries.csv has no contact_l column (written before armswing logged it)"
    return (f"no complete steady-state stride (left heel strike to heel strike within steps "
            f"{FIRST_STEADY_STEP} … N−2, N = {planned_steps(walk)}): only the human curves are drawn")


# A stride figure: three panels over the stride, which `draw_panels(axes)` fills, both feet's contact
# bars below, and a note on the first panel where strides or the human curves are missing.
def stride_figure(walk, strides, human_found, title, draw_panels):
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(11, 9), layout="constrained",
                             gridspec_kw={"height_ratios": [3, 3, 3, 1.2]})
    draw_panels(axes[:3])
    draw_contact_bars(axes[3], walk, strides)
    axes[3].set_xlim(0, 100)
    note = no_stride_note(walk, strides)
    if not human_found:
        note += ("\n" if note else "") + f"human curves not found ({os.path.normpath(HUMAN_GAIT_CSV)})"
    if note:
        axes[0].text(0.5, 0.5, note, transform=axes[0].transAxes, ha="center", va="center", fontsize=9,
                     color="tab:red", bbox={"facecolor": "white", "edgecolor": "tab:red", "alpha": 0.9})
    fig.suptitle(title)
    return fig


# The figure: three angle panels over one stride, the feet's contact bars below.
def fig_leg_joints_stride(walk, title):
    strides = steady_strides(walk)
    human = read_human_gait()

    def draw(axes):
        for ax, panel in zip(axes, LEG_PANELS):
            draw_leg_panel(ax, walk, strides, human, panel)
    return stride_figure(walk, strides, bool(human), f"{title}: left leg over one stride against a human's", draw)
