#!/usr/bin/env bash
# Viz.Report: src/viz/report.py turns a (shortened) `armswing reproduce` directory into one HTML
# page, and headless Chromium loads it: no console errors, every <img> decoded (naturalWidth > 0),
# every <video> file present with metadata loaded (readyState >= 1); a screenshot is saved.
# Bad input (missing directory / run directory / comparison.json) exits 2, a missing renderer 1.
# Usage: report_test.sh SOURCE_DIR ARMSWING_BINARY RENDER_BINARY
# Exits 77 (CTest: skipped) without chromium, xvfb-run or a Python with matplotlib.
# KEEP_REPORT_TEST=1 keeps the temporary directory (its path is printed).
set -euo pipefail

src=${1:?usage: report_test.sh SOURCE_DIR ARMSWING_BINARY RENDER_BINARY}
armswing=${2:?usage: report_test.sh SOURCE_DIR ARMSWING_BINARY RENDER_BINARY}
render=${3:?usage: report_test.sh SOURCE_DIR ARMSWING_BINARY RENDER_BINARY}
report="$src/src/viz/report.py"

fail() { echo "Viz.Report: FAIL: $*" >&2; exit 1; }
skip() { echo "Viz.Report: SKIP: $*"; exit 77; }
[ -f "$report" ] || fail "no $report"
[ -x "$armswing" ] || fail "no armswing binary at $armswing"
[ -x "$render" ] || fail "no armswing_render binary at $render"

chrome=""
for cand in chromium chromium-browser google-chrome; do
  if command -v "$cand" > /dev/null 2>&1; then chrome=$cand; break; fi
done
[ -n "$chrome" ] || skip "chromium is not installed (Debian: apt-get install chromium)"
command -v xvfb-run > /dev/null 2>&1 || skip "xvfb-run is not installed (Debian: apt-get install xvfb)"
py=""
for cand in /usr/bin/python3 python3; do
  if command -v "$cand" > /dev/null 2>&1 && "$cand" -c "import matplotlib, numpy" > /dev/null 2>&1; then
    py=$cand; break
  fi
done
[ -n "$py" ] || skip "no Python 3 with matplotlib (Debian: apt-get install python3-matplotlib)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/armswing_report_test.XXXXXX")
if [ "${KEEP_REPORT_TEST:-}" = 1 ]; then
  echo "Viz.Report: keeping $tmp"
else
  trap 'rm -rf "$tmp"' EXIT
fi
export MPLCONFIGDIR="$tmp/mplconfig"

# Short walks (steady state steps 3 .. N-2 still non-empty): 6 steps each instead of 8 / 16.
mkdir -p "$tmp/configs"
for gait in static dynamic; do
  sed -E 's/^(  steps:) [0-9]+/\1 6/' "$src/configs/$gait.yaml" > "$tmp/configs/$gait.yaml"
  grep -qE '^  steps: 6' "$tmp/configs/$gait.yaml" || fail "could not shorten configs/$gait.yaml"
done
out="$tmp/rep"
t0=$SECONDS
"$armswing" reproduce --no-report --configs "$tmp/configs" --out "$out" > "$tmp/reproduce.log" 2>&1 ||
  { tail -n 30 "$tmp/reproduce.log" >&2; fail "armswing reproduce failed"; }
echo "Viz.Report: reproduce (6 steps) took $((SECONDS - t0)) s"

# Bad input.
expect_rc() {
  local want=$1; shift
  local rc=0
  "$py" "$report" "$@" > "$tmp/bad.out" 2> "$tmp/bad.err" || rc=$?
  [ "$rc" -eq "$want" ] || { cat "$tmp/bad.err" >&2; fail "report.py $* exited $rc, expected $want"; }
  ! grep -q Traceback "$tmp/bad.err" || { cat "$tmp/bad.err" >&2; fail "report.py $* printed a traceback"; }
  echo "  ok exit $want ($*): $(head -n 1 "$tmp/bad.err")"
}
mkdir -p "$tmp/partial/static_free" "$tmp/nocomp"
for r in static_free static_zero dynamic_free dynamic_zero; do mkdir -p "$tmp/nocomp/$r"; done
expect_rc 2 "$tmp/no_such_directory"
expect_rc 2 "$tmp/partial"
expect_rc 2 "$tmp/nocomp"
expect_rc 1 "$out" --render "$tmp/no_such_renderer"
[ ! -e "$out/report.html" ] || fail "a failed run wrote report.html"

