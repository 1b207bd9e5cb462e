// Opens a report.html in headless Chromium (Debian's chromium, driven by
// playwright-core from web/package-lock.json) and checks what a reader sees:
//   - no console error, no page error, no request other than the file itself;
//   - every plot drew its data: a data count > 0 and coloured pixels on its
//     canvas (axes and grid are grey: only series are coloured);
//   - every equation rendered as MathML (boxes with a size, no <merror>, no
//     text left unparsed as <ms>);
//   - the comparison table has the expected rows, the sweep scatter one mark per sample.
// usage: node browser_check.cjs REPORT.html SCREENSHOT.png '{"rows": N, "marks": M, "plots": K}'
// env: NHGEN_PLAYWRIGHT (the playwright-core folder), NHGEN_CHROMIUM (default /usr/bin/chromium)
'use strict';
const path = require('path');
const { chromium } = require(process.env.NHGEN_PLAYWRIGHT || 'playwright-core');

const [file, shot, expectText] = process.argv.slice(2);
const expect = JSON.parse(expectText || '{}');
const failures = [];
const fail = (m) => failures.push(m);

(async () => {
  const browser = await chromium.launch({
    executablePath: process.env.NHGEN_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const url = 'file://' + path.resolve(file);
    page.on('console', (m) => { if (m.type() === 'error') fail('console error: ' + m.text()); });
    page.on('pageerror', (e) => fail('page error: ' + e.message));
    page.on('request', (r) => { if (r.url() !== url) fail('network request: ' + r.url()); });
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.nhgenReport && window.nhgenReport.done, null, { timeout: 30000 });
    const seen = await page.evaluate(() => {
      const coloured = (canvas) => {
        const ctx = canvas.getContext('2d');
        const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
        let n = 0;
        for (let i = 0; i < data.length; i += 4) {
          const r = data[i], g = data[i + 1], b = data[i + 2], a = data[i + 3];
          if (a > 128 && Math.max(r, g, b) - Math.min(r, g, b) > 60) ++n;
        }
        return n;
      };
      const plots = window.nhgenReport.plots.map((p) => ({ id: p.id, kind: p.kind, points: p.points, marks: p.marks,
                                                           pixels: coloured(p.canvas) }));
      // closed <details> hide their equations: open them all to measure
      document.querySelectorAll('details').forEach((d) => { d.open = true; });
      const maths = [...document.querySelectorAll('math')];
      const unsized = maths.filter((m) => { const r = m.getBoundingClientRect(); return !(r.width > 0 && r.height > 0); }).length;
      const rows = document.querySelectorAll('#comparison-table tbody tr').length;
      const best = document.querySelectorAll('#comparison-table td.best').length;
      return { plots, maths: maths.length, unsized, merror: document.querySelectorAll('merror').length,
               unparsed: document.querySelectorAll('math ms').length, rows, best, errors: window.nhgenReport.errors };
    });
    for (const e of seen.errors) fail('report error: ' + e);
    for (const p of seen.plots) {
      if (!(p.points > 0)) fail(`plot ${p.id}: no data`);
      if (p.pixels < 20) fail(`plot ${p.id}: nothing coloured drawn (${p.pixels} pixels)`);
    }
    if (expect.plots !== undefined && seen.plots.length < expect.plots)
      fail(`${seen.plots.length} plots, expected at least ${expect.plots}`);
    if (seen.maths === 0) fail('no equation in the page');
    if (seen.unsized) fail(`${seen.unsized} of ${seen.maths} equations have no size (MathML not rendered)`);
    if (seen.merror) fail(`${seen.merror} <merror> nodes`);
    if (seen.unparsed) fail(`${seen.unparsed} expressions left as text (<ms>)`);
    if (expect.rows !== undefined) {
      if (seen.rows !== expect.rows) fail(`comparison table: ${seen.rows} rows, expected ${expect.rows}`);
      if (expect.rows > 1 && seen.best === 0) fail('comparison table: no best value marked');
    }
    if (expect.marks !== undefined) {
      const sc = seen.plots.filter((p) => p.kind === 'scatter');
      if (sc.length === 0) fail('no sweep scatter');
      for (const p of sc) if (p.marks !== expect.marks) fail(`scatter ${p.id}: ${p.marks} marks, expected ${expect.marks}`);
    }
    if (shot) await page.screenshot({ path: shot, fullPage: true });
    console.log(`${path.basename(file)}: ${seen.plots.length} plots, ${seen.maths} equations, ${seen.rows} comparison rows` +
                (expect.marks !== undefined ? `, ${expect.marks} scatter marks` : ''));
  } finally {
    await browser.close();
  }
  if (failures.length) {
    for (const f of failures) console.error('FAIL ' + f);
    process.exit(1);
  }
})().catch((e) => { console.error('FAIL ' + e.stack); process.exit(1); });
