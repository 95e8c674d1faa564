// Opens report pages in headless Chromium (playwright-core driving Debian's chromium) and
// checks: a WebGL canvas with something drawn on it, the uPlot plots, that the slider moves
// the replay (time/state text and the rendered image change), that play advances the
// replay, and no console errors or page errors. Saves a screenshot of each page.
//
//   node page_test.mjs --out-dir DIR [--embed-tool EXE] [--html FILE ...]
//                      [--modules DIR/node_modules] [--chromium PATH]
//
// --embed-tool: a program `EXE data.json out.html` (the C++ writeReport()); with it the test
//   writes the two sample data sets (sample_data.mjs: full and --minimal), embeds them and
//   checks both pages. --html: check existing pages as they are.
// Exit codes: 0 pass, 1 fail, 77 skip (no chromium found, or node < 20; the reason is printed).
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const kSkip = 77;
const here = path.dirname(fileURLToPath(import.meta.url));
const argv = process.argv.slice(2);
const opt = (name, def) => { const i = argv.indexOf(name); return i >= 0 && i + 1 < argv.length ? argv[i + 1] : def; };
const opts = (name) => argv.flatMap((a, i) => (a === name && i + 1 < argv.length ? [argv[i + 1]] : []));

const outDir = path.resolve(opt('--out-dir', 'report_page_test'));
const modules = path.resolve(opt('--modules', path.join(here, '..', 'node_modules')));
const embedTool = opt('--embed-tool', null);

// Chromium: --chromium or $RAMO_CHROMIUM, else the Debian paths. Missing => SKIP, never a pass.
// An explicit choice is the only candidate.
const explicit = opt('--chromium', null) || process.env.RAMO_CHROMIUM;
const candidates = explicit ? [explicit] : ['/usr/bin/chromium', '/usr/bin/chromium-browser'];
const chromiumPath = candidates.find((p) => fs.existsSync(p));
if (!chromiumPath) {
  console.log(`SKIP: no Chromium found (tried ${candidates.join(', ')}); install Debian's \`chromium\` package to run the report page test`);
  process.exit(kSkip);
}

// playwright-core 1.65 needs node >= 20 (Debian 12's own nodejs is 18).
if (Number(process.versions.node.split('.')[0]) < 20) {
  console.log(`SKIP: node ${process.versions.node} is too old for playwright-core (needs >= 20)`);
  process.exit(kSkip);
}

const require = createRequire(path.join(modules, 'noop.js'));
const { chromium } = require('playwright-core');

fs.mkdirSync(outDir, { recursive: true });
const pages = opts('--html').map((h) => ({ name: path.basename(h, '.html'), html: path.resolve(h), minimal: false }));
if (embedTool) {
  for (const v of [{ name: 'sample_full', flag: [] }, { name: 'sample_minimal', flag: ['--minimal'] }]) {
    const json = path.join(outDir, `${v.name}.json`);
    const html = path.join(outDir, `${v.name}.html`);
    execFileSync(process.execPath, [path.join(here, '..', 'sample_data.mjs'), json, ...v.flag], { stdio: 'inherit' });
    execFileSync(embedTool, [json, html], { stdio: 'inherit' });
    pages.push({ name: v.name, html, minimal: v.flag.length > 0 });
  }
  // malformed and missing pieces everywhere: must load without an error
  const edge = {
    frames: { t: [0, 0.1], links: [null, [[0, 0, 0], [0, 0, 0.3], null, [0.2, 0, 0.3]]], state: [null, 'X'],
      hand: [null, [1, 'a', 2]], obstacles: [[{ shape: 'box', size: [1] }, { shape: 'torus' }], null], tool_hull: [[[0, 0, 0, -1]], 7] },
    plots: { t: [0, 1, null, 2], s: [null, null], tool: [[1, 2]], chi_lm: [[1, null, 3, 4]], qp_iterations: 'x' },
    scene: { object: { shape: 'cylinder', size: [0.03, 0.1] }, boxes: [{ size: [1, 1, 1] }, null], cloud: [[0, 0], [1, 1, 1]] },
    metrics: { expected_met: false, faults: [{ t: 1, kind: 'bus_off' }] }, expected: { outcome: 'safe_stop' },
  };
  fs.writeFileSync(path.join(outDir, 'edge.json'), JSON.stringify(edge));
  execFileSync(embedTool, [path.join(outDir, 'edge.json'), path.join(outDir, 'edge.html')], { stdio: 'inherit' });
  pages.push({ name: 'edge', html: path.join(outDir, 'edge.html'), edge: true });
}
if (!pages.length) { console.error('page_test: nothing to test (give --embed-tool or --html)'); process.exit(2); }

