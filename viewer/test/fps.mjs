// Frame rate of a viewer page in headless Chromium (Debian's, SwiftShader
// software rendering): load time, then frames per second while orbiting
// (a requestAnimationFrame loop turning the camera) in every view.
//
//   node fps.mjs PAGE.html [--seconds 5] [--width 1280 --height 800] [--noaa]
//
// Prints one JSON object. Not part of ctest (README "Viewer" gives the numbers).
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

// CPU seconds (user + system) used so far by process `root` and its
// descendants (Chromium's browser, GPU and renderer processes): a figure that
// depends much less on the machine's other load than frames per wall second.
const CLK_TCK = Number(execFileSync('getconf', ['CLK_TCK']).toString()) || 100;
function cpuSeconds(root) {
  const procs = new Map();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');  // fields from 3 on
      procs.set(Number(d), { ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]) });
    } catch { /* exited */ }
  }
  let ticks = 0;
  const inTree = (pid) => { for (let p = pid, n = 0; p > 1 && n < 64; p = procs.get(p)?.ppid ?? 0, n++) if (p === root) return true; return false; };
  for (const [pid, p] of procs) if (inTree(pid)) ticks += p.ticks;
  return ticks / CLK_TCK;
}

const argv = process.argv.slice(2);
const opt = (name, dflt) => { const i = argv.indexOf('--' + name); return i >= 0 ? argv[i + 1] : dflt; };
const page_path = resolve(argv[0]);
const seconds = Number(opt('seconds', 5));
const width = Number(opt('width', 1280)), height = Number(opt('height', 800));

const browser = await chromium.launch({
  executablePath: process.env.RANDCUTS_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--headless=new', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const result = { page: page_path, viewport: [width, height], seconds_per_measurement: seconds };
const pid = process.pid;  // Chromium runs as children of this script
result.load_average_before = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).map(Number);
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const t = Date.now();
  await page.goto('file://' + page_path + (argv.includes('--noaa') ? '#noaa' : ''));
  await page.waitForFunction(() => window.randcutsViewer && window.randcutsViewer.ready, null, { timeout: 300000 });
  result.ready_seconds = (Date.now() - t) / 1000;
  result.page_timings = await page.evaluate(() => window.randcutsViewer.timings);
  result.renderer = await page.evaluate(() => {
    const gl = document.querySelector('#stage canvas').getContext('webgl2');
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  const st = await page.evaluate(() => window.randcutsViewer.state());
  result.fps = {};
  const views = [['partition', 'p'], ['cuts', 'c'], ['segmentation', 's']];
  if (st.panels > 1) views.push(['compare (segmentation)', 'v']);
  for (const [name, key] of views) {
    const t0 = Date.now();
    await page.keyboard.press(key);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const first = (Date.now() - t0) / 1000;  // the first draw of a view builds its geometry and shaders
    await page.evaluate(() => window.randcutsViewer.measureFps(1));  // warm-up
    const cpu0 = cpuSeconds(pid);
    const m = await page.evaluate((s) => window.randcutsViewer.measureFps(s), seconds);
    const cpu = cpuSeconds(pid) - cpu0;
    result.fps[name] = { first_switch_seconds: first, ...m, cpu_seconds: cpu, cpu_ms_per_frame: 1000 * cpu / Math.max(m.frames, 1) };
  }
  result.errors = errors;
  result.load_average_after = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).map(Number);
} finally {
  await browser.close();
}
console.log(JSON.stringify(result, null, 2));
