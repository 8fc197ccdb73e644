#!/usr/bin/env bash
# `etalon report` as a reviewer sees it: the page rendered by headless Chromium, every image loaded
# and every table with its rows. Skipped (exit 77) where Chromium is not installed.
#   report_render.sh ETALON WORK_DIR ERRATA_JSON SCENARIO CAMPAIGN
set -u
etalon=$1 work=$2 errata=$3 scenario=$4 campaign=$5
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "report_render: SKIPPED: Chromium is not installed (Debian package chromium; scripts/install-deps installs it)"
  exit 77
fi
rm -rf "$work"
"$etalon" report "$work" --law "(5.7)-(5.12)" --duration 20 --witness-points 2 --errata-json "$errata" \
  --scenario "$scenario" --campaign "$campaign" --campaign-runs 50 --sweeps ||
  { echo "report_render: etalon report failed"; exit 1; }
# A page beside the report reads it in a frame once it (and its images) have loaded.
cat > "$work/check.html" <<'HTML'
<!DOCTYPE html><html><body><pre id="out">NOT CHECKED</pre>
<iframe id="f" src="index.html" width="1200" height="800"></iframe>
<script>
document.getElementById('f').addEventListener('load', () => {
  const d = document.getElementById('f').contentDocument;
  if (!d) { document.getElementById('out').textContent = 'NO ACCESS'; return; }
  const imgs = Array.from(d.images);
  const loaded = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  const tables = Array.from(d.querySelectorAll('table')).map(t => t.id + '=' + t.tBodies[0].rows.length);
  // The errata's formula columns typeset: KaTeX nodes, and no GiNaC syntax (* or ^) left in the
  // text a reader sees (KaTeX's MathML copy, which keeps the TeX source, left out).
  const cells = Array.from(d.querySelectorAll('#errata td.printed, #errata td.derived, #errata td.difference, #errata td.correction, #errata td.reading'));
  const katex = d.querySelectorAll('#errata .katex').length;
  const untypeset = d.querySelectorAll('#errata .math:not(:has(.katex))').length;
  const raw = cells.filter(c => {
    const copy = c.cloneNode(true);
    copy.querySelectorAll('.katex-mathml, details').forEach(n => n.remove());
    return /[*^]/.test(copy.textContent);
  }).map(c => c.parentNode.cells[0].textContent);
  const rows_2_13 = Array.from(d.querySelectorAll('#errata tbody tr')).filter(r => r.cells[0].textContent === '(2.13)');
  document.getElementById('out').textContent = 'IMAGES ' + loaded + '/' + imgs.length + ' TABLES ' + tables.join(' ') +
    ' KATEX ' + katex + ' UNTYPESET ' + untypeset + ' RAW ' + raw.length + ' [' + raw.join(',') + ']' +
    ' ROW_2_13_KATEX ' + rows_2_13.reduce((n, r) => n + Math.min(r.cells[4].querySelectorAll('.katex').length,
                                                            r.cells[6].querySelectorAll('.katex').length), 0) +
    ' DERIVED ' + Array.from(d.querySelectorAll('#errata td.derived')).filter(c => c.querySelector('.katex')).length +
    ' PRINTED ' + Array.from(d.querySelectorAll('#errata td.printed')).filter(c => c.querySelector('.katex')).length +
    ' LAW_SECTIONS ' + d.querySelectorAll('section[id^="law_section_"]').length +
    ' LAW_LINKS ' + d.querySelectorAll('section[id^="law_section_"] a').length +
    ' CONTENTS ' + Array.from(d.querySelectorAll('#contents a')).filter(a => d.getElementById(a.hash.slice(1))).length +
    '/' + d.querySelectorAll('#contents a').length;
});
</script></body></html>
HTML
dom=$("$browser" --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
        --virtual-time-budget=15000 --dump-dom "file://$work/check.html" 2>/dev/null)
line=$(grep -o 'IMAGES [^<]*\|NO ACCESS\|NOT CHECKED' <<<"$dom" | head -1)
echo "report_render: $line"
fail=0
if [[ ! $line =~ ^IMAGES\ ([0-9]+)/([0-9]+)\ TABLES ]]; then
  echo "report_render: the page was not checked ($line)"; exit 1
