// The web page's performance (issue 13 item 5; docs/performance.md, "The web page"): in
// headless chromium (WebGL2 on SwiftShader here), for each scene and size,
//   - illum's page frame time: the median of many frames drawn one after the other with
//     window.illum.draw() (the page's API, which returns once the frame is on the canvas); on a
//     page without it, the module's own illum_draw through Module.ccall (the same call the page
//     makes; labelled); on a page with neither, the time to illumReady of a reload (an upper
//     bound; labelled);
//   - three.js's frame time on the same scene (bench/web/three.html: MeshPhongMaterial, the same
//     lights, canvas size and tessellation), in the same browser, interleaved with illum's;
//   - the time from navigation to the first complete frame (performance.now() when the page sets
//     window.illumReady / threeReady, which counts from navigation start), fresh context each
//     load (nothing cached);
//   - the native frame time of the OpenGL renderer on this machine's OpenGL (llvmpipe here):
//     BUILD/gl_frames (bench/web/gl_frames.cpp, the same scene and size), and the whole
//     `illum render --renderer gl` command for one picture;
// and the site's size, gzip -9 per file (scenes/ left out). Prints Markdown tables, writes
// OUT/frame_times.json and, for the picture size, side-by-side PNGs (illum | three.js |
// three.js matched) into IMAGES.
//
//   node bench/web/frame_times.mjs [--site build-web/site] [--modules web/node_modules]
//        [--build build] [--illum BUILD/illum] [--scenes sphere,two-lights,...] [--sizes 800x600,320x240]
//        [--frames 30] [--rounds 3] [--loads 5] [--native-runs 5] [--out DIR] [--images DIR]
//        [--picture-size 320x240] [--illum-query present=cpu] [--chromium /usr/bin/chromium]
//
// Serves the site, bench/web, bench/scenes and three.js on 127.0.0.1 on a free port (stopped at
// the end); nothing comes from the internet. bench/web/run.sh is the one command.
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf('--' + name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const site = path.resolve(opt('site', path.join(root, 'build-web', 'site')));
const modules = path.resolve(opt('modules', path.join(root, 'web', 'node_modules')));
const build = path.resolve(opt('build', path.join(root, 'build')));
const illumExe = path.resolve(opt('illum', path.join(build, 'illum')));
const outDir = path.resolve(opt('out', path.join(root, 'build-web', 'bench')));
const imagesDir = opt('images', '') ? path.resolve(opt('images', '')) : path.join(outDir, 'images');
const chromiumPath = opt('chromium', '/usr/bin/chromium');
const frames = Number(opt('frames', 30)), rounds = Number(opt('rounds', 3));
const loads = Number(opt('loads', 5)), nativeRuns = Number(opt('native-runs', 5));
const parseSize = (s) => s.split('x').map(Number);
const sizes = opt('sizes', '800x600,320x240').split(',').map(parseSize);
const pictureSize = parseSize(opt('picture-size', '320x240'));
// scene name -> URL on the server (and file in the tree)
// (scenes/NAME.json, the site's copy of the example scenes, else bench/scenes/NAME.json)
const sceneUrl = (name) => (fs.existsSync(path.join(root, 'scenes', name + '.json')) ? '/scenes/' : '/bench/scenes/') + name + '.json';
const sceneFile = (name) => path.join(root, sceneUrl(name).slice(1));
const scenes = opt('scenes', 'empty,sphere,two-lights,primitives,overlays,decompose,mesh100k').split(',');

for (const [what, p] of [['site', path.join(site, 'index.html')], ['three.js', path.join(modules, 'three', 'build', 'three.module.js')],
  ['playwright-core', path.join(modules, 'playwright-core', 'index.mjs')], ['chromium', chromiumPath]])
  if (!fs.existsSync(p)) {
    console.error(`frame_times.mjs: no ${what} (${p}); make web builds the site, npm ci --prefix web installs the packages`);
    process.exit(2);
  }
const { chromium } = await import(path.join(modules, 'playwright-core', 'index.mjs'));

// ---- the loopback server -------------------------------------------------------------------
const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm',
  '.json': 'application/json', '.png': 'image/png', '.css': 'text/css' };
