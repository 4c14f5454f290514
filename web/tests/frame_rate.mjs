// `make bench-fps`: the page's frame rate in headless Chromium while it solves and animates
// den520d with 700 agents (MovingAI, needs it in the build: LNSLAB_MAPS at `make web` time).
// Counts requestAnimationFrame callbacks over a few seconds and reports frames per second and
// the longest gap between two frames.
//   node web/tests/frame_rate.mjs <build/web folder>     FPS_SECONDS (default 5)

import path from 'node:path';
import { numberIn, openBrowser } from './browser_support.mjs';

const folder = path.resolve(process.argv[2] ?? 'build/web');
const seconds = Number(process.env.FPS_SECONDS ?? 5);
const browser = await openBrowser(folder);
const { page } = browser;
try {
  await page.goto(`${browser.url}#map=movingai:den520d&scen=den520d-random-1.scen&agents=700&seed=0&strategy=random-walk&m=8&budget=600`);
  await page.waitForFunction(() => /Ready|Could not/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  if (!/Ready/.test(await page.textContent('#status'))) throw new Error(`den520d did not load: ${await page.textContent('#error')}`);
  await page.click('#start');
  await page.waitForFunction(() => /Searching/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
  await page.selectOption('#speed', '10');
  if ((await page.textContent('#play')) === 'Play') await page.click('#play');
  const before = await numberIn(page, '#iterations');
  const frames = await page.evaluate((duration) => new Promise((resolve) => {
    const start = performance.now();
    let count = 0;
    let last = start;
    let longest = 0;
    const tick = (now) => {
      count += 1;
      longest = Math.max(longest, now - last);
      last = now;
      if (now - start < duration * 1000) requestAnimationFrame(tick);
      else resolve({ fps: count / ((now - start) / 1000), longest });
    };
    requestAnimationFrame(tick);
  }), seconds);
  const after = await numberIn(page, '#iterations');
  const playing = (await page.textContent('#play')) === 'Pause';
  console.log(`den520d/700 solving (${after - before} iterations in ${seconds} s) and animating (${playing ? 'playing' : 'not playing'}): ` +
    `${frames.fps.toFixed(1)} frames/s, longest frame gap ${frames.longest.toFixed(1)} ms`);
  if (browser.errors.length) throw new Error(`page errors: ${browser.errors.join('; ')}`);
} finally {
  await browser.close();
}
