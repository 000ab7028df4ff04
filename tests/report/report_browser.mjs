// Browser test of one foglab HTML report: node report_browser.mjs CASE FOGLAB SOURCE_DIR WORK_DIR
// Runs `foglab <command> ... --json --report WORK/CASE.html`, opens the page in chromium (headless, through
// playwright-core; FOGLAB_CHROMIUM, default /usr/bin/chromium) and checks:
//  - no console error, no page error, and no request but the page's own file (any other is recorded and aborted);
//  - every chart is drawn: its canvas holds pixels of its series' colours (a blank or axes-only canvas has none);
//  - the page's numbers are the run's: the JSON embedded in the page equals the --json output, and every scalar of
//    it (arrays of up to 64 values included) stands in the page's table with the same value, read back from the
//    DOM text (a double shown by JS's shortest round-trip form reads back to the same double).
//  - the summary card at the top (issue 15): every number it shows is the --json value at its path, rounded (within
//    half a unit of its last digit shown); no number printed outside the folded table of every number has more than
//    6 significant digits; each legend entry is a name alone (no "--" of a value without a cursor) and no envelope
//    edge (min/max, lower/upper) is listed;
//  - for the adaptive search, its charts: the output trace in the output's colour, the dwells' levels, the locked
//    and reset dwells in the legend, and the edges +- sd in the legend as --json's, rounded.
// A screenshot of the page is left in WORK/CASE.png, and its print to PDF in WORK/CASE.pdf.
import { execFileSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { isDeepStrictEqual } from 'node:util';
import { chromium } from 'playwright-core';

const [caseName, foglab, source, work] = process.argv.slice(2);
if (!work) {
  console.error('usage: node report_browser.mjs CASE FOGLAB SOURCE_DIR WORK_DIR');
  process.exit(2);
}
mkdirSync(work, { recursive: true });
const gyro = join(source, 'examples/chen2020.toml');
const html = join(work, caseName + '.html');
const sweepLog = join(work, caseName + '-sweep.csv');

function runFoglab(args) {
  return execFileSync(foglab, args, { cwd: source, encoding: 'utf8', maxBuffer: 1 << 28 });
}

// Each case: the command whose report is checked, after any runs it needs first. Fast configurations: the paper's
// gyro's injected sweep (2400 s of gyro time, ~2 s), short constant-rate runs, the phase engine's e(R).
const cases = {
  deadband: () => ['deadband', gyro, '--method', 'injected'],
  'deadband-adaptive': () => ['deadband', gyro, '--strategy', 'adaptive'],
  'deadband-turntable': () => ['deadband', gyro, '--method', 'turntable', '--table-rate', '0.004'],
  simulate: () => ['simulate', gyro, '--rate', '0.2', '--duration', '400'],
  // A DAQ's headerless time, rate file: column 0 taken as time, the chart named by file and column.
  'allan-headerless': () => {
    const lines = [];
    for (let i = 0; i < 20000; ++i) lines.push(`${(i * 0.01).toFixed(2)} ${(0.1 + Math.sin(i * 7.3) * 0.05).toFixed(6)}`);
    writeFileSync(join(work, 'daq.txt'), lines.join('\n') + '\n');
    return ['allan', join(work, 'daq.txt'), '--units', 'deg/s'];
  },
  characterize: () => ['characterize', gyro, '--engine', 'phase', '--points', '32'],
  allan: () => ['allan', join(source, 'data/kvh1750_static.jsonl'), '--rate-col', 'wx,wy', '--units', 'deg/s',
                '--rate-hz', '250'],
  analyze: () => {
    runFoglab(['deadband', gyro, '--method', 'injected', '--sweep-rate', '0.0006', '--no-points', '--out', sweepLog,
               '--json']);
    return ['analyze', sweepLog, '--gyro', gyro];
  },
  'analyze-log': () => {
    runFoglab(['deadband', gyro, '--method', 'injected', '--sweep-rate', '0.0006', '--no-points', '--out', sweepLog,
               '--json']);
    return ['analyze', sweepLog];
  },
};
if (!cases[caseName]) {
  console.error(`unknown case '${caseName}' (cases: ${Object.keys(cases).join(', ')})`);
  process.exit(2);
}

const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); };

rmSync(html, { force: true });
const args = cases[caseName]();
const result = JSON.parse(runFoglab([...args, '--json', '--report', html]));

