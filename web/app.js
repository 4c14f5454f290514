// The page's state and wiring: instance and solver panels, the solve view (map, animation,
// counters, charts), share and export, keyboard shortcuts. The Compare view lives in compare.js.

import { StepChart } from './charts.js';
import { CompareView } from './compare.js';
import { loadManifest, manifestEntry, readFiles, resolveTexts } from './instances.js';
import { MapView } from './map_view.js';
import { makespan, unpackConflicts, unpackCurve, unpackPaths } from './packed.js';
import { Playback } from './playback.js';
import { copyText, curveCsv, decodeHash, download, encodeHash, nativeCommand } from './share.js';
import { SolverClient } from './solver_client.js';

const $ = (id) => document.getElementById(id);

const app = {
  manifest: { bundled: [], movingai: [] },
  options: null,
  map: null,          // map source (share.js)
  scen: null,         // scenario source
  files: {},          // opened files by kind
  texts: null,        // {mapText, mapFile, scenText, scenFile} of the loaded instance
  instance: null,     // what the worker reports about it
  client: null,
  phase: 'empty',     // empty, loading, loaded, starting, running, paused, finished
  curve: [],
  stats: null,
  inspected: false,   // the shown solution came from an opened paths file and is not searched
};

const mapView = new MapView($('map'));
const playback = new Playback();
const timeChart = new StepChart($('chart-time'), { xLabel: 'core time (s)', yLabel: 'delay' });
const iterationChart = new StepChart($('chart-iteration'), { xLabel: 'iterations', yLabel: 'delay' });

// ---- messages -------------------------------------------------------------------------------

function showError(message) {
  const box = $('error');
  box.textContent = message;
  const close = document.createElement('button');
  close.textContent = 'Dismiss';
  close.onclick = () => {
    box.hidden = true;
  };
  box.append(close);
  box.hidden = false;
}

function clearError() {
  $('error').hidden = true;
}

// Writes only changes: an unchanged write still costs a style recalculation.
function setText(id, text) {
  const element = $(id);
  if (element.textContent !== text) element.textContent = text;
}

function setStatus(text) {
  $('status').textContent = text;
}

window.addEventListener('error', (event) => showError(`Unexpected error: ${event.message}`));
window.addEventListener('unhandledrejection', (event) => {
  event.preventDefault();
  showError(`Unexpected error: ${event.reason?.message ?? event.reason}`);
});

// ---- settings -------------------------------------------------------------------------------

function solverSettings() {
  return {
    init: $('init').value,
    replan: $('replan').value,
    strategy: $('strategy').value,
    neighborhoodSize: Number($('neighborhood-size').value),
    accept: $('accept').value,
    budget: Number($('budget').value),
    initTimeLimit: Number($('init-time-limit').value),
    pace: Number($('pace').value),
  };
}

/** The session configuration for `settings` (the solver panel's by default). */
function sessionConfig(settings = solverSettings(), overrides = {}) {
  return {
    init: settings.init,
    initTimeLimit: settings.initTimeLimit,
    replan: settings.replan,
    strategy: settings.strategy,
    neighborhoodSize: settings.neighborhoodSize,
    accept: settings.accept,
    seed: Number($('seed').value),
    timeLimit: settings.budget,
    ...overrides,
  };
}

function shareState() {
  return {
    map: app.map,
    scen: app.scen,
    agents: Number($('agents').value),
    seed: Number($('seed').value),
    solver: solverSettings(),
    view: currentView(),
    compare: compareView.rows(),
    compareBudget: Number($('compare-budget').value),
  };
}

function updateShare() {
  if (!app.map || !app.scen) return;
  const state = shareState();
  if (app.map.kind !== 'file' && app.scen.kind !== 'file') history.replaceState(null, '', encodeHash(state));
  $('native-command').textContent = nativeCommand({ ...state, map: app.map, scen: app.scen });
}

function fillSelect(select, names, chosen) {
  select.replaceChildren(...names.map((name) => new Option(name, name, false, name === chosen)));
}

// ---- instance -------------------------------------------------------------------------------

