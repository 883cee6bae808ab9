// Bundles the viewer (src/main.js with three.js) into ONE HTML template:
//   node build.mjs OUTPUT.html
// The template holds the data marker that `randcuts view` replaces with the
// result's JSON, so the page opens from disk with no server and no network.
// Runs offline: esbuild and three.js come from node_modules (npm ci).
import { readFileSync, renameSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const output = process.argv[2];
if (!output) {
  console.error('usage: node build.mjs OUTPUT.html');
  process.exit(2);
}
const DATA_MARKER = '__RANDCUTS_VIEW_DATA__';

const result = await esbuild.build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'eof',
  write: false,
  logLevel: 'warning',
});
const js = result.outputFiles[0].text;
if (js.includes(DATA_MARKER)) throw new Error('the bundle must not contain the data marker');
const template = readFileSync(join(here, 'src', 'index.html'), 'utf8');
if (template.split(DATA_MARKER).length !== 2) throw new Error('src/index.html must hold the data marker once');
const bundleMarker = '<!--RANDCUTS_BUNDLE-->';
if (!template.includes(bundleMarker)) throw new Error('src/index.html lacks ' + bundleMarker);
// The data script comes before the bundle, so the data marker is the first match.
if (template.indexOf(DATA_MARKER) > template.indexOf(bundleMarker)) throw new Error('the data must precede the bundle');
const page = template.replace(bundleMarker, () => '<script>' + js.replace(/<\/(script)/gi, '<\\/$1') + '</script>');

mkdirSync(dirname(output), { recursive: true });
const tmp = `${output}.tmp.${process.pid}`;
writeFileSync(tmp, page);
renameSync(tmp, output);
console.log(`viewer page template: ${output} (${(page.length / 1024).toFixed(0)} KiB)`);
