// Readers for the typed arrays the wasm module hands out (layouts documented in
// wasm/bindings.cpp). Pure unpacking: no MAPF logic.

/** Packed paths [n, offsets (n + 1), vertices...] as {count, offsets, vertices} views. */
export function unpackPaths(packed) {
  if (!packed || packed.length === 0) return { count: 0, offsets: new Int32Array(1), vertices: new Int32Array(0) };
  const count = packed[0];
  return { count, offsets: packed.subarray(1, count + 2), vertices: packed.subarray(count + 2) };
}

/** Vertex of path `i` of unpacked `paths` at integer time `t` (the last vertex after its end). */
export function vertexAt(paths, i, t) {
  const begin = paths.offsets[i];
  const length = paths.offsets[i + 1] - begin;
  return paths.vertices[begin + Math.min(t, length - 1)];
}

/** The largest path length minus one: how long an animation of `paths` runs. */
export function makespan(paths) {
  let longest = 0;
  for (let i = 0; i < paths.count; ++i) longest = Math.max(longest, paths.offsets[i + 1] - paths.offsets[i] - 1);
  return longest;
}

/** Curve points from a Float64Array of [coreTimeMs, wallTimeMs, iteration, delay] quadruples. */
export function unpackCurve(flat) {
  const points = [];
  for (let k = 0; k + 3 < flat.length; k += 4) {
    points.push({ coreTimeMs: flat[k], wallTimeMs: flat[k + 1], iteration: flat[k + 2], delay: flat[k + 3] });
  }
  return points;
}

const conflictKinds = ['vertex', 'swap', 'target'];

/** Conflicts from an Int32Array of [kind, first, second, vertex, time] quintuples. */
export function unpackConflicts(flat) {
  const conflicts = [];
  for (let k = 0; k + 4 < flat.length; k += 5) {
    conflicts.push({ kind: conflictKinds[flat[k]], first: flat[k + 1], second: flat[k + 2], vertex: flat[k + 3], time: flat[k + 4] });
  }
  return conflicts;
}
