// Trained models of the learned strategies (e.g. svm): the ones `make web` ships for the maps
// they were trained on (manifest.models, from maps/models/<map>-<strategy>.json) and model files
// the user opens. A model's text is passed to the core as the strategy's `model` setting; the
// core checks that it fits the map. Models never go into a link.

export class ModelStore {
  constructor() {
    this.shipped = [];         // [{map, strategy, file}] from the manifest
    this.opened = new Map();   // strategy name -> {name, text}
    this.fetched = new Map();  // file -> text
  }

  /** Takes the manifest's list of shipped models. */
  setManifest(manifest) {
    this.shipped = manifest.models ?? [];
  }

  /** Uses an opened model file ({name, text}) for strategy `strategy` from now on. */
  open(strategy, file) {
    this.opened.set(strategy, file);
  }

  /** The model strategy `strategy` would use on map source `map` (as share.js writes it):
   * {name, opened: true} for an opened file, {name, file} for a shipped one, or null. A shipped
   * model fits a MovingAI map, or an opened map file of the same name. */
  find(strategy, map) {
    const opened = this.opened.get(strategy);
    if (opened) return { name: opened.name, opened: true };
    const mapName = map?.kind === 'movingai' ? map.name : map?.kind === 'file' ? map.name.replace(/\.map$/, '') : null;
    const shipped = this.shipped.find((m) => m.strategy === strategy && m.map === mapName);
    return shipped ? { name: shipped.file.split('/').pop(), file: shipped.file } : null;
  }

  /** The text of the model find() names, or null when there is none. */
  async text(strategy, map) {
    const found = this.find(strategy, map);
    if (!found) return null;
    if (found.opened) return this.opened.get(strategy).text;
    if (!this.fetched.has(found.file)) {
      const response = await fetch(found.file);
      if (!response.ok) throw new Error(`could not fetch ${found.file}: ${response.status} ${response.statusText}`);
      this.fetched.set(found.file, await response.text());
    }
    return this.fetched.get(found.file);
  }

  /** The maps this build ships a model of `strategy` for. */
  mapsWith(strategy) {
    return this.shipped.filter((m) => m.strategy === strategy).map((m) => m.map);
  }

  /** One line on what strategy `strategy` uses on `map`; `optional`: it runs without a model. */
  describe(strategy, map, optional = false) {
    const found = this.find(strategy, map);
    if (found?.opened) return `Model: ${found.name} (opened).`;
    if (found) return `Model: ${found.name}, shipped with lnslab for this map.`;
    if (optional) return 'No model: it starts from nothing (open a prior that lnslab solve --save-learned wrote to start from it).';
    const maps = this.mapsWith(strategy);
    return `No model for this map: open one (lnslab train svm makes them)` +
      (maps.length ? `, or choose a map with a shipped one: ${maps.join(', ')}.` : '.');
  }

  /** The error shown when strategy `strategy` has no model on `map`. */
  missing(strategy, map) {
    return `${strategy} needs a trained model. ${this.describe(strategy, map)}`;
  }
}
