// Headless Chromium (Debian's /usr/bin/chromium) through playwright-core, on the page served
// from a folder on 127.0.0.1, for the browser test and the frame-rate measurement.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { serve } from '../../scripts/serve.mjs';

/** Serves `folder` and opens a fresh headless Chromium at 1280×800; returns {page, url, close}. */
export async function openBrowser(folder) {
  const server = await serve(folder, 0);
  const url = `http://127.0.0.1:${server.address().port}/`;
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'lnslab-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1280, height: 800 },
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  const close = async () => {
    await context.close();
    server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { page, url, errors, close };
}

/** The number in element `selector` (thousands separators dropped; NaN for '–'). */
export async function numberIn(page, selector) {
  return Number((await page.textContent(selector)).replace(/,/g, ''));
}
