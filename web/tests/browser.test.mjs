// The page in headless Chromium: menus and defaults from the core's registries and parameters, a
// strategy's generated options form, load a bundled instance, solve with the arm chart, pause,
// compare two strategies, open a report in the Results view, and report a malformed map. Saves
// screenshots in build/web-test/.
//   LNSLAB_WEB (default build/web)

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';
import { numberIn, openBrowser } from './browser_support.mjs';
import { tinyReportSummary } from './report_fixture.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const web = path.resolve(root, process.env.LNSLAB_WEB ?? 'build/web');
const shots = path.join(root, 'build/web-test');

const { default: createLnslab } = await import(path.join(web, 'lnslab.mjs'));
const lnslab = await createLnslab({ wasmBinary: fs.readFileSync(path.join(web, 'lnslab.wasm')) });
const parameters = new Map(lnslab.parameters().map((p) => [p.name, p]));
const registries = lnslab.registries();

const browser = await openBrowser(web);
const { page } = browser;
test.after(() => browser.close());

async function waitForStatus(pattern, timeout = 15000) {
  await page.waitForFunction((source) => new RegExp(source).test(document.getElementById('status').textContent), pattern.source, { timeout });
}

// A fresh page at `hash` (a hash-only goto would not reload it).
async function openPage(hash = '') {
  await page.goto('about:blank');
  await page.goto(`${browser.url}${hash}`);
  await waitForStatus(/Ready/);
}

// Value and tooltip of every option of the select with id `id`.
function menuOf(id) {
  return page.$$eval(`#${id} option`, (options) => options.map((o) => ({ name: o.value, description: o.title })));
}

test('menus list every registry entry and the controls start at the core defaults', async () => {
  await openPage();
  const entries = (list) => list.map(({ name, description }) => ({ name, description }));
  assert.deepEqual(await menuOf('strategy'), entries(registries.strategies));
  assert.deepEqual(await menuOf('replan'), entries(registries.replanners));
  assert.deepEqual(await menuOf('init'), entries(registries.initialSolvers));
  assert.deepEqual((await menuOf('accept')).map((o) => o.name), parameters.get('accept').choices);
  const controls = { init: 'init', replan: 'replan', strategy: 'strategy', 'neighborhood-size': 'neighborhood-size', accept: 'accept',
    budget: 'time-limit', 'init-time-limit': 'init-time-limit', seed: 'seed' };
  for (const [id, name] of Object.entries(controls)) assert.equal(await page.inputValue(`#${id}`), parameters.get(name).default, id);
  const strategy = registries.strategies.find((e) => e.name === parameters.get('strategy').default);
  assert.equal(await page.textContent('#strategy-about'), strategy.description + (strategy.choosesSize ? ' (chooses M itself)' : ''));
  assert.equal(await page.isHidden('#arms'), true, 'no arm chart before a learning strategy runs');
  const rows = await page.$$eval('#compare-rows tbody tr', (trs) => trs.map((tr) => Array.from(tr.querySelectorAll('select, input'), (c) => c.value)));
  const m = parameters.get('neighborhood-size').default;
  assert.deepEqual(rows, registries.strategies.slice(0, 2).map((e) => [e.name, m, parameters.get('replan').default]));
});

