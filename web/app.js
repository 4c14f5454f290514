// The page's state and wiring: the phase of the solve view's search and the worker behind it,
// start-up from the core's catalogue (the worker's hello) and the URL hash, the views, share and
// export, keyboard shortcuts. The instance panel, the solver controls, the solve view, the
// Compare view and the Results view are modules of their own.

import { Catalogue, PARTS } from './catalogue.js';
import { CompareView } from './compare.js';
import { $ } from './dom.js';
import { clearError, showError } from './error_banner.js';
import { InstancePanel } from './instance_panel.js';
import { loadManifest } from './instances.js';
import { ResultsView } from './results.js';
import { ModelStore } from './models.js';
import { SearchPhase } from './search_phase.js';
import { copyText, curveCsv, decodeHash, download, encodeHash, nativeCommand } from './share.js';
import { SolveView } from './solve_view.js';
import { SolverClient } from './solver_client.js';
import { SolverControls } from './solver_controls.js';

const VIEWS = ['solve', 'compare', 'results', 'about'];
// The headings of the About view's lists of what the registries hold.
const PART_TITLES = Object.freeze({ init: 'Initial solvers', strategy: 'Neighborhood strategies', replan: 'Replan solvers' });

const app = {
  phase: SearchPhase.EMPTY,
  client: null,       // the solve view's worker
  texts: null,        // {mapText, mapFile, scenText, scenFile} of the loaded instance
  instance: null,     // what the worker reports about it
  inspected: false,   // the shown solution came from an opened paths file and is not searched
};
let solverControls = null;  // made once the worker has sent the catalogue
let compareView = null;
const models = new ModelStore();

const solveView = new SolveView({ onDropFiles: (files) => instancePanel.openFiles(files) });
const instancePanel = new InstancePanel({ onLoad: loadInstance, onPaths: openPaths, loadedTexts: () => app.texts });

function setStatus(text) {
  $('status').textContent = text;
}

window.addEventListener('error', (event) => showError(`Unexpected error: ${event.message}`));
window.addEventListener('unhandledrejection', (event) => {
  event.preventDefault();
  showError(`Unexpected error: ${event.reason?.message ?? event.reason}`);
});

// ---- share ----------------------------------------------------------------------------------

function shareState() {
  const solver = solverControls.settings();
  return {
    map: instancePanel.map,
    scen: instancePanel.scen,
    agents: instancePanel.agents(),
    seed: solver.seed,
    solver,
    view: currentView(),
    compare: compareView.rows(),
    compareBudget: compareView.budget(),
  };
}

function updateShare() {
  if (!instancePanel.map || !instancePanel.scen || !solverControls) return;
  const state = shareState();
  if (instancePanel.shareable()) history.replaceState(null, '', encodeHash(state));
  $('native-command').textContent = nativeCommand(state);
}

function settingsChanged() {
  updateShare();
  if ([SearchPhase.RUNNING, SearchPhase.PAUSED, SearchPhase.FINISHED].includes(app.phase)) setStatus('Settings changed: they apply after Reset.');
}

// ---- instance -------------------------------------------------------------------------------

function newClient() {
  app.client?.terminate();
  app.client = new SolverClient({
    onProgress: (message) => solveView.showProgress(message, app.phase === SearchPhase.RUNNING),
    onFinished: ({ stats }) => {
      app.phase = SearchPhase.FINISHED;
      setStatus(`Finished: ${stats.stopReason} after ${stats.iterations} iterations.`);
      updateButtons();
    },
    onError: (message) => {
      showError(message);
      if (app.phase === SearchPhase.RUNNING || app.phase === SearchPhase.STARTING) app.phase = SearchPhase.PAUSED;
      updateButtons();
    },
  });
  return app.client;
}

