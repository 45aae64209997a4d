#!/usr/bin/env python3
"""Figures of armswing run directories (Park 2008, arm swing in bipedal walking), PNG and SVG.

  plots.py walk DIR [--out OUTDIR]                         one walk: com_top_view, shoulder_flexion,
                                                           stance_moment, leg_joints_stride,
                                                           ground_force_stride
  plots.py reproduce DIR [--out OUTDIR]                    armswing reproduce output: the walk figures
                                                           of the four runs and free-vs-zero comparisons
  plots.py sweep DIR [DIR ...] [--labels L ...] [--out OUTDIR]
                                                           armswing sweep output: a measure against the
                                                           varied key (several sweeps on one axes)

OUTDIR defaults to DIR/figures (the first DIR for sweep). Units: SI, angles in degrees.
Bad input (missing directory, file or column) prints one line naming it and exits with status 2.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.transforms import offset_copy
except ImportError as exc:  # pragma: no cover - depends on the machine
    _debian = "/usr/bin/python3"
    _hint = (f"; or run it with {_debian}" if os.path.exists(_debian)
             and os.path.realpath(sys.executable) != os.path.realpath(_debian) else "")
    sys.exit(f"plots.py: needs numpy and matplotlib ({exc}); on Debian: apt-get install "
             f"python3-matplotlib (this interpreter: {sys.executable}{_hint})")

from stride_plots import CONTACT_PHASES, fig_leg_joints_stride  # noqa: E402 (after matplotlib.use)
from force_stride_plots import fig_ground_force_stride  # noqa: E402

EXIT_BAD_INPUT = 2

LEFT = "tab:blue"   # left arm / left foot
RIGHT = "tab:red"   # right arm / right foot
SUPPORT_STYLE = {   # shading of the support phases: (colour, alpha, legend label)
    "left": ("tab:blue", 0.12, "single support, left foot"),
    "right": ("tab:red", 0.12, "single support, right foot"),
    "double": ("0.55", 0.22, "double support"),
}
CONDITION_COLOUR = {"free": "tab:orange", "zero": "tab:green"}

WALK_COLUMNS = ["time", "support", "step", "com_x", "com_y", "com_ref_x", "com_ref_y",
                "foot_l_x", "foot_l_y", "foot_l_z", "foot_r_x", "foot_r_y", "foot_r_z",
                "shoulder_flex_l", "shoulder_flex_r", "moment_z_l", "moment_z_r"]
# Text columns besides support, kept as strings when present (contact phases: CONTACT_PHASES).
CONTACT_COLUMNS = ["contact_l", "contact_r"]
SWEEP_COLUMNS = ["status", "fell", "shoulder_range_left_deg", "shoulder_range_right_deg",
                 "stance_moment_z_rms_Nm", "yaw_slip_max_deg"]
REPRODUCE_RUNS = ["static_free", "static_zero", "dynamic_free", "dynamic_zero"]
FRICTION_KEYS = ("ground.friction", "ground.patch_friction")
KEY_UNITS = {  # axis labels of the config keys a sweep may vary
    "body.height": "m", "body.mass": "kg", "gait.steps": "–", "gait.step_length": "m",
    "gait.step_width": "m", "gait.half_period": "s", "gait.double_support_ratio": "–",
    "gait.swing_height": "m", "gait.stand_time": "s", "gait.rest_time": "s",
    "gait.leg_extension": "–", "ground.friction": "–", "ground.patch_friction": "–",
    "ground.patch_start": "m", "ground.patch_length": "m", "sim.timestep": "s",
    "control.foot_moment_limit": "N·m", "control.task_kp": "1/s²", "control.task_kd": "1/s",
    "control.posture_kp": "1/s²", "control.posture_kd": "1/s",
}
TOP_VIEW_SAMPLE_S = 0.1  # foot markers in the top view, s


class InputError(Exception):
    """A run directory or file that is missing or not what armswing writes."""


# ----------------------------------------------------------------------------------------------
# Reading run directories
# ----------------------------------------------------------------------------------------------

class Walk:
    """One walk run directory: timeseries columns, support labels, summary and config."""

    def __init__(self, path, data, support, summary, config, text=None):
        self.path = path
        self.data = data          # column name -> numpy array (every numeric column)
        self.support = support    # numpy array of 'double' | 'left' | 'right'
        self.text = text or {}    # contact_l / contact_r -> numpy array of CONTACT_PHASES, if logged
        self.summary = summary    # summary.json as a dict ({} when absent)
        self.config = config      # config.yaml flattened: 'gait.type' -> 'dynamic' ({} when absent)

    def __getitem__(self, column):
        return self.data[column]

    @property
    def time(self):
        return self.data["time"]


# Checks that a directory exists, naming what it should be.
def require_dir(path, what):
    if not os.path.isdir(path):
        raise InputError(f"{what} '{path}' does not exist or is not a directory")


# Reads a CSV file into (header, rows), naming the file on any problem.
def read_csv(path, what):
    if not os.path.isfile(path):
        raise InputError(f"'{os.path.dirname(path) or '.'}' has no {os.path.basename(path)} "
                         f"(not {what})")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            rows = [row for row in reader if row]
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(f"cannot read '{path}': {exc}") from None
    if not header:
        raise InputError(f"'{path}' is empty (expected a header row)")
    header = [h.strip() for h in header]
    for n, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise InputError(f"'{path}' line {n}: {len(row)} fields, the header has {len(header)}")
    return header, rows


# Raises if any of the required columns is absent from the header.
def require_columns(path, header, required):
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"'{path}' lacks column(s) {', '.join(missing)}")


# Reads a JSON file, or returns {} when it is absent.
def read_json(path):
    if not os.path.isfile(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"cannot read '{path}': {exc}") from None


# Reads armswing's config.yaml (nested maps of scalars) into {'gait.type': 'dynamic', ...}.
def read_config(path):
    config = {}
    if not os.path.isfile(path):
        return config
    stack = []  # (indent, key)
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read '{path}': {exc}") from None
    for line in lines:
        text = line.split("#", 1)[0].rstrip()
        if not text.strip() or ":" not in text:
            continue
        indent = len(text) - len(text.lstrip())
        key, value = (s.strip() for s in text.strip().split(":", 1))
        while stack and stack[-1][0] >= indent:
            stack.pop()
        if value:
            config[".".join([k for _, k in stack] + [key])] = value.strip("'\"")
        else:
            stack.append((indent, key))
    return config


# Loads a walk run directory (timeseries.csv required; summary.json, config.yaml optional).
def load_walk(path):
    require_dir(path, "walk directory")
    ts_path = os.path.join(path, "timeseries.csv")
    header, rows = read_csv(ts_path, "an armswing walk directory: `armswing walk --out DIR` writes one")
    require_columns(ts_path, header, WALK_COLUMNS)
    if len(rows) < 2:
        raise InputError(f"'{ts_path}' has {len(rows) or 'no'} data row(s); a walk needs at least two")
    i_support = header.index("support")
    support = np.array([row[i_support].strip() for row in rows])
    bad = sorted(set(support) - set(SUPPORT_STYLE))
    if bad:
        raise InputError(f"'{ts_path}': column support holds {bad[0]!r} "
                         f"(allowed: double, left, right)")
    text = read_contacts(ts_path, header, rows)
    data = {}
    for j, name in enumerate(header):
        if j == i_support or name in text:
            continue
        try:
            data[name] = np.array([float(row[j]) if row[j].strip() else math.nan for row in rows])
        except ValueError:
            n = next(n for n, row in enumerate(rows, start=2) if not _is_number(row[j]))
            raise InputError(f"'{ts_path}' line {n}: column {name} holds "
                             f"{rows[n - 2][j]!r}, not a number") from None
    empty = [c for c in WALK_COLUMNS if c != "support" and not np.isfinite(data[c]).any()]
    if empty:
        raise InputError(f"'{ts_path}': column(s) {', '.join(empty)} hold no numbers")
    summary = read_json(os.path.join(path, "summary.json"))
    config = read_config(os.path.join(path, "config.yaml"))
    return Walk(path, data, support, summary, config, text)


# The contact phase columns present in a timeseries (name -> numpy array of strings), checked.
def read_contacts(ts_path, header, rows):
    text = {}
    for name in CONTACT_COLUMNS:
        if name not in header:
            continue
        j = header.index(name)
        text[name] = np.array([row[j].strip() for row in rows])
        bad = sorted(set(text[name]) - set(CONTACT_PHASES))
        if bad:
            raise InputError(f"'{ts_path}': column {name} holds {bad[0]!r} "
                             f"(allowed: {', '.join(CONTACT_PHASES)})")
    return text


# True when a CSV field parses as a float (or is empty).
def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return not text.strip()


class Sweep:
    """One sweep directory: the varied key, its values and the measures per value."""

    def __init__(self, path, key, values, columns, meta, gait, samples):
        self.path = path
        self.key = key            # the varied config key (the column after `point` in study.csv)
        self.values = values      # list of the key's values as strings, in file order
        self.columns = columns    # column name -> list of strings
        self.meta = meta          # study.json ({} when absent)
        self.gait = gait          # gait.type of the points ('' when unknown)
        self.samples = samples    # per point: steady-state samples of its summary.json (-1: unknown)

    # The column as floats (NaN where empty or not a number).
    def numbers(self, column):
        out = []
        for text in self.columns[column]:
            try:
                out.append(float(text))
            except ValueError:
                out.append(math.nan)
        return np.array(out)

    # Per point: True unless the walk finished.
    def not_finished(self):
        return np.array([s.strip() != "finished" for s in self.columns["status"]])

    # Per point: True when the walk finished but had no steady-state steps (too few steps), so
    # its steady-state measures are empty (null in summary.json).
    def no_steady_state(self):
        return ~self.not_finished() & (np.array(self.samples) == 0)

    # The same sweep with its points in another order.
    def reordered(self, order):
        columns = {name: [vals[i] for i in order] for name, vals in self.columns.items()}
        return Sweep(self.path, self.key, [self.values[i] for i in order], columns, self.meta,
                     self.gait, [self.samples[i] for i in order])


# Loads a sweep directory: `armswing sweep --out DIR` (a study with one grid: study.csv with the
# point id then the varied key, study.json, points/<id>/).
def load_sweep(path):
    require_dir(path, "sweep directory")
    csv_path = os.path.join(path, "study.csv")
    header, rows = read_csv(csv_path, "an armswing sweep directory: `armswing sweep --out DIR` writes one")
    require_columns(csv_path, header, ["point"] + SWEEP_COLUMNS)
    if not rows:
        raise InputError(f"'{csv_path}' has a header but no data rows")
    key = header[1] if len(header) > 1 else ""
    if header[0] != "point" or key in SWEEP_COLUMNS:
        raise InputError(f"'{csv_path}': not a sweep's table (want the columns point, then the one varied key; "
                         "a study of several keys is drawn by its own figures/)")
    columns = {name: [row[j].strip() for row in rows] for j, name in enumerate(header)}
    meta = read_json(os.path.join(path, "study.json"))
    if len(meta.get("grid", [])) + len(meta.get("sample", [])) > 1:
        raise InputError(f"'{path}' is a study of several keys, not a sweep of one; its figures are in {path}/figures")
    gait, samples = "", []
    for point_id in columns["point"]:
        point = os.path.join(path, "points", point_id)
        gait = gait or read_config(os.path.join(point, "config.yaml")).get("gait.type", "")
        steady = read_json(os.path.join(point, "summary.json")).get("steady_state", {})
        n = steady.get("samples") if isinstance(steady, dict) else None
        samples.append(n if isinstance(n, int) else -1)
    return Sweep(path, key, columns[key], columns, meta, gait, samples)


# ----------------------------------------------------------------------------------------------
# Shared drawing helpers
# ----------------------------------------------------------------------------------------------

# Contiguous support phases as (t_start, t_end, 'double' | 'left' | 'right').
def support_intervals(time, support):
    if len(time) == 0:
        return []
    dt = float(np.median(np.diff(time))) if len(time) > 1 else 0.0
    starts = [0] + [i for i in range(1, len(support)) if support[i] != support[i - 1]]
    ends = starts[1:] + [len(support)]
    out = []
    for a, b in zip(starts, ends):
        t_end = time[b] if b < len(time) else time[-1] + dt
        out.append((float(time[a]), float(t_end), str(support[a])))
    return out


# Shades the support phases on an axes (behind the data).
def shade_support(ax, intervals):
    for t0, t1, kind in intervals:
        colour, alpha, _ = SUPPORT_STYLE[kind]
        ax.axvspan(t0, t1, facecolor=colour, alpha=alpha, linewidth=0, zorder=0)


# Legend handles for the support shading.
def support_handles():
    return [Patch(facecolor=c, alpha=min(1.0, 2.5 * a), label=label)
            for c, a, label in SUPPORT_STYLE.values()]


# Stance-foot vertical moment: m_z of the left foot in left single support, of the right in
# right single support, NaN in double support.
def stance_moment(walk, column="moment_z"):
    return np.where(walk.support == "left", walk[f"{column}_l"],
                    np.where(walk.support == "right", walk[f"{column}_r"], np.nan))


# A short title of a walk from its config and summary, e.g. "Dynamic walk, stance-foot moment zero" or
# "Dynamic walk, rolling feet, 1.1 m/s, stance-foot moment free".
def walk_title(walk):
    gait = walk.config.get("gait.type", "")
    mode = walk.config.get("control.foot_moment", "")
    parts = [f"{gait.capitalize()} walk" if gait else "Walk"]
    if walk.config.get("gait.feet") == "roll":
        parts.append("rolling feet")
    try:
        speed = float(walk.config.get("gait.speed", 0))
    except (TypeError, ValueError):
        speed = 0.0
    if speed > 0:
        parts.append(f"{speed:g} m/s")
    if mode == "limit":
        parts.append(f"stance-foot $|m_z|$ ≤ {walk.config.get('control.foot_moment_limit', '?')} N·m")
    elif mode:
        parts.append(f"stance-foot moment {mode}")
    if mode not in ("", "free") and walk.config.get("control.foot_moment_phases") == "all":
        parts.append("in double support too")
    title = ", ".join(parts)
    if walk.summary.get("fell"):
        t = walk.summary.get("fall_time")
        title += f" (FELL at t = {t:.2f} s)" if isinstance(t, (int, float)) else " (FELL)"
    elif walk.summary.get("status") == "failed":
        title += " (FAILED)"
    return title


# The steady-state measures of summary.json, or None when absent or meaningless (the walk fell or
# did not go through its steady state: summary.json then marks them invalid, null, with a reason).
def steady_state(walk):
    ss = walk.summary.get("steady_state")
    if not isinstance(ss, dict) or walk.summary.get("fell") or walk.summary.get("status") == "failed":
        return None
    if ss.get("valid") is False:
        return None
    samples = ss.get("samples")
    return ss if not isinstance(samples, (int, float)) or samples >= 2 else None


# A legend to the right of an axes (the axes' own lines plus extra handles).
def legend_outside(ax, extra=()):
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(handles=handles + list(extra), loc="upper left", bbox_to_anchor=(1.01, 1.0),
              fontsize=8, framealpha=0.9, borderaxespad=0.0)


# The file formats save() writes (--formats).
FORMATS = ["png", "svg"]


# Writes a figure as NAME.<format> in outdir for each of FORMATS; returns the paths.
def save(fig, outdir, name):
    paths = []
    for ext in FORMATS:
        path = os.path.join(outdir, f"{name}.{ext}")
        meta = {"Date": None} if ext == "svg" else {"Software": None}
        try:
            fig.savefig(path, dpi=150, metadata=meta)
        except OSError as exc:
            plt.close(fig)
            raise InputError(f"cannot write '{path}': {exc.strerror or exc}") from None
        paths.append(path)
    plt.close(fig)
    return paths


# Creates the output directory, naming it on failure.
def make_outdir(outdir):
    try:
        os.makedirs(outdir, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create output directory '{outdir}': {exc.strerror or exc}") from None
    return outdir


# ----------------------------------------------------------------------------------------------
# Walk figures
# ----------------------------------------------------------------------------------------------

# Indices of the samples nearest to every `period` seconds.
def regular_samples(time, period):
    targets = np.arange(time[0], time[-1] + 1e-9, period)
    idx = np.clip(np.searchsorted(time, targets - 1e-9), 0, len(time) - 1)
    return np.unique(idx)


# Time window of a few steady-state steps (steps 3 … 6), or None when the walk did not complete
# step 3 (then the whole walk is all there is to show).
def steady_window(walk, first_step=3, steps=4):
    step = walk["step"]
    if not np.any(step > first_step):
        return None
    a = np.nonzero(step >= first_step)[0][0]
    later = np.nonzero(step >= first_step + steps)[0]
    b = later[0] if len(later) else len(step) - 1
    return (walk.time[a], walk.time[b])


# Draws the COM path, its reference and the sampled foot positions on a top-view axes.
def draw_top_view(ax, walk, mask=None):
    t = walk.time
    mask = np.ones(len(t), dtype=bool) if mask is None else mask
    samples = regular_samples(t, TOP_VIEW_SAMPLE_S)
    samples = samples[mask[samples]]
    ax.plot(walk["com_x"][mask], walk["com_y"][mask], color="k", lw=2.0, label="COM", zorder=2)
    ax.plot(walk["com_ref_x"][mask], walk["com_ref_y"][mask], color="tab:orange", ls=(0, (3, 3)),
            lw=1.1, label="COM reference", zorder=3)
    ax.plot(walk["foot_l_x"][samples], walk["foot_l_y"][samples], "+", color=LEFT, ms=7, mew=1.2,
            label=f"left sole centre (every {TOP_VIEW_SAMPLE_S:g} s)", zorder=4)
    ax.plot(walk["foot_r_x"][samples], walk["foot_r_y"][samples], "*", color=RIGHT, ms=6,
            label=f"right sole centre (every {TOP_VIEW_SAMPLE_S:g} s)", zorder=4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x, forward (m)")
    ax.set_ylabel("y, lateral (m)")
    ax.grid(True, lw=0.4, alpha=0.5)


# The x and y extent (min, span) of the COM and both sole centres over the rows in mask.
def top_view_extent(walk, mask):
    xs = np.concatenate([walk[c][mask] for c in ("com_x", "foot_l_x", "foot_r_x")])
    ys = np.concatenate([walk[c][mask] for c in ("com_y", "foot_l_y", "foot_r_y")])
    return (float(np.nanmin(xs)), float(np.nanmax(xs) - np.nanmin(xs)),
            float(np.nanmin(ys)), float(np.nanmax(ys) - np.nanmin(ys)))


# Figs. 4/5 of the paper: top view of the COM path and reference with the foot positions.
def fig_com_top_view(walk):
    everything = np.ones(len(walk.time), dtype=bool)
    window = steady_window(walk)
    masks = [everything]
    if window is not None:
        masks.append((walk.time >= window[0]) & (walk.time <= window[1]))
    extents = [top_view_extent(walk, m) for m in masks]
    ratios = [min(max((ys + 0.1) / (max(xs, 0.3) + 0.2), 0.1), 0.6) for _, xs, _, ys in extents]
    fig, axes = plt.subplots(len(masks), 1, figsize=(12, 1.8 + 11 * sum(ratios) + 0.8 * len(masks)),
                             gridspec_kw={"height_ratios": ratios}, layout="constrained", squeeze=False)
    axes = axes[:, 0]
    for ax, mask in zip(axes, masks):
        draw_top_view(ax, walk, None if mask is everything else mask)
    axes[0].set_title("whole walk")
    if window is not None:
        steps = walk["step"][masks[1]]
        axes[1].set_title(f"detail: steps {int(steps.min())}–{int(steps.max()) - 1}, "
                          f"t = {window[0]:.2f} … {window[1]:.2f} s (dotted box above)")
        x0, xs, y0, ys = extents[1]
        axes[0].add_patch(Rectangle((x0 - 0.03, y0 - 0.03), xs + 0.06, ys + 0.06, fill=False,
                                    ls=":", lw=1.0, ec="0.3", zorder=5))
    below = offset_copy(axes[-1].transAxes, fig=fig, y=-0.45, units="inches")  # under the x label
    axes[-1].legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=below, ncols=4,
                    fontsize=9, frameon=False)
    fig.suptitle(f"{walk_title(walk)}: centre of mass and feet, top view")
    return fig


# The steady-state shoulder measures of summary.json as text ('' when absent).
def shoulder_summary(walk, sep="\n"):
    ss = steady_state(walk)
    if not ss or not isinstance(ss.get("shoulder_flex_range_deg"), dict):
        return ""
    r = ss["shoulder_flex_range_deg"]
    text = f"steady state:{sep}range L {r.get('left', math.nan):.1f}°, R {r.get('right', math.nan):.1f}°"
    corr = ss.get("corr_shoulder_left_right")
    if isinstance(corr, (int, float)):
        text += f"{sep}corr(L, R) {corr:+.2f}"
    return text


# A note in the margin right of an axes, below its legend.
def margin_note(ax, text):
    if text:
        ax.text(1.01, 0.0, text, transform=ax.transAxes, fontsize=8, va="bottom", ha="left",
                bbox=dict(facecolor="white", alpha=0.9, edgecolor="0.7"))


# Draws both shoulders' flexion against time with the support shading.
def draw_shoulders(ax, walk, intervals):
    shade_support(ax, intervals)
    ax.plot(walk.time, walk["shoulder_flex_l"], color=LEFT, lw=1.3, label="left shoulder")
    ax.plot(walk.time, walk["shoulder_flex_r"], color=RIGHT, lw=1.3, label="right shoulder")
    ax.axhline(0.0, color="0.3", lw=0.6)
    ax.set_ylabel("shoulder flexion (deg)\nforward +")
    ax.grid(True, lw=0.4, alpha=0.5)


# Draws both sole centres' forward position against time with the support shading.
def draw_feet_x(ax, walk, intervals):
    shade_support(ax, intervals)
    ax.plot(walk.time, walk["foot_l_x"], color=LEFT, lw=1.3, label="left foot")
    ax.plot(walk.time, walk["foot_r_x"], color=RIGHT, lw=1.3, ls="--", label="right foot")
    ax.set_ylabel("sole centre x,\nforward (m)")
    ax.set_xlabel("time (s)")
    ax.grid(True, lw=0.4, alpha=0.5)


# Figs. 8–11 of the paper: shoulder flexion of both arms over the foot trajectories.
def fig_shoulder_flexion(walk):
    intervals = support_intervals(walk.time, walk.support)
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(11, 6.5),
                                   gridspec_kw={"height_ratios": [3, 2]}, layout="constrained")
    draw_shoulders(ax1, walk, intervals)
    draw_feet_x(ax2, walk, intervals)
    legend_outside(ax1, extra=support_handles())
    margin_note(ax1, shoulder_summary(walk))
    legend_outside(ax2)
    ax2.set_xlim(walk.time[0], walk.time[-1])
    fig.suptitle(f"{walk_title(walk)}: shoulder flexion over the foot trajectories")
    return fig


# The stance-moment panel: stance foot's measured m_z, both feet faintly, support shaded.
def draw_stance_moment(ax, walk, intervals):
    shade_support(ax, intervals)
    for side, colour in (("l", LEFT), ("r", RIGHT)):
        ax.plot(walk.time, walk[f"moment_z_{side}"], color=colour, lw=0.7, alpha=0.45,
                label=f"{'left' if side == 'l' else 'right'} foot $m_z$ (all phases)")
    ax.plot(walk.time, stance_moment(walk), color="k", lw=1.4, label="stance foot $m_z$ (single support)")
    ax.axhline(0.0, color="0.3", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("vertical moment $m_z$ about the contact site (N·m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_xlim(walk.time[0], walk.time[-1])
    ss = steady_state(walk)
    if ss and isinstance(ss.get("stance_moment_z_Nm"), dict):
        m = ss["stance_moment_z_Nm"]
        note = (f"steady state, stance foot:\nRMS $|m_z|$ {m.get('rms', math.nan):.3g} N·m\n"
                f"peak $|m_z|$ {m.get('peak', math.nan):.3g} N·m")
        if m.get("peak_all_phases") is not None:
            note += f"\nboth feet, all phases:\npeak $|m_z|$ {m['peak_all_phases']:.3g} N·m"
        margin_note(ax, note)


# The stance foot's measured vertical (yaw) reaction moment against time.
def fig_stance_moment(walk):
    intervals = support_intervals(walk.time, walk.support)
    fig, ax = plt.subplots(figsize=(11, 4.8), layout="constrained")
    draw_stance_moment(ax, walk, intervals)
    legend_outside(ax, extra=support_handles())
    fig.suptitle(f"{walk_title(walk)}: vertical moment of the stance foot (measured, MuJoCo contacts)")
    return fig


# Leg joints over a stride against a human's (stride_plots.py).
def fig_leg_joints(walk):
    return fig_leg_joints_stride(walk, walk_title(walk))


# Ground force and the yaw budget over a stride against a human's (force_stride_plots.py).
def fig_ground_force(walk):
    return fig_ground_force_stride(walk, walk_title(walk))


WALK_FIGURES = [("com_top_view", fig_com_top_view), ("shoulder_flexion", fig_shoulder_flexion),
                ("stance_moment", fig_stance_moment), ("leg_joints_stride", fig_leg_joints),
                ("ground_force_stride", fig_ground_force)]


# Writes every walk figure of one walk, names prefixed; returns the paths.
def write_walk_figures(walk, outdir, prefix=""):
    paths = []
    for name, make in WALK_FIGURES:
        paths += save(make(walk), outdir, prefix + name)
    return paths


# ----------------------------------------------------------------------------------------------
# Reproduce comparison figures
# ----------------------------------------------------------------------------------------------

# Figs. 8/9 and 10/11: shoulder flexion, stance-foot moment free beside zero, over the feet.
def fig_shoulder_flexion_pair(free, zero, gait):
    fig, axes = plt.subplots(2, 2, sharex="col", sharey="row", figsize=(14, 6.5),
                             gridspec_kw={"height_ratios": [3, 2]}, layout="constrained")
    for col, (walk, mode) in enumerate([(free, "free"), (zero, "zero")]):
        intervals = support_intervals(walk.time, walk.support)
        draw_shoulders(axes[0, col], walk, intervals)
        draw_feet_x(axes[1, col], walk, intervals)
        title = f"stance-foot moment {mode}"
        if walk.summary.get("fell"):
            title += " (FELL)"
        note = shoulder_summary(walk, sep=" ")
        if note:
            title += f"\n{note}"
        axes[0, col].set_title(title)
        axes[1, col].set_xlim(walk.time[0], walk.time[-1])
        if col == 1:
            axes[0, col].set_ylabel("")
            axes[1, col].set_ylabel("")
    legend_outside(axes[0, 1], extra=support_handles())
    legend_outside(axes[1, 1])
    fig.suptitle(f"{gait.capitalize()} walk: shoulder flexion with the stance-foot moment free "
                 f"(left) and held at zero (right)")
    return fig


# Stance-foot m_z with the moment free against zero on one axes, support shaded.
def fig_stance_moment_pair(free, zero, gait):
    fig, ax = plt.subplots(figsize=(11, 4.8), layout="constrained")
    shade_support(ax, support_intervals(free.time, free.support))
    for walk, mode in [(free, "free"), (zero, "zero")]:
        label = f"moment {mode}"
        ss = steady_state(walk)
        if ss and isinstance(ss.get("stance_moment_z_Nm"), dict):
            label += f" (steady-state RMS {ss['stance_moment_z_Nm'].get('rms', math.nan):.3g} N·m)"
        if walk.summary.get("fell"):
            label += ", FELL"
        ax.plot(walk.time, stance_moment(walk), color=CONDITION_COLOUR[mode], lw=1.4, label=label)
    ax.axhline(0.0, color="0.3", lw=0.6)
    ax.set_xlim(min(free.time[0], zero.time[0]), max(free.time[-1], zero.time[-1]))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("stance foot vertical moment $m_z$ (N·m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    legend_outside(ax, extra=support_handles())
    fig.suptitle(f"{gait.capitalize()} walk: stance foot's measured vertical moment, "
                 f"free against zero (single support; shading from the free walk)")
    return fig


# Writes the walk figures of the four runs and the free-vs-zero comparisons.
def write_reproduce_figures(path, outdir):
    require_dir(path, "reproduce directory")
    missing = [r for r in REPRODUCE_RUNS if not os.path.isdir(os.path.join(path, r))]
    if missing:
        raise InputError(f"reproduce directory '{path}' lacks run folder(s) {', '.join(missing)} "
                         f"(`armswing reproduce --out DIR` writes them)")
    walks = {r: load_walk(os.path.join(path, r)) for r in REPRODUCE_RUNS}
    make_outdir(outdir)
    paths = []
    for run, walk in walks.items():
        paths += write_walk_figures(walk, outdir, prefix=f"{run}_")
    for gait in ("static", "dynamic"):
        free, zero = walks[f"{gait}_free"], walks[f"{gait}_zero"]
        paths += save(fig_shoulder_flexion_pair(free, zero, gait), outdir, f"shoulder_flexion_{gait}")
        paths += save(fig_stance_moment_pair(free, zero, gait), outdir, f"stance_moment_{gait}")
    return paths


# ----------------------------------------------------------------------------------------------
# Sweep figures
# ----------------------------------------------------------------------------------------------

# The x positions of a sweep's values: numbers when all parse, else category indices.
def sweep_x(sweeps):
    try:
        return [np.array([float(v) for v in s.values]) for s in sweeps], None
    except ValueError:
        categories = []
        for s in sweeps:
            categories += [v for v in s.values if v not in categories]
        return ([np.array([categories.index(v) for v in s.values], dtype=float) for s in sweeps],
                categories)


# Axis label of a config key with its unit.
def key_label(key):
    return f"{key} ({KEY_UNITS[key]})" if key in KEY_UNITS else key


# Legend labels of the sweeps: --labels, else what their study.json --set lists do not share.
def sweep_labels(sweeps, labels):
    if labels:
        return labels
    sets = [[str(x) for x in s.meta.get("set", [])] if isinstance(s.meta.get("set"), list) else []
            for s in sweeps]
    common = set.intersection(*(set(x) for x in sets)) if sets else set()
    out = []
    for s, st in zip(sweeps, sets):
        own = [x.rsplit(".", 1)[-1] if "=" in x else x
               for x in st if x not in common or len(sweeps) == 1]
        out.append(", ".join(own) if own else os.path.basename(os.path.normpath(s.path)))
    return out


# Sets category tick labels on a sweep axis, if the key's values are not numbers.
def set_category_ticks(ax, categories):
    if categories is not None:
        ax.set_xticks(range(len(categories)), categories)
        ax.set_xlim(-0.5, len(categories) - 0.5)


# Marks the points of a sweep that did not finish (red x, labelled with status and fall time,
# label row `row` of several sweeps); returns whether the legend entry is still to be made.
def mark_unfinished(ax, sweep, x, y, label_once, row=0):
    bad = sweep.not_finished()
    if not bad.any():
        return label_once
    ax.plot(x[bad], y[bad], "x", color="red", ms=10, mew=2.2, zorder=6,
            label="did not finish (fell; fall time in s): measured up to the fall"
            if label_once else None)
    fall_time = sweep.numbers("fall_time") if "fall_time" in sweep.columns else np.full(len(x), np.nan)
    status = np.array(sweep.columns["status"])
    for xi, yi, st, tf in zip(x[bad], y[bad], status[bad], fall_time[bad]):
        text = st + (f" {tf:.1f} s" if np.isfinite(tf) else "")
        ax.annotate(text, (xi, yi), xytext=(8, 4 - 10 * row), textcoords="offset points", fontsize=7,
                    color="red")
    return False


# Marks finished points without steady-state steps (grey hollow circles); returns whether the
# legend entry is still to be made.
def mark_no_steady_state(ax, x, y, label_once):
    if len(x) == 0:
        return label_once
    ax.plot(x, y, "o", ms=11, mfc="none", mec="0.4", mew=1.5, zorder=6,
            label="finished, but no steady-state steps (too few gait.steps): measures 0"
            if label_once else None)
    return False


# Moves the legend entries of marked points to the end.
def finished_first(handles, labels):
    marks = ("did not finish", "finished, but")
    pairs = sorted(zip(handles, labels), key=lambda hl: hl[1].startswith(marks))
    return [h for h, _ in pairs], [l for _, l in pairs]


# Shoulder flexion range of each arm and stance RMS |m_z| against the varied key (twin y axes).
def fig_arm_swing_vs(sweeps, labels, xlabel, title, xscale=None):
    xs, categories = sweep_x(sweeps)
    fig, ax = plt.subplots(figsize=(10, 5.5), layout="constrained")
    ax2 = ax.twinx()
    styles = ["-", "--", ":", "-."]
    first_bad = first_empty = True
    for k, (sweep, x, label) in enumerate(zip(sweeps, xs, labels)):
        order = np.argsort(x, kind="stable")
        sw = sweep.reordered(order)
        empty = sw.no_steady_state()
        ok = ~sw.not_finished() & ~empty
        xo = x[order]
        suffix = f" — {label}" if len(sweeps) > 1 else ""
        ls = styles[k % len(styles)]
        for column, colour, marker, arm in [("shoulder_range_left_deg", LEFT, "o", "left"),
                                            ("shoulder_range_right_deg", RIGHT, "s", "right")]:
            y = sweep.numbers(column)[order]
            ax.plot(xo[ok], y[ok], ls=ls, marker=marker, color=colour, ms=5,
                    label=f"shoulder flexion range, {arm} arm{suffix}")
            first_bad = mark_unfinished(ax, sw, xo, y, first_bad, k)
            first_empty = mark_no_steady_state(ax, xo[empty], y[empty], first_empty)
        rms = sweep.numbers("stance_moment_z_rms_Nm")[order]
        ax2.plot(xo[ok], rms[ok], ls=ls, marker="^", color="k", ms=5,
                 label=f"stance RMS $|m_z|$ (right axis){suffix}")
        first_bad = mark_unfinished(ax2, sw, xo, rms, first_bad, k)
        first_empty = mark_no_steady_state(ax2, xo[empty], rms[empty], first_empty)
    if xscale == "symlog":
        ax.set_xscale("symlog", linthresh=1.0, linscale=0.6)
        ticks = sorted(set(np.concatenate(xs).tolist()))
        ax.set_xticks(ticks, [f"{v:g}" for v in ticks])
    set_category_ticks(ax, categories)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("shoulder flexion range, steady state (deg)")
    ax2.set_ylabel("stance-foot RMS $|m_z|$, single support (N·m)")
    ax.set_ylim(bottom=0)
    ax2.set_ylim(bottom=0)
    ax.grid(True, lw=0.4, alpha=0.5)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(*finished_first(h1 + h2, l1 + l2), loc="upper center", bbox_to_anchor=(0.5, -0.13),
              ncols=2, fontsize=8, frameon=False)
    fig.suptitle(title)
    return fig


# Largest stance-foot yaw slip against (patch) friction, unfinished walks marked.
def fig_yaw_slip_vs_friction(sweeps, labels):
    key = sweeps[0].key
    xs, categories = sweep_x(sweeps)
    fig, ax = plt.subplots(figsize=(9, 5.5), layout="constrained")
    markers = ["o", "s", "D", "^", "v"]
    floor = 1e-4  # deg; log axis floor for a slip of exactly zero
    first_bad = True
    for k, (sweep, x, label) in enumerate(zip(sweeps, xs, labels)):
        order = np.argsort(x, kind="stable")
        sw = sweep.reordered(order)
        xo = x[order]
        y = np.maximum(sw.numbers("yaw_slip_max_deg"), floor)
        ok = ~sw.not_finished()
        line, = ax.plot(xo, y, ls="-", lw=0.8, alpha=0.6, color=f"C{k}")
        marker = markers[k % len(markers)]
        ax.plot(xo[ok], y[ok], ls="none", marker=marker, ms=6, color=line.get_color(),
                label=f"{label}: walked")
        ax.plot(xo[~ok], y[~ok], ls="none", marker=marker, ms=13, mfc="none", mec=line.get_color(),
                mew=1.2, zorder=5)
        first_bad = mark_unfinished(ax, sw, xo, y, first_bad, k)
    ax.set_yscale("log")
    set_category_ticks(ax, categories)
    what = "patch" if key == "ground.patch_friction" else "floor"
    ax.set_xlabel(f"{what} friction coefficient μ (–)  [{key}]")
    ax.set_ylabel("largest stance-foot yaw slip in one single support (deg)")
    ax.grid(True, which="major", lw=0.5, alpha=0.6)
    ax.grid(True, which="minor", axis="y", lw=0.3, alpha=0.25)
    ax.legend(*finished_first(*ax.get_legend_handles_labels()), loc="best", fontsize=8,
              framealpha=0.9)
    gait = sweeps_gait(sweeps)
    fig.suptitle(f"{(gait.capitalize() + ' walk') if gait else 'Walk'}: stance-foot yaw slip against "
                 f"{'patch ' if key == 'ground.patch_friction' else ''}friction")
    return fig


# The gait type shared by all sweeps ('' when unknown or mixed).
def sweeps_gait(sweeps):
    gaits = {s.gait for s in sweeps}
    return gaits.pop() if len(gaits) == 1 else ""


# Writes the figure of one or more sweeps of the same key; returns the paths.
def write_sweep_figures(paths_in, labels, outdir):
    sweeps = [load_sweep(p) for p in paths_in]
    keys = sorted({s.key for s in sweeps})
    if len(keys) > 1:
        raise InputError("the sweep directories vary different keys (" + ", ".join(
            f"'{s.path}': {s.key}" for s in sweeps) + "); give sweeps of one key")
    key = keys[0]
    labels = sweep_labels(sweeps, labels)
    make_outdir(outdir)
    gait = sweeps_gait(sweeps)
    where = f"{gait.capitalize()} walk" if gait else "Walk"
    if key == "control.foot_moment_limit":
        fig = fig_arm_swing_vs(sweeps, labels, "allowed stance-foot moment $M$: $|m_z| \\leq M$ (N·m)",
                               f"{where}: arm swing against the allowed stance-foot vertical moment",
                               xscale="symlog")
        return save(fig, outdir, "arm_swing_vs_moment_limit")
    if key in FRICTION_KEYS:
        return save(fig_yaw_slip_vs_friction(sweeps, labels), outdir, "yaw_slip_vs_friction")
    fig = fig_arm_swing_vs(sweeps, labels, key_label(key),
                           f"{where}: arm swing and stance-foot moment against {key}")
    return save(fig, outdir, "arm_swing_vs_" + re.sub(r"[^A-Za-z0-9]+", "_", key).strip("_"))


# ----------------------------------------------------------------------------------------------
# Command line
# ----------------------------------------------------------------------------------------------

# The argparse parser of the three commands.
def build_parser():
    parser = argparse.ArgumentParser(
        prog="plots.py",
        description="Figures (PNG and SVG) of armswing run directories, after Park 2008.",
        epilog="Bad input exits with status 2 and a message naming the directory or file.")
    parser.add_argument("--formats", default="png,svg", choices=["png,svg", "png", "svg"],
                        help="files per figure (default png,svg; the report page needs only png)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{walk,reproduce,sweep}")
    p = sub.add_parser("walk", help="one walk directory (armswing walk --out DIR)",
                       description="com_top_view, shoulder_flexion, stance_moment of one walk.")
    p.add_argument("dir", metavar="DIR", help="walk run directory (timeseries.csv, summary.json)")
    p.add_argument("--out", metavar="OUTDIR", help="output directory (default DIR/figures)")
    p = sub.add_parser("reproduce", help="armswing reproduce output (four walks)",
                       description="The walk figures of {static,dynamic}_{free,zero} (prefixed by run "
                                   "name) and shoulder_flexion_{static,dynamic}, "
                                   "stance_moment_{static,dynamic} comparing free with zero.")
    p.add_argument("dir", metavar="DIR", help="reproduce output directory")
    p.add_argument("--out", metavar="OUTDIR", help="output directory (default DIR/figures)")
    p = sub.add_parser("sweep", help="one or more armswing sweep directories of the same key",
                       description="control.foot_moment_limit: arm_swing_vs_moment_limit; "
                                   "ground.friction or ground.patch_friction: yaw_slip_vs_friction; "
                                   "any other key: arm_swing_vs_<key>.")
    p.add_argument("dirs", metavar="DIR", nargs="+", help="sweep directory (study.csv of `armswing sweep`)")
    p.add_argument("--labels", metavar="LABEL", nargs="+",
                   help="legend label per DIR (default: from study.json's --set list)")
    p.add_argument("--out", metavar="OUTDIR", help="output directory (default: first DIR/figures)")
    return parser


# Runs one command; returns the written paths.
def run(args):
    # Every input is read and checked before the output directory is created.
    if args.command == "walk":
        walk = load_walk(args.dir)
        return write_walk_figures(walk, make_outdir(args.out or os.path.join(args.dir, "figures")))
    if args.command == "reproduce":
        return write_reproduce_figures(args.dir, args.out or os.path.join(args.dir, "figures"))
    if args.labels is not None and len(args.labels) != len(args.dirs):
        raise InputError(f"--labels gives {len(args.labels)} label(s) for {len(args.dirs)} sweep "
                         f"director{'y' if len(args.dirs) == 1 else 'ies'}")
    return write_sweep_figures(args.dirs, args.labels,
                               args.out or os.path.join(args.dirs[0], "figures"))


# Parses the command line, draws, prints the written files; exit status 0, or 2 for bad input.
def main(argv=None):
    args = build_parser().parse_args(argv)
    matplotlib.rcParams["svg.hashsalt"] = "armswing"  # reproducible SVG ids
    FORMATS[:] = args.formats.split(",")
    try:
        paths = run(args)
    except InputError as exc:
        print(f"plots.py: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
