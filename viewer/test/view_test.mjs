// The viewer in a real browser: makes a small `randcuts run` result and its
// page (`randcuts view`), opens it from disk in headless Chromium (Debian's,
// through playwright-core), and checks numerically that it works: no console
// error, the mesh is drawn (not blank) with the partition function's dark
// edges, stepping through three cuts with the arrow keys and the slider moves
// the drawn cut (red pixels lie on the projected cut, and change where the
// cuts are), the segmentation and the side-by-side comparison show, the PNG
// export downloads a picture. Screenshots are kept in --out (CI artefacts).
//
//   node view_test.mjs --randcuts build/bin/randcuts --out build/viewer-test
//
// Exit 0 = passed, 1 = failed, 77 = skipped (no Chromium / playwright-core).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { inflateSync } from 'node:zlib';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []));
const randcuts = args.randcuts || join(root, 'build', 'bin', 'randcuts');
const out = resolve(args.out || join(root, 'build', 'viewer-test'));
const chromiumPath = process.env.RANDCUTS_CHROMIUM || '/usr/bin/chromium';
const started = Date.now();

function skip(why) {
  console.log(`SKIPPED: ${why}`);
  process.exit(77);
}
if (!existsSync(chromiumPath)) skip(`no Chromium at ${chromiumPath} (Debian package chromium; scripts/test.sh installs it)`);
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  skip(`playwright-core is not installed (npm ci in viewer/): ${e.message}`);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

// --- Minimal PNG decoder (8-bit RGB/RGBA, non-interlaced: Chromium's screenshots).
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, colorType = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('ascii', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error('unsupported PNG');
      colorType = body[9];
    } else if (type === 'IDAT') idat.push(body);
    pos += 12 + len;
  }
  const bpp = colorType === 6 ? 4 : colorType === 2 ? 3 : 0;
  if (!bpp) throw new Error(`unsupported PNG colour type ${colorType}`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * bpp, px = new Uint8Array(width * height * 4);
  let prev = new Uint8Array(stride), cur = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? cur[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let p = line[i];
      if (f === 1) p += a;
      else if (f === 2) p += b;
      else if (f === 3) p += (a + b) >> 1;
      else if (f === 4) { const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c); p += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      cur[i] = p & 255;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 3; k++) px[4 * (y * width + x) + k] = cur[x * bpp + k];
      px[4 * (y * width + x) + 3] = bpp === 4 ? cur[x * bpp + 3] : 255;
    }
    [prev, cur] = [cur, prev];
  }
  return { width, height, px };
}

const isBackground = (px, i) => px[i] > 248 && px[i + 1] > 248 && px[i + 2] > 248;
const isCut = (px, i) => px[i] > 150 && px[i + 1] < 130 && px[i + 2] < 110 && px[i] - px[i + 1] > 60;
const isDark = (px, i) => Math.max(px[i], px[i + 1], px[i + 2]) < 90;

function stats(img, x0 = 0, x1 = img.width) {
  let mesh = 0, dark = 0, cut = 0, total = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = 4 * (y * img.width + x);
      total++;
      if (!isBackground(img.px, i)) mesh++;
      if (isDark(img.px, i)) dark++;
      if (isCut(img.px, i)) cut++;
    }
  }
  return { mesh: mesh / total, dark, cut };
}

function distanceToSegments(x, y, segments) {
  let best = Infinity;
  for (const [ax, ay, bx, by] of segments) {
    const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
    best = Math.min(best, Math.hypot(x - (ax + t * dx), y - (ay + t * dy)));
  }
  return best;
}

// Fraction of the pixels selected by `pick(i)` within `radius` px of `segments`.
function fractionNear(img, pick, segments, radius = 6) {
  let n = 0, near = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      const i = 4 * (y * img.width + x);
      if (!pick(i)) continue;
      n++;
      if (distanceToSegments(x + 0.5, y + 0.5, segments) <= radius) near++;
    }
  }
  return { n, fraction: n ? near / n : 0 };
}

