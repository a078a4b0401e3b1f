#!/usr/bin/env bash
# index.html in headless Chromium: the page loads with no console error, and its self-test
# (index.html#selftest, compare/report_script.h) finds the matrix, flips a case's reference to
# the test image and back, and reads a pixel through the magnifier, and where report.json has
# judged pixels, that the magnifier names a pixel's verdict, rule and figure.  Exit 77 (skipped) only when
# there is no Chromium; CI installs it (scripts/packages.txt).
#   test_html.sh REPORT_DIR WORK_DIR
set -uo pipefail
report="$(cd "$1" && pwd)" work="$2"
chromium="$(command -v chromium || command -v chromium-browser || true)"
[[ -n "$chromium" ]] || { echo "test_html: no chromium (apt-get install chromium): skipped"; exit 77; }
[[ -f "$report/index.html" ]] || { echo "test_html: no $report/index.html"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
timeout 120 "$chromium" --headless --disable-gpu --no-sandbox --no-first-run --user-data-dir="$work/profile" \
  --enable-logging=stderr --v=0 --virtual-time-budget=15000 --dump-dom "file://$report/index.html#selftest" \
  >"$work/dom.html" 2>"$work/stderr.txt"
status=$?
grep -o 'selftest: [^<]*' "$work/dom.html" | head -n 1
console_errors="$(grep -E 'CONSOLE|Uncaught' "$work/stderr.txt" | grep -Ei 'error|uncaught' || true)"
[[ -z "$console_errors" ]] || { echo "console errors:"; echo "$console_errors"; exit 1; }
[[ $status -eq 0 ]] || { echo "chromium exited $status"; tail -n 20 "$work/stderr.txt"; exit 1; }
grep -q '<pre id="selftest-result"[^>]*>selftest: pass</pre>' "$work/dom.html" || { echo "test_html: the self-test did not pass"; exit 1; }
if grep -Eq '"(errors|allowed)": [1-9]' "$report/report.json"; then
  grep -q '<pre id="selftest-result" data-checked="[^"]*verdict' "$work/dom.html" ||
    { echo "test_html: report.json has judged pixels, but the self-test read no verdict in the magnifier"; exit 1; }
fi
echo "test_html: passed"
