// share.js without a browser: the URL hash round-trips, and "copy native command" gives command
// lines that really build and solve the instance the page shows (run here in a scratch folder
// that sees the repository's build/ and maps/).

import assert from 'node:assert/strict';
import { execSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';
import { decodeHash, encodeHash, nativeCommand } from '../share.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const web = path.resolve(root, process.env.LNSLAB_WEB ?? 'build/web');
const { default: createLnslab } = await import(path.join(web, 'lnslab.mjs'));
const lnslab = await createLnslab({ wasmBinary: fs.readFileSync(path.join(web, 'lnslab.wasm')) });

const solver = { init: 'pp', initTimeLimit: 10, replan: 'pbs', strategy: 'intersection', neighborhoodSize: 12, accept: 'non-worsening', budget: 0, pace: 0 };

test('the URL hash round-trips instance, agents, seed, solver and compare rows', () => {
  const state = {
    map: { kind: 'generated', type: 'random', width: 40, height: 30, obstacles: 20, seed: 3 },
    scen: { kind: 'generated', seed: 7 },
    agents: 90,
    seed: 5,
    solver: { ...solver, options: { 'adaptive-reaction': '0.05', 'pbs-node-limit': '200' } },
    view: 'compare',
    compare: [{ strategy: 'random-walk', neighborhoodSize: 8, replan: 'pp' }, { strategy: 'adaptive', neighborhoodSize: 16, replan: 'pbs' }],
    compareBudget: 3,
  };
  const back = decodeHash(encodeHash(state));
  assert.deepEqual(back.map, state.map);
  assert.deepEqual(back.scen, state.scen);
  assert.equal(back.agents, 90);
  assert.equal(back.seed, 5);
  assert.equal(back.view, 'compare');
  assert.deepEqual(back.compare, state.compare);
  assert.equal(back.compareBudget, 3);
  for (const [key, value] of Object.entries(solver)) assert.equal(String(back.solver[key]), String(value), key);
  assert.deepEqual(back.solver.options, state.solver.options);
  assert.deepEqual(decodeHash('#map=bundled:lnslab-empty-16-16&scen=lnslab-empty-16-16-1.scen').map, { kind: 'bundled', name: 'lnslab-empty-16-16' });
});

// Runs the native command in a scratch folder and returns its "sum of dists" line's number.
function nativeSumOfDistances(command) {
  const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-share-'));
  try {
    fs.symlinkSync(path.join(root, 'build'), path.join(scratch, 'build'));
    fs.symlinkSync(path.join(root, 'maps'), path.join(scratch, 'maps'));
    const out = execSync(command, { cwd: scratch, encoding: 'utf8', shell: '/bin/bash' });
    return Number(out.match(/sum of dists\s+(\d+)/)[1]);
  } finally {
    fs.rmSync(scratch, { recursive: true, force: true });
  }
}

test('the native command of a generated instance solves the same instance', () => {
  const map = { kind: 'generated', type: 'random', width: 24, height: 20, obstacles: 15, seed: 2 };
  const state = { map, scen: { kind: 'generated', seed: 4 }, agents: 40, seed: 1, solver };
  const made = lnslab.generateMap(map);
  const scen = lnslab.generateScenario(made.mapText, 'gen-random-24x20-15-2.map', 40, 4);
  const session = new lnslab.Session();
  assert.ok(session.load(made.mapText, scen.scenText, 40).ok);
  assert.equal(nativeSumOfDistances(nativeCommand(state)), session.instance().sumOfDistances);
});

test('the native command of a bundled instance names its files in maps/', () => {
  const state = { map: { kind: 'bundled', name: 'lnslab-empty-16-16' }, scen: { kind: 'file', name: 'lnslab-empty-16-16-2.scen' }, agents: 30, seed: 9, solver };
  const command = nativeCommand(state);
  assert.equal(command, 'build/native/native/lnslab solve --map maps/lnslab-empty-16-16.map --scen maps/lnslab-empty-16-16-2.scen ' +
    '--agents 30 --seed 9 --init pp --init-time-limit 10 --replan pbs --strategy intersection --neighborhood-size 12 ' +
    '--accept non-worsening --time-limit 0');
  const session = new lnslab.Session();
  assert.ok(session.load(fs.readFileSync(path.join(root, 'maps/lnslab-empty-16-16.map'), 'utf8'),
    fs.readFileSync(path.join(root, 'maps/lnslab-empty-16-16-2.scen'), 'utf8'), 30).ok);
  assert.equal(nativeSumOfDistances(command), session.instance().sumOfDistances);
});

// Every option a registry entry declares, set on the page, becomes a flag the native CLI takes.
test('the native command carries the options of each part, and the CLI accepts them', () => {
  const parameters = new Map(lnslab.parameters().map((p) => [p.name, p]));
  const registries = lnslab.registries();
  const parts = { strategy: registries.strategies, replan: registries.replanners, init: registries.initialSolvers };
  const state = { map: { kind: 'bundled', name: 'lnslab-empty-16-16' }, scen: { kind: 'file', name: 'lnslab-empty-16-16-2.scen' }, agents: 30, seed: 9 };
  const session = new lnslab.Session();
  assert.ok(session.load(fs.readFileSync(path.join(root, 'maps/lnslab-empty-16-16.map'), 'utf8'),
    fs.readFileSync(path.join(root, 'maps/lnslab-empty-16-16-2.scen'), 'utf8'), 30).ok);
  // A learned strategy needs a model of the map, opened as a file: train a tiny one per setting.
  const models = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-share-models-'));
  const modelFor = (strategy) => {
    const file = path.join(models, `${strategy}.json`);
    execSync(`build/native/native/lnslab train svm --map maps/lnslab-empty-16-16.map --agents 20 --scenes 1 ` +
      `--validation-scenes 1 --iterations 2 ${strategy === 'ori-svm' ? '--setting ori' : '--size 4'} --out ${file}`, { cwd: root });
    return file;
  };
  for (const [part, entries] of Object.entries(parts)) {
    // Neural strategies are native-only: the page never offers them.
    for (const entry of entries.filter((e) => e.options.length > 0 && !e.neural)) {
      // Text options (e.g. a model file's contents) have no default worth passing on.
      const options = Object.fromEntries(entry.options.filter((name) => parameters.get(name).type !== 'text')
        .map((name) => [name, parameters.get(name).default]));
      const files = entry.learned ? { model: modelFor(entry.name) } : {};
      const command = nativeCommand({ ...state, solver: { ...solver, [part]: entry.name, options, files } });
      assert.match(command, new RegExp(` --${part} ${entry.name} `));
      for (const name of Object.keys(options)) assert.match(command, new RegExp(` --${name} \\S+`), name);
      if (entry.learned) assert.match(command, / --model \S+\.json$/);
      assert.equal(nativeSumOfDistances(command), session.instance().sumOfDistances, command);
    }
  }
  fs.rmSync(models, { recursive: true, force: true });
});
