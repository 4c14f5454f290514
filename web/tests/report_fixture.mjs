// A real report summary for the Results view's tests: the tiny plan (bench/plans/tiny.json, six
// LNS cells with an iteration limit) run by the native CLI, then `lnslab report --no-figures`.
//   LNSLAB_CLI (default build/native/native/lnslab)

import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const cli = path.resolve(root, process.env.LNSLAB_CLI ?? 'build/native/native/lnslab');

/** Runs the tiny plan and its report in a scratch folder; returns summary.json's text. */
export function tinyReportSummary() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-results-'));
  try {
    const plan = path.join(root, 'bench/plans/tiny.json');
    execFileSync(cli, ['eval', plan, '--run-dir', path.join(dir, 'run'), '--jobs', '2'], { stdio: 'pipe' });
    execFileSync(cli, ['report', path.join(dir, 'run/results.sqlite'), '--out', path.join(dir, 'report'), '--no-figures'], { stdio: 'pipe' });
    return fs.readFileSync(path.join(dir, 'report/summary.json'), 'utf8');
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}