const mounts = [['/three/', path.join(modules, 'three')], ['/bench/web/', path.join(root, 'bench', 'web')],
  ['/bench/scenes/', path.join(root, 'bench', 'scenes')], ['/', site]];
const server = http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
  const [prefix, dir] = mounts.find(([p]) => url.startsWith(p));
  const file = path.join(dir, url.slice(prefix.length));
  if (!file.startsWith(dir) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404, { 'Content-Type': 'text/plain' });
    return res.end('not found');
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream', 'Cache-Control': 'no-store' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}`;

// ---- helpers ---------------------------------------------------------------------------------
const median = (v) => {
  const s = [...v].sort((a, b) => a - b), n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
};
const f1 = (x) => (Number.isFinite(x) ? x.toFixed(1) : '—');
const f2 = (x) => (Number.isFinite(x) ? x.toFixed(2) : '—');
const load = () => os.loadavg().map((x) => x.toFixed(2)).join(' ');
const illumQuery = opt('illum-query', '');  // more of the page's URL parameters, e.g. present=cpu
const illumUrl = (scene, w, h) =>
  `${base}/index.html?scene=${encodeURIComponent(sceneUrl(scene))}&width=${w}&height=${h}${illumQuery ? '&' + illumQuery : ''}`;
const threeUrl = (scene, w, h, mapping = 'literal', extra = '') =>
  `${base}/bench/web/three.html?scene=${encodeURIComponent(sceneUrl(scene))}&width=${w}&height=${h}&mapping=${mapping}${extra}`;

// Records performance.now() (milliseconds since navigation start) when the page sets its flag.
const readyProbe = (flag) => `Object.defineProperty(window, ${JSON.stringify(flag)}, { configurable: true,
  get() { return this.__benchReady; },
  set(v) { if (v && this.__benchReadyAt === undefined) this.__benchReadyAt = performance.now(); this.__benchReady = v; } });`;

// On illum's page, also when the WebAssembly runtime is up (emscripten's onRuntimeInitialized,
// wrapped as the page hands its Module object over): what the first frame spends before and after.
const runtimeProbe = `(() => { let m; Object.defineProperty(window, 'Module', { configurable: true,
  get() { return m; },
  set(v) {
    if (v && typeof v.onRuntimeInitialized === 'function' && !v.__benchWrapped) {
      const f = v.onRuntimeInitialized;
      v.onRuntimeInitialized = function () { window.__benchRuntimeAt = performance.now(); return f.apply(this, arguments); };
      v.__benchWrapped = true;
    }
    m = v;
  } }); })();`;

