// What every browser test of the web page shares (docs/web.md, issue 13 item 4):
// - its arguments: SOURCE_DIR ILLUM SITE SCRATCH (the source tree, the native `illum`, the web
//   build's site folder, a scratch folder of its own);
// - a skip (exit 77) when chromium, the web build or the node packages (make deps: npm ci
//   --prefix web) are missing;
// - a copy of the site in SCRATCH/site, with the tests' own scenes (tests/web/data) in
//   SCRATCH/site/test-data, served by a loopback HTTP server (node's http module) on
//   127.0.0.1 on a free port, stopped at the end;
// - Debian's chromium, headless, WebGL2 through ANGLE on SwiftShader, driven by playwright-core
//   (web/package-lock.json);
// - the page's contract: load index.html?QUERY, wait for window.illumReady or illumError;
// - `illum` runs, checks that print ok / FAIL, notes that are reported and not asserted, and
//   the exit code: 0 pass, 1 fail, 77 skip.
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { createRequire } from 'node:module';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { decodeDataUrl } from './png.mjs';

export const CHROMIUM_ARGS = ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];
const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png', '.css': 'text/css',
  '.obj': 'text/plain', '.ply': 'application/octet-stream', '.stl': 'application/octet-stream',
};

function skip(reason) {
  console.log('SKIP: ' + reason);
  process.exit(77);
}

/** The command line: {src, illum, site, scratch}, checked; skips when a tool is missing. */
export function setup(testName) {
  const [src, illum, site, scratch] = process.argv.slice(2).map((p) => p && resolve(p));
  if (!scratch) {
    console.log(`usage: node ${testName}.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR`);
    process.exit(2);
  }
  const chromium = process.env.ILLUM_CHROMIUM || '/usr/bin/chromium';
  if (!existsSync(chromium)) skip(`no chromium at ${chromium} (make deps installs Debian's)`);
  // The module: illum.js (with illum.wasm beside it, or inside it when built SINGLE_FILE).
  if (!existsSync(join(site, 'index.html')) || !existsSync(join(site, 'illum.js'))) skip(`no web build in ${site} (make web)`);
  if (!existsSync(illum)) skip(`no ${illum} (make build)`);
  const require = createRequire(join(src, 'web', 'package.json'));
  let playwright;
  try {
    playwright = require('playwright-core');
  } catch {
    skip('no playwright-core in web/node_modules (make deps: npm ci --prefix web)');
  }
  rmSync(scratch, { recursive: true, force: true });
  mkdirSync(scratch, { recursive: true });
  return { src, illum, site, scratch, chromium, playwright, testName };
}

/**
 * Serves `root` on 127.0.0.1 on a free port: {url, notFound, close()}. Plain GET of files
 * only; notFound lists the paths asked for that are not there.
 */