async function loadInstance() {
  clearError();
  if (!instancePanel.map || !instancePanel.scen) return;
  app.phase = SearchPhase.LOADING;
  updateButtons();
  setStatus('Loading…');
  const client = newClient();
  const agents = instancePanel.agents();
  try {
    app.texts = await instancePanel.texts(client);
  } catch (error) {
    app.phase = app.instance ? SearchPhase.LOADED : SearchPhase.EMPTY;
    showError(error.message);
    setStatus('Could not load the instance.');
    updateButtons();
    return;
  }
  const loaded = await client.request('load', { mapText: app.texts.mapText, scenText: app.texts.scenText, agents });
  if (!loaded.ok) {
    app.phase = SearchPhase.EMPTY;
    app.instance = null;
    showError(`Could not load ${app.texts.mapFile} / ${app.texts.scenFile}: ${loaded.message}`);
    setStatus('Could not load the instance.');
    updateButtons();
    return;
  }
  app.instance = loaded.instance;
  app.inspected = false;
  instancePanel.showLoaded(app.texts, loaded.instance);
  solveView.setInstance(loaded.instance);
  app.phase = SearchPhase.LOADED;
  setStatus('Ready: press Start.');
  solverControls?.showModel();
  updateButtons();
  updateShare();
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
    app.phase = SearchPhase.PAUSED;
    setStatus(`Started from ${name}: press Continue to improve it.`);
    updateButtons();
    return;
  }
  app.inspected = true;
  solveView.showInvalidSolution(name, inspected);
  setStatus(`Showing ${name} (not searchable: it is not a valid solution). Reset returns to the instance.`);
  updateButtons();
}

// ---- search ---------------------------------------------------------------------------------

async function ensureStarted() {
  if (app.phase === SearchPhase.PAUSED || app.phase === SearchPhase.RUNNING) return true;
  if (app.phase !== SearchPhase.LOADED) return false;
  clearError();
  const settings = solverControls.settings();
  const modelFields = await solverControls.modelConfig(settings.strategy);
  if (!modelFields) {
    showError(models.missing(settings.strategy, instancePanel.map));
    return false;
  }
  const config = { ...solverControls.sessionConfig(settings), ...modelFields };
  const configured = await app.client.request('configure', { config });
  if (!configured.ok) {
    showError(`Bad solver settings: ${configured.message}`);
    return false;
  }
  app.phase = SearchPhase.STARTING;
  updateButtons();
  setStatus(`Computing the initial solution (${settings.init})…`);
  const started = await app.client.request('start');
  if (!started.ok) {
    app.phase = SearchPhase.LOADED;
    showError(`No initial solution: ${started.message}`);
    setStatus('No initial solution: try fewer agents, another seed or a longer initial limit.');
    updateButtons();
    return false;
  }
  app.phase = SearchPhase.PAUSED;
  setStatus(`Initial solution in ${started.initialTimeMs.toFixed(0)} ms (${started.attemptsText}).`);
  solveView.play();
  return true;
}

async function startSearch() {
  if (app.phase === SearchPhase.RUNNING || app.phase === SearchPhase.STARTING) return;
  if (app.phase === SearchPhase.FINISHED) {
    setStatus('The search has finished: Reset to run again.');
    return;
  }
  if (!(await ensureStarted())) return;
  if (app.inspected) return;
  app.phase = SearchPhase.RUNNING;
  await app.client.request('run', { pace: Number($('pace').value) });
  setStatus('Searching…');
  updateButtons();
}

async function pauseSearch() {
  if (app.phase !== SearchPhase.RUNNING) return;
  app.phase = SearchPhase.PAUSED;
  await app.client.request('pause');
  setStatus('Paused.');
  updateButtons();
}