test('a strategy with options gets a form for them, carried into the link and the native command', async () => {
  const adaptive = registries.strategies.find((e) => e.name === 'adaptive');
  assert.deepEqual(adaptive.options.slice(0, 2), ['adaptive-reaction', 'adaptive-decay']);
  await page.selectOption('#strategy', 'adaptive');
  // The form also holds the replan solver's options; these are the strategy's.
  const shown = (await page.$$eval('#part-options input, #part-options select', (cs) =>
    cs.map((c) => ({ name: c.name, value: c.value, min: c.type === 'number' ? c.min : null, max: c.type === 'number' ? c.max : null }))))
    .filter((c) => adaptive.options.includes(c.name));
  assert.deepEqual(shown, adaptive.options.map((name) => {
    const p = parameters.get(name);
    const numeric = p.type === 'integer' || p.type === 'real';
    return { name, value: p.default, min: numeric ? String(p.min) : null, max: numeric ? String(p.max) : null };
  }));
  assert.equal(await page.isVisible('#neighborhood-size'), !adaptive.choosesSize);
  assert.doesNotMatch(await page.textContent('#native-command'), /--adaptive-/, 'options at their defaults are left out');
  await page.fill(`#option-${adaptive.options[0]}`, '0.05');
  await page.dispatchEvent(`#option-${adaptive.options[0]}`, 'change');
  assert.match(await page.textContent('#native-command'), new RegExp(`--strategy adaptive .*--${adaptive.options[0]} 0\\.05$`));
  assert.match(await page.evaluate(() => location.hash), new RegExp(`&opt\\.${adaptive.options[0]}=0\\.05`));
  for (const entry of registries.strategies.filter((e) => !e.neural)) {
    await page.selectOption('#strategy', entry.name);
    const names = await page.$$eval('#part-options input, #part-options select', (cs) => cs.map((c) => c.name));
    assert.deepEqual(names.filter((n) => entry.options.includes(n)), entry.options, entry.name);
    assert.equal(await page.isVisible('#neighborhood-size'), !entry.choosesSize, `M shown unless ${entry.name} chooses it`);
  }
  await page.selectOption('#strategy', parameters.get('strategy').default);
  assert.deepEqual(browser.errors, []);
});

test('loads a bundled instance, solves it live with the arm chart, pauses', async () => {
  await openPage('#map=bundled:lnslab-random-32-32-15&scen=lnslab-random-32-32-15-1.scen&agents=150&seed=0&strategy=adaptive&opt.adaptive-decay=0.02');
  assert.equal(await page.inputValue('#option-adaptive-decay'), '0.02');
  assert.match(await page.textContent('#instance-info'), /150 agents on a 32×32 map/);
  await page.click('#start');
  await waitForStatus(/Searching/);
  const initialDelay = await numberIn(page, '#initial-delay');
  const early = await numberIn(page, '#iterations');
  await page.waitForTimeout(2000);
  const later = await numberIn(page, '#iterations');
  const delay = await numberIn(page, '#delay');
  const arms = await page.$$eval('#arms .arm-bars li', (rows) => rows.map((row) => Number(row.querySelector('.arm-share').textContent.replace(' %', ''))));
  assert.equal(await page.isVisible('#arms'), true);
  assert.equal(arms.length, 3, 'adaptive reports its three arms');
  assert.ok(Math.abs(arms.reduce((a, b) => a + b, 0) - 100) < 0.5, `shares sum to 100 %: ${arms}`);
  assert.match(await page.textContent('#arms .last-arm'), /^Last iteration chose /);
  assert.ok(later > early, `iterations grew: ${early} -> ${later}`);
  assert.ok(later > 100, `iterations after 2 s: ${later}`);
  assert.ok(delay < initialDelay, `delay dropped: ${initialDelay} -> ${delay}`);
  await page.click('#pause');
  await waitForStatus(/Paused/);
  const paused = await numberIn(page, '#iterations');
  await page.waitForTimeout(600);
  assert.equal(await numberIn(page, '#iterations'), paused, 'no iterations while paused');
  await page.click('#step');
  await page.waitForFunction((n) => Number(document.getElementById('iterations').textContent.replace(/,/g, '')) === n + 1, paused);
  assert.match(await page.textContent('#neighborhood'), new RegExp(`^Iteration ${paused + 1}: adaptive|^Iteration ${paused + 1}: `));
  assert.match(await page.textContent('#native-command'), /lnslab solve --map maps\/lnslab-random-32-32-15.map .*--strategy adaptive .*--adaptive-decay 0\.02$/);
  fs.mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: path.join(shots, 'solve.png') });
  assert.deepEqual(browser.errors, []);
});

