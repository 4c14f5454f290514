// The Compare view: 2-6 configurations (strategy × neighborhood size × replan solver) run on one
// instance from one initial solution, each in its own worker, for the same core-time budget;
// overlaid delay curves and a results table ranked like the paper's (final delay, then AUC).
// The menus and the default rows come from the core's registries and defaults.

import { seriesColor, StepChart } from './charts.js';
import { $ } from './dom.js';
import { setUpControl } from './parameter_control.js';
import { unpackCurve } from './packed.js';
import { SolverClient } from './solver_client.js';

const MIN_ROWS = 2;
const MAX_ROWS = 6;
// Core seconds per run: a page-level choice rather than the core's time-limit default (60 s).
// Every row runs for it, all at once on the machine's few cores, so 10 s keeps a comparison of
// the default rows to about ten seconds of waiting (twenty when run one at a time).
const DEFAULT_BUDGET_S = 10;

// The states of one run, as its table row shows them.
const RunState = Object.freeze({
  WAITING: 'waiting',
  RUNNING: 'running',
  DONE: 'done',
  FAILED: 'failed',
  STOPPED: 'stopped',
});

export class CompareView {
  /** `catalogue` lists what the core offers; `getInstance()` gives the loaded {mapText, scenText,
   * agents, ...} or null; `getBaseConfig()` the solver panel's session configuration, which each
   * row's strategy, M and replan solver override; `getModelConfig(strategy)` the fields a learned
   * strategy needs (its model; null when there is none: `describeMissingModel(strategy)` says so). */
  constructor({ catalogue, getInstance, getBaseConfig, getModelConfig, describeMissingModel, onChange, showError }) {
    Object.assign(this, { catalogue, getInstance, getBaseConfig, getModelConfig, describeMissingModel, onChange, showError });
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
    $('compare-budget').value = DEFAULT_BUDGET_S;
    $('compare-stop').disabled = true;
  }

  /** The core seconds each run gets. */
  budget() {
    return Number($('compare-budget').value);
  }

  /** Sets the core seconds per run (kept when `seconds` is not a positive number). */
  setBudget(seconds) {
    if (seconds > 0) $('compare-budget').value = seconds;
  }

  /** The default rows: the registry's first strategies at the core's default M and replan solver. */
  defaultRows() {
    const neighborhoodSize = Number(this.catalogue.defaultOf('neighborhood-size'));
    const replan = this.catalogue.defaultOf('replan');
    return this.catalogue.entries('strategy').filter((e) => !e.neural)
      .map(({ name }) => ({ strategy: name, neighborhoodSize, replan }));
  }

  /** How a row is named in the chart and table (M only where the strategy does not choose it). */
  label(row) {
    const size = this.catalogue.choosesSize(row.strategy) ? '' : `, M=${row.neighborhoodSize}`;
    return `${row.strategy}${size}, ${row.replan}`;
  }

  /** The configurations, as the URL hash stores them. */
  rows() {
    return this.config;
  }

  /** Sets the configurations: the valid ones of `rows`, topped up to MIN_ROWS with default rows
   * of other strategies (all defaults when `rows` is empty or undefined). */
  setRows(rows) {
    const { catalogue } = this;
    const runnable = (name) => catalogue.entry('strategy', name) && !catalogue.entry('strategy', name).neural;
    const valid = (rows ?? []).filter((r) => runnable(r.strategy) && catalogue.entry('replan', r.replan) && r.neighborhoodSize >= 1);
    this.config = valid.slice(0, MAX_ROWS).map((r) => ({ ...r }));
    const unused = this.defaultRows().filter((d) => !this.config.some((r) => r.strategy === d.strategy));
    while (this.config.length < MIN_ROWS && unused.length > 0) this.config.push(unused.shift());
    this.renderRows();
  }