// --- Data: a small run on the embedded elephant, and a second segmentation to compare.
mkdirSync(out, { recursive: true });
const mesh = args.mesh || join(root, 'datasets', 'meshes', 'elephant.off');
const runDir = join(out, 'run');
const sh = (...a) => execFileSync(randcuts, a, { stdio: ['ignore', 'pipe', 'inherit'] }).toString();
sh('run', mesh, '--out', runDir, '-n', '120', '-k', '5', '--seed', '1', '--top', '10', '--quiet', '--no-view');
const otherSeg = join(out, 'concavity.seg');
sh('segment', mesh, '-m', 'concavity', '-k', '5', '-o', otherSeg, '--max-faces', '0', '--quiet');
const pagePath = join(out, 'view.html');
sh('view', runDir, '--seg', otherSeg, '-o', pagePath);
console.log(`page: ${pagePath} (${(readFileSync(pagePath).length / 1024).toFixed(0)} KiB), data after ${((Date.now() - started) / 1000).toFixed(1)} s`);

// --- The browser.
const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--headless=new', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--disable-default-apps', '--disable-extensions'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`network request ${r.url()}`); });
  await page.goto('file://' + pagePath);
  await page.waitForFunction(() => window.randcutsViewer && window.randcutsViewer.ready, null, { timeout: 60000 });
  const viewer = (expr) => page.evaluate(expr);
  const canvas = page.locator('#stage canvas');
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  async function shot(name) {
    await settle();
    const buf = await canvas.screenshot();
    writeFileSync(join(out, name + '.png'), buf);
    return decodePng(buf);
  }

  // Partition function view.
  const initial = await viewer(() => window.randcutsViewer.state());
  check(initial.mode === 'partition', `opens on the partition function (${initial.mode})`);
  const pf = await shot('partition');
  const pfStats = stats(pf);
  check(pfStats.mesh > 0.08, `the mesh is drawn: ${(100 * pfStats.mesh).toFixed(1)}% of the canvas is not background`);
  check(pfStats.dark > 40, `partition-function edges darken the surface: ${pfStats.dark} dark pixels`);

  // Three cuts, with the arrow keys, then back with the slider.
  await page.keyboard.press('c');
  const cuts = [];
  for (let rank = 1; rank <= 3; rank++) {
    if (rank > 1) await page.keyboard.press('ArrowRight');
    const st = await viewer(() => window.randcutsViewer.state());
    check(st.mode === 'cuts' && st.cut === rank, `cut ${rank} selected (mode ${st.mode}, cut ${st.cut})`);
    const img = await shot(`cut${rank}`);
    const segments = await viewer(() => window.randcutsViewer.projectCut(0));
    const info = await page.locator('#cut-info').innerText();
    const near = fractionNear(img, (i) => isCut(img.px, i), segments);
    check(near.n > 30, `cut ${rank} is drawn: ${near.n} cut-coloured pixels`);
    check(near.fraction > 0.9, `cut ${rank}: ${(100 * near.fraction).toFixed(1)}% of its pixels lie within 6 px of the projected cut`);
    check(new RegExp(`rank ${rank}\\b`).test(info) && /consistency/.test(info) && /multiplicity/.test(info) && /length/.test(info),
      `cut ${rank}: rank, consistency, multiplicity and length shown`);
    cuts.push({ img, segments });
    if (rank === 1) await page.screenshot({ path: join(out, 'page-cuts.png') });  // the whole page (docs/gallery/viewer.png)
  }
  // Each later cut against the first (neighbouring ranks can differ only on the hidden side).
  for (let k = 1; k < 3; k++) {
    const a = cuts[0], b = cuts[k];
    const changed = (i) => isCut(a.img.px, i) !== isCut(b.img.px, i);
    const near = fractionNear(a.img, changed, [...a.segments, ...b.segments]);
    check(near.n > 30 && near.fraction > 0.9,
      `cut 1 -> ${k + 1}: ${near.n} pixels change colour, ${(100 * near.fraction).toFixed(1)}% of them where the two cuts are`);
  }
  await page.locator('#cut-slider').fill('1');
  const back = await viewer(() => window.randcutsViewer.state());
  check(back.cut === 1, `the slider selects cut 1 again (${back.cut})`);
  const again = await shot('cut1-again');
  let diff = 0;
  for (let i = 0; i < again.px.length; i += 4) if (Math.abs(again.px[i] - cuts[0].img.px[i]) > 8) diff++;
  check(diff < 0.002 * again.width * again.height, `cut 1 renders the same again (${diff} pixels differ)`);

  // Segmentation: several distinct colours.
  await page.keyboard.press('s');
  const seg = await shot('segmentation');
  const hues = new Map();
  for (let i = 0; i < seg.px.length; i += 4) {
    const r = seg.px[i], g = seg.px[i + 1], b = seg.px[i + 2], mx = Math.max(r, g, b), mn = Math.min(r, g, b);
    if (mx - mn < 40) continue;  // grey or white
    let h = mx === r ? (g - b) / (mx - mn) : mx === g ? 2 + (b - r) / (mx - mn) : 4 + (r - g) / (mx - mn);
    h = Math.floor(((h + 6) % 6) * 4);  // 24 hue bins
    hues.set(h, (hues.get(h) || 0) + 1);
  }
  const bins = [...hues.values()].filter((n) => n > 0.003 * seg.width * seg.height).length;
  check(bins >= 3, `segmentation in colours: ${bins} hue bins with > 0.3% of the pixels`);
  const segRows = await page.locator('#seg-table tbody tr').count();
  check(segRows === 5, `the segments are listed (${segRows} rows for -k 5)`);

  // Side by side: ours against the concavity segmentation, with metrics.
  await page.keyboard.press('v');
  const st = await viewer(() => window.randcutsViewer.state());
  check(st.compare && st.panels === 2, `compare mode with ${st.panels} panels`);
  const cmp = await shot('compare');
  await page.screenshot({ path: join(out, 'page-compare.png') });
  const half = Math.floor(cmp.width / 2);
  const left = stats(cmp, 0, half), right = stats(cmp, half, cmp.width);
  check(left.mesh > 0.05 && right.mesh > 0.05, `both halves show the mesh (${(100 * left.mesh).toFixed(1)}%, ${(100 * right.mesh).toFixed(1)}%)`);
  const overlay = await page.locator('#overlay-right').innerText();
  check(/1−RI \d\.\d{3}/.test(overlay), `the right panel states its metrics against ours: "${overlay.replace(/\s+/g, ' ').slice(0, 90)}..."`);
  await page.keyboard.press('p');
  const cmpPf = await shot('compare-partition');
  check(stats(cmpPf, 0, half).dark > 40, 'compare + partition function: the left panel shows its partition function');

  // Picture export.
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#save-png').click()]);
  const exported = join(out, 'export.png');
  await download.saveAs(exported);
  const png = readFileSync(exported);
  const exportedImage = decodePng(png);
  check(png.subarray(1, 4).toString() === 'PNG' && exportedImage.width === cmp.width && stats(exportedImage).mesh > 0.05,
    `Save PNG downloads the view (${download.suggestedFilename()}, ${exportedImage.width}x${exportedImage.height})`);

  // Orbit and zoom with the mouse change the picture.
  await page.keyboard.press('v');
  await page.keyboard.press('c');
  const before = await shot('before-orbit');
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 5 });
  await page.mouse.up();
  await page.mouse.wheel(0, -300);
  const after = await shot('after-orbit');
  let moved = 0;
  for (let i = 0; i < after.px.length; i += 4) if (Math.abs(after.px[i] - before.px[i]) > 30) moved++;
  check(moved > 0.01 * after.width * after.height, `orbit + zoom change ${(100 * moved / (after.width * after.height)).toFixed(1)}% of the pixels`);

  const fps = await viewer(() => window.randcutsViewer.measureFps(2));
  console.log(`info: ${fps.fps.toFixed(1)} frames/s while orbiting (${st.panels} panels data, 1 shown; SwiftShader software rendering)`);

  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
} finally {
  await browser.close();
}
console.log(`screenshots: ${out}; ${((Date.now() - started) / 1000).toFixed(1)} s`);
if (failures) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
