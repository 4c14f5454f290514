// The page in headless Chromium: load a bundled instance, solve, pause, compare two strategies,
// and report a malformed map. Saves a screenshot in build/web-test/.
//   LNSLAB_WEB (default build/web)

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';
import { numberIn, openBrowser } from './browser_support.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const web = path.resolve(root, process.env.LNSLAB_WEB ?? 'build/web');
const shots = path.join(root, 'build/web-test');

const browser = await openBrowser(web);
const { page } = browser;
test.after(() => browser.close());

async function waitForStatus(pattern, timeout = 15000) {
  await page.waitForFunction((source) => new RegExp(source).test(document.getElementById('status').textContent), pattern.source, { timeout });
}

test('loads a bundled instance, solves it live, pauses', async () => {
  await page.goto(`${browser.url}#map=bundled:lnslab-random-32-32-15&scen=lnslab-random-32-32-15-1.scen&agents=150&seed=0&strategy=adaptive`);
  await waitForStatus(/Ready/);
  assert.match(await page.textContent('#instance-info'), /150 agents on a 32×32 map/);
  await page.click('#start');
  await waitForStatus(/Searching/);
  const initialDelay = await numberIn(page, '#initial-delay');
  const early = await numberIn(page, '#iterations');
  await page.waitForTimeout(2000);
  const later = await numberIn(page, '#iterations');
  const delay = await numberIn(page, '#delay');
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
  assert.match(await page.textContent('#native-command'), /lnslab solve --map maps\/lnslab-random-32-32-15.map .*--strategy adaptive/);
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
  assert.deepEqual(rows.map((r) => r[1].trim()).sort(), ['intersection, M=8, pp', 'random-walk, M=8, pp']);
  await page.screenshot({ path: path.join(shots, 'compare.png') });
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