test('compares two strategies and fills the table', async () => {
  await page.click('#tab-compare');
  await page.fill('#compare-budget', '1');
  await page.click('#compare-run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('compare-status').textContent), null, { timeout: 30000 });
  const rows = await page.$$eval('#compare-results tbody tr', (trs) => trs.map((tr) => Array.from(tr.cells, (td) => td.textContent)));
  assert.equal(rows.length, 2);
  for (const row of rows) {
    assert.equal(row[6], 'done');
    assert.ok(Number(row[2].replace(/,/g, '')) >= 0, `final delay ${row[2]}`);
    assert.ok(Number(row[4].replace(/,/g, '')) > 0, `iterations ${row[4]}`);
  }
  assert.deepEqual(rows.map((r) => r[0]).sort(), ['1', '2']);
  const m = parameters.get('neighborhood-size').default;
  const replan = parameters.get('replan').default;
  assert.deepEqual(rows.map((r) => r[1].trim()).sort(), registries.strategies.slice(0, 2).map((e) => (e.choosesSize ? `${e.name}, ${replan}` : `${e.name}, M=${m}, ${replan}`)).sort());
  await page.screenshot({ path: path.join(shots, 'compare.png') });
  assert.deepEqual(browser.errors, []);
});

test('the Results view opens a report summary and shows its curves and ranked table', async () => {
  await openPage();
  await page.click('#tab-results');
  assert.equal(await page.isHidden('#results-controls'), true, 'no menus before a summary is open');
  await page.setInputFiles('#results-file', [{ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"format": 1}') }]);
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'), /^broken\.json: not an lnslab report summary/);
  await page.click('#error button');
  const text = tinyReportSummary();
  await page.setInputFiles('#results-file', [{ name: 'summary.json', mimeType: 'application/json', buffer: Buffer.from(text) }]);
  await page.waitForSelector('#results-controls:not([hidden])');
  assert.match(await page.textContent('#results-source'), /^summary\.json: 6 of 6 LNS cells done/);
  assert.deepEqual(await page.$$eval('#results-table option', (os) => os.map((o) => o.textContent)), ['initial solver lns2, 30 s']);
  assert.deepEqual(await page.$$eval('#results-setting option', (os) => os.map((o) => o.textContent)), ['lnslab-random-32-32-15+100']);
  const rows = await page.$$eval('#results-rows tbody tr', (trs) => trs.map((tr) => Array.from(tr.cells, (td) => td.textContent.trim())));
  const setting = JSON.parse(text).settings[0];
  const ranked = [...setting.methods].sort((a, b) => a.delay_rank - b.delay_rank || a.auc_rank - b.auc_rank);
  assert.deepEqual(rows.map((r) => [r[0], r[1], r[2], r[7]]), ranked.map((m) => [String(m.delay_rank), m.method, String(m.size), String(m.runs)]));
  assert.deepEqual(rows.map((r) => Number(r[3].replace(/,/g, ''))), ranked.map((m) => Math.round(m.final_delay.mean * 10) / 10));
  assert.equal(await page.$$eval('#results-rows td.first', (tds) => tds.length), 2, 'the best delay and the best AUC');
  await page.screenshot({ path: path.join(shots, 'results.png') });
  assert.deepEqual(browser.errors, []);
});

test('a malformed .map shows the parser error', async () => {
  await page.click('#tab-solve');
  await page.setInputFiles('#open-files', [
    { name: 'broken.map', mimeType: 'text/plain', buffer: Buffer.from('type octile\nheight 2\nwidth 2\nmap\n..\n.x\n') },
  ]);
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'), /map line 6: unknown cell 'x' at column 1/);
  await page.screenshot({ path: path.join(shots, 'error.png') });
  assert.deepEqual(browser.errors, []);
});

test('a learned strategy says it needs a model where none is shipped', async () => {
  const svm = registries.strategies.find((e) => e.name === 'svm');
  assert.equal(svm.learned, true);
  await openPage('#map=bundled:lnslab-random-32-32-15&scen=lnslab-random-32-32-15-1.scen&agents=100&strategy=svm');
  assert.match(await page.textContent('#model-status'), /^No model for this map: open one/);
  await page.click('#start');
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'), /^svm needs a trained model\. No model for this map/);
  assert.doesNotMatch(await page.textContent('#native-command'), /--model/);
  assert.deepEqual(browser.errors, []);
});

test('contextual runs without a prior, and from one opened as its model', async () => {
  const cli = path.resolve(root, process.env.LNSLAB_CLI ?? 'build/native/native/lnslab');
  fs.mkdirSync(shots, { recursive: true });
  const prior = path.join(shots, 'contextual-prior.json');
  execFileSync(cli, ['solve', '--map', path.join(root, 'maps/lnslab-random-32-32-15.map'), '--scen',
    path.join(root, 'maps/lnslab-random-32-32-15-1.scen'), '--agents', '100', '--strategy', 'contextual',
    '--max-iterations', '100', '--save-learned', prior], { stdio: 'ignore' });
  await openPage('#map=bundled:lnslab-random-32-32-15&scen=lnslab-random-32-32-15-1.scen&agents=100&strategy=contextual&budget=1');
  assert.match(await page.textContent('#model-status'), /^No model: it starts from nothing/);
  await page.setInputFiles('#option-model', prior);
  await page.waitForFunction(() => document.getElementById('model-status').textContent === 'Model: contextual-prior.json (opened).');
  await page.click('#start');
  await waitForStatus(/Finished/, 30000);
  assert.ok(await numberIn(page, '#iterations') > 0);
  assert.match(await page.textContent('#native-command'), /--model contextual-prior\.json/);
  assert.deepEqual(browser.errors, []);
});

test('svm solves a benchmark map with its shipped model', async (t) => {
  const manifest = JSON.parse(fs.readFileSync(path.join(web, 'manifest.json'), 'utf8'));
  const model = manifest.models.find((m) => m.strategy === 'svm' && manifest.movingai.some((e) => e.map === m.map));
  if (!model) {
    t.skip('this build has no MovingAI map with a shipped svm model');
    return;
  }
  const entry = manifest.movingai.find((e) => e.map === model.map);
  await openPage(`#map=movingai:${model.map}&scen=${entry.defaultScenario}&agents=${entry.agents}&strategy=svm&budget=3`);
  assert.equal(await page.textContent('#model-status'), `Model: ${model.map}-svm.json, shipped with lnslab for this map.`);
  await page.click('#start');
  await waitForStatus(/Searching|Finished/, 30000);
  await waitForStatus(/Finished/, 30000);
  assert.ok(await numberIn(page, '#iterations') > 0);
  assert.ok(await numberIn(page, '#delay') < await numberIn(page, '#initial-delay'));
  assert.match(await page.textContent('#neighborhood'), /^Iteration \d+: /);
  // Compare it with the first registry strategy: each worker gets the model it needs.
  await page.click('#tab-compare');
  await page.selectOption('#compare-rows tbody tr:nth-child(1) select', 'svm');
  await page.fill('#compare-budget', '1');
  await page.click('#compare-run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('compare-status').textContent), null, { timeout: 60000 });
  const rows = await page.$$eval('#compare-results tbody tr', (trs) => trs.map((tr) => Array.from(tr.cells, (td) => td.textContent)));
  assert.deepEqual(rows.map((r) => r[6]), ['done', 'done']);
  assert.ok(rows.some((r) => /^\s*svm, pp$/.test(r[1])), rows.map((r) => r[1]).join('; '));
  await page.click('#tab-solve');
  assert.deepEqual(browser.errors, []);
});
