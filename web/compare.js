// The Compare view: 2-6 configurations (strategy × neighborhood size × replan solver) run on one
// instance from one initial solution, each in its own worker, for the same core-time budget;
// overlaid delay curves and a results table ranked like the paper's (final delay, then AUC).

import { seriesColor, StepChart } from './charts.js';
import { unpackCurve } from './packed.js';
import { SolverClient } from './solver_client.js';

const $ = (id) => document.getElementById(id);
const MAX_ROWS = 6;
const DEFAULT_ROWS = [
  { strategy: 'random-walk', neighborhoodSize: 8, replan: 'pp' },
  { strategy: 'intersection', neighborhoodSize: 8, replan: 'pp' },
];

function label(row) {
  return `${row.strategy}, M=${row.neighborhoodSize}, ${row.replan}`;
}

export class CompareView {
  /** `getInstance()` gives the loaded {mapText, scenText, agents, ...} or null; `getBaseConfig()`
   * the solver panel's session configuration; `getOptions()` the option names. */
  constructor({ getInstance, getBaseConfig, getOptions, onChange, showError }) {
    Object.assign(this, { getInstance, getBaseConfig, getOptions, onChange, showError });
    this.config = [];
    this.runs = [];
    this.clients = [];
    this.generation = 0;  // bumped by stop(), so queued runs of a stopped comparison never start
    this.chart = new StepChart($('chart-compare'), { xLabel: 'core time (s)', yLabel: 'delay' });
    $('compare-add').onclick = () => {
      if (this.config.length >= MAX_ROWS) return;
      this.config.push({ ...this.config.at(-1) });
      this.renderRows();
    };
    $('compare-run').onclick = () => this.run();
    $('compare-stop').onclick = () => this.stop('Stopped.');
    $('compare-budget').onchange = () => this.onChange();
    $('compare-stop').disabled = true;
  }

  /** The configurations, as the URL hash stores them. */
  rows() {
    return this.config;
  }

  /** Sets the configurations (the defaults when `rows` is empty or undefined). */
  setRows(rows) {
    const names = this.getOptions();
    const valid = (rows ?? []).filter((r) => names.strategies.includes(r.strategy) && names.replanners.includes(r.replan) && r.neighborhoodSize >= 1);
    this.config = (valid.length >= 1 ? valid : DEFAULT_ROWS).slice(0, MAX_ROWS).map((r) => ({ ...r }));
    if (this.config.length === 1) this.config.push({ ...DEFAULT_ROWS[1] });
    this.renderRows();
  }

  renderRows() {
    const names = this.getOptions();
    const body = $('compare-rows').tBodies[0];
    body.replaceChildren();
    this.config.forEach((row, k) => {
      const tr = body.insertRow();
      tr.insertCell().innerHTML = `<span class="swatch" style="background:${seriesColor(k)}"></span>`;
      const strategy = document.createElement('select');
      strategy.setAttribute('aria-label', `Strategy of configuration ${k + 1}`);
      strategy.append(...names.strategies.map((n) => new Option(n, n, false, n === row.strategy)));
      strategy.onchange = () => {
        row.strategy = strategy.value;
        this.onChange();
      };
      tr.insertCell().append(strategy);
      const size = document.createElement('input');
      size.type = 'number';
      size.min = 1;
      size.value = row.neighborhoodSize;
      size.setAttribute('aria-label', `Neighborhood size of configuration ${k + 1}`);
      size.onchange = () => {
        row.neighborhoodSize = Math.max(1, Math.round(Number(size.value)) || 1);
        this.onChange();
      };
      tr.insertCell().append(size);
      const replan = document.createElement('select');
      replan.setAttribute('aria-label', `Replan solver of configuration ${k + 1}`);
      replan.append(...names.replanners.map((n) => new Option(n, n, false, n === row.replan)));
      replan.onchange = () => {
        row.replan = replan.value;
        this.onChange();
      };
      tr.insertCell().append(replan);
      const remove = document.createElement('button');
      remove.textContent = 'Remove';
      remove.disabled = this.config.length <= 2;
      remove.onclick = () => {
        this.config.splice(k, 1);
        this.renderRows();
      };
      tr.insertCell().append(remove);
    });
    $('compare-add').disabled = this.config.length >= MAX_ROWS;
    this.onChange();
  }

  setStatus(text) {
    $('compare-status').textContent = text;
  }

  /** Ends every worker of the comparison. */
  stop(message) {
    this.generation += 1;
    for (const client of this.clients) client.terminate();
    this.clients = [];
    for (const run of this.runs) {
      if (run.state === 'running' || run.state === 'waiting') run.state = 'stopped';
      run.settle?.();
    }
    $('compare-run').disabled = false;
    $('compare-stop').disabled = true;
    if (message) this.setStatus(message);
    this.renderResults();
  }

