// Browser test of the paper page (docs/EXPERIMENTS.md "paper"), run by CTest as `browser_paper`:
//   node paper_page.test.mjs SNAKEBOT_BINARY SOURCE_DIR OUT_DIR
// Runs a tiny `snakebot experiment paper` into OUT_DIR/paper, opens its paper.html from file:// in headless
// Debian Chromium and checks that every section of the seed's Section 3 is there with its verdicts, figures
// and plots, that the best gaits' replay links lead to files that exist, that the page fetches nothing and
// logs no errors. Keeps a screenshot in OUT_DIR. Set-up: support.mjs.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { checks, launchBrowser, openPage, parseArgs } from './support.mjs';

const { binary, sourceDir, outDir } = parseArgs('paper_page.test.mjs');

const paperDir = join(outDir, 'paper');
rmSync(paperDir, { recursive: true, force: true });
execFileSync(binary, ['experiment', 'paper', '--out', paperDir, '--grid-levels', '1', '--threads', '2',
  '--quiet', '--set', 'gp.population=12', '--set', 'gp.generations=1', '--set', 'trial.steps=20',
  '--set', 'world.box_count=8', '--set', 'world.rugged_count=10'], { stdio: 'inherit' });

const SECTIONS = ['sidewinding', 'forward', 'tunnel', 'head', 'robustness', 'adaptation', 'adaptation_limp_hops', 'serpenoid',
  'seed_literal', 'rolling_resistance'];
const browser = await launchBrowser(sourceDir);
const { check, failed } = checks();

const pagePath = join(paperDir, 'paper.html');
const { page, problems } = await openPage(browser, pagePath, { viewport: { width: 1300, height: 1000 } });

await check('every section of the seed\'s Section 3 is on the page, in the paper\'s order', async () => {
  const ids = await page.$$eval('section.paper-section', (s) => s.map((e) => e.id));
  assert.deepEqual(ids, SECTIONS.map((s) => `section-${s}`));
  const headings = await page.$$eval('section.paper-section h2', (h) => h.map((e) => e.textContent));
  for (const n of ['3.1', '3.2', '3.3']) assert.ok(headings.some((h) => h.startsWith(n)), `no ${n} heading`);
});

await check('the page opens with the answer in five lines, before the verdicts', async () => {
  assert.equal(await page.locator('#answer ul.answer li').count(), 5);
  const order = await page.$$eval('section', (s) => s.map((e) => e.id));
  assert.ok(order.indexOf('answer') < order.indexOf('verdicts'), order.join(' '));
});

await check('the verdict table has every claim graded (none pending after a finished run)', async () => {
  const outcomes = await page.$$eval('#verdicts tr.verdict', (r) => r.map((e) => e.dataset.outcome));
  assert.equal(outcomes.length, 28);
  for (const o of outcomes)
    assert.ok(['reproduced', 'partly', 'not reproduced', 'inconclusive', 'not measured'].includes(o), o);
  assert.equal(await page.locator('p.pending').count(), 0);
});

await check('each section shows its figures beside the seed\'s, and its plot', async () => {
  for (const s of SECTIONS) {
    const rows = await page.locator(`#section-${s} table.figures-table tr`).count();
    assert.ok(rows > 2, `${s}: ${rows} rows`);
  }
  for (const s of ['sidewinding', 'forward', 'tunnel', 'head', 'adaptation', 'adaptation_limp_hops'])
    assert.equal(await page.locator(`#figure-${s}-plot svg`).count(), 1, `${s} plot`);
});

await check('every sidewinding run has its ground tracks drawn, with its measured class, and the worlds are shown', async () => {
  const captions = await page.$$eval('#section-sidewinding .figures.small figcaption', (c) => c.map((e) => e.textContent));
  assert.equal(captions.length, 10);
  for (const c of captions) assert.ok(/runs\/run_\d\d: \S+ \S+, tracks at [\d.]+ deg/.test(c), c);
  for (const w of ['boxes', 'burial', 'rugged', 'pen'])
    assert.equal(await page.locator(`#figure-robustness-${w} svg`).count(), 1, w);
});

await check('the best gaits are drawn as the seed draws them, and their replays exist', async () => {
  for (const f of ['top_view', 'cs_around_cm', 'ground_contacts', 'front_view'])
    assert.equal(await page.locator(`#figure-sidewinding-${f} svg`).count(), 1, f);
  // One body snapshot at least in the sidewinder's top view; ids made unique across sections.
  assert.ok(await page.locator('#figure-sidewinding-top_view svg .snapshot').count() > 0);
  const ids = await page.$$eval('[id]', (e) => e.map((x) => x.id));
  assert.equal(new Set(ids).size, ids.length, 'duplicate ids');
  const links = await page.$$eval('a.replay', (a) => a.map((e) => e.href));
  assert.ok(links.length >= 4, `${links.length} replay links`);
  for (const l of links) assert.ok(existsSync(fileURLToPath(l)), `missing ${l}`);
});

await check('no network, no console errors', async () => {
  assert.deepEqual(problems, []);
});

await browser.close();

// The README's picture of the campaign's page is drawn by scripts/page_screenshot.mjs: it draws this page,
// and refuses one that asks the network for anything.
await check('scripts/page_screenshot.mjs draws the page, and refuses one that fetches', async () => {
  const script = join(sourceDir, 'scripts', 'page_screenshot.mjs');
  const png = join(outDir, 'paper.png');
  rmSync(png, { force: true });
  execFileSync(process.execPath, [script, pagePath, png, '1300', '1000'], { stdio: 'pipe' });
  assert.deepEqual([...readFileSync(png).subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], 'not a PNG');
  const fetching = join(outDir, 'fetching.html');
  writeFileSync(fetching, '<!doctype html><title>x</title><img src="http://example.invalid/x.png">');
  const refused = join(outDir, 'fetching.png');
  rmSync(refused, { force: true });
  assert.throws(() => execFileSync(process.execPath, [script, fetching, refused], { stdio: 'pipe' }),
    (e) => e.status === 1 && /network request/.test(e.stderr.toString()));
  assert.ok(!existsSync(refused), 'a picture of a page that fetched');
});
if (failed()) process.exit(1);
console.log(`paper page: ${pagePath}`);
