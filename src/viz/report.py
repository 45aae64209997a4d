#!/usr/bin/env python3
"""One HTML page for an `armswing reproduce --out DIR` run directory: DIR/report.html.

Usage: report.py DIR [--render BIN] [--no-video] [--video-runs RUN ...] [--no-render]

Figures come from plots.py (run as a subprocess with Debian's /usr/bin/python3 unless
--python is given), snapshots and MP4 videos from armswing_render (under xvfb-run unless
DISPLAY is set). Images are embedded as base64 data URIs; videos are linked relatively
(DIR/videos/<run>.mp4). The figures, snapshots and videos are made --jobs at a time (default:
one per core), the longest first. Exit 2: DIR, a run directory or comparison.json missing; exit 1:
renderer missing (unless --no-render) or a plotting/rendering step failed.
"""
import argparse
import base64
import concurrent.futures
import html
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = ("static_free", "static_zero", "dynamic_free", "dynamic_zero")
GAITS = ("static", "dynamic")
DEFAULT_RENDER = os.path.join(HERE, "..", "..", "build", "src", "viz", "armswing_render")
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24"]


def fail(msg, code):
    print(f"report.py: error: {msg}", file=sys.stderr)
    sys.exit(code)


def log(msg):
    print(f"report.py: {msg}", file=sys.stderr, flush=True)


def display_prefix():
    if os.environ.get("DISPLAY"):
        return []
    if shutil.which("xvfb-run") is None:
        fail("no DISPLAY and no xvfb-run (Debian: apt-get install xvfb)", 1)
    return list(XVFB)


# Runs commands, a few at a time in the order given; after the first failure no more start, and
# those running finish (each writes whole files or none, so none is left half-written).
class JobRunner:
    # `workers` commands at once; nothing failed yet.
    def __init__(self, workers):
        self.workers = max(1, workers)
        self.lock = threading.Lock()
        self.failed = None

    # One command, unless one has failed already; logs its time, or records it as the first failure.
    def run_one(self, cmd, what):
        with self.lock:
            if self.failed:
                return
        t0 = time.time()
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if proc.returncode == 0:
            log(f"{what}: {time.time() - t0:.1f} s")
            return
        with self.lock:
            if not self.failed:
                self.failed = (what, cmd, proc.returncode, proc.stdout)

    # Runs (cmd, what) pairs; fail()s (exit 1) with the first failing one's output and command.
    def run(self, jobs):
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.workers) as pool:
            for fut in [pool.submit(self.run_one, cmd, what) for cmd, what in jobs]:
                fut.result()
        if self.failed:
            what, cmd, code, out = self.failed
            sys.stderr.write(out[-4000:])
            fail(f"{what} failed (exit {code}): {' '.join(cmd)}", 1)


# Size of a run's qpos.csv in bytes (0 if absent): proportional to its duration, so to its video's cost.
def walk_length(d, run):
    path = os.path.join(d, run, "qpos.csv")
    return os.path.getsize(path) if os.path.isfile(path) else 0


def data_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def fmt(value, digits=3):
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value == 0:
            return "0"
        if abs(value) >= 100:
            return f"{value:.1f}"
        if abs(value) >= 1e-3:
            return f"{value:.3g}".replace("-", "−")
        return f"{value:.2e}".replace("-", "−")
    return html.escape(str(value))


def esc(text):
    return html.escape(str(text))


