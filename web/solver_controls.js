// The solver panel's settings: initial solver, replan solver, strategy, neighborhood size M,
// acceptance, time budgets and seed, each set up from the core's parameter (menu, bounds,
// default), and a small generated form for the options of the chosen initial solver, strategy
// and replan solver. The same settings feed configure(), the URL hash and the native command.

import { $, setText } from './dom.js';
import { chooseListed, makeLabelledControl, readControl, setUpControl, writeControl } from './parameter_control.js';

// The panel's fixed controls: the settings field each fills (the URL hash's and the native
// command's name for it), its element, the core setting it sets and, for a menu of a registry's
// entries, the part.
const GENERAL_CONTROLS = Object.freeze([
  { field: 'init', id: 'init', parameter: 'init', part: 'init' },
  { field: 'replan', id: 'replan', parameter: 'replan', part: 'replan' },
  { field: 'strategy', id: 'strategy', parameter: 'strategy', part: 'strategy' },
  { field: 'neighborhoodSize', id: 'neighborhood-size', parameter: 'neighborhood-size' },
  { field: 'accept', id: 'accept', parameter: 'accept' },
  { field: 'budget', id: 'budget', parameter: 'time-limit' },
  { field: 'initTimeLimit', id: 'init-time-limit', parameter: 'init-time-limit' },
  { field: 'seed', id: 'seed', parameter: 'seed' },
]);

export class SolverControls {
  /** Sets the panel up from `catalogue` with the core's defaults; `onChange()` hears of every
   * edit; `models` (a ModelStore) and `currentMap()` (the map source) tell which model a strategy
   * that takes one uses, shown in its form, where a model file can be opened. */
  constructor(catalogue, { onChange, models, currentMap }) {
    this.catalogue = catalogue;
    this.onChange = onChange;
    this.models = models;
    this.currentMap = currentMap;
    this.optionTexts = new Map();  // the parts' options the user has set, by setting name
    this.shownParts = '';          // the chosen parts (as JSON) whose options the form shows
    for (const c of GENERAL_CONTROLS) {
      setUpControl($(c.id), catalogue.parameter(c.parameter), c.part && catalogue.entries(c.part));
      $(c.id).addEventListener('change', () => {
        this.showChosenParts();
        this.onChange();
      });
    }
    this.showChosenParts();
  }

  /** The settings, as text: {init, replan, strategy, neighborhoodSize, accept, budget,
   * initTimeLimit, seed, pace, options: {setting name: text} for each option of a chosen part
   * changed from its default, files: {setting name: file name} for an opened model}. Models
   * themselves are not settings here: see modelConfig(). */
  settings() {
    const out = { pace: $('pace').value, options: this.changedOptions(), files: {} };
    const strategy = $('strategy').value;
    const model = this.catalogue.takesModel(strategy) && this.models.find(strategy, this.currentMap());
    if (model?.opened) out.files.model = model.name;
    for (const c of GENERAL_CONTROLS) out[c.field] = readControl($(c.id), this.catalogue.parameter(c.parameter));
    return out;
  }

  /** The configure() object for `settings` (the panel's by default), keyed by the settings' keys. */
  sessionConfig(settings = this.settings()) {
    const config = {};
    for (const c of GENERAL_CONTROLS) config[this.catalogue.parameter(c.parameter).key] = settings[c.field];
    for (const [name, text] of Object.entries(settings.options)) config[this.catalogue.parameter(name).key] = text;
    return config;
  }

  /** Shows what a URL hash says (`solver` as decodeHash gives it, `seed`); the rest keeps the
   * defaults. Names the core does not know are ignored. */
  restore(solver, seed) {
    for (const c of GENERAL_CONTROLS) {
      const text = c.field === 'seed' ? seed : solver[c.field];
      if (text !== undefined) writeControl($(c.id), this.catalogue.parameter(c.parameter), String(text));
    }
    if (solver.pace !== undefined) chooseListed($('pace'), solver.pace);
    for (const [name, text] of Object.entries(solver.options ?? {})) {
      if (this.catalogue.parameter(name)?.part) this.optionTexts.set(name, text);
    }
    this.shownParts = '';  // rebuild the form, so it shows the restored values
    this.showChosenParts();
  }

  /** The configure() fields strategy `strategy` needs beyond sessionConfig(): {model: text} when
   * it takes a model and has one ({} for the others and when an optional one is missing), or
   * null when a learned strategy has no model for the map. */
  async modelConfig(strategy) {
    if (!this.catalogue.takesModel(strategy)) return {};
    const text = await this.models.text(strategy, this.currentMap());
    if (text === null) return this.catalogue.entry('strategy', strategy).learned ? null : {};
    return { [this.catalogue.parameter('model').key]: text };
  }

  /** Shows, in the options form, which model the chosen strategy uses on the current map. */
  showModel() {
    const status = document.getElementById('model-status');
    const strategy = $('strategy').value;
    if (status) status.textContent = this.models.describe(strategy, this.currentMap(), !this.catalogue.entry('strategy', strategy)?.learned);
  }

  chosenParts() {
    return { init: $('init').value, strategy: $('strategy').value, replan: $('replan').value };
  }

  changedOptions() {
    const out = {};
    for (const { parameters } of this.catalogue.optionsOf(this.chosenParts())) {
      for (const p of parameters) {
        const text = this.optionTexts.get(p.name);
        if (p.type !== 'text' && text !== undefined && text !== p.default) out[p.name] = text;
      }
    }
    return out;
  }

  // The descriptions of the chosen entries, M only where the strategy does not choose it, and
  // the options form of the chosen parts (rebuilt only when a different part is chosen).
  showChosenParts() {
    const chosen = this.chosenParts();
    for (const c of GENERAL_CONTROLS.filter((g) => g.part)) $(c.id).title = this.catalogue.entry(c.part, chosen[c.part]).description;
    const choosesSize = this.catalogue.choosesSize(chosen.strategy);
    $('neighborhood-size').closest('label').hidden = choosesSize;
    setText('strategy-about', this.catalogue.entry('strategy', chosen.strategy).description +
      (choosesSize ? ' (chooses M itself)' : ''));
    const key = JSON.stringify(chosen);
    if (key === this.shownParts) return;
    this.shownParts = key;
    const form = $('part-options');
    form.replaceChildren();
    for (const { entry, parameters } of this.catalogue.optionsOf(chosen)) {
      const group = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = `${entry.name} options`;
      group.append(legend);
      for (const p of parameters) {
        const { label, control } = makeLabelledControl(p);
        if (p.type === 'text') {
          // A model file: read it, keep it for this strategy, show which model is in use.
          const status = document.createElement('span');
          status.id = 'model-status';
          status.className = 'hint';
          label.append(status);
          control.addEventListener('change', async () => {
            const [file] = control.files;
            if (!file) return;
            this.models.open(entry.name, { name: file.name, text: await file.text() });
            this.showModel();
            this.onChange();
          });
        } else {
          if (this.optionTexts.has(p.name)) writeControl(control, p, this.optionTexts.get(p.name));
          control.addEventListener('change', () => {
            this.optionTexts.set(p.name, readControl(control, p));
            this.onChange();
          });
        }
        group.append(label);
      }
      form.append(group);
    }
    this.showModel();
  }
}