// Software WebGL: without a GPU Chromium falls back to SwiftShader (ANGLE over Vulkan); since
// Chromium 13x that fallback must be allowed with --enable-unsafe-swiftshader.
const kArgs = ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

const failures = [];
const check = (page, cond, what) => { if (!cond) failures.push(`${page}: ${what}`); console.log(`  ${cond ? 'ok  ' : 'FAIL'} ${what}`); };

const browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args: kArgs });
try {
  for (const p of pages) {
    console.log(`page ${p.name}: ${p.html}`);
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console.error: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
    const external = [];
    page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) external.push(r.url()); });

    await page.goto(pathToFileURL(p.html).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.ramoReport && window.ramoReport.ready, null, { timeout: 20000 });
    const info = await page.evaluate(() => ({ frames: window.ramoReport.frameCount, plots: window.ramoReport.plotCount,
      webgl: !!document.querySelector('#viewer canvas') && !!document.querySelector('#viewer canvas').getContext('webgl2') }));
    if (p.edge) {
      check(p.name, /NOT MET/.test(await page.locator('#verdict').textContent()), 'the header shows NOT MET');
      await page.locator('#slider').focus();
      await page.keyboard.press('End');
      check(p.name, (await page.locator('#state-label').textContent()) === 'X', 'the slider reaches the last frame');
      check(p.name, errors.length === 0, `no console or page errors${errors.length ? ':\n    ' + errors.join('\n    ') : ''}`);
      await page.close();
      continue;
    }
    check(p.name, info.webgl, 'the replay has a WebGL canvas');
    const stats0 = await page.evaluate(() => window.ramoReport.pixelStats());
    check(p.name, stats0.drawn > 0.02 * stats0.total, `the 3D canvas is drawn (${stats0.drawn} of ${stats0.total} pixels differ from the background)`);

    const canvases = await page.locator('#plots .uplot canvas').count();
    const expectPlots = p.minimal ? 8 : 9;
    check(p.name, info.plots === expectPlots && canvases === expectPlots, `${expectPlots} uPlot plots (page: ${info.plots}, canvases: ${canvases})`);
    if (p.name === 'sample_full') {
      check(p.name, (await page.locator('#legend input[data-layer="link_hull"]').count()) === 1, 'the legend lists the link hull');
    }
    const verdict = await page.locator('#verdict').textContent();
    check(p.name, /MET/.test(verdict) && !/NOT MET/.test(verdict), `the header shows the verdict ("${verdict}")`);

    const before = { time: await page.locator('#time-label').textContent(), state: await page.locator('#state-label').textContent() };
    await page.locator('#slider').focus();
    await page.keyboard.press('End');
    const after = { time: await page.locator('#time-label').textContent(), state: await page.locator('#state-label').textContent(),
      frame: await page.evaluate(() => window.ramoReport.frame()) };
    const stats1 = await page.evaluate(() => window.ramoReport.pixelStats());
    check(p.name, after.frame === info.frames - 1, `the slider's End key moves to the last frame (${after.frame + 1}/${info.frames})`);
    check(p.name, before.time !== after.time && before.state !== after.state, `time/state text follow the slider ("${before.time}", ${before.state} -> "${after.time}", ${after.state})`);
    check(p.name, stats1.hash !== stats0.hash, 'the rendered replay changes with the slider');

    await page.keyboard.press('Home');
    await page.locator('#play').click();
    let advanced = true;
    try { await page.waitForFunction(() => window.ramoReport.frame() > 3, null, { timeout: 15000 }); } catch { advanced = false; }
    await page.locator('#play').click(); // pause
    check(p.name, advanced, 'play advances the replay');

    // a mid-run frame for the screenshot (the obstacle and the hand are in view in the full sample)
    await page.evaluate(() => window.ramoReport.setFrame(Math.round(window.ramoReport.frameCount * 0.6)));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const shot = path.join(outDir, `${p.name}.png`);
    await page.screenshot({ path: shot, fullPage: true });
    const shot3d = path.join(outDir, `${p.name}_3d.png`);
    await page.locator('#viewer-wrap').screenshot({ path: shot3d });
    console.log(`  screenshots: ${shot}, ${shot3d}`);

    check(p.name, external.length === 0, `no network requests (${external.join(', ') || 'none'})`);
    check(p.name, errors.length === 0, `no console or page errors${errors.length ? ':\n    ' + errors.join('\n    ') : ''}`);
    await page.close();
  }
} finally {
  await browser.close();
}
if (failures.length) { console.log(`page_test: ${failures.length} check(s) failed`); process.exit(1); }
console.log('page_test: all checks passed');