COMPARISON_COLS = [
    ("status", "status", None),
    ("steps_completed", "steps", None),
    ("distance_m", "distance (m)", None),
    ("shoulder_range_left_deg", "shoulder range L (°)", None),
    ("shoulder_range_right_deg", "shoulder range R (°)", None),
    ("shoulder_stride_range_left_deg", "per-stride range L (°, median)", None),
    ("shoulder_stride_range_right_deg", "per-stride range R (°, median)", None),
    ("corr_shoulder_left_right", "corr(L, R)", None),
    ("corr_shoulder_left_hip_right", "corr(L, hip R)", None),
    ("corr_shoulder_right_hip_left", "corr(R, hip L)", None),
    ("stance_moment_z_rms_Nm", "stance RMS |m_z| (N·m)", None),
    ("stance_moment_z_peak_Nm", "stance peak |m_z| (N·m)", None),
    ("rms_com_m", "RMS COM error (m)", None),
    ("rms_swing_foot_m", "RMS swing foot error (m)", None),
    ("rms_swing_ori_deg", "RMS swing foot ori. error (°)", None),
    ("rms_pelvis_z_m", "RMS pelvis height error (m)", None),
    ("rms_pelvis_ori_deg", "RMS pelvis ori. error (°)", None),
    ("rms_chest_ori_deg", "RMS chest ori. error (°)", None),
    ("rms_head_ori_deg", "RMS head ori. error (°)", None),
    ("joint_limit_ticks", "joint-limit ticks", None),
    ("moment_level_dropped_ticks", "moment level dropped (ticks)", None),
]


def comparison_table(comp):
    rows = ["<table><thead><tr><th>gait</th><th>foot moment</th>"]
    rows += [f"<th>{esc(label)}</th>" for _, label, _ in COMPARISON_COLS]
    rows.append("</tr></thead><tbody>")
    for gait in GAITS:
        for cond in ("free", "zero"):
            r = comp.get(gait, {}).get(cond, {})
            cells = [f"<td>{esc(gait)}</td><td>{esc(cond)}</td>"]
            for key, _, _ in COMPARISON_COLS:
                val = r.get(key)
                cls = ""
                if key == "status":
                    cls = ' class="pass"' if val == "finished" else ' class="fail"'
                cells.append(f"<td{cls}>{fmt(val)}</td>")
            rows.append("<tr>" + "".join(cells) + "</tr>")
    rows.append("</tbody></table>")
    return "\n".join(rows)


def claims_table(comp):
    rows = ["<table><thead><tr><th>gait</th><th>claim</th><th>value</th><th>bound</th>"
            "<th>result</th></tr></thead><tbody>"]
    for gait in GAITS:
        for c in comp.get(gait, {}).get("claims", []):
            ok = bool(c.get("pass"))
            rows.append(f"<tr><td>{esc(gait)}</td><td>{esc(c.get('claim', ''))}</td>"
                        f"<td>{fmt(c.get('value'))}</td><td>{esc(c.get('bound', ''))}</td>"
                        f"<td class=\"{'pass' if ok else 'fail'}\">{'PASS' if ok else 'FAIL'}</td></tr>")
    rows.append("</tbody></table>")
    return "\n".join(rows)


def figure(path, caption):
    if not os.path.isfile(path):
        return f"<p class=\"missing\">(figure {esc(os.path.basename(path))} not drawn)</p>"
    return (f"<figure><img src=\"{data_uri(path)}\" alt=\"{esc(caption)}\">"
            f"<figcaption>{esc(caption)}</figcaption></figure>")


CSS = """
body { font-family: sans-serif; max-width: 1250px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: right; }
th { background: #eee; }
td:first-child, td:nth-child(2) { text-align: left; }
td.pass { background: #c8f0c8; color: #064; font-weight: bold; }
td.fail { background: #f6c6c6; color: #900; font-weight: bold; }
figure { margin: 0.5em 0 1.5em; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; }
.videos { display: flex; flex-wrap: wrap; gap: 1em; }
.videos figure { margin: 0; }
video { width: 600px; max-width: 100%; background: #000; }
pre { background: #f6f6f6; border: 1px solid #ddd; padding: 0.5em; overflow-x: auto; font-size: 0.8em; }
details { margin-bottom: 0.5em; }
.missing { color: #900; }
"""


# Frames per second of the page's videos.
VIDEO_FPS = 20


# Simulated seconds per video second of a run's video: the static walk (2 s steps) plays at 2x.
def video_speed(run):
    return 2 if run.startswith("static") else 1


