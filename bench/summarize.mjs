// Turns lnslab-bench's JSON output into markdown tables: one LNS iteration per replan solver (per
// scene, strategy and neighborhood size, microseconds per iteration and delay improvement per
// iteration, each solver's time and gain as a ratio to PP's), then the initial solves (ms and
// delay of the first solution per scene and solver).
//   node bench/summarize.mjs results.json > summary.md
import { readFileSync } from 'node:fs';

const results = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const rows = new Map();  // "scene|strategy|M" -> {replanner: {us, improvement}}
const replanners = [];   // in the order the benchmarks name them (pp first)
const initial = new Map();  // scene -> {solver: {ms, delay}}
const solvers = [];
for (const b of results.benchmarks) {
  const parts = b.name.split('/');
  if (b.error_occurred) continue;
  if (parts[0] === 'initial_solve') {
    const [, map, agents, solver] = parts;
    if (!solvers.includes(solver)) solvers.push(solver);
    const scene = `${map}/${agents}`;
    if (!initial.has(scene)) initial.set(scene, {});
    initial.get(scene)[solver] = { ms: b.real_time, delay: b.delay };
    continue;
  }
  if (parts[0] !== 'lns_iteration') continue;
  const [, map, agents, replanner, strategy, size] = parts;
  if (!replanners.includes(replanner)) replanners.push(replanner);
  const key = `${map}/${agents}|${strategy}|${size}`;
  if (!rows.has(key)) rows.set(key, {});
  rows.get(key)[replanner] = {
    us: b.real_time,  // the benchmarks report microseconds
    improvement: b.improvement,
  };
}

const fmt = (x, digits = 1) => (x === undefined ? '-' : x.toFixed(digits));
const ratio = (a, b) => (a === undefined || b === undefined || b === 0 ? '-' : (a / b).toFixed(2));
const upper = (name) => name.toUpperCase();
const others = replanners.filter((r) => r !== 'pp');
const header = ['scene', 'strategy', 'M',
  ...replanners.map((r) => `${upper(r)} µs/iter`),
  ...others.map((r) => `${upper(r)}/PP time`),
  ...replanners.map((r) => `${upper(r)} Δdelay/iter`),
  ...others.map((r) => `${upper(r)}/PP Δdelay`),
  ...replanners.map((r) => `${upper(r)} Δdelay/ms`)];
if (rows.size > 0) {
  console.log(`| ${header.join(' | ')} |`);
  console.log(`|${header.map(() => '---').join('|')}|`);
}
for (const [key, byReplanner] of rows) {
  const [scene, strategy, size] = key.split('|');
  const pp = byReplanner.pp;
  const perMs = (r) => (r ? fmt((r.improvement / r.us) * 1000, 2) : '-');
  const cells = [scene, strategy, size,
    ...replanners.map((r) => fmt(byReplanner[r]?.us)),
    ...others.map((r) => ratio(byReplanner[r]?.us, pp?.us)),
    ...replanners.map((r) => fmt(byReplanner[r]?.improvement, 2)),
    ...others.map((r) => ratio(byReplanner[r]?.improvement, pp?.improvement)),
    ...replanners.map((r) => perMs(byReplanner[r]))];
  console.log(`| ${cells.join(' | ')} |`);
}
if (initial.size > 0) {
  const head = ['scene', ...solvers.map((s) => `${s} ms`), ...solvers.map((s) => `${s} delay`)];
  console.log(`${rows.size > 0 ? '\n' : ''}| ${head.join(' | ')} |`);
  console.log(`|${head.map(() => '---').join('|')}|`);
  for (const [scene, bySolver] of initial) {
    console.log(`| ${[scene, ...solvers.map((s) => fmt(bySolver[s]?.ms)), ...solvers.map((s) => fmt(bySolver[s]?.delay, 0))].join(' | ')} |`);
  }
}
for (const b of results.benchmarks) {
  if (b.error_occurred) {
    console.log(`\nskipped ${b.name}: ${b.error_message}`);
  }
}
