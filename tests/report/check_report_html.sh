#!/usr/bin/env bash
# Renders report.html in headless Chromium and checks every figure drew: each <figure>'s inline
# SVG must lay out with a non-zero size and hold at least one non-empty polyline, and every
# <img> must have loaded (naturalWidth > 0). A deliberately broken copy must fail the same check.
# Usage: check_report_html.sh BICOPTER SOURCE_DIR CHROMIUM
set -euo pipefail
bicopter=$1 root=$2 chromium=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bicopter" reproduce --quiet --no-plots --root "$root" --out "$tmp/out" \
  --experiments step_10,track_10,robust_rotor1_high,mc_step_10

check='<script>
(function () {
  var bad = [], figures = document.querySelectorAll("figure");
  figures.forEach(function (f, i) {
    var svg = f.querySelector("svg"), img = f.querySelector("img"), ok = false;
    if (svg) {
      // Our charts draw polylines (every one must have extent); gnuplot draws paths (at
      // least one outside <defs> must).
      var r = svg.getBoundingClientRect(), lines = svg.querySelectorAll("polyline"), drawn = 0;
      svg.querySelectorAll("path").forEach(function (p) {
        if (!p.closest("defs") && p.getBBox().width > 0) drawn++;
      });
      ok = r.width > 10 && r.height > 10 && (lines.length > 0 || drawn > 0);
      lines.forEach(function (l) { ok = ok && l.getBBox().width > 0; });
    } else if (img) {
      ok = img.complete && img.naturalWidth > 0;
    }
    if (!ok) bad.push(i);
  });
  document.querySelectorAll("img").forEach(function (img, i) {
    if (!(img.complete && img.naturalWidth > 0)) bad.push("img" + i);
  });
  document.body.setAttribute("data-figure-check",
    figures.length > 0 && bad.length === 0 ? "ok " + figures.length : "missing " + bad.join(","));
})();
</script>'

# Prints the check's verdict for an HTML file (the check script appended before </body>).
verdict() {
  local page="$tmp/out/check-$2.html"
  python3 - "$1" "$page" "$check" <<'PY'
import sys
html = open(sys.argv[1], encoding="utf-8").read()
open(sys.argv[2], "w", encoding="utf-8").write(html.replace("</body>", sys.argv[3] + "\n</body>"))
PY
  "$chromium" --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" \
    --virtual-time-budget=3000 --dump-dom "file://$page" 2>/dev/null |
    grep -o 'data-figure-check="[^"]*"' | head -1
}

expected=$(grep -c '<figure>' "$tmp/out/report.html")
got=$(verdict "$tmp/out/report.html" report)
echo "report.html: $got (expected $expected figures)"
[ "$got" = "data-figure-check=\"ok $expected\"" ] || { echo "FAIL: a figure did not render"; exit 1; }

# Negative control: one figure's image missing, another figure's lines gone.
python3 - "$tmp/out/report.html" "$tmp/out/broken.html" <<'PY'
import sys
html = open(sys.argv[1], encoding="utf-8").read()
html = html.replace("<figure>", "<figure><img src=\"no-such-figure.png\" alt=\"x\">", 1)
first = html.index("<polyline")
html = html[:first] + html[first:].replace("<polyline", "<polygon", 3)
open(sys.argv[2], "w", encoding="utf-8").write(html)
PY
broken=$(verdict "$tmp/out/broken.html" broken)
echo "broken copy: $broken"
case "$broken" in
  *missing*) ;;
  *) echo "FAIL: the check did not notice missing figures"; exit 1 ;;
esac
echo "PASS"
