#!/usr/bin/env bash
# Opens a quick report's index.html in headless Chromium (Debian `chromium`) and checks that
# every figure loads (complete, with a width) and every table cell is filled. A checker page
# loads the report in an iframe (file:// access allowed by flag), writes its verdict into its
# title, and --dump-dom prints it. Usage: report_browser_test.sh NATGRAD
set -euo pipefail
natgrad=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$natgrad" report --quick --out "$work/report" 2>/dev/null >/dev/null
figures=$(grep -c '<img ' "$work/report/index.html")
cat >"$work/checker.html" <<'HTML'
<!DOCTYPE html><html><head><title>pending</title></head><body><script>
const frame = document.createElement('iframe');
frame.src = 'report/index.html';
frame.onload = () => {
  const page = frame.contentDocument;
  const images = [...page.images];
  const check = () => {
    if (images.some(i => !i.complete)) { setTimeout(check, 50); return; }
    const broken = images.filter(i => i.naturalWidth === 0).map(i => i.getAttribute('src'));
    const cells = [...page.querySelectorAll('td')];
    const empty = cells.filter(c => c.textContent.trim() === '').length;
    document.title = 'RESULT images=' + images.length + ' broken=' + broken.length +
        ' tables=' + page.querySelectorAll('table').length + ' cells=' + cells.length +
        ' empty=' + empty + (broken.length ? ' ' + broken.join(',') : '');
  };
  check();
};
document.body.appendChild(frame);
</script></body></html>
HTML
verdict() {  # the checker page's title after Chromium ran it
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" --allow-file-access-from-files --virtual-time-budget=20000 \
    --dump-dom "file://$work/checker.html" 2>/dev/null |
    grep -o '<title>RESULT[^<]*' | sed 's/<title>//' || true
}
result=$(verdict)
echo "${result:-no result}"
if [[ ! $result =~ ^RESULT\ images=$figures\ broken=0\ tables=([0-9]+)\ cells=([0-9]+)\ empty=0$ ]] ||
   [[ ${BASH_REMATCH[1]} -lt 3 || ${BASH_REMATCH[2]} -lt 10 ]]; then
  echo "FAIL: expected $figures loaded figures, >= 3 tables and no empty cell"; exit 1
fi
# Negative control: a missing figure must be seen as broken.
rm "$work/report/fig2c_cost.svg"
control=$(verdict)
echo "control: ${control:-no result}"
if [[ ! $control =~ broken=1\ .*fig2c_cost.svg ]]; then
  echo "FAIL: the checker did not notice a missing figure"; exit 1
fi
echo "browser: $figures figures loaded, tables filled; a missing figure is caught"