const browser = await chromium.launch({
  executablePath: process.env.FOGLAB_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
let shown;
try {
  const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
  const pageUrl = pathToFileURL(html).href;
  const requests = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url === pageUrl) return route.continue();
    requests.push(url);
    return route.abort();
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('request', (r) => { if (r.url() !== pageUrl) requests.push(r.url()); });
  await page.goto(pageUrl, { waitUntil: 'load' });
  await page.waitForFunction(() => window.foglabReport && window.foglabReport.ready, null, { timeout: 10000 });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));

  shown = await page.evaluate(() => {
    const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
    const charts = window.foglabReport.charts.map((c) => {
      const canvas = document.querySelector('#chart-' + CSS.escape(c.id) + ' canvas');
      if (!canvas) return { id: c.id, pixels: [], colors: c.colors };
      const img = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      const pixels = c.colors.map((color) => {
        const [r, g, b] = hex(color);
        let n = 0;
        for (let i = 0; i < img.length; i += 4) {
          if (img[i + 3] > 200 && Math.abs(img[i] - r) < 24 && Math.abs(img[i + 1] - g) < 24 &&
              Math.abs(img[i + 2] - b) < 24) ++n;
        }
        return n;
      });
      return { id: c.id, pixels, colors: c.colors };
    });
    const keyed = {};
    for (const e of document.querySelectorAll('[data-key]')) keyed[e.getAttribute('data-key')] = e.textContent;
    const data = JSON.parse(document.getElementById('foglab-data').textContent);
    const summary = [...document.querySelectorAll('#summary [data-summary-key]')].map(
        (e) => [e.getAttribute('data-summary-key'), e.textContent]);
    // The page's text as a reader sees it, without the folded table of every number.
    const copy = document.getElementById('report').cloneNode(true);
    for (const d of copy.querySelectorAll('details.all-numbers')) d.remove();
    const legends = [...document.querySelectorAll('.u-legend .u-series')]
        .filter((e) => e.style.display !== 'none').map((e) => e.textContent);
    return { charts, keyed, data, summary, legends, text: copy.textContent,
             seed: document.getElementById('foglab-seed').textContent };
  });
  await page.screenshot({ path: join(work, caseName + '.png'), fullPage: true });
  await page.emulateMedia({ media: 'print' });
  await page.pdf({ path: join(work, caseName + '.pdf'), printBackground: false });
  await context.close();
  check(errors.length === 0, 'console errors: ' + errors.join(' | '));
  check(requests.length === 0, 'network requests: ' + [...new Set(requests)].join(', '));
} finally {
  await browser.close();
}

// Charts: each drawn, with at least 30 pixels in the colour of its first series (a line or a few points).
check(shown.charts.length >= 1, 'no chart');
for (const c of shown.charts) {
  check(c.pixels.length > 0 && c.pixels[0] >= 30, `chart ${c.id}: series pixels ${JSON.stringify(c.pixels)}`);
}
// Numbers: the embedded result is the --json object, and each scalar is on the page as the same value.
check(isDeepStrictEqual(shown.data.result, result), 'the page\'s embedded JSON differs from the --json output');
const leaves = [];
const walk = (v, path) => {
  if (v === null || typeof v !== 'object') leaves.push([path, v]);
  else if (Array.isArray(v)) { if (v.length <= 64) v.forEach((x, i) => walk(x, `${path}[${i}]`)); }
  else for (const [k, x] of Object.entries(v)) walk(x, path ? `${path}.${k}` : k);
};
walk(result, '');
let numbers = 0;
for (const [path, value] of leaves) {
  const text = shown.keyed[path];
  if (text === undefined) { failures.push(`${path}: not on the page`); continue; }
  if (typeof value === 'number') {
    ++numbers;
    check(Number(text) === value, `${path}: page ${text}, --json ${value}`);
  } else {
    check(text === String(value), `${path}: page '${text}', --json '${value}'`);
  }
}
check(numbers >= 5, `only ${numbers} numbers compared`);
check(Object.keys(shown.keyed).length === leaves.length, 'the page shows values the --json output does not hold');
if (result.seed !== undefined) check(shown.seed === String(result.seed), `seed on the page ${shown.seed}`);

