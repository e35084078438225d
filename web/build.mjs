// Builds the two page templates the C++ report writer embeds (docs/REPORT.md):
//   OUT_DIR/replay_page.html  src/replay_page.html + page.css + src/replay/main.js bundled with three.js
//                             and OrbitControls by esbuild into one classic script (an IIFE), so the page
//                             needs no module loading and works from file:// with no network;
//   OUT_DIR/run_page.html     src/run_page.html + page.css.
//   OUT_DIR/paper_page.html   src/paper_page.html + page.css.
// Usage: node web/build.mjs OUT_DIR   (run by CMake; the packages come from `npm ci --prefix web`).
import { build } from 'esbuild';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outDir = process.argv[2];
if (!outDir) {
  console.error('usage: node build.mjs OUT_DIR');
  process.exit(2);
}

const css = readFileSync(join(here, 'src/page.css'), 'utf8');
const bundle = await build({
  entryPoints: [join(here, 'src/replay/main.js')],
  bundle: true,
  format: 'iife',
  minify: true,
  legalComments: 'inline',  // three.js's MIT notice stays in the page
  target: 'es2020',
  write: false,
});
const script = bundle.outputFiles[0].text;
// The script is inlined in a <script> element, which ends at the first "</script".
if (/<\/script/i.test(script)) throw new Error('the bundle contains "</script": it cannot be inlined');

// Replaces the build markers; the C++ writer's markers (<!--@SNAKEBOT_...@-->) must survive untouched.
function page(template, parts, cppMarkers) {
  let html = readFileSync(join(here, 'src', template), 'utf8');
  for (const [marker, text] of Object.entries(parts)) {
    if (!html.includes(marker)) throw new Error(`${template}: no ${marker}`);
    html = html.replace(marker, () => text);
  }
  for (const marker of cppMarkers)
    if (!html.includes(marker)) throw new Error(`${template}: no ${marker}`);
  return html;
}

mkdirSync(outDir, { recursive: true });
writeFileSync(join(outDir, 'replay_page.html'),
              page('replay_page.html', { '/*@PAGE_CSS@*/': css, '/*@REPLAY_JS@*/': script },
                   ['<!--@SNAKEBOT_FIGURES@-->', '<!--@SNAKEBOT_RECORDING@-->']));
writeFileSync(join(outDir, 'paper_page.html'),
              page('paper_page.html', { '/*@PAGE_CSS@*/': css },
                   ['<!--@SNAKEBOT_SUBTITLE@-->', '<!--@SNAKEBOT_SECTIONS@-->']));
writeFileSync(join(outDir, 'run_page.html'),
              page('run_page.html', { '/*@PAGE_CSS@*/': css },
                   ['<!--@SNAKEBOT_TITLE@-->', '<!--@SNAKEBOT_SUBTITLE@-->', '<!--@SNAKEBOT_CONVERGENCE@-->',
                    '<!--@SNAKEBOT_BEST@-->']));