function fillPicker() {
  const picker = $('instance-picker');
  picker.replaceChildren();
  for (const [kind, label] of [['bundled', 'lnslab instances'], ['movingai', 'MovingAI benchmark']]) {
    if (app.manifest[kind].length === 0) continue;
    const group = document.createElement('optgroup');
    group.label = label;
    for (const entry of app.manifest[kind]) group.append(new Option(entry.map, `${kind}:${entry.map}`));
    picker.append(group);
  }
  if (app.map && (app.map.kind === 'file' || app.map.kind === 'generated')) {
    const label = app.map.kind === 'file' ? `${app.map.name} (opened)` : 'generated map';
    picker.append(new Option(label, 'current'));
    picker.value = 'current';
  } else if (app.map) {
    picker.value = `${app.map.kind}:${app.map.name}`;
  }
}

function fillScenarios() {
  const select = $('scenario-picker');
  const entry = manifestEntry(app.manifest, app.map);
  const names = entry ? [...entry.scenarios] : [];
  if (app.files.scen && app.map?.kind === 'file') names.unshift(app.files.scen.name);
  const options = names.map((name) => new Option(name, name));
  const random = app.scen?.kind === 'generated' ? app.scen.seed : Number($('gen-seed').value);
  options.push(new Option(`random scenario (seed ${random})`, 'generated'));
  select.replaceChildren(...options);
  select.value = app.scen?.kind === 'generated' ? 'generated' : (app.scen?.name ?? names[0] ?? 'generated');
}

function chooseMap(map) {
  app.map = map;
  const entry = manifestEntry(app.manifest, map);
  if (entry) {
    app.scen = { kind: 'file', name: entry.defaultScenario };
    if (entry.agents) $('agents').value = entry.agents;
  }
  fillPicker();
  fillScenarios();
}

function newClient() {
  app.client?.terminate();
  app.client = new SolverClient({
    onProgress: showProgress,
    onFinished: ({ stats }) => {
      app.phase = 'finished';
      setStatus(`Finished: ${stats.stopReason} after ${stats.iterations} iterations.`);
      updateButtons();
    },
    onError: (message) => {
      showError(message);
      if (app.phase === 'running' || app.phase === 'starting') app.phase = 'paused';
      updateButtons();
    },
  });
  return app.client;
}

async function loadInstance() {
  clearError();
  if (!app.map || !app.scen) return;
  app.phase = 'loading';
  updateButtons();
  setStatus('Loading…');
  const client = newClient();
  const agents = Number($('agents').value);
  try {
    app.texts = await resolveTexts({ manifest: app.manifest, map: app.map, scen: app.scen, agents, files: app.files, client });
  } catch (error) {
    app.phase = app.instance ? 'loaded' : 'empty';
    showError(error.message);
    setStatus('Could not load the instance.');
    updateButtons();
    return;
  }
  const loaded = await client.request('load', { mapText: app.texts.mapText, scenText: app.texts.scenText, agents });
  if (!loaded.ok) {
    app.phase = 'empty';
    app.instance = null;
    showError(`Could not load ${app.texts.mapFile} / ${app.texts.scenFile}: ${loaded.message}`);
    setStatus('Could not load the instance.');
    updateButtons();
    return;
  }
  app.instance = loaded.instance;
  const info = loaded.instance;
  $('instance-info').textContent = `${app.texts.mapFile} / ${app.texts.scenFile}: ${info.agents} agents on a ` +
    `${info.width}×${info.height} map (${info.freeCells} free cells); sum of distances ${info.sumOfDistances}.`;
  mapView.setInstance(info);
  resetSearchView();
  app.phase = 'loaded';
  setStatus('Ready: press Start.');
  updateButtons();
  updateShare();
}

// ---- search ---------------------------------------------------------------------------------

function resetSearchView() {
  latestProgress = null;
  app.curve = [];
  app.stats = null;
  app.inspected = false;
  mapView.setPaths(null);
  mapView.setTeaching(null);
  mapView.setConflicts([]);
  playback.seek(0);
  playback.setEnd(0);
  for (const id of ['rate', 'delay', 'sum-of-costs', 'accepted', 'core-time', 'initial-delay', 'auc']) $(id).textContent = '–';
  $('iterations').textContent = '0';
  $('neighborhood').textContent = '';
  $('conflict-info').textContent = '';
  drawCharts();
}

