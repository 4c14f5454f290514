// results.js without a browser: summary.json files are checked, and a real report's summary
// (the tiny plan run by the native CLI) becomes one chart series per method with its band.

import assert from 'node:assert/strict';
import test from 'node:test';
import { curveSeries, methodLabel, parseSummary, settingLabel, SUMMARY_FORMAT } from '../results.js';
import { tinyReportSummary } from './report_fixture.mjs';

test('files that are not report summaries are refused with a reason', () => {
  assert.match(parseSummary('{').message, /^not JSON: /);
  assert.equal(parseSummary('{"format": "other"}').message, `not an lnslab report summary (format "other", expected "${SUMMARY_FORMAT}")`);
  assert.equal(parseSummary(`{"format": "${SUMMARY_FORMAT}"}`).message, 'the summary has no tables or settings');
  assert.equal(parseSummary(`{"format": "${SUMMARY_FORMAT}", "settings": [], "tables": [{"title": "t", "settings": [0]}]}`).message,
    'table "t" names a setting the summary lacks');
});

test('a real report summary gives each method its mean curve and min-max band', () => {
  const parsed = parseSummary(tinyReportSummary());
  assert.equal(parsed.ok, true, parsed.message);
  const { summary } = parsed;
  assert.equal(summary.lns_cells, 6);
  assert.equal(summary.runs, 6);
  assert.equal(summary.tables.length, 1);
  assert.equal(summary.tables[0].title, 'initial solver lns2, 30 s');
  assert.deepEqual(summary.tables[0].methods, ['RW', 'RWP']);
  const setting = summary.settings[summary.tables[0].settings[0]];
  assert.equal(settingLabel(setting), 'lnslab-random-32-32-15+100');
  for (const curve of ['time_curve', 'iteration_curve']) {
    const series = curveSeries(setting, curve, (name) => (name === 'RW' ? 'red' : 'blue'));
    assert.deepEqual(series.map((s) => s.label), setting.methods.map(methodLabel));
    assert.deepEqual(series.map((s) => s.color), ['red', 'blue']);
    for (const s of series) {
      assert.ok(s.points.length > 1);
      assert.equal(s.band.length, s.points.length);
      s.band.forEach(([x, low, high], k) => {
        assert.equal(x, s.points[k][0]);
        assert.ok(low <= s.points[k][1] && s.points[k][1] <= high, `mean within the band at ${x}`);
      });
      assert.ok(s.points.at(-1)[1] < s.points[0][1], 'the delay fell');
    }
  }
  const iterations = curveSeries(setting, 'iteration_curve', () => 'x');
  assert.equal(iterations[0].points.at(-1)[0], 300, 'the iteration curve ends at the runs\' 300 iterations');
});
