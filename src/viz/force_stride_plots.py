"""The ground's push and turn over one stride, for plots.py: the left foot's fore-aft and vertical
ground reaction force (% of body weight, mean over the steady-state strides) against a human's,
and where the rate of the whole-body vertical angular momentum about the COM comes from
(dH_z/dt = Σ feet's free moments + Σ their horizontal forces' lever, yaw_budget.hpp), with both
feet's contact phases below.

Strides as in stride_plots.py (left heel strike to heel strike inside steps 3 … N−2). Forces
are the ground's on the foot, W: fore-aft + forward (W +x, the walking direction), as the human
data set's grf_fore_aft (braking negative); vertical + up. dH_z/dt is the central difference of
hz_total at the timeseries' 10 ms samples, which blurs the single-tick impacts at touchdown and
foot flat (summary.json's steady_state.yaw_budget pairs every 1 ms tick instead). N·m.
"""

import csv

import numpy as np

from stride_plots import (HUMAN_GAIT_CSV, HUMAN_LABEL, MODEL_COLOUR, STRIDE_PCT, steady_strides,
                          stride_curves, stride_figure)

GRAVITY_MPS2 = 9.81
# The force panels: (timeseries column, y label, human column stem).
FORCE_PANELS = [
    ("force_x_l", "fore-aft force, left foot\n(% body weight, forward +)", "grf_fore_aft"),
    ("force_z_l", "vertical force, left foot\n(% body weight)", "grf_vertical"),
]
BUDGET_TERMS = [("rate", "dH$_z$/dt, whole body about its COM", "k"),
                ("free", "Σ feet: free moment about the CoP", "tab:orange"),
                ("lever", "Σ feet: lever of the horizontal force, ((p$_{cop}$ − c) × f)$_z$", "tab:green")]


# The human data set's ground reaction force columns over STRIDE_PCT: stem -> (mean, sd) in % of
# body weight, or {} when the file is absent or unreadable.
def read_human_forces(path=HUMAN_GAIT_CSV):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        pct = np.array([float(r["gait_cycle_pct"]) for r in rows])
        out = {}
        for _, _, stem in FORCE_PANELS:
            mean = np.array([float(r[f"{stem}_mean"]) for r in rows])
            sd = np.array([float(r[f"{stem}_sd"]) for r in rows])
            out[stem] = (np.interp(STRIDE_PCT, pct, mean), np.interp(STRIDE_PCT, pct, sd))
        return out
    except (OSError, KeyError, ValueError, csv.Error):
        return {}


# Body weight of the walk, N (config body.mass; NaN when the config does not say).
def body_weight_N(walk):
    try:
        return float(walk.config.get("body.mass")) * GRAVITY_MPS2
    except (TypeError, ValueError):
        return float("nan")


# The budget's terms at every sample: name -> array, N·m (see the module's docstring).
def budget_terms(walk):
    t = walk.time
    rate = np.gradient(walk["hz_total"], t)
    free = np.zeros_like(t)
    lever = np.zeros_like(t)
    for side in ("l", "r"):
        on = walk[f"force_z_{side}"] > 0.0
        dx = walk[f"cop_{side}_x"] - walk["com_x"]
        dy = walk[f"cop_{side}_y"] - walk["com_y"]
        free += np.where(on, walk[f"moment_z_free_{side}"], 0.0)
        lever += np.where(on, dx * walk[f"force_y_{side}"] - dy * walk[f"force_x_{side}"], 0.0)
    return {"rate": rate, "free": free, "lever": lever}


# Draws one force panel: the model's strides and mean in % body weight, the human's mean ± SD.
def draw_force_panel(ax, walk, strides, human, panel, weight_N):
    column, ylabel, stem = panel
    if stem in human:
        mean, sd = human[stem]
        ax.fill_between(STRIDE_PCT, mean - sd, mean + sd, color="0.6", alpha=0.3, lw=0)
        ax.plot(STRIDE_PCT, mean, color="0.25", lw=1.6, ls="--", label=HUMAN_LABEL)
    if strides and column in walk.data and np.isfinite(weight_N):
        curves = 100.0 * stride_curves(walk, column, strides) / weight_N
        for c in curves:
            ax.plot(STRIDE_PCT, c, color=MODEL_COLOUR, lw=0.6, alpha=0.3)
        ax.plot(STRIDE_PCT, curves.mean(axis=0), color=MODEL_COLOUR, lw=2.0,
                label=f"armswing, left foot, mean of {len(strides)} steady stride(s)")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_ylabel(ylabel)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, borderaxespad=0.0)


# Columns the budget needs.
BUDGET_COLUMNS = (["hz_total", "com_x", "com_y"]
                  + [f"{c}_{s}" for s in "lr" for c in ("force_x", "force_y", "force_z", "moment_z_free")]
                  + [f"cop_{s}_{a}" for s in "lr" for a in "xy"])


# The mean over the strides of a per-sample series, resampled to STRIDE_PCT.
def stride_mean(walk, values, strides):
    t = walk.time
    return np.mean([np.interp(STRIDE_PCT, 100.0 * (t[a:b + 1] - t[a]) / (t[b] - t[a]), values[a:b + 1])
                    for a, b in strides], axis=0)


# Draws the budget's three terms, mean over the strides, and the summary's 1 ms shares.
def draw_budget_panel(ax, walk, strides):
    if strides and all(c in walk.data for c in BUDGET_COLUMNS):
        terms = budget_terms(walk)
        for name, label, colour in BUDGET_TERMS:
            ax.plot(STRIDE_PCT, stride_mean(walk, terms[name], strides), color=colour,
                    lw=2.0 if name == "rate" else 1.6, label=label)
    budget = (walk.summary.get("steady_state") or {}).get("yaw_budget") or {}
    single = budget.get("single_support") or {}
    if single.get("free_share") is not None and single.get("lever_share") is not None:
        ax.text(0.01, 0.97, f"single support, every 1 ms tick (summary.json): the free moments give "
                f"{100 * single['free_share']:.0f} % of dH$_z$/dt, the lever "
                f"{100 * single['lever_share']:.0f} %", transform=ax.transAxes, va="top", fontsize=8)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_ylabel("vertical moment on the body\nabout its COM (N·m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, borderaxespad=0.0)


# The figure: two force panels and the yaw budget over one stride, the feet's contact bars below.
def fig_ground_force_stride(walk, title):
    strides = steady_strides(walk)
    human = read_human_forces()
    weight_N = body_weight_N(walk)

    def draw(axes):
        for ax, panel in zip(axes[:2], FORCE_PANELS):
            draw_force_panel(ax, walk, strides, human, panel, weight_N)
        draw_budget_panel(axes[2], walk, strides)
    return stride_figure(walk, strides, bool(human),
                         f"{title}: the ground's push and turn over one stride against a human's", draw)