  renderRows() {
    const { catalogue } = this;
    const body = $('compare-rows').tBodies[0];
    body.replaceChildren();
    this.config.forEach((row, k) => {
      const tr = body.insertRow();
      tr.insertCell().innerHTML = `<span class="swatch" style="background:${seriesColor(k)}"></span>`;
      const strategy = this.menu('strategy', row.strategy, `Strategy of configuration ${k + 1}`);
      const size = document.createElement('input');
      setUpControl(size, catalogue.parameter('neighborhood-size'));
      size.value = row.neighborhoodSize;
      size.setAttribute('aria-label', `Neighborhood size of configuration ${k + 1}`);
      // A strategy that chooses each neighborhood's size leaves M unused.
      const showSizeUse = () => {
        size.disabled = catalogue.choosesSize(row.strategy);
        size.title = size.disabled ? `${row.strategy} chooses M itself` : catalogue.parameter('neighborhood-size').description;
      };
      showSizeUse();
      strategy.onchange = () => {
        row.strategy = strategy.value;
        strategy.title = catalogue.entry('strategy', row.strategy).description;
        showSizeUse();
        this.onChange();
      };
      tr.insertCell().append(strategy);
      size.onchange = () => {
        const { min } = catalogue.parameter('neighborhood-size');
        row.neighborhoodSize = Math.max(min, Math.round(Number(size.value)) || min);
        this.onChange();
      };
      tr.insertCell().append(size);
      const replan = this.menu('replan', row.replan, `Replan solver of configuration ${k + 1}`);
      replan.onchange = () => {
        row.replan = replan.value;
        replan.title = catalogue.entry('replan', row.replan).description;
        this.onChange();
      };
      tr.insertCell().append(replan);
      const remove = document.createElement('button');
      remove.textContent = 'Remove';
      remove.disabled = this.config.length <= MIN_ROWS;
      remove.onclick = () => {
        this.config.splice(k, 1);
        this.renderRows();
      };
      tr.insertCell().append(remove);
    });
    $('compare-add').disabled = this.config.length >= MAX_ROWS;
    this.onChange();
  }

  // A menu of part `part`'s registry entries with `chosen` selected and its description as tooltip.
  menu(part, chosen, ariaLabel) {
    const select = document.createElement('select');
    setUpControl(select, this.catalogue.parameter(part), this.catalogue.entries(part));
    select.value = chosen;
    select.title = this.catalogue.entry(part, chosen).description;
    select.setAttribute('aria-label', ariaLabel);
    return select;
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
      if (run.state === RunState.RUNNING || run.state === RunState.WAITING) run.state = RunState.STOPPED;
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
    const budget = this.budget();
    if (!(budget > 0)) {
      this.showError('The comparison budget must be positive.');
      return;
    }
    const base = this.getBaseConfig();
    const modelFields = [];
    for (const row of this.config) {
      const fields = await this.getModelConfig(row.strategy);
      if (!fields) {
        this.showError(`Comparison: ${this.describeMissingModel(row.strategy)}`);
        return;
      }
      modelFields.push(fields);
    }
    if (generation !== this.generation) return;
    $('compare-run').disabled = true;
    $('compare-stop').disabled = false;
    this.runs = this.config.map((row, k) => ({ row, k, state: RunState.WAITING, curve: [], stats: null, modelFields: modelFields[k] }));
    this.renderResults();
    this.setStatus(`Computing the shared initial solution (${base.init}, seed ${base.seed})…`);
    const initial = new SolverClient();
    this.clients.push(initial);
    // The initial solution does not depend on the strategy, but configure() checks it: use the
    // first row's, with its model.
    const pathsText = await this.initialSolution(initial, instance, { ...base, ...this.runs[0].row, ...this.runs[0].modelFields });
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
    const timeLimitKey = this.catalogue.parameter('time-limit').key;
    const worker = async () => {
      for (let run = queue.shift(); run && generation === this.generation; run = queue.shift()) await this.runOne(run, instance, { ...base, [timeLimitKey]: budget }, pathsText);
    };
    await Promise.all(Array.from({ length: parallel }, worker));
    if (this.runs.every((r) => r.state === RunState.DONE)) {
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
          run.state = RunState.DONE;
          client.terminate();
          this.renderResults();
          resolve();
        },
        onError: (message) => {
          if (run.state !== RunState.RUNNING) return;
          run.state = RunState.FAILED;
          this.showError(`${this.label(run.row)}: ${message}`);
          client.terminate();
          this.renderResults();
          resolve();
        },
      });
      this.clients.push(client);
      run.state = RunState.RUNNING;
      (async () => {
        const steps = [
          ['load', { mapText: instance.mapText, scenText: instance.scenText, agents: instance.agents }],
          ['configure', { config: { ...config, ...run.row, ...run.modelFields } }],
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
      label: this.label(run.row),
      color: seriesColor(run.k),
      points: run.curve.map((p) => [p.coreTimeMs / 1000, p.delay]),
      extendTo: run.stats ? run.stats.coreTimeMs / 1000 : 0,
    })));
    const ranked = [...this.runs].sort((a, b) => {
      if (!a.stats || !b.stats) return (a.stats ? -1 : 1) - (b.stats ? -1 : 1) || a.k - b.k;
      return a.stats.delay - b.stats.delay || a.stats.areaUnderCurve - b.stats.areaUnderCurve;
    });
    const done = this.runs.filter((r) => r.state === RunState.DONE && r.stats);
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
      const final = run.state === RunState.DONE && s;
      tr.insertCell().textContent = final ? String(position + 1) : '';
      tr.insertCell().innerHTML = `<span class="swatch" style="background:${seriesColor(run.k)}"></span> ${this.label(run.row)}`;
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
