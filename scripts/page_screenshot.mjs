// The picture of a page that a repository browser (which shows no HTML) can show, e.g. the campaign's page in
// the README:
//   node scripts/page_screenshot.mjs results/full/paper.html docs/img/paper.png [WIDTH HEIGHT]
// Headless Debian Chromium as the browser tests drive it (tests/browser/support.mjs); refuses to write the
// picture of a page that logged an error or asked the network for anything.
import { existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, openPage } from '../tests/browser/support.mjs';

const [pageArg, outArg, width = '1300', height = '1100'] = process.argv.slice(2);
if (!outArg || !(Number(width) > 0) || !(Number(height) > 0)) {
  console.error('usage: node scripts/page_screenshot.mjs PAGE.html OUT.png [WIDTH HEIGHT]');
  process.exit(2);
}
if (!existsSync(pageArg)) {
  console.error(`${pageArg}: no such page`);
  process.exit(2);
}
const sourceDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const browser = await launchBrowser(sourceDir);
try {
  const viewport = { width: Number(width), height: Number(height) };
  const { page, problems } = await openPage(browser, resolve(pageArg), { viewport });
  if (problems.length > 0) {
    console.error(`${pageArg}: ${problems.join('; ')}`);
    process.exitCode = 1;
  } else {
    await page.screenshot({ path: outArg, fullPage: false });
    console.log(`${outArg}: ${width} x ${height} of ${pageArg}`);
  }
} finally {
  await browser.close();
}
