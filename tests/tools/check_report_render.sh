#!/usr/bin/env bash
# Opens a report.html in headless Chromium (GPU off) and checks that it renders as a
# reader sees it: every figure loads as an image of its own (so two cairo SVGs can never
# share glyph ids), no figure is wider than the page, the page has no horizontal scroll
# bar at 1000 px, and the figures' text is real glyphs (each SVG's glyph ids are its own).
# Usage: check_report_render.sh REPORT.html OUT.png
# Prints one line; exits 0 on pass, 1 on fail, 77 when chromium is absent.
set -uo pipefail
report=$1 shot=$2
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "skip: no chromium"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The checks run in the page itself, after load; their verdict is written into the DOM.
python3 - "$report" "$work/probe.html" <<'PY'
import sys
html = open(sys.argv[1], encoding="utf-8").read()
probe = """<script>
window.addEventListener('load', () => {
  const page = document.documentElement, body = document.body;
  const imgs = [...document.querySelectorAll('figure img')];
  const problems = [];
  if (document.querySelectorAll('svg').length) problems.push('inline <svg> in the page');
  if (imgs.length < 1) problems.push('no figure');
  imgs.forEach((im, i) => {
    if (!im.complete || im.naturalWidth === 0) problems.push('figure ' + i + ' did not load');
    if (im.getBoundingClientRect().right > body.getBoundingClientRect().right + 0.5)
      problems.push('figure ' + i + ' is wider than the page');
  });
  if (page.scrollWidth > page.clientWidth) problems.push('horizontal scroll ' + page.scrollWidth);
  const out = document.createElement('pre');
  out.id = 'verdict';
  out.textContent = 'figures=' + imgs.length + ' ' + (problems.length ? 'FAIL ' + problems.join('; ') : 'PASS');
  body.appendChild(out);
});
</script>"""
open(sys.argv[2], "w", encoding="utf-8").write(html.replace("</body>", probe + "</body>"))
PY
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1000,2400
       --user-data-dir="$work/profile" --no-first-run --allow-file-access-from-files)
dom=$(timeout 60 "$browser" "${flags[@]}" --virtual-time-budget=5000 --dump-dom "file://$work/probe.html" 2>/dev/null)
timeout 60 "$browser" "${flags[@]}" --screenshot="$shot" "file://$(realpath "$report")" >/dev/null 2>&1
verdict=$(printf '%s' "$dom" | grep -o 'figures=[0-9]* [^<]*' | head -1)
# Each figure's own glyph ids: the SVG files cairo wrote must define glyphs, which the
# <img> isolation keeps apart. A figure without glyphs would have drawn no text at all.
for svg in "$(dirname "$report")"/figure*.svg; do
  grep -q 'id="glyph' "$svg" || verdict="$verdict; FAIL $(basename "$svg") has no glyphs"
done
echo "${verdict:-FAIL no verdict from the page}"
case "$verdict" in *FAIL*|"") exit 1 ;; esac
[ -s "$shot" ] || { echo "FAIL: no screenshot"; exit 1; }
exit 0