def build_page(d, comp, figdir, snapshots, videos):
    title = "armswing: arm swing from the stance foot's vertical moment (reproduce run)"
    parts = [
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{esc(title)}</title>", f"<style>{CSS}</style>", "</head>", "<body>",
        f"<h1>{esc(title)}</h1>",
        f"<p>Run directory: <code>{esc(os.path.abspath(d))}</code>; generated "
        f"{esc(time.strftime('%Y-%m-%d %H:%M:%S'))}.</p>",
        "<p>A simulated human walks in MuJoCo under whole-body control, reproducing Park (2008). "
        "Two gaits (<em>static</em>: slow walk; <em>dynamic</em>: 0.6 m/s walk), each under two "
        "conditions for the stance foot's vertical moment m<sub>z</sub>: <strong>free</strong> "
        "(the controller does not constrain m<sub>z</sub>; the foot's friction supplies whatever "
        "yaw moment is needed) and <strong>zero</strong> (the controller asks for m<sub>z</sub> = 0 "
        "in single support, so the upper body, the arms above all, must absorb the swinging leg's "
        "yaw angular momentum). The paper's claim: constraining m<sub>z</sub> to zero makes "
        "out-of-phase arm swing emerge, each arm going forward with the opposite leg, without "
        "worse tracking.</p>",
        f"<p>All statistics are over the steady state, steps 3 … N−2 of N "
        f"({esc(comp.get('steady_state', 'the first two and the last two steps excluded'))}). "
        "Units: SI, angles in degrees, moments in N·m, lengths in m.</p>",
        "<h2>Comparison</h2>", comparison_table(comp),
        "<h2>Claims</h2>", claims_table(comp),
    ]
    for gait in GAITS:
        parts.append(f"<h2>{esc(gait.capitalize())} walk</h2>")
        if gait in snapshots:
            parts.append(figure(snapshots[gait], f"{gait}: three poses of a steady-state left "
                                f"stance; moment free (top), zero (bottom)"))
        parts.append(figure(os.path.join(figdir, f"shoulder_flexion_{gait}.png"),
                            f"{gait}: shoulder flexion (°) over the foot trajectories, free beside zero"))
        parts.append(figure(os.path.join(figdir, f"stance_moment_{gait}.png"),
                            f"{gait}: stance foot's vertical moment m_z (N·m), free beside zero"))
        for cond in ("free", "zero"):
            parts.append(figure(os.path.join(figdir, f"{gait}_{cond}_com_top_view.png"),
                                f"{gait} {cond}: top view of the COM path, soles every 0.1 s (m)"))
        for cond in ("free", "zero"):
            parts.append(figure(os.path.join(figdir, f"{gait}_{cond}_leg_joints_stride.png"),
                                f"{gait} {cond}: left knee, ankle and foot pitch (°) over a steady "
                                f"stride against a human's at 1.32 m/s, both feet's contact phases below"))
        for cond in ("free", "zero"):
            parts.append(figure(os.path.join(figdir, f"{gait}_{cond}_ground_force_stride.png"),
                                f"{gait} {cond}: left foot's fore-aft and vertical force (% body weight) over a "
                                f"steady stride against a human's, and where the body's dH_z/dt comes from "
                                f"(free moments and the horizontal forces' lever, N·m)"))
    if videos:
        parts.append("<h2>Videos</h2><div class=\"videos\">")
        for run in videos:
            speed = video_speed(run)
            parts.append(f"<figure><video controls preload=\"metadata\" src=\"videos/{esc(run)}.mp4\">"
                         f"</video><figcaption>{esc(run)}{f' ({speed}× speed)' if speed != 1 else ''}"
                         f"</figcaption></figure>")
        parts.append("</div>")
    parts.append("<h2>Configurations</h2>")
    for run in RUNS:
        cfg = os.path.join(d, run, "config.yaml")
        text = open(cfg, encoding="utf-8", errors="replace").read() if os.path.isfile(cfg) else "(no config.yaml)"
        parts.append(f"<details><summary>{esc(run)}/config.yaml</summary><pre>{esc(text)}</pre></details>")
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description="Write DIR/report.html for an armswing reproduce run.")
    ap.add_argument("dir", metavar="DIR", help="output of `armswing reproduce --out DIR`")
    ap.add_argument("--render", default=DEFAULT_RENDER, help="armswing_render binary")
    ap.add_argument("--no-video", action="store_true", help="no videos")
    ap.add_argument("--video-runs", nargs="+", choices=RUNS, default=None,
                    help="render videos of these runs only (default: all four)")
    ap.add_argument("--no-render", action="store_true",
                    help="no snapshots or videos; the renderer is not needed")
    ap.add_argument("--python", default="/usr/bin/python3" if os.path.exists("/usr/bin/python3")
                    else sys.executable, help="Python with matplotlib for plots.py")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2,
                    help="figures, snapshots and videos made at once (default: the number of cores)")
    args = ap.parse_args()

    d = args.dir
    if not os.path.isdir(d):
        fail(f"no reproduce directory '{d}'", 2)
    missing = [r for r in RUNS if not os.path.isdir(os.path.join(d, r))]
    if missing:
        fail(f"'{d}' lacks run director{'y' if len(missing) == 1 else 'ies'} {', '.join(missing)}", 2)
    comp_path = os.path.join(d, "comparison.json")
    if not os.path.isfile(comp_path):
        fail(f"'{d}' lacks comparison.json", 2)
    try:
        with open(comp_path, encoding="utf-8") as f:
            comp = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read {comp_path}: {e}", 2)

    render = None
    if not args.no_render:
        render = os.path.abspath(args.render)
        if not (os.path.isfile(render) and os.access(render, os.X_OK)):
            fail(f"renderer '{args.render}' not found or not executable (build armswing_render, "
                 f"pass --render BIN, or --no-render for a page without snapshots and videos)", 1)

    t_start = time.time()
    figdir = os.path.join(d, "figures")
    os.makedirs(figdir, exist_ok=True)
    # One queue on all cores, roughly longest first so that the short jobs fill in at the end:
    # the videos (longest walk first), with the figures (single-threaded, as long as a short
    # video) after the first two, then the snapshots.
    prefix = display_prefix() if render else []
    snapshots, videos, jobs = {}, [], []
    if render and not args.no_video:
        videos = list(args.video_runs or RUNS)
        os.makedirs(os.path.join(d, "videos"), exist_ok=True)
        for run in sorted(videos, key=lambda r: -walk_length(d, r)):
            jobs.append((prefix + [render, "video", os.path.join(d, run), "--out",
                                   os.path.join(d, "videos", f"{run}.mp4"), "--width", "640", "--height", "360",
                                   "--fps", str(VIDEO_FPS), "--speed", str(video_speed(run))], f"video {run}"))
    jobs.insert(min(2, len(jobs)), ([args.python, os.path.join(HERE, "plots.py"), "--formats", "png", "reproduce", d,
                                     "--out", figdir], "figures (plots.py)"))
    if render:
        for gait in GAITS:
            out = os.path.join(figdir, f"snapshots_{gait}.png")
            jobs.append((prefix + [render, "snapshots_pair", os.path.join(d, f"{gait}_free"),
                                   os.path.join(d, f"{gait}_zero"), "--out", out,
                                   "--width", "1200", "--height", "800"], f"snapshots {gait}"))
            snapshots[gait] = out
    JobRunner(args.jobs).run(jobs)

    page = build_page(d, comp, figdir, snapshots, videos)
    out = os.path.join(d, "report.html")
    fd, tmp = tempfile.mkstemp(prefix=".report.", suffix=".html.tmp", dir=d)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(page)
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    log(f"wrote {out} ({len(page) / 1e6:.1f} MB) in {time.time() - t_start:.1f} s")
    print(out)


if __name__ == "__main__":
    main()