export async function serve(root) {
  const notFound = [];
  const server = createServer((req, res) => {
    const path = normalize(join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    if (!path.startsWith(root + sep) || !existsSync(path) || !statSync(path).isFile()) {
      notFound.push(new URL(req.url, 'http://x').pathname);
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end('not found');
      return;
    }
    res.writeHead(200, { 'Content-Type': TYPES[extname(path)] || 'application/octet-stream', 'Cache-Control': 'no-store' });
    res.end(readFileSync(path));
  });
  await new Promise((ok, bad) => server.once('error', bad).listen(0, '127.0.0.1', ok));
  const url = `http://127.0.0.1:${server.address().port}/`;
  return {
    url,
    notFound,
    close: () => new Promise((ok) => {
      server.close(ok);
      server.closeAllConnections?.();  // node >= 18.2: no keep-alive socket holds the exit
    }),
  };
}

/**
 * Runs body(t) with the site served and chromium started, then stops both and exits with
 * 0 (every check passed), 1 (a check failed or body threw).
 */
export async function run(testName, body) {
  const env = setup(testName);
  const root = join(env.scratch, 'site');
  cpSync(env.site, root, { recursive: true });
  const data = join(env.src, 'tests', 'web', 'data');
  if (existsSync(data)) cpSync(data, join(root, 'test-data'), { recursive: true });
  const server = await serve(root);
  let browser = null, failures = 0;
  const t = {
    ...env, root, url: server.url, notFound: server.notFound,
    ok(name, pass, detail = '') {
      console.log(`${pass ? 'ok' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
      if (!pass) ++failures;
      return pass;
    },
    note(name, detail) {
      console.log(`note ${name}: ${detail}`);
    },
    /** `illum ARGS` in cwd (default: the site's copy, where scenes/ and test-data/ are). */
    illum(args, cwd = root) {
      const r = spawnSync(env.illum, args, { cwd, encoding: 'utf8' });
      return { status: r.status, stdout: r.stdout, stderr: r.stderr };
    },
    /** The picture `illum render SCENE --width W --height H ...` in the site's copy (a file). */
    render(scene, w, h, extra, file) {
      const r = t.illum(['render', scene, '--width', String(w), '--height', String(h), '-o', file, ...extra]);
      if (r.status !== 0) throw new Error(`illum render ${scene} ${extra.join(' ')}: exit ${r.status}: ${r.stderr}`);
      return r;
    },
    /**
     * Opens index.html?QUERY in a fresh page (from the loopback server, or from `base`: a
     * file:// folder) and waits for illumReady or illumError: {page, ready, error, logs}. The
     * viewport holds a 4W x H decomposition; `touch`: a touch screen.
     */
    async open(query, { timeout = 60000, base = server.url, touch = false } = {}) {
      const page = await browser.newPage({ viewport: { width: 1800, height: 1400 }, deviceScaleFactor: 1, hasTouch: touch });
      const logs = [];
      page.on('console', (m) => logs.push(`console.${m.type()}: ${m.text()}`));
      page.on('pageerror', (e) => logs.push(`page error: ${e.message}`));
      await page.goto(base + 'index.html?' + query);
      try {
        await page.waitForFunction(() => window.illumReady === true || window.illumError !== undefined, null, { timeout });
      } catch {
        const status = await page.evaluate(() => document.getElementById('illum-status')?.textContent);
        return { page, ready: false, logs,
                 error: `neither window.illumReady nor illumError after ${timeout / 1000} s; #illum-status "${status}"; ` +
                        (logs.length ? logs.join('; ') : 'no console messages') };
      }
      const [ready, error] = await page.evaluate(() => [window.illumReady === true, window.illumError ?? null]);
      return { page, ready, error, logs };
    },
    /** The canvas #illum-canvas as a picture {width, height, rgb} (its PNG, as a download gives). */
    async canvas(page) {
      return decodeDataUrl(await page.evaluate(() => document.getElementById('illum-canvas').toDataURL('image/png')));
    },
    /**
     * Waits until the page has drawn what the last input asked for: the page redraws on the
     * next animation frame after a change (contract.md), so two frames later it has.
     */
    async settle(page) {
      await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(ok, 0)))));
    },
    /** Checks that the page has these element ids (contract.md); returns true when all are there. */
    async controls(page, name, ids) {
      const missing = await page.evaluate((list) => list.filter((id) => !document.getElementById(id)), ids);
      return t.ok(`${name}: the page has ${ids.map((i) => '#' + i).join(' ')}`, missing.length === 0,
                  missing.length ? 'missing ' + missing.map((i) => '#' + i).join(', ') + ' (contract.md)' : '');
    },
    /** window.illum.state() (contract.md), or null (checked: a FAIL says it is missing). */
    async state(page, name = 'window.illum.state()') {
      const s = await page.evaluate(() => (window.illum && typeof window.illum.state === 'function' ? window.illum.state() : null));
      if (!s) t.ok(name, false, 'the page has no window.illum.state() (contract.md)');
      return s;
    },
    /** The top-left corner of the canvas's content (inside its border), in page pixels. */
    async canvasOrigin(page) {
      return page.evaluate(() => {
        const c = document.getElementById('illum-canvas'), r = c.getBoundingClientRect();
        return { x: r.left + c.clientLeft, y: r.top + c.clientTop };
      });
    },
  };
  try {
    browser = await env.playwright.chromium.launch({ executablePath: env.chromium, headless: true, args: CHROMIUM_ARGS });
    console.log(`${testName}: chromium ${browser.version()} (headless, ANGLE on SwiftShader), node ${process.version}, site ${server.url}`);
    await body(t);
  } catch (e) {
    console.log(`FAIL ${testName}: ${e.stack || e}`);
    ++failures;
  } finally {
    if (browser) await browser.close().catch(() => {});
    await server.close();
  }
  console.log(failures ? `${testName}: ${failures} check(s) failed` : `${testName}: all checks passed`);
  process.exit(failures ? 1 : 0);
}

/** Waits for fn() (in the page) to be truthy, or returns false after timeout ms. */
export async function until(page, fn, arg, timeout = 20000) {
  try {
    await page.waitForFunction(fn, arg, { timeout });
    return true;
  } catch {
    return false;
  }
}
