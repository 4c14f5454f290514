// Share and export: the URL hash (instance, agents, seed, configuration, compare rows), the
// equivalent `lnslab solve` command line, and downloads of the solution and the curve.

const SOLVER_KEYS = { init: 'init', initlimit: 'initTimeLimit', replan: 'replan', strategy: 'strategy', m: 'neighborhoodSize', accept: 'accept', budget: 'budget', pace: 'pace' };
// The hash key of a part's option is its setting name after this prefix, e.g. opt.adaptive-decay.
const OPTION_PREFIX = 'opt.';

/** The map source as text: bundled:NAME, movingai:NAME, gen:TYPE:W:H:OBSTACLES:SEED, file:NAME. */
export function mapSpecText(map) {
  if (map.kind === 'generated') return ['gen', map.type, map.width, map.height, map.obstacles, map.seed].join(':');
  return `${map.kind}:${map.name}`;
}

/** The inverse of mapSpecText (null when malformed). */
export function parseMapSpec(text) {
  const [kind, ...rest] = (text ?? '').split(':');
  if (kind === 'gen' && rest.length === 5) {
    const [type, width, height, obstacles, seed] = rest;
    return { kind: 'generated', type, width: Number(width), height: Number(height), obstacles: Number(obstacles), seed: Number(seed) };
  }
  if (['bundled', 'movingai', 'file'].includes(kind) && rest.length >= 1) return { kind, name: rest.join(':') };
  return null;
}

/** The scenario source as text: gen:SEED (random scenario) or a file name. */
export function scenSpecText(scen) {
  return scen.kind === 'generated' ? `gen:${scen.seed}` : scen.name;
}

/** The inverse of scenSpecText. */
export function parseScenSpec(text) {
  if (!text) return null;
  if (text.startsWith('gen:')) return { kind: 'generated', seed: Number(text.slice(4)) };
  return { kind: 'file', name: text };
}

/** The hash for `state` = {map, scen, agents, seed, solver: {..., options: {setting name: text}},
 * view, compare: [{strategy, neighborhoodSize, replan}], compareBudget}. */
export function encodeHash(state) {
  const params = new URLSearchParams();
  if (state.map) params.set('map', mapSpecText(state.map));
  if (state.scen) params.set('scen', scenSpecText(state.scen));
  params.set('agents', state.agents);
  params.set('seed', state.seed);
  for (const [key, field] of Object.entries(SOLVER_KEYS)) params.set(key, state.solver[field]);
  for (const [name, text] of Object.entries(state.solver.options ?? {})) params.set(OPTION_PREFIX + name, text);
  if (state.view && state.view !== 'solve') params.set('view', state.view);
  if (state.compare?.length) {
    params.set('cmp', state.compare.map((c) => `${c.strategy}/${c.neighborhoodSize}/${c.replan}`).join(','));
    params.set('cmpbudget', state.compareBudget);
  }
  return '#' + params.toString();
}

/** What a hash says, as far as it says it (absent parts are left undefined). */
export function decodeHash(hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const out = { solver: {} };
  if (params.has('map')) out.map = parseMapSpec(params.get('map'));
  if (params.has('scen')) out.scen = parseScenSpec(params.get('scen'));
  if (params.has('agents')) out.agents = Number(params.get('agents'));
  if (params.has('seed')) out.seed = Number(params.get('seed'));
  for (const [key, field] of Object.entries(SOLVER_KEYS)) if (params.has(key)) out.solver[field] = params.get(key);
  const options = [...params].filter(([key]) => key.startsWith(OPTION_PREFIX));
  if (options.length) out.solver.options = Object.fromEntries(options.map(([key, text]) => [key.slice(OPTION_PREFIX.length), text]));
  if (params.has('view')) out.view = params.get('view');
  if (params.has('cmp')) {
    out.compare = params.get('cmp').split(',').map((row) => {
      const [strategy, m, replan] = row.split('/');
      return { strategy, neighborhoodSize: Number(m), replan };
    });
  }
  if (params.has('cmpbudget')) out.compareBudget = Number(params.get('cmpbudget'));
  return out;
}