async function ensureStarted() {
  if (app.phase === 'paused' || app.phase === 'running') return true;
  if (app.phase !== 'loaded') return false;
  clearError();
  const configured = await app.client.request('configure', { config: sessionConfig() });
  if (!configured.ok) {
    showError(`Bad solver settings: ${configured.message}`);
    return false;
  }
  app.phase = 'starting';
  updateButtons();
  setStatus(`Computing the initial solution (${$('init').value})…`);
  const started = await app.client.request('start');
  if (!started.ok) {
    app.phase = 'loaded';
    showError(`No initial solution: ${started.message}`);
    setStatus('No initial solution: try fewer agents, another seed or a longer initial limit.');
    updateButtons();
    return false;
  }
  app.phase = 'paused';
  setStatus(`Initial solution in ${started.initialTimeMs.toFixed(0)} ms (${started.attemptsText}).`);
  if (!playback.playing) playback.toggle();
  return true;
}

async function startSearch() {
  if (app.phase === 'running' || app.phase === 'starting') return;
  if (app.phase === 'finished') {
    setStatus('The search has finished: Reset to run again.');
    return;
  }
  if (!(await ensureStarted())) return;
  if (app.inspected) return;
  app.phase = 'running';
  await app.client.request('run', { pace: Number($('pace').value) });
  setStatus('Searching…');
  updateButtons();
}

async function pauseSearch() {
  if (app.phase !== 'running') return;
  app.phase = 'paused';
  await app.client.request('pause');
  setStatus('Paused.');
  updateButtons();
}

async function stepSearch() {
  if (app.phase === 'running' || app.phase === 'starting' || app.phase === 'finished' || app.inspected) return;
  if (!(await ensureStarted())) return;
  const reply = await app.client.request('stepOnce');
  if (reply.ok) setStatus('One iteration done; paused.');
  else showError(reply.message);
  updateButtons();
}

async function resetSearch() {
  if (!app.texts) return;
  await loadInstance();
}

// Progress arrives every few milliseconds; the map takes it at once, counters and charts at most
// every UI_INTERVAL_MS (redrawing them is what would cost frames).
const UI_INTERVAL_MS = 150;
let latestProgress = null;
let progressShownAt = 0;

function showProgress(message) {
  app.stats = message.stats;
  app.curve.push(...unpackCurve(message.curve));
  if (message.paths) {
    const paths = unpackPaths(message.paths);
    mapView.setPaths(paths);
    playback.setEnd(makespan(paths));
  }
  mapView.setTeaching({
    agents: message.neighborhood,
    oldPaths: unpackPaths(message.oldPaths),
    newPaths: unpackPaths(message.newPaths),
    accepted: message.report.lastAccepted,
  });
  latestProgress = message;
  if (performance.now() - progressShownAt >= UI_INTERVAL_MS || !['running'].includes(app.phase)) showCounters();
}

function showCounters() {
  if (!latestProgress) return;
  const { report, stats, neighborhood } = latestProgress;
  latestProgress = null;
  progressShownAt = performance.now();
  setText('iterations', stats.iterations.toLocaleString('en'));
  setText('rate', stats.coreTimeMs > 0 ? Math.round(stats.iterationsPerSecond).toLocaleString('en') : '–');
  setText('delay', stats.delay.toLocaleString('en'));
  setText('sum-of-costs', stats.sumOfCosts.toLocaleString('en'));
  setText('accepted', stats.iterations > 0 ? `${((100 * stats.acceptedIterations) / stats.iterations).toFixed(1)} %` : '–');
  setText('core-time', `${(stats.coreTimeMs / 1000).toFixed(2)} s`);
  setText('initial-delay', stats.initialDelay.toLocaleString('en'));
  setText('auc', stats.areaUnderCurve.toFixed(1));
  if (stats.iterations > 0) {
    const agents = Array.from(neighborhood);
    const shown = agents.length > 12 ? `${agents.slice(0, 12).join(', ')}, …` : agents.join(', ');
    setText('neighborhood', agents.length === 0
      ? `Iteration ${stats.iterations}: ${report.lastStrategy} found no neighborhood.`
      : `Iteration ${stats.iterations}: ${report.lastStrategy} chose ${agents.length} agents (${shown}); ` +
        (report.lastAccepted ? 'their new paths were accepted.' : 'no cheaper paths, kept the old ones.'));
  }
  drawCharts();
}