fi
loaded=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
# (5.7)-(5.12) has three cases (the three regimes): three plots, three cross-check rows, one proof;
# the scenario one plot and one row; the campaign four plots and a row per law (four laws); --sweeps
# six plots (five sweeps, the slews), a row per run of the sweeps (5 + 4 + 4 + 5 + 8 torque limits) and two
# slew rows.
[ "$total" -eq 18 ] && [ "$loaded" -eq "$total" ] || { echo "report_render: $loaded of $total images loaded, expected 18 of 18 (three cross-check figures, each also in its law's section; the campaign's five: settling, torque, mu_error, phi0, nominal; ...)"; fail=1; }
grep -q ' proofs=1\b' <<<"$line" || { echo "report_render: the proof table does not have its 1 row"; fail=1; }
grep -q ' crosscheck=3\b' <<<"$line" || { echo "report_render: the cross-check table does not have its 3 rows"; fail=1; }
grep -q ' examples=1\b' <<<"$line" || { echo "report_render: the examples table does not have its 1 row"; fail=1; }
grep -Eq ' campaign_1_[A-Za-z0-9_-]*_laws=4( |$)' <<<"$line" || { echo "report_render: the campaign table does not have its 4 rows"; fail=1; }
grep -Eq ' errata=[1-9][0-9]*\b' <<<"$line" || { echo "report_render: the errata table has no rows"; fail=1; }
grep -q ' sweeps_table=26\b' <<<"$line" || { echo "report_render: the sweeps table does not have its 26 rows"; fail=1; }
# The page's contents link to sections that exist; one section per proved law, linking its prints
# and its cross-check figures.
[[ $line =~ CONTENTS\ ([0-9]+)/([0-9]+) ]] && [ "${BASH_REMATCH[1]}" -eq "${BASH_REMATCH[2]}" ] && [ "${BASH_REMATCH[2]}" -ge 6 ] ||
  { echo "report_render: a contents link points at no section"; fail=1; }
grep -q ' LAW_SECTIONS 1 ' <<<"$line" || { echo "report_render: not one section per law"; fail=1; }
[[ $line =~ LAW_LINKS\ ([0-9]+) ]] && [ "${BASH_REMATCH[1]}" -ge 4 ] || { echo "report_render: the law's section links fewer than its three cross-checks and a print"; fail=1; }
grep -q ' campaign_1_montecarlo-regular_comparison=4\b' <<<"$line" || { echo "report_render: the side-by-side table does not have its 4 laws"; fail=1; }
# The mathematics typeset by KaTeX (copied into the report): the errata's formulas are KaTeX nodes,
# every .math element rendered, no raw * or ^ in the formula columns, the (2.13) row a formula;
# the traceability matrix has its rows.
[[ $line =~ \ KATEX\ ([0-9]+)\ UNTYPESET\ ([0-9]+)\ RAW\ ([0-9]+)\ \[([^]]*)\]\ ROW_2_13_KATEX\ (-?[0-9]+) ]] ||
  { echo "report_render: no KaTeX figures in the check"; exit 1; }
[ "${BASH_REMATCH[1]}" -gt 0 ] || { echo "report_render: no KaTeX node in the errata table"; fail=1; }
[ "${BASH_REMATCH[2]}" -eq 0 ] || { echo "report_render: ${BASH_REMATCH[2]} formulas not typeset"; fail=1; }
[ "${BASH_REMATCH[3]}" -eq 0 ] || { echo "report_render: raw * or ^ in the errata rows ${BASH_REMATCH[4]}"; fail=1; }
[ "${BASH_REMATCH[5]}" -gt 0 ] || { echo "report_render: the (2.13) row has no typeset printed form and difference"; fail=1; }
# Every law row has its printed form and the derivation's form typeset (the errata has 12 laws).
[[ $line =~ \ DERIVED\ ([0-9]+)\ PRINTED\ ([0-9]+) ]] && [ "${BASH_REMATCH[1]}" -ge 12 ] && [ "${BASH_REMATCH[2]}" -ge 40 ] ||
  { echo "report_render: too few typeset derived ($line) or printed forms"; fail=1; }
[ -s "$work/katex/katex.min.js" ] && [ -s "$work/katex/katex.min.css" ] && ls "$work"/katex/fonts/*.woff2 >/dev/null 2>&1 ||
  { echo "report_render: KaTeX is not copied into the report"; fail=1; }
grep -Eq ' traceability=[1-9][0-9]*\b' <<<"$line" || { echo "report_render: the traceability table has no rows"; fail=1; }
grep -q ' sweeps_slew=2\b' <<<"$line" || { echo "report_render: the slew table does not have its 2 rows"; fail=1; }
# --sweeps: the section, its first-order theory, and its six figures written and named by the page.
grep -q '<h2 id="flight">The loop as flight has it</h2>' "$work/index.html" ||
  { echo "report_render: no section \"The loop as flight has it\""; fail=1; }
grep -q '<p id="sweeps_theory">' "$work/index.html" && grep -q '<p id="sweeps_torque_theory">' "$work/index.html" ||
  { echo "report_render: the sweeps' first-order theory is not stated"; fail=1; }
# Every run has its measured / predicted (a number; the two torque limits above the threshold are
# predicted 0): 5 rates, 4 + 3 noise, 4 + 3 bias, 5 + 4 inertia (each with its own part), 6 torque limits.
ratios=$(grep -o '<td class="ratio">[0-9][.][0-9]\{4\}</td>' "$work/index.html" | wc -l)
[ "$ratios" -eq 34 ] || { echo "report_render: $ratios measured/predicted ratios in the sweeps table, expected 34"; fail=1; }
for f in sweep_rate sweep_gyro_noise sweep_gyro_bias sweep_inertia sweep_torque_limit sweep_slew; do
  [ -s "$work/plots/$f.svg" ] || { echo "report_render: plots/$f.svg is missing"; fail=1; }
  grep -q "<img src=\"plots/$f.svg\"" "$work/index.html" || { echo "report_render: the page does not show plots/$f.svg"; fail=1; }
done
exit $fail
