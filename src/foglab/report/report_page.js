// foglab's report renderer: reads the page's JSON (report_page.hpp), writes the header (configuration, seed,
// version, every reported number) and draws each chart with uPlot. No drawing of its own but the shaded x-ranges,
// filled in uPlot's drawClear hook. window.foglabReport tells a test what was drawn, in which colours.
(function () {
  'use strict';
  // Mid-tone colours that read on a white page and on a dark one. One colour per quantity across every chart
  // (QUANTITY, matched on the series' label, first match): the output is always blue, the input orange, a fit green,
  // the ramp purple; the adaptive search's edges pink, its locked dwells teal and its resets amber; a series matching
  // none takes the next free colour of PALETTE.
  const PALETTE = ['#3b7dd8', '#e0662e', '#2f9e44', '#9c5fd4', '#c99a06', '#1aa3a6', '#d6336c', '#868e96'];
  const QUANTITY = [
    [/fit|model/i, '#2f9e44'],
    [/output = |= input|= applied/i, '#868e96'],
    [/output|adev|e\(r\)/i, '#3b7dd8'],
    [/applied|input|injected|level/i, '#e0662e'],
    [/ramp/i, '#9c5fd4'],
    [/random walk|quantization|bias instability|rate ramp/i, null],
    [/\bedge\b/i, '#d6336c'],
    [/locked/i, '#1aa3a6'],
    [/reset/i, '#c99a06'],
  ];
  const SHADE = 'rgba(255, 170, 0, 0.22)';
  const MAX_INLINE_ARRAY = 64;

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function fade(hex, alpha) {
    const n = parseInt(hex.slice(1), 16);
    return 'rgba(' + (n >> 16) + ', ' + ((n >> 8) & 255) + ', ' + (n & 255) + ', ' + alpha + ')';
  }
  function show(v) {
    if (v === null) return 'null';
    return String(v);  // numbers: the shortest text that reads back as the same double
  }
  // A number for a person: 4 significant digits, no trailing zeros.
  function rounded(v) {
    if (typeof v !== 'number') return show(v);
    if (v === 0 || !isFinite(v)) return String(v);
    const a = Math.abs(v);
    return a >= 1e-4 && a < 1e7 ? String(+v.toPrecision(4)) : v.toExponential(3).replace(/\.?0+e/, 'e');
  }
  // A value rounded to its uncertainty u (2 significant digits of u decide the last digit shown).
  function toUncertainty(v, u) {
    if (!(u > 0) || !isFinite(u)) return rounded(v);
    const digit = Math.floor(Math.log10(u)) - 1;  // the place of u's second significant digit
    if (digit < -12 || digit > 12 || Math.abs(v) >= 1e7 || Math.abs(v / u) > 1e5) return rounded(v);
    const step = Math.pow(10, digit);
    const fixed = (x) => (Math.round(x / step) * step).toFixed(Math.max(0, -digit));
    return {value: fixed(v), u: fixed(u)};
  }
  const isScalar = (v) => v === null || typeof v !== 'object';
  // Axis ticks that stay readable at any scale (e(R) is ~1e-6 rad): plain up to 6 digits, else exponential.
  function tick(v) {
    if (v === null || v === undefined) return '';
    const a = Math.abs(v);
    if (a === 0) return '0';
    if (a >= 1e-3 && a < 1e6) return String(+v.toPrecision(6));
    return v.toExponential(2).replace(/\.?0+e/, 'e');
  }
  const ticks = (u, splits) => splits.map(tick);

  // Rows of [path, value] for every scalar; arrays of scalars up to MAX_INLINE_ARRAY long, else one summary row.
  function flatten(value, path, rows) {
    if (isScalar(value)) {
      rows.push({path: path, value: value});
    } else if (Array.isArray(value)) {
      if (value.length > MAX_INLINE_ARRAY) {
        rows.push({path: path, summary: value.length + ' values (plotted below)'});
      } else {
        value.forEach((v, i) => flatten(v, path + '[' + i + ']', rows));
      }
    } else {
      for (const [k, v] of Object.entries(value)) flatten(v, path ? path + '.' + k : k, rows);
    }
  }

  function table(caption, object, keyed) {
    const rows = [];
    flatten(object, '', rows);
    const t = el('table', {class: 'numbers'});
    t.appendChild(el('caption', {}, caption));
    for (const r of rows) {
      const tr = el('tr');
      tr.appendChild(el('th', {}, r.path));
      const td = r.summary !== undefined ? el('td', {class: 'summary'}, r.summary)
                                         : el('td', keyed ? {'data-key': r.path} : {}, show(r.value));
      tr.appendChild(td);
      t.appendChild(tr);
    }
    return t;
  }

  function chart(c, parent) {
    const box = el('section', {class: 'chart', id: 'chart-' + c.id});
    box.appendChild(el('h2', {}, c.title));
    parent.appendChild(box);
    const data = [c.x];
    const series = [{label: c.x_label}];
    const bands = [];
    const colors = [];
    const hidden = [];  // legend rows of the envelopes' edges: drawn, never listed
    let free = 0;
    const colorOf = (label) => {
      for (const [re, color] of QUANTITY) if (re.test(label)) return color || PALETTE[5 + (free++ % 3)];
      return PALETTE[(3 + free++) % PALETTE.length];
    };
    c.series.forEach((s, i) => {
      const color = colorOf(s.label);
      colors.push(color);
      const scale = s.axis === 1 ? 'y2' : 'y';
      const opts = {label: s.label, stroke: color, width: 1.5, scale: scale, points: {show: false}};
      if (s.style === 'points') {
        opts.paths = () => null;
        opts.points = {show: true, size: 4, stroke: color, fill: color};
      } else if (s.style === 'bars') {
        opts.paths = uPlot.paths.bars({size: [0.9, Infinity]});
        opts.fill = fade(color, 0.45);
      } else if (s.style === 'dashed') {
        opts.dash = [8, 5];
        opts.width = 2;
      }
      if (s.axis === 1) opts.dash = opts.dash || [2, 3];
      data.push(s.y);
      series.push(opts);
      if (s.min) {
        const edge = (values, name) => {
          data.push(values);
          series.push({label: s.label + ' (' + name + ')', stroke: fade(color, 0.55), width: 1, scale: scale,
                       points: {show: false}});
          hidden.push(data.length - 1);
          return data.length - 1;
        };
        const lo = edge(s.min, s.min_label);
        const hi = edge(s.max, s.max_label);
        bands.push({series: [hi, lo], fill: fade(color, 0.18)});
      }
    });
    const y2 = c.series.some((s) => s.axis === 1);
    // Axis text and grid in the page's scheme (uPlot draws them on the canvas, which CSS cannot restyle).
    const dark = window.matchMedia && window.matchMedia('(prefers-color-scheme: dark)').matches;
    const ink = {stroke: dark ? '#c8ccd2' : '#333333', grid: {stroke: dark ? '#2c3138' : '#e6e6e6', width: 1},
                 ticks: {stroke: dark ? '#3a4049' : '#cccccc', width: 1}};
    const axes = [Object.assign({label: c.x_label, values: ticks}, ink),
                  Object.assign({label: c.y_label, values: ticks, size: 70}, ink)];
    const scales = {x: {time: false, distr: c.log_x ? 3 : 1}, y: {distr: c.log_y ? 3 : 1}};
    if (y2) {
      axes.push(Object.assign({}, ink, {label: c.y2_label, scale: 'y2', side: 1, grid: {show: false}, values: ticks,
                                        size: 70}));
      scales.y2 = {distr: 1};
    }
    const shade = (u) => {
      const ctx = u.ctx;
      ctx.save();
      ctx.fillStyle = SHADE;
      for (const s of c.shades) {
        const a = u.valToPos(s.from, 'x', true);
        const b = u.valToPos(s.to, 'x', true);
        const left = Math.max(Math.min(a, b), u.bbox.left);
        const right = Math.min(Math.max(a, b), u.bbox.left + u.bbox.width);
        if (right > left) ctx.fillRect(left, u.bbox.top, right - left, u.bbox.height);
      }
      ctx.restore();
    };
    const width = Math.max(480, Math.min(1100, document.documentElement.clientWidth - 48));
    // By label: a static legend has no row for x, so rows and series do not share indices.
    const hideEdges = (u) => {
      const names = new Set(hidden.map((i) => series[i].label));
      for (const row of u.root.querySelectorAll('.u-legend .u-series')) {
        if (names.has(row.textContent.trim())) row.style.display = 'none';
      }
    };
    // A static legend: names only (no "--" values without a cursor), the envelopes' edges left out.
    const plot = new uPlot({width: width, height: 360, series: series, bands: bands, axes: axes, scales: scales,
                            legend: {live: false}, hooks: {drawClear: [shade], ready: [hideEdges]}}, data, box);
    if (c.shades.length) {
      const list = c.shades.map((s) => s.label + ': [' + rounded(s.from) + ', ' + rounded(s.to) + ']').join('; ');
      box.appendChild(el('p', {class: 'shades'}, 'Shaded: ' + list));
    }
    if (c.caption) box.appendChild(el('p', {class: 'caption'}, c.caption));
    return {id: c.id, colors: colors, plot: plot};
  }

  function lookup(object, path) {
    let v = object;
    for (const part of path.replace(/\[(\d+)\]/g, '.$1').split('.')) v = v === null || v === undefined ? v : v[part];
    return v;
  }

  // The card at the top: each result rounded to its uncertainty with its +-, or with its interval; the warnings.
  function summaryCard(summary, result) {
    const card = el('section', {class: 'summary', id: 'summary'});
    const list = el('dl');
    for (const item of summary.items) {
      const v = lookup(result, item.key);
      const dd = el('dd');
      const unit = item.unit ? ' ' + item.unit : '';
      if (typeof v !== 'number') {
        dd.appendChild(el('span', {'data-summary-key': item.key}, show(v)));
      } else if (item.sd_key) {
        const r = toUncertainty(v, lookup(result, item.sd_key));
        if (typeof r === 'string') {
          dd.appendChild(el('span', {'data-summary-key': item.key}, r));
        } else {
          dd.appendChild(el('span', {'data-summary-key': item.key}, r.value));
          dd.appendChild(document.createTextNode(' \u00b1 '));
          dd.appendChild(el('span', {'data-summary-key': item.sd_key}, r.u));
        }
      } else if (item.lower_key) {
        const lo = lookup(result, item.lower_key);
        const hi = lookup(result, item.upper_key);
        const r = toUncertainty(v, Math.abs(hi - lo) / 2);
        const text = (x) => (typeof r === 'string' ? rounded(x) : toUncertainty(x, Math.abs(hi - lo) / 2).value);
        dd.appendChild(el('span', {'data-summary-key': item.key}, text(v)));
        dd.appendChild(document.createTextNode(' ['));
        dd.appendChild(el('span', {'data-summary-key': item.lower_key}, text(lo)));
        dd.appendChild(document.createTextNode(', '));
        dd.appendChild(el('span', {'data-summary-key': item.upper_key}, text(hi)));
        dd.appendChild(document.createTextNode(']'));
      } else {
        dd.appendChild(el('span', {'data-summary-key': item.key}, rounded(v)));
      }
      dd.appendChild(document.createTextNode(unit));
      list.appendChild(el('dt', {}, item.label));
      list.appendChild(dd);
    }
    card.appendChild(list);
    for (const w of summary.warnings) card.appendChild(el('p', {class: 'warning'}, '\u26a0 ' + w));
    return card;
  }

  const report = JSON.parse(document.getElementById('foglab-data').textContent);
  const root = document.getElementById('report');
  root.textContent = '';
  const head = el('header');
  head.appendChild(el('h1', {}, report.title));
  const meta = el('p', {class: 'meta'});
  const seed = report.result && report.result.seed !== undefined ? report.result.seed
             : report.config && report.config.noise ? report.config.noise.seed : null;
  meta.appendChild(el('span', {}, 'foglab ' + report.command + ' \u00b7 version '));
  meta.appendChild(el('span', {id: 'foglab-version'}, report.version));
  meta.appendChild(el('span', {}, ' \u00b7 seed '));
  meta.appendChild(el('span', {id: 'foglab-seed'}, seed === null ? 'none' : show(seed)));
  head.appendChild(meta);
  root.appendChild(head);
  root.appendChild(summaryCard(report.summary || {items: [], warnings: []}, report.result));
  const charts = el('div', {class: 'charts'});
  root.appendChild(charts);
  const drawn = report.charts.map((c) => chart(c, charts));
  const tables = el('div', {class: 'tables'});
  const boxed = (t) => { const d = el('div'); d.appendChild(t); return d; };
  tables.appendChild(boxed(table('Reported numbers (the --json object)', report.result, true)));
  if (report.config !== null) tables.appendChild(boxed(table('Configuration', report.config, false)));
  const folded = el('details', {class: 'all-numbers'});
  folded.appendChild(el('summary', {}, 'Every reported number and the configuration'));
  folded.appendChild(tables);
  root.appendChild(folded);
  // Printing unfolds it: the PDF holds every number.
  window.addEventListener('beforeprint', () => { folded.open = true; });
  window.foglabReport = {ready: true, charts: drawn.map((d) => ({id: d.id, colors: d.colors}))};
})();