function drawCharts() {
  const stats = app.stats;
  timeChart.setSeries([{ label: 'delay', color: '#1f6feb', points: app.curve.map((p) => [p.coreTimeMs / 1000, p.delay]), extendTo: stats ? stats.coreTimeMs / 1000 : 0 }]);
  iterationChart.setSeries([{ label: 'delay', color: '#1a7f37', points: app.curve.map((p) => [p.iteration, p.delay]), extendTo: stats ? stats.iterations : 0 }]);
}

function updateButtons() {
  const { phase } = app;
  const ready = ['loaded', 'paused'].includes(phase) && !app.inspected;
  $('start').disabled = !(ready || phase === 'finished');
  $('start').textContent = phase === 'paused' ? 'Continue' : 'Start';
  $('pause').disabled = phase !== 'running';
  $('step').disabled = !ready;
  $('reset').disabled = !app.texts || phase === 'loading';
  $('load').disabled = phase === 'loading';
  for (const id of ['export-paths', 'export-curve']) $(id).disabled = !['paused', 'running', 'finished'].includes(phase);
}

// ---- opened files ---------------------------------------------------------------------------

async function openFiles(fileList) {
  clearError();
  const files = await readFiles(fileList);
  if (files.map) {
    app.files = { ...files };
    app.map = { kind: 'file', name: files.map.name };
    app.scen = files.scen ? { kind: 'file', name: files.scen.name } : { kind: 'generated', seed: Number($('gen-seed').value) };
    fillPicker();
    fillScenarios();
    await loadInstance();
  } else if (files.scen) {
    if (!app.texts) {
      showError('Open a map (.map) together with the scenario.');
      return;
    }
    app.files.scen = files.scen;
    if (app.map.kind !== 'file') {
      app.files.map = { name: app.texts.mapFile, text: app.texts.mapText };
      app.map = { kind: 'file', name: app.texts.mapFile };
    }
    app.scen = { kind: 'file', name: files.scen.name };
    fillPicker();
    fillScenarios();
    await loadInstance();
  }
  if (files.paths) await openPaths(files.paths);
}

// A solution file: searched on from when valid, else shown with its conflicts.
async function openPaths({ name, text }) {
  if (!app.texts) {
    showError('Load the instance before opening its solution.');
    return;
  }
  await loadInstance();
  const inspected = await app.client.request('inspectPaths', { pathsText: text });
  if (!inspected.ok) {
    showError(`${name}: ${inspected.message}`);
    return;
  }
  if (inspected.valid) {
    const started = await app.client.request('startFrom', { pathsText: text });
    if (!started.ok) {
      showError(`${name}: ${started.message}`);
      return;
    }
    app.phase = 'paused';
    setStatus(`Started from ${name}: press Continue to improve it.`);
    updateButtons();
    return;
  }
  app.inspected = true;
  const paths = unpackPaths(inspected.paths);
  const conflicts = unpackConflicts(inspected.conflicts);
  mapView.setPaths(paths);
  mapView.setConflicts(conflicts);
  playback.setEnd(makespan(paths));
  playback.seek(conflicts.length ? conflicts[0].time : 0);
  const first = conflicts[0];
  $('conflict-info').textContent = `${name} is not a valid solution (${inspected.violation}). ` +
    (conflicts.length ? `${conflicts.length}${conflicts.length >= 2000 ? '+' : ''} conflicts, marked ✕ at their time step; the first: ${first.kind} conflict of agents ${first.first} and ${first.second} at t=${first.time}.` : 'No conflicts between agents.');
  setStatus(`Showing ${name} (not searchable: it is not a valid solution). Reset returns to the instance.`);
  updateButtons();
}

// ---- views and controls ---------------------------------------------------------------------

function currentView() {
  return ['solve', 'compare', 'about'].find((v) => $(`tab-${v}`).getAttribute('aria-selected') === 'true');
}

