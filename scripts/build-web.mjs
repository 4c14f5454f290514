// `make web`: assembles the servable page in build/web (or the folder given as argv[2]):
// the page's files from web/, the wasm module from build/wasm/wasm, lnslab's own instances from
// maps/, and, when the MovingAI benchmark is on disk ($LNSLAB_MAPS, default ../shared/maps),
// its maps and scenarios too (third-party data: copied into the build folder, never committed),
// and the trained models of maps/models. manifest.json tells the page what it can offer.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const out = path.resolve(process.argv[2] ?? path.join(root, 'build/web'));
const wasmDir = path.join(root, 'build/wasm/wasm');
const movingAiDir = path.resolve(root, process.env.LNSLAB_MAPS || '../shared/maps');

function copyFile(from, to) {
  fs.mkdirSync(path.dirname(to), { recursive: true });
  fs.copyFileSync(from, to);
}

// Scenario files of `map` in `dir`, in natural order (…-2 before …-10).
function scenariosOf(dir, map, files) {
  const collator = new Intl.Collator('en', { numeric: true });
  return files.filter((f) => f.endsWith('.scen') && f.startsWith(map + '-')).sort(collator.compare);
}

// Copies every map with at least one scenario from `dir` to `out/<folder>` and lists them.
function collectMaps(dir, folder, defaults) {
  if (!fs.existsSync(dir)) return [];
  const files = fs.readdirSync(dir);
  const entries = [];
  // Known maps first, in the core's order; then the rest by name.
  const rank = (file) => {
    const k = defaults.findIndex((s) => `${s.map}.map` === file);
    return k < 0 ? defaults.length : k;
  };
  const mapFiles = files.filter((f) => f.endsWith('.map')).sort().sort((a, b) => rank(a) - rank(b));
  for (const file of mapFiles) {
    const map = file.slice(0, -4);
    const scenarios = scenariosOf(dir, map, files);
    if (scenarios.length === 0) continue;
    for (const f of [file, ...scenarios]) copyFile(path.join(dir, f), path.join(out, folder, f));
    const known = defaults.find((s) => s.map === map);
    entries.push({ map, folder, scenarios, agents: known ? known.agents : null, defaultScenario: known ? known.scenario : scenarios[0] });
  }
  return entries;
}

// Copies the trained models of the learned strategies (maps/models/<map>-<strategy>.json) to
// out/models and lists them, so the page can offer each on the map it was trained for. Neural
// ones (nns) are left out: the page cannot run them.
function collectModels(strategies) {
  const dir = path.join(root, 'maps/models');
  if (!fs.existsSync(dir)) return [];
  // Longest names first: "den520d-ori-svm" is an ori-svm model, not an svm one of "den520d-ori".
  const byLength = (a, b) => b.length - a.length;
  const learned = strategies.filter((e) => e.learned).map((e) => e.name).sort(byLength);
  const neural = new Set(strategies.filter((e) => e.neural).map((e) => e.name));
  const entries = [];
  for (const file of fs.readdirSync(dir).filter((f) => f.endsWith('.json')).sort()) {
    const stem = file.slice(0, -'.json'.length);
    const strategy = learned.find((name) => stem.endsWith(`-${name}`));
    if (!strategy || neural.has(strategy)) continue;
    copyFile(path.join(dir, file), path.join(out, 'models', file));
    entries.push({ map: stem.slice(0, -(strategy.length + 1)), strategy, file: `models/${file}` });
  }
  return entries;
}

for (const f of ['lnslab.mjs', 'lnslab.wasm']) {
  if (!fs.existsSync(path.join(wasmDir, f))) {
    console.error(`build-web: ${path.join(wasmDir, f)} is missing; build the wasm preset first`);
    process.exit(1);
  }
}
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
for (const f of fs.readdirSync(path.join(root, 'web'))) {
  if (/\.(html|js|css|svg)$/.test(f)) copyFile(path.join(root, 'web', f), path.join(out, f));
}
for (const f of ['lnslab.mjs', 'lnslab.wasm']) copyFile(path.join(wasmDir, f), path.join(out, f));

// The module itself names the bundled instances and the benchmark scenes' agent counts.
const { default: createLnslab } = await import(path.join(wasmDir, 'lnslab.mjs'));
const lnslab = await createLnslab({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'lnslab.wasm')) });
const manifest = {
  bundled: collectMaps(path.join(root, 'maps'), 'maps/bundled', lnslab.bundledScenes()),
  movingai: collectMaps(movingAiDir, 'maps/movingai', lnslab.benchmarkScenes()),
  models: collectModels(lnslab.registries().strategies),
};
fs.writeFileSync(path.join(out, 'manifest.json'), JSON.stringify(manifest, null, 1) + '\n');
console.log(`build-web: ${out} (${manifest.bundled.length} bundled maps, ${manifest.movingai.length} MovingAI maps` +
  (manifest.movingai.length ? ` from ${movingAiDir}` : `: none in ${movingAiDir}`) + `, ${manifest.models.length} trained models)`);