function quote(text) {
  return /^[\w./:=@%+-]+$/.test(text) ? text : `'${text.replace(/'/g, `'\\''`)}'`;
}

/** The file name a map source has on disk (for generated maps, the one the command writes). */
export function mapFileName(map) {
  return map.kind === 'generated' ? `gen-${map.type}-${map.width}x${map.height}-${map.obstacles}-${map.seed}.map` : `${map.name}.map`;
}

function mapPath(map) {
  if (map.kind === 'bundled') return `maps/${map.name}.map`;
  if (map.kind === 'movingai') return `"\${LNSLAB_MAPS:-../shared/maps}"/${quote(map.name)}.map`;
  return quote(mapFileName(map));
}

/** The shell commands (run from the repository root after `make build`) that solve the same
 * instance with the same seed and configuration natively: every general setting,
 * `--<name> <value>` for each option in `solver.options` (those changed from their defaults) and
 * `--<name> <file>` for each opened file in `solver.files` (e.g. a model). */
export function nativeCommand(state) {
  const lnslab = 'build/native/native/lnslab';
  const lines = [];
  const { map, scen, solver } = state;
  if (map.kind === 'generated') {
    const size = map.type === 'warehouse' ? '' : ` --width ${map.width} --height ${map.height}`;
    const obstacles = map.type === 'random' ? ` --obstacles ${map.obstacles} --seed ${map.seed}` : '';
    lines.push(`${lnslab} gen map --type ${map.type}${size}${obstacles} --out ${mapPath(map)}`);
  }
  let scenPath;
  if (scen.kind === 'generated') {
    scenPath = `gen-${scen.seed}-${state.agents}.scen`;
    lines.push(`${lnslab} gen scen --map ${mapPath(map)} --agents ${state.agents} --seed ${scen.seed} --out ${scenPath}`);
  } else if (map.kind === 'bundled') {
    scenPath = `maps/${quote(scen.name)}`;
  } else if (map.kind === 'movingai') {
    scenPath = `"\${LNSLAB_MAPS:-../shared/maps}"/${quote(scen.name)}`;
  } else {
    scenPath = quote(scen.name);
  }
  const options = [
    `--map ${mapPath(map)}`, `--scen ${scenPath}`, `--agents ${state.agents}`, `--seed ${state.seed}`,
    `--init ${solver.init}`, `--init-time-limit ${solver.initTimeLimit}`, `--replan ${solver.replan}`,
    `--strategy ${solver.strategy}`, `--neighborhood-size ${solver.neighborhoodSize}`, `--accept ${solver.accept}`,
    `--time-limit ${solver.budget}`,
    ...Object.entries(solver.options ?? {}).map(([name, text]) => `--${name} ${quote(String(text))}`),
    // An opened model is named by its file; a shipped one the command line finds by itself.
    ...Object.entries(solver.files ?? {}).map(([name, file]) => `--${name} ${quote(file)}`),
  ];
  lines.push(`${lnslab} solve ${options.join(' ')}`);
  return lines.join(' && \\\n  ');
}

/** The curve as CSV: one row per improvement point. */
export function curveCsv(points) {
  const rows = ['iteration,core_time_s,wall_time_s,delay'];
  for (const p of points) rows.push(`${p.iteration},${(p.coreTimeMs / 1000).toFixed(6)},${(p.wallTimeMs / 1000).toFixed(6)},${p.delay}`);
  return rows.join('\n') + '\n';
}

/** Offers `text` as a download named `name`. */
export function download(name, text, type = 'text/plain') {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Copies `text` to the clipboard; falls back to a prompt where the clipboard is refused. */
export async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    window.prompt('Copy this:', text);
    return false;
  }
}
