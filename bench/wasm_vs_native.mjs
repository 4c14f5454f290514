// `make bench-wasm`: LNS iterations per second of the wasm module under Node and of the native
// CLI, in one run, on random-32-32-20 with 250 agents and den520d with 700 (random-walk, M = 8,
// seed 0), both started from the same initial solution computed once natively. The last line
// gives both figures (geometric means over the scenes) and their ratio.
//   node bench/wasm_vs_native.mjs <lnslab binary> <build/web folder>
//   BENCH_SECONDS (default 10): core seconds per run; LNSLAB_MAPS (default ../shared/maps)

import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const [cli, web] = process.argv.slice(2).map((p) => path.resolve(p));
const maps = path.resolve(root, process.env.LNSLAB_MAPS || '../shared/maps');
const seconds = Number(process.env.BENCH_SECONDS ?? 10);
const scenes = [
  { map: 'random-32-32-20', agents: 250 },
  { map: 'den520d', agents: 700 },
];
const settings = { strategy: 'random-walk', neighborhoodSize: 8, seed: 0 };
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-bench-wasm-'));

// LNS2 solves random-32-32-20/250 where plain PP fails.
const init = 'lns2';

const { default: createLnslab } = await import(path.join(web, 'lnslab.mjs'));
const lnslab = await createLnslab({ wasmBinary: fs.readFileSync(path.join(web, 'lnslab.wasm')) });

function wasmRate(mapText, scenText, agents, initText) {
  const session = new lnslab.Session();
  for (const status of [session.load(mapText, scenText, agents), session.configure({ ...settings, timeLimit: seconds }), session.startFrom(initText)]) {
    if (!status.ok) throw new Error(`wasm: ${status.message}`);
  }
  while (!session.step(1000).finished);
  const stats = session.stats();
  return { rate: stats.iterationsPerSecond, iterations: stats.iterations, delay: stats.delay };
}

function nativeRate(files, agents, initPaths) {
  const out = path.join(work, 'native.json');
  execFileSync(cli, ['solve', ...files, '--agents', String(agents), '--seed', String(settings.seed), '--init-paths', initPaths,
    '--strategy', settings.strategy, '--neighborhood-size', String(settings.neighborhoodSize), '--time-limit', String(seconds),
    '--out', out], { stdio: 'ignore' });
  const result = JSON.parse(fs.readFileSync(out, 'utf8'));
  return { rate: result.iterations_per_second, iterations: result.iterations, delay: result.final.delay };
}

const measured = [];
for (const { map, agents } of scenes) {
  const files = ['--map', path.join(maps, `${map}.map`), '--scen', path.join(maps, `${map}-random-1.scen`)];
  const name = `${map}/${agents}`;
  if (!fs.existsSync(files[1]) || !fs.existsSync(files[3])) {
    console.log(`${name}: skipped, ${map} is not in ${maps}`);
    continue;
  }
  const initPaths = path.join(work, `${map}-init.txt`);
  const initRun = spawnSync(cli, ['solve', ...files, '--agents', String(agents), '--seed', String(settings.seed), '--init', init,
    '--time-limit', '0', '--paths', initPaths], { encoding: 'utf8' });
  if (initRun.status !== 0) {
    console.log(`${name}: skipped, no initial solution with --init ${init} (${(initRun.stdout.match(/initial.*/) ?? [''])[0].trim()})`);
    continue;
  }
  const mapText = fs.readFileSync(files[1], 'utf8');
  const scenText = fs.readFileSync(files[3], 'utf8');
  const native = nativeRate(files, agents, initPaths);
  const wasm = wasmRate(mapText, scenText, agents, fs.readFileSync(initPaths, 'utf8'));
  measured.push({ native: native.rate, wasm: wasm.rate });
  console.log(`${name} (init ${init}, ${settings.strategy}, M=${settings.neighborhoodSize}, ${seconds} core s): ` +
    `wasm ${wasm.rate.toFixed(1)} it/s (${wasm.iterations} iterations, delay ${wasm.delay}), ` +
    `native ${native.rate.toFixed(1)} it/s (${native.iterations} iterations, delay ${native.delay}), ratio ${(wasm.rate / native.rate).toFixed(3)}`);
}
fs.rmSync(work, { recursive: true, force: true });
if (measured.length === 0) {
  console.log('bench-wasm: no scene could be measured');
  process.exit(1);
}
const geomean = (values) => Math.exp(values.reduce((sum, v) => sum + Math.log(v), 0) / values.length);
const wasm = geomean(measured.map((m) => m.wasm));
const native = geomean(measured.map((m) => m.native));
console.log(`bench-wasm: wasm ${wasm.toFixed(1)} it/s, native ${native.toFixed(1)} it/s, ratio ${(wasm / native).toFixed(3)} ` +
  `(geometric means over ${measured.length} scene${measured.length === 1 ? '' : 's'})`);
