// The wasm module under Node against the native CLI: the same seed and iteration count give the
// same final sum of costs and the same solution hash (bit-identical determinism), from the
// initial solver and from a saved initial solution; errors come back as the core's messages.
//   LNSLAB_CLI (default build/native/native/lnslab)  LNSLAB_WEB (default build/web)

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const cli = path.resolve(root, process.env.LNSLAB_CLI ?? 'build/native/native/lnslab');
const web = path.resolve(root, process.env.LNSLAB_WEB ?? 'build/web');
const maps = path.join(root, 'maps');
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-node-'));
test.after(() => fs.rmSync(work, { recursive: true, force: true }));

const { default: createLnslab } = await import(path.join(web, 'lnslab.mjs'));
const lnslab = await createLnslab({ wasmBinary: fs.readFileSync(path.join(web, 'lnslab.wasm')) });

const instance = {
  map: path.join(maps, 'lnslab-random-32-32-15.map'),
  scen: path.join(maps, 'lnslab-random-32-32-15-1.scen'),
  agents: 150,
};
const mapText = fs.readFileSync(instance.map, 'utf8');
const scenText = fs.readFileSync(instance.scen, 'utf8');

// Runs `lnslab solve` and returns its --out JSON.
function nativeSolve(args) {
  const out = path.join(work, `r-${Math.random().toString(36).slice(2)}.json`);
  execFileSync(cli, ['solve', '--map', instance.map, '--scen', instance.scen, '--agents', String(instance.agents), ...args, '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
  return JSON.parse(fs.readFileSync(out, 'utf8'));
}

function loadedSession() {
  const session = new lnslab.Session();
  assert.deepEqual(session.load(mapText, scenText, instance.agents), { ok: true, message: '' });
  return session;
}

// Steps in small wall-time slices, as the page does, until the iteration limit stops the search.
function runToEnd(session) {
  for (let guard = 0; guard < 1e6; ++guard) {
    const report = session.step(5);
    assert.ok(report.ok, report.message);
    if (report.finished) return report;
  }
  throw new Error('the search did not finish');
}

const cases = [
  { seed: 0, strategy: 'adaptive', m: 8, replan: 'pp', accept: 'strict', iterations: 600 },
  { seed: 11, strategy: 'random-walk', m: 8, replan: 'pp', accept: 'strict', iterations: 600 },
  { seed: 5, strategy: 'random-walk-prob', m: 10, replan: 'pp', accept: 'non-worsening', iterations: 400 },
  { seed: 3, strategy: 'intersection', m: 6, replan: 'pbs', accept: 'strict', iterations: 150 },
];

for (const c of cases) {
  test(`wasm equals native: ${c.strategy}, M=${c.m}, ${c.replan}, ${c.accept}, seed ${c.seed}, ${c.iterations} iterations`, () => {
    const native = nativeSolve(['--seed', String(c.seed), '--strategy', c.strategy, '--neighborhood-size', String(c.m),
      '--replan', c.replan, '--accept', c.accept, '--max-iterations', String(c.iterations)]);
    const session = loadedSession();
    const configured = session.configure({ seed: c.seed, strategy: c.strategy, neighborhoodSize: c.m, replan: c.replan, accept: c.accept, maxIterations: c.iterations });
    assert.ok(configured.ok, configured.message);
    const started = session.start();
    assert.ok(started.ok, started.message);
    const report = runToEnd(session);
    assert.equal(report.iterations, c.iterations);
    assert.equal(report.stopReason, 'iteration limit');
    assert.equal(native.initial.sum_of_costs, session.curve()[3] + session.instance().sumOfDistances);
    assert.equal(report.sumOfCosts, native.final.sum_of_costs);
    assert.equal(session.solutionHash(), native.solution_hash);
    assert.deepEqual(session.validate(), { ok: true, message: '' });
    assert.equal(session.conflicts(10).length, 0);
  });
}

// The learned strategies with the determinism check's tiny models, on the map they were trained
// on, from a scenario the module generates.
for (const strategy of ['svm', 'ori-svm']) {
  test(`wasm equals native: ${strategy} with its test model, 120 iterations`, () => {
    const data = path.join(root, 'tests/data');
    const checkMap = fs.readFileSync(path.join(data, 'determinism-check.map'), 'utf8');
    const model = path.join(data, `check-${strategy}.json`);
    const generated = lnslab.generateScenario(checkMap, 'determinism-check.map', 110, 9);
    assert.ok(generated.ok, generated.message);
    const scen = path.join(work, `check-${strategy}.scen`);
    fs.writeFileSync(scen, generated.scenText);
    const out = path.join(work, `check-${strategy}.json`);
    execFileSync(cli, ['solve', '--map', path.join(data, 'determinism-check.map'), '--scen', scen, '--agents', '110', '--seed', '4',
      '--strategy', strategy, '--model', model, '--max-iterations', '120', '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
    const native = JSON.parse(fs.readFileSync(out, 'utf8'));
    const session = new lnslab.Session();
    assert.ok(session.load(checkMap, generated.scenText, 110).ok);
    const configured = session.configure({ seed: 4, strategy, model: fs.readFileSync(model, 'utf8'), maxIterations: 120 });
    assert.ok(configured.ok, configured.message);
    assert.ok(session.start().ok);
    const report = runToEnd(session);
    assert.equal(report.iterations, 120);
    assert.equal(report.sumOfCosts, native.final.sum_of_costs);
    assert.equal(session.solutionHash(), native.solution_hash);
    assert.ok(native.neighborhoods_tried > 120, 'some iterations tried several candidates');
  });
}

// The contextual bandit started from a prior that a native run saved: the same run in both.
test('wasm equals native: contextual from a saved prior, 150 iterations', () => {
  const prior = path.join(work, 'prior.json');
  execFileSync(cli, ['solve', '--map', instance.map, '--scen', instance.scen, '--agents', String(instance.agents), '--seed', '1',
    '--strategy', 'contextual', '--max-iterations', '150', '--save-learned', prior], { stdio: ['ignore', 'ignore', 'inherit'] });
  const out = path.join(work, 'contextual-prior.json');
  execFileSync(cli, ['solve', '--map', instance.map, '--scen', instance.scen, '--agents', String(instance.agents), '--seed', '2',
    '--strategy', 'contextual', '--model', prior, '--max-iterations', '150', '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
  const native = JSON.parse(fs.readFileSync(out, 'utf8'));
  const session = new lnslab.Session();
  assert.ok(session.load(mapText, scenText, instance.agents).ok);
  const configured = session.configure({ seed: 2, strategy: 'contextual', model: fs.readFileSync(prior, 'utf8'), maxIterations: 150 });
  assert.ok(configured.ok, configured.message);
  assert.ok(session.start().ok);
  const report = runToEnd(session);
  assert.equal(report.iterations, 150);
  assert.equal(report.sumOfCosts, native.final.sum_of_costs);
  assert.equal(session.solutionHash(), native.solution_hash);
});

test('a model for another map or setting is refused with its reason', () => {
  const session = loadedSession();
  const model = fs.readFileSync(path.join(root, 'tests/data/check-svm.json'), 'utf8');
  assert.deepEqual(session.configure({ strategy: 'svm', model }), {
    ok: false,
    message: "model: the model was trained on map 'determinism-check' (24x24), not on this 32x32 map",
  });
  assert.deepEqual(session.configure({ strategy: 'svm' }), {
    ok: false,
    message: 'svm needs a trained model: give --model F (maps/models/ holds one per benchmark map; lnslab train svm makes others)',
  });
  assert.deepEqual(session.configure({ strategy: 'svm', model: '{"format": "lnslab-svm-model", "version": 2}' }), {
    ok: false,
    message: 'model: model format version 2 is not supported (this lnslab reads version 1)',
  });
});

test('wasm startFrom equals native --init-paths', () => {
  const initPaths = path.join(work, 'init.txt');
  nativeSolve(['--seed', '2', '--time-limit', '0', '--paths', initPaths]);
  const native = nativeSolve(['--seed', '2', '--init-paths', initPaths, '--strategy', 'random-walk', '--max-iterations', '500']);
  const session = loadedSession();
  assert.ok(session.configure({ seed: 2, strategy: 'random-walk', maxIterations: 500 }).ok);
  const started = session.startFrom(fs.readFileSync(initPaths, 'utf8'));
  assert.ok(started.ok, started.message);
  const report = runToEnd(session);
  assert.equal(report.sumOfCosts, native.final.sum_of_costs);
  assert.equal(session.solutionHash(), native.solution_hash);
  assert.equal(session.exportPaths().split('\n')[0].slice(0, 9), 'Agent 0: ');
});

test('a malformed map returns the parser message with its line', () => {
  const session = new lnslab.Session();
  const bad = 'type octile\nheight 2\nwidth 2\nmap\n..\n.x\n';
  assert.deepEqual(session.load(bad, scenText, 1), {
    ok: false,
    message: "map line 6: unknown cell 'x' at column 1 (expected . G S passable or @ O T W blocked)",
  });
  assert.deepEqual(session.step(10), { ok: false, message: 'the search has not been started' });
});

test('too many agents and bad settings are reported, not thrown', () => {
  const session = new lnslab.Session();
  const tooMany = session.load(mapText, scenText, 100000);
  assert.equal(tooMany.ok, false);
  assert.match(tooMany.message, /^the scenario has \d+ agents, 100000 requested$/);
  const strategies = lnslab.registries().strategies.map((e) => e.name).join(', ');
  assert.deepEqual(session.configure({ strategy: 'greedy' }), { ok: false, message: `strategy must be one of ${strategies}, got 'greedy'` });
  assert.deepEqual(session.configure({ neighborhoodSize: 0 }), { ok: false, message: "neighborhood-size must be a whole number in [1, 1000000000], got '0'" });
  assert.deepEqual(session.start(), { ok: false, message: 'no instance loaded', attempts: 0, initialTimeMs: 0, plannerCalls: 0 });
});

test('an invalid solution is shown with its conflicts', () => {
  const session = loadedSession();
  // Every agent waits at agent 0's start: vertex conflicts from t = 0 on.
  const info = session.instance();
  const start0 = info.starts[0];
  const x = start0 % info.width;
  const y = Math.floor(start0 / info.width);
  const text = Array.from({ length: instance.agents }, (_, i) => `Agent ${i}: (${x},${y})->(${x},${y})`).join('\n') + '\n';
  const inspected = session.inspectPaths(text, 10);
  assert.equal(inspected.ok, true);
  assert.equal(inspected.valid, false);
  assert.equal(inspected.conflicts.length, 10 * 5);
  assert.deepEqual(Array.from(inspected.conflicts.subarray(0, 5)), [0, 0, 1, start0, 0]);
  assert.match(session.startFrom(text).message, /^not a valid solution: /);
});

test('generated instances match lnslab gen', () => {
  const made = lnslab.generateMap({ type: 'random', width: 20, height: 16, obstacles: 15, seed: 4 });
  assert.ok(made.ok, made.message);
  const mapFile = path.join(work, 'gen.map');
  execFileSync(cli, ['gen', 'map', '--type', 'random', '--width', '20', '--height', '16', '--obstacles', '15', '--seed', '4', '--out', mapFile], { stdio: 'ignore' });
  assert.equal(made.mapText, fs.readFileSync(mapFile, 'utf8'));
  const scen = lnslab.generateScenario(made.mapText, 'gen.map', 30, 9);
  assert.ok(scen.ok, scen.message);
  const scenFile = path.join(work, 'gen.scen');
  execFileSync(cli, ['gen', 'scen', '--map', mapFile, '--agents', '30', '--seed', '9', '--out', scenFile], { stdio: 'ignore' });
  assert.equal(scen.scenText, fs.readFileSync(scenFile, 'utf8'));
});
