// Browser test of the replay page (docs/REPORT.md), run by CTest as `browser_report`:
//   node report_page.test.mjs SNAKEBOT_BINARY SOURCE_DIR OUT_DIR
// Writes a replay of genomes/sidewinding.xml into OUT_DIR, opens its report.html from file:// in headless
// Debian Chromium (software WebGL) and checks that the 3D view draws, that the scrub bar moves the body,
// that play/pause and the orbit camera work, that the page fetches nothing and logs no errors, and that
// obstacles in the recording's world are drawn. Keeps screenshots in OUT_DIR. Set-up: support.mjs.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { WEBGL_ARGS, checks, launchBrowser, openPage, parseArgs } from './support.mjs';

const { binary, sourceDir, outDir } = parseArgs('report_page.test.mjs');

const replayDir = join(outDir, 'replay');
// From the source directory, so that the page is titled with the repository path of the genome.
execFileSync(binary, ['replay', 'genomes/sidewinding.xml', '--out', replayDir],
             { cwd: sourceDir, stdio: 'inherit' });
const pagePath = join(replayDir, 'report.html');
const recording = JSON.parse(readFileSync(join(replayDir, 'recording.json'), 'utf8'));
const head = recording.body.head;
const last = recording.frames.length - 1;

// The same page with two obstacles in its world section (no world has them yet).
const OPEN = '<script type="application/json" id="snakebot-recording">';
function withObstacles(html) {
  const start = html.indexOf(OPEN) + OPEN.length;
  const end = html.indexOf('</script>', start);
  const rec = JSON.parse(html.slice(start, end));
  rec.world.obstacles.push(
    { size: [0.4, 4, 0.4], position: [1, 0, 0.2], orientation: [1, 0, 0, 0], dynamic: false, mass: 0 },
    { size: [0.3, 0.3, 0.3], position: [-1, 0, 0.15], orientation: [1, 0, 0, 0], dynamic: true, mass: 0.5 });
  rec.frames.forEach((f, i) => f.obstacles.push({ position: [-1, 0.01 * i, 0.15], orientation: [1, 0, 0, 0] }));
  return html.slice(0, start) + JSON.stringify(rec).replaceAll('<', '\\u003c') + html.slice(end);
}
const obstaclesPath = join(outDir, 'obstacles.html');
writeFileSync(obstaclesPath, withObstacles(readFileSync(pagePath, 'utf8')));

const browser = await launchBrowser(sourceDir, WEBGL_ARGS);
const { check, failed } = checks();

// Opens `path` once the 3D view has drawn a few frames.
const open = (path) => openPage(browser, path, {
  viewport: { width: 1280, height: 900 },
  ready: () => window.snakebotDebug && window.snakebotDebug.renders() > 2,
});

// Luminance statistics of a PNG, decoded by the browser itself.
async function pixelStats(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const canvas = new OffscreenCanvas(img.width, img.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const { data } = ctx.getImageData(0, 0, img.width, img.height);
    let sum = 0, sum2 = 0;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2];
      sum += y;
      sum2 += y * y;
      colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    }
    const n = data.length / 4;
    return { mean: sum / n, std: Math.sqrt(sum2 / n - (sum / n) ** 2), colours: colours.size };
  }, png.toString('base64'));
}

// Share of pixels that differ between two PNGs of the same size.
async function changedShare(page, a, b) {
  return page.evaluate(async ([pa, pb]) => {
    const load = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      c.getContext('2d').drawImage(img, 0, 0);
      return c.getContext('2d').getImageData(0, 0, img.width, img.height).data;
    };
    const [x, y] = [await load(pa), await load(pb)];
    let changed = 0;
    for (let i = 0; i < x.length; i += 4)
      if (Math.abs(x[i] - y[i]) + Math.abs(x[i + 1] - y[i + 1]) + Math.abs(x[i + 2] - y[i + 2]) > 30) ++changed;
    return changed / (x.length / 4);
  }, [a.toString('base64'), b.toString('base64')]);
}

