// Turns lnslab-bench's JSON output into a markdown table of one LNS iteration with PP vs PBS:
// per scene, strategy and neighborhood size, microseconds per iteration and delay improvement per
// iteration, with PBS/PP ratios.
//   node bench/summarize.mjs results.json > summary.md
import { readFileSync } from 'node:fs';

const results = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const rows = new Map();  // "scene|strategy|M" -> {pp, pbs}
for (const b of results.benchmarks) {
  const parts = b.name.split('/');
  if (parts[0] !== 'lns_iteration' || b.error_occurred) continue;
  const [, map, agents, replanner, strategy, size] = parts;
  const key = `${map}/${agents}|${strategy}|${size}`;
  if (!rows.has(key)) rows.set(key, {});
  rows.get(key)[replanner] = {
    us: b.real_time,  // the benchmarks report microseconds
    improvement: b.improvement,
    success: b.success_rate,
  };
}

const fmt = (x, digits = 1) => (x === undefined ? '-' : x.toFixed(digits));
const ratio = (a, b) => (a === undefined || b === undefined || b === 0 ? '-' : (a / b).toFixed(2));
console.log('| scene | strategy | M | PP µs/iter | PBS µs/iter | PBS/PP time | PP Δdelay/iter | PBS Δdelay/iter | PBS/PP Δdelay | PP Δdelay/ms | PBS Δdelay/ms |');
console.log('|---|---|---|---|---|---|---|---|---|---|---|');
for (const [key, { pp, pbs }] of rows) {
  const [scene, strategy, size] = key.split('|');
  const perMs = (r) => (r ? fmt((r.improvement / r.us) * 1000, 2) : '-');
  console.log(`| ${scene} | ${strategy} | ${size} | ${fmt(pp?.us)} | ${fmt(pbs?.us)} | ${ratio(pbs?.us, pp?.us)} | ` +
              `${fmt(pp?.improvement, 2)} | ${fmt(pbs?.improvement, 2)} | ${ratio(pbs?.improvement, pp?.improvement)} | ` +
              `${perMs(pp)} | ${perMs(pbs)} |`);
}
for (const b of results.benchmarks) {
  if (b.error_occurred) {
    console.log(`\nskipped ${b.name}: ${b.error_message}`);
  }
}
