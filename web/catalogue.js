// What the core offers, as the worker's hello reply carries it: every setting
// (lnslab.parameters(): name, key, type, default, bounds, choices, description) and the registries
// of initial solvers, strategies and replan solvers (lnslab.registries(): name, description,
// options, choosesSize, learned, neural). Menus, defaults, bounds and the options of each part come from here, so
// the page names no strategy and writes no default of its own.

// The parts a registry lists, each the general setting that chooses one of them, and the
// registries() field holding its entries.
const REGISTRY_OF_PART = Object.freeze({ init: 'initialSolvers', strategy: 'strategies', replan: 'replanners' });

/** The parts, in the order the solver panel shows their options. */
export const PARTS = Object.freeze(Object.keys(REGISTRY_OF_PART));

export class Catalogue {
  /** `parameters` as lnslab.parameters() gives them, `registries` as lnslab.registries(). */
  constructor({ parameters, registries }) {
    this.registries = registries;
    this.byName = new Map(parameters.map((p) => [p.name, p]));
  }

  /** The setting named `name` (its command-line name, e.g. 'time-limit'), or undefined. */
  parameter(name) {
    return this.byName.get(name);
  }

  /** The core's default of setting `name`, as text ('8', 'pp', 'none'). */
  defaultOf(name) {
    return this.byName.get(name).default;
  }

  /** The entries of part `part` ('init', 'strategy' or 'replan'), in menu order:
   * [{name, description, options, choosesSize, learned, neural}]; neural strategies run only in
   * the native lnslab. */
  entries(part) {
    return this.registries[REGISTRY_OF_PART[part]];
  }

  /** The entry of part `part` named `name`, or undefined. */
  entry(part, name) {
    return this.entries(part).find((e) => e.name === name);
  }

  /** The names of part `part`'s entries, in menu order. */
  names(part) {
    return this.entries(part).map((e) => e.name);
  }

  /** Whether strategy `name` picks each neighborhood's size itself (M is then unused). */
  choosesSize(name) {
    return Boolean(this.entry('strategy', name)?.choosesSize);
  }

  /** Whether strategy `name` reads a model file: a learned one needs it, others (the contextual
   * bandit: a prior) may take one. */
  takesModel(name) {
    const entry = this.entry('strategy', name);
    return Boolean(entry && (entry.learned || entry.options.includes('model')));
  }

  /** The options that the parts chosen in `chosen` ({init, strategy, replan}: names) read:
   * [{part, entry, parameters}] for each chosen part that declares any. */
  optionsOf(chosen) {
    const out = [];
    for (const part of PARTS) {
      const entry = this.entry(part, chosen[part]);
      if (entry && entry.options.length > 0) out.push({ part, entry, parameters: entry.options.map((name) => this.parameter(name)) });
    }
    return out;
  }
}