async function stepSearch() {
  if ([SearchPhase.RUNNING, SearchPhase.STARTING, SearchPhase.FINISHED].includes(app.phase) || app.inspected) return;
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

function updateButtons() {
  const { phase } = app;
  const ready = [SearchPhase.LOADED, SearchPhase.PAUSED].includes(phase) && !app.inspected;
  $('start').disabled = !(ready || phase === SearchPhase.FINISHED);
  $('start').textContent = phase === SearchPhase.PAUSED ? 'Continue' : 'Start';
  $('pause').disabled = phase !== SearchPhase.RUNNING;
  $('step').disabled = !ready;
  $('reset').disabled = !app.texts || phase === SearchPhase.LOADING;
  instancePanel.setLoading(phase === SearchPhase.LOADING);
  const searched = [SearchPhase.PAUSED, SearchPhase.RUNNING, SearchPhase.FINISHED].includes(phase);
  for (const id of ['export-paths', 'export-curve']) $(id).disabled = !searched;
}

// ---- views and controls ---------------------------------------------------------------------

function currentView() {
  return VIEWS.find((v) => $(`tab-${v}`).getAttribute('aria-selected') === 'true');
}

function showView(view) {
  for (const v of VIEWS) {
    $(`tab-${v}`).setAttribute('aria-selected', String(v === view));
    $(`view-${v}`).hidden = v !== view;
  }
  document.querySelector('main').classList.toggle('wide-view', view !== 'solve');
  updateShare();
}

// The About view lists what the registries hold, with their descriptions.
function describeParts(catalogue) {
  const lists = PARTS.map((part) => {
    const heading = document.createElement('h3');
    heading.textContent = PART_TITLES[part];
    const list = document.createElement('ul');
    for (const { name, description, neural } of catalogue.entries(part)) {
      const item = document.createElement('li');
      const term = document.createElement('b');
      term.textContent = name;
      item.append(term, `: ${description}`, neural ? ' (native only)' : '');
      list.append(item);
    }
    return [heading, list];
  });
  $('about-parts').replaceChildren(...lists.flat());
}

function wireControls() {
  $('start').onclick = () => (app.phase === SearchPhase.FINISHED ? resetSearch().then(startSearch) : startSearch());
  $('pause').onclick = pauseSearch;
  $('step').onclick = stepSearch;
  $('reset').onclick = resetSearch;
  // The pace applies at once, unlike the settings that configure the next search.
  $('pace').onchange = () => {
    if (app.phase === SearchPhase.RUNNING) app.client.request('run', { pace: Number($('pace').value) });
    updateShare();
  };
  $('copy-link').onclick = async () => {
    updateShare();
    await copyText(location.href);
    setStatus(instancePanel.shareable() ? 'Link copied.' : 'Link copied (opened files are not in it: only the settings).');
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
  $('export-curve').onclick = () => download('lnslab-curve.csv', curveCsv(solveView.curve), 'text/csv');
  for (const view of VIEWS) $(`tab-${view}`).onclick = () => showView(view);

  const searchActions = {
    ' ': () => (app.phase === SearchPhase.RUNNING ? pauseSearch() : startSearch()),
    n: stepSearch,
    r: resetSearch,
  };
  document.addEventListener('keydown', (event) => {
    if (event.target.closest('input, select, textarea') || event.ctrlKey || event.metaKey || event.altKey) return;
    const action = searchActions[event.key] ?? solveView.keyActions()[event.key];
    if (!action || currentView() !== 'solve') return;
    event.preventDefault();
    action();
  });
}

// ---- start-up -------------------------------------------------------------------------------

async function main() {
  wireControls();
  new ResultsView({ showError });
  updateButtons();
  const client = newClient();
  const [hello, manifest] = await Promise.all([client.request('hello'), loadManifest()]);
  if (!hello.ok) {
    showError(hello.message);
    return;
  }
  const catalogue = new Catalogue(hello);
  models.setManifest(manifest);
  solverControls = new SolverControls(catalogue, { onChange: settingsChanged, models, currentMap: () => instancePanel.map });
  compareView = new CompareView({
    catalogue,
    getInstance: () => (app.texts && app.instance ? { ...app.texts, agents: instancePanel.agents() } : null),
    getBaseConfig: () => solverControls.sessionConfig(),
    getModelConfig: async (strategy) => solverControls.modelConfig(strategy),
    describeMissingModel: (strategy) => models.missing(strategy, instancePanel.map),
    onChange: updateShare,
    showError,
  });
  describeParts(catalogue);
  const hash = decodeHash(location.hash);
  solverControls.restore(hash.solver, hash.seed);
  compareView.setBudget(hash.compareBudget);
  compareView.setRows(hash.compare);
  instancePanel.restore(manifest, hash);
  if (hash.view) showView(hash.view);
  await loadInstance();
}

main();