# A job failing among the others (a renderer that exits 3): exit 1 naming it, no page.
printf '#!/bin/sh\necho "fake renderer: failing on purpose"\nexit 3\n' > "$tmp/failing_render"
chmod +x "$tmp/failing_render"
rc=0
"$py" "$report" "$out" --render "$tmp/failing_render" > /dev/null 2> "$tmp/failing.err" || rc=$?
[ "$rc" -eq 1 ] || { cat "$tmp/failing.err" >&2; fail "a failing renderer: exit $rc, expected 1"; }
grep -q "failed (exit 3)" "$tmp/failing.err" && grep -q "failing on purpose" "$tmp/failing.err" ||
  { cat "$tmp/failing.err" >&2; fail "a failing renderer: the message names neither the job nor its output"; }
[ ! -e "$out/report.html" ] || fail "a failing renderer wrote report.html"
echo "  ok exit 1 (a failing job): $(grep 'error:' "$tmp/failing.err" | head -n 1 | cut -c1-100)"

# The page: snapshots and one video.
t0=$SECONDS
"$py" "$report" "$out" --render "$render" --video-runs dynamic_zero > "$tmp/report.out" 2> "$tmp/report.err" ||
  { cat "$tmp/report.err" >&2; fail "report.py failed"; }
cat "$tmp/report.err"
echo "Viz.Report: report.py took $((SECONDS - t0)) s"
page="$out/report.html"
[ -f "$page" ] || fail "no $page"
! ls "$out"/.report.* > /dev/null 2>&1 || fail "report.py left a temporary file"

# Static checks in Python: HTML5 doctype and title, no external resources, every data-URI PNG
# decodes to a PNG with a non-zero size, every <video> src is a relative file that exists.
"$py" - "$page" <<'EOF' || fail "static page checks"
import base64, html.parser, os, re, struct, sys
path = sys.argv[1]
text = open(path, encoding="utf-8").read()
errors = []
if not text.startswith("<!DOCTYPE html>"):
    errors.append("no <!DOCTYPE html>")
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.imgs = []; self.videos = []; self.title = ""; self.in_title = False; self.urls = []
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img": self.imgs.append(a.get("src", ""))
        if tag == "video": self.videos.append(a.get("src", ""))
        if tag == "title": self.in_title = True
        for k in ("src", "href"):
            if k in a and re.match(r"(?i)(https?:)?//", a[k] or ""): self.urls.append(a[k])
    def handle_endtag(self, tag):
        if tag == "title": self.in_title = False
    def handle_data(self, data):
        if self.in_title: self.title += data
p = P(); p.feed(text)
if not p.title.strip(): errors.append("no <title>")
if p.urls: errors.append(f"external resources: {p.urls}")
if len(p.imgs) < 6: errors.append(f"only {len(p.imgs)} images")
for i, src in enumerate(p.imgs):
    if not src.startswith("data:image/png;base64,"):
        errors.append(f"img {i} is not an embedded PNG"); continue
    data = base64.b64decode(src.split(",", 1)[1], validate=True)
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        errors.append(f"img {i} is not a PNG"); continue
    w, h = struct.unpack(">II", data[16:24])
    if w == 0 or h == 0: errors.append(f"img {i} is {w}x{h}")
