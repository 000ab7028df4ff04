// foglab's report renderer: reads the page's JSON (report_page.hpp), writes the header (configuration, seed,
// version, every reported number) and draws each chart with uPlot. No drawing of its own but the shaded x-ranges,
// filled in uPlot's drawClear hook. window.foglabReport tells a test what was drawn, in which colours.
(function () {
  'use strict';
  const PALETTE = ['#1f5fbf', '#d0451b', '#2a8c3a', '#8a3ab9', '#b8860b', '#0f8b8d', '#c2185b', '#555555'];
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
    c.series.forEach((s, i) => {
      const color = PALETTE[i % PALETTE.length];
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
      data.push(s.y);
      series.push(opts);
      if (s.min) {
        const edge = (values, name) => {
          data.push(values);
          series.push({label: s.label + ' (' + name + ')', stroke: fade(color, 0.55), width: 1, scale: scale,
                       points: {show: false}});
          return data.length - 1;
        };
        const lo = edge(s.min, s.min_label);
        const hi = edge(s.max, s.max_label);
        bands.push({series: [hi, lo], fill: fade(color, 0.18)});
      }
    });
    const y2 = c.series.some((s) => s.axis === 1);
    const axes = [{label: c.x_label, values: ticks}, {label: c.y_label, values: ticks, size: 70}];
    const scales = {x: {time: false, distr: c.log_x ? 3 : 1}, y: {distr: c.log_y ? 3 : 1}};
    if (y2) {
      axes.push({label: c.y2_label, scale: 'y2', side: 1, grid: {show: false}, values: ticks, size: 70});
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
    const plot = new uPlot({width: width, height: 360, series: series, bands: bands, axes: axes, scales: scales,
                            hooks: {drawClear: [shade]}}, data, box);
    if (c.shades.length) {
      const list = c.shades.map((s) => s.label + ': [' + show(s.from) + ', ' + show(s.to) + ']').join('; ');
      box.appendChild(el('p', {class: 'shades'}, 'Shaded: ' + list));
    }
    if (c.caption) box.appendChild(el('p', {class: 'caption'}, c.caption));
    return {id: c.id, colors: colors, plot: plot};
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
  const charts = el('div', {class: 'charts'});
  root.appendChild(charts);
  const drawn = report.charts.map((c) => chart(c, charts));
  const tables = el('div', {class: 'tables'});
  const boxed = (t) => { const d = el('div'); d.appendChild(t); return d; };
  tables.appendChild(boxed(table('Reported numbers (the --json object)', report.result, true)));
  if (report.config !== null) tables.appendChild(boxed(table('Configuration', report.config, false)));
  root.appendChild(tables);
  window.foglabReport = {ready: true, charts: drawn.map((d) => ({id: d.id, colors: d.colors}))};
})();
