// The Results view: opens the summary.json that `lnslab report` writes and draws what the
// report's figures show for one setting (an initial solver, time limit, map and agent count):
// delay over core time and over iterations, each method at its best neighborhood size, the mean
// over scenarios as a line with the min-max band shaded; and that setting's table row by row,
// ranked like the paper (final delay, then AUC; first and second highlighted). Nothing is
// computed here that the report did not compute.

import { seriesColor, StepChart } from './charts.js';
import { $, setText } from './dom.js';

/** The summary format this view reads (summary.json's "format"). */
export const SUMMARY_FORMAT = 'lnslab-report-1';

/** Reads summary.json text: {ok: true, summary} or {ok: false, message}. */
export function parseSummary(text) {
  let summary;
  try {
    summary = JSON.parse(text);
  } catch (error) {
    return { ok: false, message: `not JSON: ${error.message}` };
  }
  if (summary?.format !== SUMMARY_FORMAT) {
    return { ok: false, message: `not an lnslab report summary (format "${summary?.format}", expected "${SUMMARY_FORMAT}")` };
  }
  if (!Array.isArray(summary.tables) || !Array.isArray(summary.settings)) return { ok: false, message: 'the summary has no tables or settings' };
  for (const table of summary.tables) {
    if (!Array.isArray(table.settings) || table.settings.some((i) => !summary.settings[i])) {
      return { ok: false, message: `table "${table.title}" names a setting the summary lacks` };
    }
  }
  return { ok: true, summary };
}

/** How a setting is named in the menu: "den520d+700". */
export function settingLabel(setting) {
  return `${setting.map}+${setting.agents}`;
}

/** How a method at its size is named: "RW (M=8)" ("own" when the strategy chooses sizes). */
export function methodLabel(method) {
  return `${method.method} (M=${method.size ?? 'own'})`;
}

/** The chart series of a setting's methods over `curve` ("time_curve" or "iteration_curve"):
 * the mean as points and the min-max band, coloured by `colorOf(method name)`. */
export function curveSeries(setting, curve, colorOf) {
  return setting.methods
    .filter((m) => m[curve]?.x?.length > 0)
    .map((m) => {
      const { x, mean, min, max } = m[curve];
      return {
        label: methodLabel(m),
        color: colorOf(m.method),
        points: x.map((value, k) => [value, mean[k]]),
        band: x.map((value, k) => [value, min[k], max[k]]),
      };
    });
}

function rankClass(rank) {
  return rank === 1 ? 'first' : rank === 2 ? 'second' : '';
}

function formatNumber(x, digits = 1) {
  if (x === null || x === undefined) return '–';
  if (x !== 0 && Math.abs(x) < 1) return x.toPrecision(3);
  return x.toLocaleString('en-US', { minimumFractionDigits: digits, maximumFractionDigits: digits });
}

export class ResultsView {
  /** Wires the view's file input and menus; `showError` reports a file that is not a summary. */
  constructor({ showError }) {
    this.showError = showError;
    this.summary = null;
    this.timeChart = new StepChart($('chart-results-time'), { xLabel: 'core time (s)', yLabel: 'delay' });
    this.iterationChart = new StepChart($('chart-results-iteration'), { xLabel: 'iteration', yLabel: 'delay' });
    $('results-file').onchange = async (event) => {
      const [file] = event.target.files;
      if (file) this.open(file.name, await file.text());
      event.target.value = '';
    };
    $('results-table').onchange = () => this.showTable();
    $('results-setting').onchange = () => this.showSetting();
  }

  /** Shows the summary in `text` (from file `name`), or reports why it cannot. */
  open(name, text) {
    const parsed = parseSummary(text);
    if (!parsed.ok) {
      this.showError(`${name}: ${parsed.message}`);
      return false;
    }
    this.summary = parsed.summary;
    const { summary } = this;
    setText('results-source', `${name}: ${summary.runs} of ${summary.lns_cells} LNS cells done (database ${summary.source}).`);
    const tables = $('results-table');
    tables.replaceChildren(...summary.tables.map((t, k) => new Option(t.title, String(k))));
    $('results-controls').hidden = summary.tables.length === 0;
    if (summary.tables.length === 0) setText('results-source', `${name}: no LNS cell is done yet.`);
    this.showTable();
    return true;
  }

  table() {
    return this.summary?.tables[Number($('results-table').value)];
  }

  setting() {
    return this.summary?.settings[Number($('results-setting').value)];
  }

  showTable() {
    const table = this.table();
    if (!table) return;
    $('results-setting').replaceChildren(...table.settings.map((i) => new Option(settingLabel(this.summary.settings[i]), String(i))));
    this.showSetting();
  }

  showSetting() {
    const table = this.table();
    const setting = this.setting();
    if (!table || !setting) return;
    // A method keeps its colour across the table's maps.
    const colorOf = (name) => seriesColor(Math.max(0, table.methods.indexOf(name)));
    this.timeChart.setSeries(curveSeries(setting, 'time_curve', colorOf));
    this.iterationChart.setSeries(curveSeries(setting, 'iteration_curve', colorOf));
    const body = $('results-rows').tBodies[0];
    body.replaceChildren();
    const methods = [...setting.methods].sort((a, b) => a.delay_rank - b.delay_rank || a.auc_rank - b.auc_rank);
    for (const m of methods) {
      const tr = body.insertRow();
      const cell = (text, className = '') => {
        const td = tr.insertCell();
        td.textContent = text;
        td.className = className;
        return td;
      };
      cell(String(m.delay_rank));
      const name = tr.insertCell();
      name.innerHTML = `<span class="swatch" style="background:${colorOf(m.method)}"></span> `;
      name.append(m.method);
      cell(String(m.size ?? 'own'), 'number');
      cell(formatNumber(m.final_delay.mean), `number ${rankClass(m.delay_rank)}`);
      cell(`${formatNumber(m.final_delay.min)} – ${formatNumber(m.final_delay.max)}`, 'number');
      cell(formatNumber(m.auc_1e4), `number ${rankClass(m.auc_rank)}`);
      cell(formatNumber(m.iterations, 0), 'number');
      cell(String(m.runs), 'number');
      cell(m.worst.size === m.size ? '–' : `${formatNumber(m.worst.final_delay.mean)} (M=${m.worst.size ?? 'own'})`, 'number');
    }
    setText('results-setting-info', `${settingLabel(setting)}, initial solver ${setting.initial}, ${setting.time_limit_s} s` +
      (setting.level ? `, ${setting.level} agent count` : '') + ': means over scenarios; shaded: min to max.');
  }
}
