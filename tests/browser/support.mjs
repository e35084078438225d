// What the browser tests share (report_page.test.mjs, paper_page.test.mjs): their command line, headless
// Debian Chromium driven by web/node_modules/playwright-core, named checks that report and go on, and
// pages opened from file:// that record every console error, page error and network request.
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const CHROMIUM = '/usr/bin/chromium';
// No sandbox (the tests may run as root) and no background traffic (the test machine may have no network).
const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
// SwiftShader, for WebGL without a GPU (the replay page's 3D view).
export const WEBGL_ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

// `node SCRIPT SNAKEBOT_BINARY SOURCE_DIR OUT_DIR`: the three arguments CTest passes (exit 2 without
// them), and exit 1 when Chromium is not installed.
export function parseArgs(script) {
  const [binary, sourceDir, outArg] = process.argv.slice(2);
  if (!outArg) {
    console.error(`usage: node ${script} SNAKEBOT_BINARY SOURCE_DIR OUT_DIR`);
    process.exit(2);
  }
  if (!existsSync(CHROMIUM)) {
    console.error(`${CHROMIUM} is missing: apt-get install chromium (README, set-up)`);
    process.exit(1);
  }
  return { binary: resolve(binary), sourceDir, outDir: resolve(outArg) };
}

// Headless Chromium; playwright-core comes from web/node_modules (npm ci --prefix web), like three.js.
export async function launchBrowser(sourceDir, extraArgs = []) {
  const { chromium } = createRequire(join(sourceDir, 'web', 'package.json'))('playwright-core');
  return chromium.launch({ executablePath: CHROMIUM, args: [...CHROMIUM_ARGS, ...extraArgs] });
}

// Named checks: each prints ok or FAIL with its stack and the run goes on; failed() says whether any did.
export function checks() {
  let anyFailed = false;
  return {
    async check(name, body) {
      try {
        await body();
        console.log(`ok    ${name}`);
      } catch (e) {
        anyFailed = true;
        console.log(`FAIL  ${name}\n${e.stack || e}`);
      }
    },
    failed: () => anyFailed,
  };
}

// Opens `path` in a new page of `viewport` size and records console errors, uncaught exceptions and any
// request that leaves the file in `problems`; waits for `ready` (a function run in the page) if given,
// else for the load event.
export async function openPage(browser, path, { viewport, ready } = {}) {
  const page = await browser.newPage({ viewport });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) problems.push(`network request: ${r.url()}`);
  });
  await page.goto(pathToFileURL(path).href);
  if (ready) await page.waitForFunction(ready, null, { timeout: 60000 });
  else await page.waitForLoadState('load');
  return { page, problems };
}