// The summary card: its numbers are the --json values at their paths, rounded to the digits shown.
const at = (path) => path.replace(/\[(\d+)\]/g, '.$1').split('.').reduce((v, k) => (v == null ? v : v[k]), result);
check(shown.summary.length >= 2, `summary card: ${shown.summary.length} values`);
for (const [path, text] of shown.summary) {
  const value = at(path);
  if (typeof value !== 'number') { check(text === String(value), `summary ${path}: '${text}', --json ${value}`); continue; }
  const m = /^(-?\d*)(?:\.(\d+))?(?:e([-+]?\d+))?$/.exec(text);
  if (!m) { failures.push(`summary ${path}: '${text}' is not a number`); continue; }
  // The last digit shown sets the rounding step: 0.05809 (5 decimals), 2.5e-7, and -215000 (a value rounded to its
  // uncertainty's thousands shows its place by trailing zeros).
  const trailing = m[2] === undefined && m[3] === undefined ? (/0*$/.exec(m[1])[0].length) : 0;
  const decimals = (m[2] || '').length - Number(m[3] || 0) - trailing;
  const tolerance = 0.5 * 10 ** -decimals * (1 + 1e-9) + Math.abs(value) * 1e-12;
  check(Math.abs(Number(text) - value) <= tolerance, `summary ${path}: '${text}' is not --json's ${value} rounded`);
}
// Every number printed for a reader has at most 6 significant digits (leading zeros and an exponent aside).
for (const n of shown.text.match(/\d+(?:\.\d+)?(?:e[-+]?\d+)?/gi) || []) {
  const digits = n.replace(/e.*$/i, '').replace('.', '').replace(/^0+/, '').replace(n.includes('.') ? /$^/ : /0+$/, '');
  check(digits.length <= 6, `printed number ${n} has ${digits.length} significant digits`);
}
for (const entry of shown.legends) {
  check(!entry.includes('--'), `legend entry '${entry}' shows '--'`);
  check(!/\((min|max|lower|upper)\)/.test(entry), `legend lists the envelope edge '${entry}'`);
}

// The adaptive search (report/adaptive_search_charts.hpp): the output trace in the output's colour of every chart
// (docs/reports.md: output blue), the levels, the locked and reset dwells named in the legend, and the edges' legend
// entries carrying --json's edges, each +- its sd, rounded.
if (caseName === 'deadband-adaptive') {
  const ids = shown.charts.map((c) => c.id);
  check(ids.includes('search') && ids.includes('brackets'), `adaptive charts: ${ids.join(', ')}`);
  const search = shown.data.charts.find((c) => c.id === 'search');
  const drawn = shown.charts.find((c) => c.id === 'search');
  if (search && drawn) {
    const labels = search.series.map((x) => x.label);
    const out = labels.indexOf('gyro output');
    check(out >= 0 && drawn.colors[out] === '#3b7dd8', `search chart: output ${out}, colours ${drawn.colors}`);
    check(labels.some((l) => /level/.test(l)), `search chart: no level series in ${labels}`);
    const levels = new Set(search.series.find((x) => /level/.test(x.label)).y);
    for (const d of result.dwells) check(levels.has(d.input_deg_per_h), `dwell level ${d.input_deg_per_h} not drawn`);
  }
  check(shown.legends.some((e) => /locked/.test(e)) && shown.legends.some((e) => /reset/.test(e)),
        `legend names no locked or reset dwells: ${shown.legends.join(' | ')}`);
  for (const name of ['upper', 'lower']) {
    const entry = shown.legends.find((e) => e.startsWith(name + ' edge ') && e.includes('\u00b1'));
    const m = entry && /edge (-?\d+\.\d+) \u00b1 (\d+\.\d+) deg\/h/.exec(entry);
    if (!m) { failures.push(`no legend entry of the ${name} edge +- sd: ${shown.legends.join(' | ')}`); continue; }
    const step = 10 ** -m[2].split('.')[1].length;
    const sd = result[name + '_sd_deg_per_h'];
    check(Math.abs(Number(m[1]) - result[name + '_deg_per_h']) <= 0.5 * step * (1 + 1e-9),
          `legend ${entry}: not --json's ${result[name + '_deg_per_h']}`);
    check(Math.abs(Number(m[2]) - sd) <= 0.5 * step * (1 + 1e-9), `legend ${entry}: sd not ${sd}`);
  }
}

if (failures.length) {
  for (const f of failures) console.error(`report_browser ${caseName}: FAIL ${f}`);
  process.exit(1);
}
console.log(`report_browser ${caseName}: ok (${shown.charts.length} charts drawn, ${numbers} numbers equal to ` +
            `--json, no console error, no network request)`);
