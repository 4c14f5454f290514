// Where instances come from: the manifest `make web` writes (lnslab's bundled maps and, when on
// disk, the MovingAI benchmark), files the user opens or drops, and maps and scenarios the core
// generates. Everything ends up as map and scenario text handed to the worker.

import { mapFileName } from './share.js';

/** The manifest: {bundled: [...], movingai: [...]}, each {map, folder, scenarios, agents, defaultScenario}, and
 * models: [{map, strategy, file}] (trained models of learned strategies). */
export async function loadManifest() {
  try {
    const response = await fetch('manifest.json');
    if (!response.ok) throw new Error(response.statusText);
    return await response.json();
  } catch {
    return { bundled: [], movingai: [], models: [] };
  }
}

/** The manifest entry of map source `map` ({kind: bundled|movingai, name}), or undefined. */
export function manifestEntry(manifest, map) {
  if (!map || (map.kind !== 'bundled' && map.kind !== 'movingai')) return undefined;
  return manifest[map.kind].find((e) => e.map === map.name);
}

async function fetchText(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`could not fetch ${url}: ${response.status} ${response.statusText}`);
  return response.text();
}

/** Sorts opened or dropped files by kind: {map, scen, paths}, each {name, text} or undefined. */
export async function readFiles(fileList) {
  const out = {};
  for (const file of fileList) {
    const kind = file.name.endsWith('.map') ? 'map' : file.name.endsWith('.scen') ? 'scen' : 'paths';
    out[kind] = { name: file.name, text: await file.text() };
  }
  return out;
}

/** The texts of an instance: {mapText, mapFile, scenText, scenFile}. `map` and `scen` are the
 * sources (see share.js); `files` holds opened files; `client` generates what is generated.
 * Throws an Error with a readable message when something is missing. */
export async function resolveTexts({ manifest, map, scen, agents, files, client }) {
  let mapText;
  let mapFile;
  if (map.kind === 'bundled' || map.kind === 'movingai') {
    const entry = manifestEntry(manifest, map);
    if (!entry) throw new Error(`no map '${map.name}' in this build`);
    mapFile = `${map.name}.map`;
    mapText = await fetchText(`${entry.folder}/${mapFile}`);
  } else if (map.kind === 'generated') {
    const made = await client.request('generateMap', { options: map });
    if (!made.ok) throw new Error(made.message);
    mapText = made.mapText;
    mapFile = mapFileName(map);
  } else {
    if (!files.map || files.map.name !== map.name) throw new Error(`open the map file ${map.name} first`);
    mapText = files.map.text;
    mapFile = map.name;
  }
  let scenText;
  let scenFile;
  if (scen.kind === 'generated') {
    const made = await client.request('generateScenario', { mapText, mapName: mapFile, agents, seed: scen.seed });
    if (!made.ok) throw new Error(made.message);
    scenText = made.scenText;
    scenFile = `random scenario (seed ${scen.seed})`;
  } else if (files.scen && files.scen.name === scen.name) {
    scenText = files.scen.text;
    scenFile = scen.name;
  } else {
    const entry = manifestEntry(manifest, map);
    if (!entry || !entry.scenarios.includes(scen.name)) throw new Error(`open the scenario file ${scen.name} first`);
    scenText = await fetchText(`${entry.folder}/${scen.name}`);
    scenFile = scen.name;
  }
  return { mapText, mapFile, scenText, scenFile };
}