if len(p.videos) != 1: errors.append(f"{len(p.videos)} videos, expected 1")
for src in p.videos:
    f = os.path.join(os.path.dirname(path), src)
    if src.startswith("/") or not os.path.isfile(f) or os.path.getsize(f) < 10000:
        errors.append(f"video {src} missing or tiny")
for needle in ("PASS", "config.yaml", "N·m", "free", "zero"):
    if needle not in text: errors.append(f"page lacks '{needle}'")
print(f"  ok static checks: {len(p.imgs)} PNGs, videos {p.videos}, title '{p.title}'")
for e in errors: print("  error:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
EOF

# Chromium: a copy of the page next to it (so videos/ resolves) with a checker script appended
# that writes its verdict into the DOM; --dump-dom prints the DOM after the virtual time budget.
check="$out/report_check.html"
"$py" - "$page" "$check" <<'EOF'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
script = """<script>
window.__errors = [];
window.addEventListener('error', e => window.__errors.push('error: ' + (e.message || e.target && (e.target.src || e.target.tagName))), true);
function verdict() {
  const out = [];
  document.querySelectorAll('img').forEach((im, i) => {
    if (!im.complete || im.naturalWidth === 0) out.push('img ' + i + ' not decoded');
  });
  document.querySelectorAll('video').forEach((v, i) => {
    if (v.readyState < 1) out.push('video ' + i + ' readyState ' + v.readyState + (v.error ? ' error ' + v.error.code : ''));
  });
  out.push(...window.__errors);
  const d = document.createElement('div');
  d.id = 'report-check';
  d.textContent = out.length ? 'REPORT_CHECK_FAIL ' + out.join('; ') : 'REPORT_CHECK_OK imgs=' + document.images.length + ' videos=' + document.querySelectorAll('video').length;
  document.body.appendChild(d);
  if (out.length) console.error('report check: ' + out.join('; '));
}
window.addEventListener('load', () => setTimeout(verdict, 2000));
</script>
"""
i = page.rindex("</body>")
open(sys.argv[2], "w", encoding="utf-8").write(page[:i] + script + page[i:])
EOF

chrome_run() {
  local ud
  ud=$(mktemp -d "$tmp/chrome.XXXXXX")
  timeout 120 "$chrome" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$ud" --enable-logging=stderr --v=0 "$@"
}
chrome_run --virtual-time-budget=15000 --dump-dom "file://$check" > "$tmp/dom.html" 2> "$tmp/chrome_dom.err" ||
  { tail -n 20 "$tmp/chrome_dom.err" >&2; fail "chromium --dump-dom failed"; }
verdict=$(grep -o '<div id="report-check">[^<]*' "$tmp/dom.html" | sed 's/^<div id="report-check">//' || true)
[ -n "$verdict" ] || { tail -n 20 "$tmp/chrome_dom.err" >&2; fail "chromium printed no verdict (page did not load?)"; }
echo "  chromium: $verdict"
case "$verdict" in REPORT_CHECK_OK*) ;; *) fail "in chromium: $verdict" ;; esac
if grep -E 'CONSOLE|Uncaught' "$tmp/chrome_dom.err" > "$tmp/console.txt"; then
  cat "$tmp/console.txt" >&2
  fail "console messages while loading the page"
fi
rm -f "$check"

# Screenshot of the page itself.
shot="$out/report_screenshot.png"
chrome_run --screenshot="$shot" --window-size=1280,2000 --hide-scrollbars "file://$page" \
  > /dev/null 2> "$tmp/chrome_shot.err" || { tail -n 20 "$tmp/chrome_shot.err" >&2; fail "chromium --screenshot failed"; }
[ -f "$shot" ] && [ "$(wc -c < "$shot")" -gt 50000 ] || fail "no (or blank) screenshot $shot"
if grep -E 'CONSOLE|Uncaught' "$tmp/chrome_shot.err" >&2; then fail "console messages in the screenshot run"; fi
echo "  ok screenshot $shot ($(wc -c < "$shot") bytes)"

echo "Viz.Report: passed"