const browser = await chromium.launch({
  executablePath: chromiumPath, headless: true,
  args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

// Opens url in a fresh context; resolves when flag (or errorFlag) is set. Returns the page, the
// time from navigation start to the flag (ms) and the wall time from goto to it.
async function open(url, flag, errorFlag, w, h) {
  const context = await browser.newContext({ viewport: { width: Math.max(w + 40, 400), height: h + 120 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.addInitScript(readyProbe(flag));
  if (flag === 'illumReady') await page.addInitScript(runtimeProbe);
  const t0 = performance.now();
  await page.goto(url);
  await page.waitForFunction(([f, e]) => window[f] || window[e], [flag, errorFlag], { timeout: 120000, polling: 5 });
  const wall = performance.now() - t0;
  const error = await page.evaluate((e) => window[e], errorFlag);
  if (error) throw new Error(`${url}: ${error}`);
  const ready = await page.evaluate(() => window.__benchReadyAt);
  const runtime = await page.evaluate(() => window.__benchRuntimeAt);
  const wasm = await page.evaluate(() => {  // when the module's files (illum.js, illum.wasm unless inside it) had arrived
    const e = performance.getEntriesByType('resource').filter((r) => /\/illum\.(js|wasm)$/.test(new URL(r.name).pathname));
    return e.length ? Math.max(...e.map((r) => r.responseEnd)) : undefined;
  });
  return { page, context, ready, wall, runtime, wasm };
}

// Which frame call illum's page offers.
const illumMode = (page) => page.evaluate(() =>
  window.illum && typeof window.illum.draw === 'function' ? 'illum.draw()' :
    window.Module && typeof window.Module.ccall === 'function' ? 'Module.ccall(illum_draw)' : 'reload');

// n frames drawn one after the other in the page, each timed there (ms).
function drawFrames(page, who, mode, n) {
  return page.evaluate(([who, mode, n]) => {
    // window.illum.draw() returns once the frame is on the canvas; where the page also offers a
    // finish call (a one-pixel read), it is made too, so that no frame is left queued.
    const finish = window.illum && typeof window.illum.finish === 'function' ? () => window.illum.finish() :
      window.Module && typeof window.Module._illum_finish === 'function' ? () => window.Module._illum_finish() : () => {};
    const draw = who === 'three' ? () => window.threeDraw() :
      mode === 'illum.draw()' ? () => { window.illum.draw(); finish(); } :
        () => { if (window.Module.ccall('illum_draw', 'number', ['string', 'string', 'string'], ['', '', '']) !== 0) throw new Error('illum_draw failed'); };
    const t = [];
    for (let i = 0; i < n; ++i) {
      const t0 = performance.now();
      draw();
      t.push(performance.now() - t0);
    }
    return t;
  }, [who, mode, n]);
}

const canvasPng = async (page, id) =>
  Buffer.from((await page.evaluate((id) => document.getElementById(id).toDataURL('image/png'), id)).split(',')[1], 'base64');

function nativeFrames(scene, w, h) {
  const exe = path.join(build, 'gl_frames');
  if (!fs.existsSync(exe)) return null;
  const r = spawnSync(exe, [sceneFile(scene), '--width', String(w), '--height', String(h), '--frames', String(frames * rounds)], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`gl_frames ${scene}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

function nativeCommand(scene, w, h) {
  const exe = illumExe;
  if (!fs.existsSync(exe)) return NaN;
  const out = path.join(os.tmpdir(), `illum-web-bench-${process.pid}.png`);
  const t = [];
  for (let i = 0; i < nativeRuns + 1; ++i) {
    const t0 = performance.now();
    execFileSync(exe, ['render', sceneFile(scene), '-o', out, '--renderer', 'gl', '--width', String(w), '--height', String(h), '-q']);
    if (i > 0) t.push(performance.now() - t0);  // the first run warms the file cache
  }
  fs.rmSync(out, { force: true });
  return median(t);
}

// Side by side: illum | three.js | three.js matched, with the share of pixels within 3/255.
async function sideBySide(pngs, file) {
  const context = await browser.newContext({ deviceScaleFactor: 1 });
  const page = await context.newPage();
  const src = pngs.map((b) => 'data:image/png;base64,' + b.toString('base64'));
  await page.setContent(`<body style="margin:0;background:#fff"><div id="row" style="display:inline-flex;gap:4px;background:#fff">${
    src.map((s) => `<img src="${s}" style="display:block">`).join('')}</div></body>`);
  await page.waitForFunction(() => [...document.images].every((i) => i.complete));
  const agree = await page.evaluate(() => {
    const data = [...document.images].map((img) => {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth, c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    });
    return data.slice(1).map((d) => {
      let ok = 0;
      for (let i = 0; i < d.length; i += 4)
        ok += Math.abs(d[i] - data[0][i]) <= 3 && Math.abs(d[i + 1] - data[0][i + 1]) <= 3 && Math.abs(d[i + 2] - data[0][i + 2]) <= 3;
      return (100 * ok) / (d.length / 4);
    });
  });
  fs.writeFileSync(file, await page.locator('#row').screenshot());
  await context.close();
  return agree;
}

// ---- the run -------------------------------------------------------------------------------
const results = { date: new Date().toISOString(), machine: `${os.cpus().length} CPUs, ${os.cpus()[0].model}`,
  chromium: browser.version(), loadBefore: load(), sizes: [], site: [] };
let mode = null, threeInfo = {};
fs.mkdirSync(imagesDir, { recursive: true });
try {
  for (const [w, h] of sizes) {
    for (const scene of scenes) {
      const row = { scene, width: w, height: h, load: load() };
      // navigation to the first complete frame, fresh context each load, illum and three.js alternating
      const illumReady = [], threeReady = [], illumWall = [], illumRuntime = [], illumWasm = [];
      for (let i = 0; i < loads; ++i) {
        const a = await open(illumUrl(scene, w, h), 'illumReady', 'illumError', w, h);
        illumReady.push(a.ready), illumWall.push(a.wall), illumRuntime.push(a.runtime), illumWasm.push(a.wasm);
        await a.context.close();
        const b = await open(threeUrl(scene, w, h), 'threeReady', 'threeError', w, h);
        threeReady.push(b.ready);
        await b.context.close();
      }
      row.illumFirstFrameMs = median(illumReady), row.illumFirstFrameWallMs = median(illumWall);
      row.illumRuntimeMs = median(illumRuntime.filter(Number.isFinite)), row.illumWasmMs = median(illumWasm.filter(Number.isFinite));
      row.threeFirstFrameMs = median(threeReady);
      // frame times: both pages open, batches of frames alternating
      const a = await open(illumUrl(scene, w, h), 'illumReady', 'illumError', w, h);
      const b = await open(threeUrl(scene, w, h), 'threeReady', 'threeError', w, h);
      mode = await illumMode(a.page);
      threeInfo = await b.page.evaluate(() => window.threeInfo);
      row.threeTriangles = threeInfo.drawnTriangles;
      // and three.js drawing as illum's page does (float target + a present pass): what that costs
      const bf = await open(threeUrl(scene, w, h, 'literal', '&target=float'), 'threeReady', 'threeError', w, h);
      const ti = [], tt = [], tf = [];
      await drawFrames(b.page, 'three', mode, 3);
      await drawFrames(bf.page, 'three', mode, 3);
      if (mode !== 'reload') await drawFrames(a.page, 'illum', mode, 3);
      for (let r = 0; r < rounds; ++r) {
        if (mode !== 'reload') ti.push(...(await drawFrames(a.page, 'illum', mode, frames)));
        tt.push(...(await drawFrames(b.page, 'three', mode, frames)));
        tf.push(...(await drawFrames(bf.page, 'three', mode, frames)));
      }
      await bf.context.close();
      row.illumMode = mode;
      row.illumFrameMs = mode === 'reload' ? row.illumFirstFrameMs : median(ti);
      row.threeFrameMs = median(tt);
      row.threeFloatFrameMs = median(tf);
      if (w === pictureSize[0] && h === pictureSize[1] && scene !== 'empty') {
        const c = await open(threeUrl(scene, w, h, 'matched'), 'threeReady', 'threeError', w, h);
        const file = path.join(imagesDir, `web-vs-three-${scene}.png`);
        row.picture = path.relative(root, file);
        [row.agreeLiteral, row.agreeMatched] = await sideBySide(
          [await canvasPng(a.page, 'illum-canvas'), await canvasPng(b.page, 'three-canvas'), await canvasPng(c.page, 'three-canvas')], file);
        await c.context.close();
      }
      await a.context.close();
      await b.context.close();
      const n = nativeFrames(scene, w, h);
      if (n) {
        row.nativeDrawMs = n.draw_ms, row.nativePageLikeMs = n.page_ms, row.nativeNoCpuCullingMs = n.no_cpu_culling_ms;
        row.nativeRenderer = n.renderer, row.nativeUploadMs = n.upload_ms, row.nativeTriangles = n.submitted_triangles;
      }
      row.nativeCommandMs = nativeCommand(scene, w, h);
      results.sizes.push(row);
      console.error(`${scene} ${w}x${h}: illum ${f2(row.illumFrameMs)} ms (${mode}), three.js ${f2(row.threeFrameMs)} ms (float target ${f2(row.threeFloatFrameMs)}), ` +
        `native ${f2(row.nativeDrawMs)} / ${f2(row.nativePageLikeMs)} ms, first frame ${f1(row.illumFirstFrameMs)} ms (load ${row.load})`);
    }
  }
} finally {
  await browser.close();
  server.close();
}
results.loadAfter = load();
results.nativeRenderer = results.sizes.find((r) => r.nativeRenderer)?.nativeRenderer || '(no gl_frames in ' + build + ')';
results.three = threeInfo.three;

// ---- the site's size -------------------------------------------------------------------------
let total = 0, totalRaw = 0;
for (const name of fs.readdirSync(site).sort()) {
  const p = path.join(site, name);
  if (!fs.statSync(p).isFile()) continue;  // scenes/ and any folder: not the page
  const raw = fs.readFileSync(p);
  const gz = zlib.gzipSync(raw, { level: 9 }).length;
  results.site.push({ file: name, bytes: raw.length, gzip: gz });
  total += gz, totalRaw += raw.length;
}
results.siteGzip = total, results.siteBytes = totalRaw;
fs.mkdirSync(outDir, { recursive: true });
fs.writeFileSync(path.join(outDir, 'frame_times.json'), JSON.stringify(results, null, 1) + '\n');

// ---- the tables ------------------------------------------------------------------------------
const out = [];
out.push(`date: ${results.date}; machine: ${results.machine}; load average before: ${results.loadBefore}, after: ${results.loadAfter}`);
out.push(`browser: chromium ${results.chromium} headless, WebGL2 on ANGLE/SwiftShader (${threeInfo.renderer || '?'}); three.js r${results.three}`);
out.push(`native: ${results.nativeRenderer}; illum page frames by ${[...new Set(results.sizes.map((r) => r.illumMode))].join(', ')}${illumQuery ? ', page URL + &' + illumQuery : ''}`);
out.push(`medians: ${frames * rounds} frames each (${rounds} alternating batches), ${loads} fresh loads each for the first frame`);
out.push('');
out.push('Frame times (medians; ratios > 1: the first is slower):');
out.push('');
out.push('| scene | size | illum page | three.js | illum / three.js | three.js via a float target + present pass | native: draw + readback + to8bit | native: draw | page / native draw + readback | page / native draw | three.js triangles |');
out.push('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const r of results.sizes)
  out.push(`| ${r.scene} | ${r.width}x${r.height} | ${f2(r.illumFrameMs)} ms | ${f2(r.threeFrameMs)} ms | ${f2(r.illumFrameMs / r.threeFrameMs)} | ${f2(r.threeFloatFrameMs)} ms | ` +
    `${f2(r.nativePageLikeMs)} ms | ${f2(r.nativeDrawMs)} ms | ${f2(r.illumFrameMs / r.nativePageLikeMs)} | ${f2(r.illumFrameMs / r.nativeDrawMs)} | ${r.threeTriangles} |`);
out.push('');
out.push('First frame (medians of fresh loads; ms from navigation start): illum\'s module received (illum.js, and illum.wasm where it is a file of its own), its WebAssembly runtime up (compiled, instantiated), its first frame complete (illumReady), the wall time from page.goto to illumReady; three.js\'s first frame (threeReady); and the whole `illum render --renderer gl` command for one picture.');
out.push('');
out.push('| scene | size | module received | runtime up | illum first frame | wall, goto → illumReady | three.js first frame | `illum render --renderer gl` |');
out.push('|---|---|---:|---:|---:|---:|---:|---:|');
for (const r of results.sizes)
  out.push(`| ${r.scene} | ${r.width}x${r.height} | ${Math.round(r.illumWasmMs)} | ${Math.round(r.illumRuntimeMs)} | ${Math.round(r.illumFirstFrameMs)} | ` +
    `${Math.round(r.illumFirstFrameWallMs)} | ${Math.round(r.threeFirstFrameMs)} | ${Math.round(r.nativeCommandMs)} |`);
out.push('');
out.push('| file | bytes | gzip -9 |');
out.push('|---|---:|---:|');
for (const f of results.site) out.push(`| ${f.file} | ${f.bytes} | ${f.gzip} |`);
out.push(`| **site (scenes/ left out)** | ${totalRaw} | **${total}** (${(total / 1e6).toFixed(3)} MB) |`);
const pics = results.sizes.filter((r) => r.picture);
if (pics.length) {
  out.push('');
  out.push('| picture (illum page \\| three.js \\| three.js matched) | pixels within 3/255 of illum: three.js | three.js matched |');
  out.push('|---|---:|---:|');
  for (const r of pics) out.push(`| ${r.picture} | ${f1(r.agreeLiteral)} % | ${f1(r.agreeMatched)} % |`);
}
console.log(out.join('\n'));
