// nhgen report.html: draws the plots and the comparison table from the data
// nhgen wrote into the page (#nhgen-data), with uPlot (inlined before this
// script). Nothing is fetched. window.nhgenReport lists what was drawn, for
// the browser test (tests/report/browser_check.cjs) and for curious readers.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('nhgen-data').textContent);
  const report = (window.nhgenReport = { plots: [], errors: [] });
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf',
                   '#7f7f7f', '#bcbd22'];
  const outcomeColour = { converged: '#2ca02c', not_settled: '#ff7f0e', left_domain: '#d62728',
                          nonfinite_state: '#9467bd', nonfinite_input: '#8c564b', reference_lost: '#e377c2',
                          integrator_failure: '#7f7f7f' };
  const units = data.units || {};
  const withUnit = (name) => (units[name] ? name + ' [' + units[name] + ']' : name);
  const timeLabel = withUnit('t') === 't' ? 't [s]' : withUnit('t');
  const fmt = (v) => (v == null ? '—' : Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0)
                                            ? v.toExponential(3) : +v.toPrecision(5) + '');

  function widthOf(el) { return Math.max(320, Math.min(1100, (el.clientWidth || 800) - 8)); }

  // Plots follow their container's width: a resized window, and printing (a page is narrower than a screen).
  const sized = [];  // [uPlot, parent element, widest width]
  function fit(u, parent, widest) { sized.push([u, parent, widest]); return u; }
  function refit() {
    for (const [u, parent, widest] of sized) {
      const w = Math.min(widthOf(parent), widest);
      if (Math.abs(w - u.width) > 2) u.setSize({ width: w, height: u.height });
    }
  }
  let pending = 0;
  window.addEventListener('resize', () => { clearTimeout(pending); pending = setTimeout(refit, 150); });
  window.addEventListener('beforeprint', refit);
  if (window.matchMedia) window.matchMedia('print').addEventListener('change', refit);

  function guarded(what, fn) {
    try { fn(); } catch (e) {
      report.errors.push(what + ': ' + e.message);
      console.error('nhgen report: ' + what + ': ' + e.message);
    }
  }

  function panel(parent, title) {
    const box = document.createElement('figure');
    box.className = 'plot';
    const cap = document.createElement('figcaption');
    cap.textContent = title;
    box.appendChild(cap);
    parent.appendChild(box);
    return box;
  }

  function countFinite(arrays) {
    let n = 0;
    for (const a of arrays) for (const v of a) if (v != null && isFinite(v)) ++n;
    return n;
  }

  // Vertical lines where the controller changed mode, labelled with the new mode.
  function modeMarks(modes) {
    return {
      hooks: {
        draw: [(u) => {
          if (!modes || !modes.length) return;
          const ctx = u.ctx;
          ctx.save();
          ctx.strokeStyle = '#888';
          ctx.fillStyle = '#555';
          ctx.setLineDash([4, 3]);
          ctx.font = Math.round(10 * devicePixelRatio) + 'px sans-serif';
          for (let i = 0; i < modes.length; ++i) {
            const x = u.valToPos(modes[i].t, 'x', true);
            if (i === 0) {  // the initial mode: named, no line
              ctx.fillText(modes[0].name, x + 3, u.bbox.top + 12 * devicePixelRatio);
              continue;
            }
            if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
            ctx.beginPath();
            ctx.moveTo(x, u.bbox.top);
            ctx.lineTo(x, u.bbox.top + u.bbox.height);
            ctx.stroke();
            ctx.fillText('→ ' + modes[i].name, x + 3, u.bbox.top + 12 * devicePixelRatio);
          }
          ctx.restore();
        }],
      },
    };
  }

  function timePlot(parent, id, title, t, names, series, opts) {
    opts = opts || {};
    const box = panel(parent, title);
    const s = [{ label: timeLabel, value: (u, v) => (v == null ? '—' : v.toFixed(3)) }];
    names.forEach((n, i) => s.push({ label: withUnit(n), stroke: palette[i % palette.length], width: 1.4,
                                     value: (u, v) => fmt(v), dash: opts.dash && opts.dash[i] ? [5, 4] : undefined }));
    const u = new uPlot({
      width: widthOf(parent), height: opts.height || 230,
      series: s,
      scales: { x: { time: false }, y: opts.log ? { distr: 3 } : {} },
      axes: [{ label: timeLabel }, { label: opts.ylabel || '', size: 60 }],
      cursor: { drag: { x: true, y: false } },
      plugins: [modeMarks(opts.modes)],
    }, [t].concat(series), box);
    fit(u, parent, 1100);
    report.plots.push({ id: id, kind: 'time', title: title, points: countFinite(series), canvas: u.ctx.canvas });
  }

  // The path in the plane, equal scales on both axes, the heading drawn at intervals.
  function planePlot(parent, id, run, plane) {
    const st = run.states;
    const xs = st.series[plane[0]], ys = st.series[plane[1]];
    const hs = plane.length > 2 ? st.series[plane[2]] : null;
    const box = panel(parent, 'Path in the plane (' + st.names[plane[0]] + ', ' + st.names[plane[1]] + '), from the ring to the dot' +
                              (hs ? ', heading ' + st.names[plane[2]] + ' drawn at intervals' : ''));
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    xs.forEach((v, i) => {
      if (v == null || ys[i] == null) return;
      x0 = Math.min(x0, v); x1 = Math.max(x1, v); y0 = Math.min(y0, ys[i]); y1 = Math.max(y1, ys[i]);
    });
    const w = Math.min(widthOf(parent), 560), h = 420;
    const span = Math.max((x1 - x0) / (w - 80), (y1 - y0) / (h - 70), 1e-9) * 1.1;
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const arrows = {
      hooks: {
        draw: [(u) => {
          const ctx = u.ctx, step = Math.max(1, Math.floor(xs.length / 24));
          ctx.save();
          // the start (a ring) and the end (a dot)
          const ends = [0, xs.length - 1].filter((i) => xs[i] != null && ys[i] != null);
          ends.forEach((i, k) => {
            ctx.beginPath();
            ctx.arc(u.valToPos(xs[i], 'x', true), u.valToPos(ys[i], 'y', true), 5 * devicePixelRatio, 0, 2 * Math.PI);
            ctx.lineWidth = 2 * devicePixelRatio;
            ctx.strokeStyle = ctx.fillStyle = '#2ca02c';
            if (k) ctx.fill(); else ctx.stroke();
          });
          if (!hs) { ctx.restore(); return; }
          ctx.strokeStyle = '#d62728';
          ctx.lineWidth = 1.5 * devicePixelRatio;
          const len = 14 * devicePixelRatio;
          for (let i = 0; i < xs.length; i += step) {
            if (xs[i] == null || ys[i] == null || hs[i] == null) continue;
            const px = u.valToPos(xs[i], 'x', true), py = u.valToPos(ys[i], 'y', true);
            const dx = Math.cos(hs[i]) * len, dy = -Math.sin(hs[i]) * len;
            ctx.beginPath();
            ctx.moveTo(px, py);
            ctx.lineTo(px + dx, py + dy);
            ctx.lineTo(px + dx - 0.35 * dx + 0.25 * dy, py + dy - 0.35 * dy - 0.25 * dx);
            ctx.moveTo(px + dx, py + dy);
            ctx.lineTo(px + dx - 0.35 * dx - 0.25 * dy, py + dy - 0.35 * dy + 0.25 * dx);
            ctx.stroke();
          }
          ctx.restore();
        }],
      },
    };
    const u = new uPlot({
      mode: 2, width: w, height: h,
      scales: { x: { time: false, range: [cx - span * (w - 80) / 2, cx + span * (w - 80) / 2] },
                y: { range: [cy - span * (h - 70) / 2, cy + span * (h - 70) / 2] } },
      series: [{}, { label: 'path', stroke: '#1f77b4', width: 1.6, paths: uPlot.paths.linear(), points: { show: false } }],
      axes: [{ label: withUnit(st.names[plane[0]]) }, { label: withUnit(st.names[plane[1]]), size: 60 }],
      legend: { show: false },
      plugins: [arrows],
    }, [null, [xs, ys]], box);
    report.plots.push({ id: id, kind: 'plane', title: 'path', points: countFinite([xs]), canvas: u.ctx.canvas });
  }

  function drawRun(el, run) {
    const t = run.t;
    if (!t) return;
    const m = run.modes;
    if (run.plane && run.plane.length >= 2) guarded(run.id + ' path', () => planePlot(el, run.id + '-plane', run, run.plane));
    guarded(run.id + ' states', () => timePlot(el, run.id + '-states', 'States', t, run.states.names, run.states.series, { modes: m }));
    if (run.chained)
      guarded(run.id + ' chained', () => timePlot(el, run.id + '-chained', 'Chained states', t, run.chained.names,
                                                  run.chained.series, { modes: m }));
    guarded(run.id + ' inputs', () => timePlot(el, run.id + '-inputs', 'Physical inputs', t, run.inputs.names,
                                               run.inputs.series, { modes: m }));
    if (run.monitors)
      guarded(run.id + ' monitors', () => timePlot(el, run.id + '-monitors', 'Sliding variables, estimates and other signals of the law',
                                                   t, run.monitors.names, run.monitors.series, { modes: m }));
    if (run.norm) {
      const radius = t.map(() => run.radius);
      // below 1e-16 the norm is rounding (and a log axis over hundreds of decades draws nothing)
      const pos = run.norm.map((v) => (v != null && isFinite(v) ? Math.max(v, 1e-16) : null));
      guarded(run.id + ' norm', () => timePlot(el, run.id + '-norm', '|x − target| (log scale) and the success radius', t,
                                               ['|x − target|', 'success radius'], [pos, radius],
                                               { log: true, modes: m, dash: [false, true] }));
    }
  }

  function comparison() {
    const host = document.getElementById('comparison-table');
    if (!host) return;
    const rows = data.comparison;
    const cols = [['method', 'method'], ['ic', 'initial condition'], ['converged', 'converged'], ['reason', 'reason'],
                  ['final_norm', 'final |x|'], ['settling_time', 'settling time'], ['control_effort', 'control effort'],
                  ['max_abs_input', 'max |u|'], ['chattering', 'chattering']];
    const numeric = new Set(['final_norm', 'settling_time', 'control_effort', 'max_abs_input', 'chattering']);
    const best = {};
    for (const k of numeric) {
      let b = Infinity;
      for (const r of rows) if (r.converged && r[k] != null && r[k] < b) b = r[k];
      best[k] = b;
    }
    const table = document.createElement('table');
    table.className = 'comparison';
    const head = table.createTHead().insertRow();
    const body = table.createTBody();
    let sortKey = null, asc = true;
    function fill() {
      body.innerHTML = '';
      const sorted = rows.slice();
      if (sortKey) sorted.sort((a, b) => {
        const x = a[sortKey], y = b[sortKey];
        if (x == y) return 0;
        if (x == null) return 1;
        if (y == null) return -1;
        return (x < y ? -1 : 1) * (asc ? 1 : -1);
      });
      for (const r of sorted) {
        const tr = body.insertRow();
        for (const [k] of cols) {
          const td = tr.insertCell();
          const v = r[k];
          if (k === 'method') {
            const a = document.createElement('a');
            a.href = '#' + r.run;
            a.textContent = v;
            td.appendChild(a);
          } else td.textContent = k === 'converged' ? (v ? 'yes' : 'no') : numeric.has(k) ? fmt(v) : (v == null ? '' : v);
          if (numeric.has(k) && r.converged && v != null && v === best[k]) td.className = 'best';
          if (k === 'converged' && !v) td.className = 'bad';
        }
      }
    }
    for (const [k, label] of cols) {
      const th = document.createElement('th');
      th.textContent = label;
      th.title = 'sort by ' + label;
      th.addEventListener('click', () => {
        asc = sortKey === k ? !asc : true;
        sortKey = k;
        fill();
      });
      head.appendChild(th);
    }
    fill();
    host.appendChild(table);
  }

  function histogram(parent, id, title, values) {
    const v = values.filter((x) => x != null && isFinite(x));
    if (!v.length) return;
    let lo = Infinity, hi = -Infinity;  // a loop: spreading 10^5 values overflows the call stack
    for (const x of v) { if (x < lo) lo = x; if (x > hi) hi = x; }
    if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
    const bins = Math.max(5, Math.min(40, Math.ceil(Math.sqrt(v.length))));
    const width = (hi - lo) / bins;
    const centres = [], counts = new Array(bins).fill(0);
    for (let i = 0; i < bins; ++i) centres.push(lo + (i + 0.5) * width);
    for (const x of v) counts[Math.min(bins - 1, Math.floor((x - lo) / width))]++;
    const box = panel(parent, title + ' (' + v.length + ' converged runs)');
    const u = new uPlot({
      width: Math.min(widthOf(parent), 540), height: 220,
      scales: { x: { time: false, range: [lo, hi] } },
      series: [{ label: title, value: (u, x) => fmt(x) },
               { label: 'runs', stroke: '#1f77b4', fill: 'rgba(31,119,180,0.35)', paths: uPlot.paths.bars({ size: [0.95, Infinity] }),
                 points: { show: false } }],
      axes: [{ label: title }, { label: 'runs', size: 50 }],
    }, [centres, counts], box);
    fit(u, parent, 540);
    report.plots.push({ id: id, kind: 'histogram', title: title, points: v.length, canvas: u.ctx.canvas });
  }

  // Samples over two chosen axes (states, or what a sweep draws), one mark per sample coloured by outcome; a click
  // names the nearest sample and its outcome.
  function scatter(host, sw) {
    const el = host.querySelector('.scatter'), read = host.querySelector('.readout'), choice = host.querySelector('.axes-choice');
    const names = sw.state_names;
    const axes = sw.axes.slice();
    const selects = [0, 1].map((a) => {
      const s = document.createElement('select');
      names.forEach((n, i) => { const o = document.createElement('option'); o.value = i; o.textContent = n; s.appendChild(o); });
      s.value = axes[a];
      const l = document.createElement('label');
      l.textContent = (a ? ' vertical ' : 'horizontal ');
      l.appendChild(s);
      choice.appendChild(l);
      return s;
    });
    let entry = null, plot = null;
    function draw() {
      if (plot) plot.destroy();
      el.innerHTML = '';
      const xs = sw.x0[axes[0]], ys = sw.x0[axes[1]];
      const shown = sw.total > xs.length ? xs.length + ' of ' + sw.total + ' samples: the first by index' : xs.length + ' samples';
      const box = panel(el, 'Samples (' + shown + '): initial conditions and draws, by outcome');
      const series = [{}];
      const facets = [null];
      sw.outcomes.forEach((o, k) => {
        series.push({ label: o + ' (' + sw.outcome.filter((x) => x === k).length + ')', stroke: outcomeColour[o] || palette[k % 10],
                      fill: outcomeColour[o] || palette[k % 10], paths: () => null, points: { show: false } });
        const px = [], py = [];
        sw.outcome.forEach((x, i) => { if (x === k) { px.push(xs[i]); py.push(ys[i]); } });
        facets.push([px, py]);
      });
      let marks = 0;
      const dots = { hooks: { draw: [(u) => {
        const ctx = u.ctx, r = 2.6 * devicePixelRatio;
        marks = 0;
        ctx.save();
        for (let s = 1; s < facets.length; ++s) {
          ctx.fillStyle = series[s].fill;
          const [px, py] = facets[s];
          for (let i = 0; i < px.length; ++i) {
            ctx.beginPath();
            ctx.arc(u.valToPos(px[i], 'x', true), u.valToPos(py[i], 'y', true), r, 0, 2 * Math.PI);
            ctx.fill();
            ++marks;
          }
        }
        ctx.restore();
        if (entry) entry.marks = marks;
      }] } };
      plot = new uPlot({
        mode: 2, width: Math.min(widthOf(host), 620), height: 440,
        scales: { x: { time: false }, y: {} },
        series: series,
        axes: [{ label: withUnit(names[axes[0]]) }, { label: withUnit(names[axes[1]]), size: 60 }],
        plugins: [dots],
      }, facets, box);
      if (!entry) {
        entry = { id: sw.id + '-scatter', kind: 'scatter', title: 'sweep', points: xs.length, marks: marks, canvas: plot.ctx.canvas };
        report.plots.push(entry);
      }
      entry.marks = marks;
      entry.canvas = plot.ctx.canvas;
      plot.over.addEventListener('click', (ev) => {
        const r = plot.over.getBoundingClientRect();
        const cx = ev.clientX - r.left, cy = ev.clientY - r.top;
        let bestI = -1, bestD = Infinity;
        for (let i = 0; i < xs.length; ++i) {
          const d = Math.hypot(plot.valToPos(xs[i], 'x') - cx, plot.valToPos(ys[i], 'y') - cy);
          if (d < bestD) { bestD = d; bestI = i; }
        }
        if (bestI < 0) return;
        const x0 = names.map((n, j) => n + ' = ' + fmt(sw.x0[j][bestI])).join(', ');
        const o = sw.outcomes[sw.outcome[bestI]];
        read.textContent = 'sample ' + bestI + ': ' + o + (sw.final_norm ? ', final |x| = ' + fmt(sw.final_norm[bestI]) : '') +
                           (sw.t_end ? ' at t = ' + fmt(sw.t_end[bestI]) : '') + '; ' + x0;
      });
    }
    selects.forEach((s, a) => s.addEventListener('change', () => { axes[a] = +s.value; guarded(sw.id + ' scatter', draw); }));
    draw();
  }

  function drawSweep(host, sw) {
    if (!sw.x0) return;
    guarded(sw.id + ' scatter', () => scatter(host, sw));
    for (const el of host.querySelectorAll('.hist')) {
      const of = el.dataset.of;
      if (!sw[of]) continue;
      const conv = sw.outcomes.indexOf('converged');
      const v = sw[of].filter((x, i) => sw.outcome[i] === conv);
      guarded(sw.id + ' ' + of, () => histogram(el, sw.id + '-' + of, of.replace('_', ' '), v));
    }
  }

  for (const el of document.querySelectorAll('.plots[data-run]')) {
    const run = data.runs[+el.dataset.run];
    if (run) guarded('run ' + run.id, () => drawRun(el, run));
  }
  guarded('comparison', comparison);
  for (const el of document.querySelectorAll('.sweep[data-sweep]')) {
    const sw = data.sweeps[+el.dataset.sweep];
    if (sw) drawSweep(el, sw);
  }
  report.done = true;
})();