  async run() {
    const instance = this.getInstance();
    if (!instance) {
      this.showError('Load an instance before comparing.');
      return;
    }
    this.stop();
    const generation = this.generation;
    const budget = Number($('compare-budget').value);
    if (!(budget > 0)) {
      this.showError('The comparison budget must be positive.');
      return;
    }
    $('compare-run').disabled = true;
    $('compare-stop').disabled = false;
    const base = this.getBaseConfig();
    this.runs = this.config.map((row, k) => ({ row, k, state: 'waiting', curve: [], stats: null }));
    this.renderResults();
    this.setStatus(`Computing the shared initial solution (${base.init}, seed ${base.seed})…`);
    const initial = new SolverClient();
    this.clients.push(initial);
    const pathsText = await this.initialSolution(initial, instance, base);
    initial.terminate();
    if (generation !== this.generation) return;
    if (pathsText === null) {
      this.stop();
      return;
    }
    const parallel = $('compare-sequential').checked ? 1 : this.runs.length;
    this.setStatus(`Running ${this.runs.length} configurations for ${budget} core s each` +
      (parallel === 1 ? ', one at a time…' : ` in ${this.runs.length} workers at once…`));
    const queue = [...this.runs];
    const worker = async () => {
      for (let run = queue.shift(); run && generation === this.generation; run = queue.shift()) await this.runOne(run, instance, { ...base, timeLimit: budget }, pathsText);
    };
    await Promise.all(Array.from({ length: parallel }, worker));
    if (this.runs.every((r) => r.state === 'done')) {
      this.setStatus(`Done: ${this.runs.length} configurations, ${budget} core s each, from one initial solution.`);
      $('compare-run').disabled = false;
      $('compare-stop').disabled = true;
    }
  }

  async initialSolution(client, instance, base) {
    const loaded = await client.request('load', { mapText: instance.mapText, scenText: instance.scenText, agents: instance.agents });
    if (!loaded.ok) return this.failed(loaded.message);
    const configured = await client.request('configure', { config: base });
    if (!configured.ok) return this.failed(configured.message);
    const started = await client.request('start');
    if (!started.ok) return this.failed(`no initial solution: ${started.message}`);
    const exported = await client.request('exportPaths');
    return exported.ok ? exported.text : this.failed(exported.message);
  }

  failed(message) {
    this.showError(`Comparison: ${message}`);
    this.setStatus('Comparison failed.');
    return null;
  }

  runOne(run, instance, config, pathsText) {
    return new Promise((resolve) => {
      run.settle = resolve;
      const client = new SolverClient({
        onProgress: (message) => {
          run.curve.push(...unpackCurve(message.curve));
          run.stats = message.stats;
          this.renderLater();
        },
        onFinished: ({ stats }) => {
          run.stats = stats;
          run.state = 'done';
          client.terminate();
          this.renderResults();
          resolve();
        },
        onError: (message) => {
          if (run.state !== 'running') return;
          run.state = 'failed';
          this.showError(`${label(run.row)}: ${message}`);
          client.terminate();
          this.renderResults();
          resolve();
        },
      });
      this.clients.push(client);
      run.state = 'running';
      (async () => {
        const steps = [
          ['load', { mapText: instance.mapText, scenText: instance.scenText, agents: instance.agents }],
          ['configure', { config: { ...config, ...run.row } }],
          ['startFrom', { pathsText }],
          ['run', { pace: 0, countersOnly: true }],
        ];
        for (const [type, fields] of steps) {
          const reply = await client.request(type, fields);
          if (!reply.ok) {
            client.onError(reply.message);
            return;
          }
        }
      })();
    });
  }

  renderLater() {
    if (this.renderQueued) return;
    this.renderQueued = true;
    setTimeout(() => {
      this.renderQueued = false;
      this.renderResults();
    }, 200);
  }

  renderResults() {
    this.chart.setSeries(this.runs.map((run) => ({
      label: label(run.row),
      color: seriesColor(run.k),
      points: run.curve.map((p) => [p.coreTimeMs / 1000, p.delay]),
      extendTo: run.stats ? run.stats.coreTimeMs / 1000 : 0,
    })));
    const ranked = [...this.runs].sort((a, b) => {
      if (!a.stats || !b.stats) return (a.stats ? -1 : 1) - (b.stats ? -1 : 1) || a.k - b.k;
      return a.stats.delay - b.stats.delay || a.stats.areaUnderCurve - b.stats.areaUnderCurve;
    });
    const done = this.runs.filter((r) => r.state === 'done' && r.stats);
    const place = (key, value) => {
      const sorted = [...new Set(done.map((r) => r.stats[key]))].sort((x, y) => x - y);
      const index = sorted.indexOf(value);
      return index === 0 ? 'first' : index === 1 ? 'second' : '';
    };
    const body = $('compare-results').tBodies[0];
    body.replaceChildren();
    ranked.forEach((run, position) => {
      const tr = body.insertRow();
      const s = run.stats;
      const final = run.state === 'done' && s;
      tr.insertCell().textContent = final ? String(position + 1) : '';
      tr.insertCell().innerHTML = `<span class="swatch" style="background:${seriesColor(run.k)}"></span> ${label(run.row)}`;
      const cells = [
        [s ? s.delay.toLocaleString('en') : '–', final ? place('delay', s.delay) : ''],
        [s ? (s.areaUnderCurve / 1e4).toPrecision(4) : '–', final ? place('areaUnderCurve', s.areaUnderCurve) : ''],
        [s ? s.iterations.toLocaleString('en') : '–', ''],
        [s ? Math.round(s.iterationsPerSecond).toLocaleString('en') : '–', ''],
      ];
      for (const [text, rank] of cells) {
        const td = tr.insertCell();
        td.className = `number ${rank}`;
        td.textContent = text;
      }
      tr.insertCell().textContent = run.state;
    });
  }
}