function showView(view) {
  for (const v of ['solve', 'compare', 'about']) {
    $(`tab-${v}`).setAttribute('aria-selected', String(v === view));
    $(`view-${v}`).hidden = v !== view;
  }
  document.querySelector('main').classList.toggle('wide-view', view !== 'solve');
  updateShare();
}

const compareView = new CompareView({
  getInstance: () => (app.texts && app.instance ? { ...app.texts, agents: Number($('agents').value) } : null),
  getBaseConfig: () => sessionConfig(),
  getOptions: () => app.options,
  onChange: () => updateShare(),
  showError,
});

function wireControls() {
  $('instance-picker').onchange = () => {
    const value = $('instance-picker').value;
    if (value === 'current') return;
    const [kind, ...name] = value.split(':');
    chooseMap({ kind, name: name.join(':') });
    loadInstance();
  };
  $('scenario-picker').onchange = () => {
    const value = $('scenario-picker').value;
    app.scen = value === 'generated' ? { kind: 'generated', seed: Number($('gen-seed').value) } : { kind: 'file', name: value };
    loadInstance();
  };
  $('agents').onchange = () => loadInstance();
  $('load').onclick = () => loadInstance();
  $('open-files').onchange = (event) => {
    openFiles(event.target.files);
    event.target.value = '';
  };
  $('gen-map').onclick = () => {
    app.map = { kind: 'generated', type: $('gen-type').value, width: Number($('gen-width').value), height: Number($('gen-height').value), obstacles: Number($('gen-obstacles').value), seed: Number($('gen-seed').value) };
    app.scen = { kind: 'generated', seed: Number($('gen-seed').value) };
    fillPicker();
    fillScenarios();
    loadInstance();
  };
  $('gen-scen').onclick = () => {
    app.scen = { kind: 'generated', seed: Number($('gen-seed').value) };
    fillScenarios();
    loadInstance();
  };
  $('start').onclick = () => (app.phase === 'finished' ? resetSearch().then(startSearch) : startSearch());
  $('pause').onclick = pauseSearch;
  $('step').onclick = stepSearch;
  $('reset').onclick = resetSearch;
  $('pace').onchange = () => {
    if (app.phase === 'running') app.client.request('run', { pace: Number($('pace').value) });
    updateShare();
  };
  for (const id of ['init', 'replan', 'strategy', 'neighborhood-size', 'accept', 'budget', 'init-time-limit', 'seed']) {
    $(id).addEventListener('change', () => {
      updateShare();
      if (['running', 'paused', 'finished'].includes(app.phase)) setStatus('Settings changed: they apply after Reset.');
    });
  }
  $('copy-link').onclick = async () => {
    updateShare();
    const shareable = app.map && app.map.kind !== 'file' && app.scen?.kind !== 'file';
    await copyText(location.href);
    setStatus(shareable ? 'Link copied.' : 'Link copied (opened files are not in it: only the settings).');
  };
  $('copy-command').onclick = async () => {
    updateShare();
    await copyText($('native-command').textContent);
    setStatus('Native command copied.');
  };
  $('export-paths').onclick = async () => {
    const reply = await app.client.request('exportPaths');
    if (reply.ok) download(`lnslab-paths-${reply.hash}.txt`, reply.text);
  };
  $('export-curve').onclick = () => download('lnslab-curve.csv', curveCsv(app.curve), 'text/csv');
  for (const view of ['solve', 'compare', 'about']) $(`tab-${view}`).onclick = () => showView(view);

  $('play').onclick = () => playback.toggle();
  $('back').onclick = () => playback.step(-1);
  $('forward').onclick = () => playback.step(1);
  $('scrubber').oninput = () => playback.seek(Number($('scrubber').value));
  $('speed').onchange = () => {
    playback.speed = Number($('speed').value);
  };
  $('show-teaching').onchange = (e) => mapView.setOption('teaching', e.target.checked);
  $('show-starts').onchange = (e) => mapView.setOption('starts', e.target.checked);
  $('show-goals').onchange = (e) => mapView.setOption('goals', e.target.checked);
  $('fit').onclick = () => mapView.fit();

  const stage = $('stage');
  stage.addEventListener('dragover', (event) => {
    event.preventDefault();
    $('drop-hint').hidden = false;
  });
  stage.addEventListener('dragleave', () => {
    $('drop-hint').hidden = true;
  });
  stage.addEventListener('drop', (event) => {
    event.preventDefault();
    $('drop-hint').hidden = true;
    openFiles(event.dataTransfer.files);
  });

  document.addEventListener('keydown', (event) => {
    if (event.target.closest('input, select, textarea') || event.ctrlKey || event.metaKey || event.altKey) return;
    const actions = {
      ' ': () => (app.phase === 'running' ? pauseSearch() : startSearch()),
      n: stepSearch,
      p: () => playback.toggle(),
      ArrowLeft: () => playback.step(-1),
      ArrowRight: () => playback.step(1),
      r: resetSearch,
      '+': () => mapView.zoom(1.25),
      '=': () => mapView.zoom(1.25),
      '-': () => mapView.zoom(0.8),
      f: () => mapView.fit(),
    };
    const action = actions[event.key];
    if (!action || currentView() !== 'solve') return;
    event.preventDefault();
    action();
  });
}