const distance = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
// Waits for the next rendered frames, so that a screenshot shows the state just set.
const settle = (page) => page.evaluate(() => new Promise((done) => {
  const target = window.snakebotDebug.renders() + 2;
  const poll = () => (window.snakebotDebug.renders() >= target ? done() : requestAnimationFrame(poll));
  poll();
}));

const { page, problems } = await open(pagePath);
const canvas = page.locator('#view3d canvas');
const scrub = page.locator('#scrub');

await check('the page shows the gait\'s numbers and the five figures', async () => {
  assert.match(await page.locator('#result').innerText(), /fitness\s+\d+\.\d\d/);
  assert.equal(await page.locator('#valid-badge').innerText(), recording.result.valid ? 'valid' : 'invalid');
  assert.equal(await page.locator('figure svg').count(), 5);
});

await check('play/pause toggles playback and playing advances time', async () => {
  assert.equal(await page.evaluate(() => window.snakebotDebug.playing()), true);  // it starts playing
  await page.locator('#play').click();
  assert.equal(await page.evaluate(() => window.snakebotDebug.playing()), false);
  const t0 = await page.evaluate(() => window.snakebotDebug.time());
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => window.snakebotDebug.time()), t0);
  await page.locator('#play').click();
  await page.waitForFunction((t) => window.snakebotDebug.time() !== t, t0, { timeout: 10000 });
  await page.locator('#play').click();
});

let atStart, atEnd;
await check('the scrub bar moves the body to the recorded pose', async () => {
  await scrub.fill('0');
  assert.equal(await page.evaluate(() => window.snakebotDebug.playing()), false);  // scrubbing pauses
  const h0 = await page.evaluate(() => window.snakebotDebug.headPosition());
  assert.ok(distance(h0, recording.frames[0].position[head]) < 1e-9, `head at ${h0}`);
  await settle(page);
  atStart = await canvas.screenshot();
  await scrub.fill(String(last));
  const h1 = await page.evaluate(() => window.snakebotDebug.headPosition());
  assert.ok(distance(h1, recording.frames[last].position[head]) < 1e-9, `head at ${h1}`);
  assert.ok(distance(h0, h1) > 1, 'the head travelled');
  assert.match(await page.locator('#clock').innerText(), new RegExp(`step ${recording.frames[last].step} /`));
  await settle(page);
  atEnd = await canvas.screenshot();
  const share = await changedShare(page, atStart, atEnd);
  assert.ok(share > 0.002, `only ${share} of the pixels changed`);
});

await check('the WebGL canvas draws something (not blank)', async () => {
  const stats = await pixelStats(page, atEnd);
  assert.ok(stats.std > 8 && stats.colours > 200, JSON.stringify(stats));
});

await check('dragging orbits the camera', async () => {
  const box = await canvas.boundingBox();
  const before = await canvas.screenshot();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 200, box.y + box.height / 2 + 40, { steps: 8 });
  await page.mouse.up();
  await settle(page);
  const after = await canvas.screenshot();
  assert.ok(await changedShare(page, before, after) > 0.05, 'the view did not change');
});

await check('screenshots kept', async () => {
  await page.reload();
  await page.waitForFunction(() => window.snakebotDebug && window.snakebotDebug.renders() > 2);
  await scrub.fill(String(Math.round(last * 0.6)));
  await settle(page);
  await page.screenshot({ path: join(outDir, 'report.png') });
  await page.screenshot({ path: join(outDir, 'report_full.png'), fullPage: true });
});

await check('no console errors, page errors or network requests', async () => {
  assert.deepEqual(problems, []);
});

const withBoxes = await open(obstaclesPath);
await check('obstacles in the recording\'s world are drawn', async () => {
  assert.equal(await withBoxes.page.evaluate(() => window.snakebotDebug.obstacles), 2);
  await withBoxes.page.locator('#scrub').fill(String(last));
  await settle(withBoxes.page);
  await withBoxes.page.screenshot({ path: join(outDir, 'obstacles.png') });
  assert.deepEqual(withBoxes.problems, []);
});

await browser.close();
console.log(failed() ? 'browser_report: FAILED' : `browser_report: passed (screenshots in ${outDir})`);
process.exit(failed() ? 1 : 0);