// ---- animation loop -------------------------------------------------------------------------

let lastFrame = performance.now();
let shownLabel = '';
function frame(now) {
  if (latestProgress && now - progressShownAt >= UI_INTERVAL_MS) showCounters();
  playback.tick(Math.min(0.1, (now - lastFrame) / 1000));
  lastFrame = now;
  mapView.setTime(playback.time);
  mapView.draw();
  const label = `t = ${Math.floor(playback.time)} / ${playback.end}`;
  if (label !== shownLabel) {
    shownLabel = label;
    $('time-label').textContent = label;
    $('scrubber').max = playback.end;
  }
  if (Math.abs(Number($('scrubber').value) - playback.time) > 0.01) $('scrubber').value = playback.time;
  setText('play', playback.playing ? 'Pause' : 'Play');
  requestAnimationFrame(frame);
}

// ---- start-up -------------------------------------------------------------------------------

async function main() {
  wireControls();
  updateButtons();
  requestAnimationFrame(frame);
  const client = newClient();
  const [hello, manifest] = await Promise.all([client.request('hello'), loadManifest()]);
  if (!hello.ok) {
    showError(hello.message);
    return;
  }
  app.options = hello.options;
  app.manifest = manifest;
  const hash = decodeHash(location.hash);
  const solver = hash.solver;
  fillSelect($('init'), hello.options.initialSolvers, solver.init ?? 'lns2');
  fillSelect($('replan'), hello.options.replanners, solver.replan ?? 'pp');
  fillSelect($('strategy'), hello.options.strategies, solver.strategy ?? 'random-walk-prob');
  fillSelect($('accept'), hello.options.acceptances, solver.accept ?? 'non-worsening');
  if (solver.neighborhoodSize) $('neighborhood-size').value = solver.neighborhoodSize;
  if (solver.budget) $('budget').value = solver.budget;
  if (solver.initTimeLimit) $('init-time-limit').value = solver.initTimeLimit;
  if (solver.pace) $('pace').value = solver.pace;
  if (hash.seed !== undefined) $('seed').value = hash.seed;
  if (hash.compareBudget) $('compare-budget').value = hash.compareBudget;
  compareView.setRows(hash.compare);
  const fromHash = hash.map && hash.map.kind !== 'file' ? hash.map : null;
  if (fromHash && fromHash.kind !== 'generated' && !manifestEntry(manifest, fromHash)) {
    showError(`The link names ${fromHash.kind} map '${fromHash.name}', which this build does not have.`);
  }
  const first = manifest.bundled[0];
  if (fromHash && (fromHash.kind === 'generated' || manifestEntry(manifest, fromHash))) {
    chooseMap(fromHash);
    if (hash.scen && hash.scen.kind === 'generated') app.scen = hash.scen;
    else if (hash.scen) app.scen = hash.scen;
    if (hash.agents) $('agents').value = hash.agents;
    fillScenarios();
  } else if (first) {
    chooseMap({ kind: 'bundled', name: first.map });
  }
  if (hash.view) showView(hash.view);
  await loadInstance();
}

main();
