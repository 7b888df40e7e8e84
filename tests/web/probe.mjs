// A click on the canvas probes the point under it (issue 13 item 4), as the desktop viewer's
// probe does (apps/viewer/input.cpp: the ray through the clicked point, the picked surface
// point, the core's pointTerms and lightTerms). The desktop probe prints nothing a test can
// read, so its numbers are computed here twice over:
// - from the tests' own formulas (lib/model.mjs: the ray of docs/model.md §7, the unit
//   sphere, the terms of §2) on tests/web/data/probe-sphere.json, where the centre point is
//   known in closed form (P = N = −u = (1,0,0), w = (1,0,1)/√2, w_r = (1,0,−1)/√2);
// - from `illum render` (the CPU renderer): the probe's sum, made 8-bit, is the pixel the
//   command line draws there (on the probe sphere and on scenes/primitives.json).
// window.illumProbe = {object, position, normal, ambient, diffuse, specular, sum} (contract.md;
// w, wr, toEye when the page gives them); a click off every object clears it.
//
// Usage: node probe.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { pixel, readPng } from './lib/png.mjs';
import { bytes, hitSphere, project, ray, shade } from './lib/model.mjs';

const W = 161, H = 121;
const camera = { position: [5, 0, 0], target: [0, 0, 0], fovy: 40 };
const material = { color: [0.4, 0.2, 0.1], ambi: 0.1, diff: 0.5, spec: 0.6, shine: 0.8 };
const lights = [{ position: [5, 0, 4] }];
const EPS = 1e-4;  // single precision in the module, double here

const near = (a, b, eps = EPS) => Array.isArray(a) && a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= eps);
const fmt = (a) => (Array.isArray(a) ? '(' + a.map((x) => x.toFixed(5)).join(', ') + ')' : String(a));

await run('probe', async (t) => {
  const { page, ready, error } = await t.open(`scene=test-data/probe-sphere.json&width=${W}&height=${H}`);
  if (!t.ok('the probe sphere loads', ready, error || '')) return;
  if (!(await t.controls(page, 'probe', ['illum-canvas', 'illum-probe']))) return;
  const origin = await t.canvasOrigin(page);
  const probe = () => page.evaluate(() => window.illumProbe ?? null);
  const cpuFile = join(t.scratch, 'probe-sphere.png');
  t.render('test-data/probe-sphere.json', W, H, ['-q'], cpuFile);
  const cpu = readPng(cpuFile);

  // clickAt(x, y): a left click without drag at canvas point (x, y), then the probe.
  async function clickAt(x, y) {
    await page.mouse.click(origin.x + x, origin.y + y);
    await t.settle(page);
    return probe();
  }
  // expectAt(NAME, x, y): the probe at (x, y) against the formulas, and its sum against the
  // CPU renderer's pixel there (the click at a pixel centre: that pixel's ray).
  async function expectAt(name, x, y) {
    const p = await clickAt(x, y);
    const hit = hitSphere(ray(camera, x, y, W, H), [0, 0, 0], 1);
    if (!t.ok(`${name}: window.illumProbe is set`, p && typeof p === 'object', JSON.stringify(p))) return;
    const want = shade({ m: material, P: hit.position, normal: hit.normal, eye: camera.position, lights });
    t.ok(`${name}: object`, p.object === 0, String(p.object));
    // Where the page's point is seen from the camera: the canvas point it probed.
    const seen = Array.isArray(p.position) ? project(camera, p.position, W, H) : [NaN, NaN];
    if (!t.ok(`${name}: position`, near(p.position, hit.position),
              `page ${fmt(p.position)}, formula ${fmt(hit.position)}: the page probed canvas point ` +
              `(${seen.map((v) => v.toFixed(2)).join(', ')}), ${(seen[0] - x).toFixed(2)} px right and ${(seen[1] - y).toFixed(2)} px down ` +
              'of the click (the terms there are not compared)'))
      return p;
    t.ok(`${name}: normal`, near(p.normal, hit.normal), `page ${fmt(p.normal)}, formula ${fmt(hit.normal)}`);
    for (const k of ['ambient', 'diffuse', 'specular', 'sum'])
      t.ok(`${name}: ${k}`, near(p[k], want[k]), `page ${fmt(p[k])}, formula ${fmt(want[k])}`);
    for (const [k, mine] of [['w', 'w'], ['wr', 'wr'], ['toEye', 'toEye']])
      if (p[k] !== undefined) t.ok(`${name}: ${k}`, near(p[k], want[mine]), `page ${fmt(p[k])}, formula ${fmt(want[mine])}`);
    const px = pixel(cpu, Math.floor(x), Math.floor(y)), sum = Array.isArray(p.sum) ? bytes(p.sum) : null;
    t.ok(`${name}: the sum, 8-bit, is illum render's pixel there`, sum && sum.every((v, i) => Math.abs(v - px[i]) <= 1), `probe ${sum}, CPU ${px}`);
    const text = await page.locator('#illum-probe').textContent();
    t.ok(`${name}: #illum-probe shows the point`, /object\s*0/.test(text) && text.includes(p.position[0].toFixed(4)), JSON.stringify(text));
    return p;
  }

  // The centre: the closed form of tests/web/data/probe-sphere.json's comment.
  const c = await expectAt('centre (80.5, 60.5)', W / 2, H / 2);
  if (c) {
    const s = Math.SQRT1_2;
    t.ok('centre: the closed form P = N = (1,0,0)', near(c.position, [1, 0, 0]) && near(c.normal, [1, 0, 0]), `${fmt(c.position)} ${fmt(c.normal)}`);
    if (c.w) t.ok('centre: the closed form w = (1,0,1)/√2, w_r = (1,0,−1)/√2', near(c.w, [s, 0, s]) && near(c.wr, [s, 0, -s]), `${fmt(c.w)} ${fmt(c.wr)}`);
    // ③ = spec·shine·(1/√2)^(1/(1−0.8)) = 0.6·0.8·2^(−2.5) (SPEC §2)
    t.ok('centre: the closed form ③ = 0.48·2^(−5/2)', near(c.specular, [1, 1, 1].map(() => 0.48 * Math.pow(2, -2.5))), fmt(c.specular));
  }
  // Off-centre points, up-left and down-right of the centre, on the sphere.
  await expectAt('(60.5, 40.5)', 60.5, 40.5);
  await expectAt('(97.5, 75.5)', 97.5, 75.5);

  // A click off the sphere clears the probe (the desktop's probe.active = false).
  const off = await clickAt(5.5, 5.5);
  t.ok('a click off every object clears window.illumProbe', !off, JSON.stringify(off));

  // A drag is not a click: it orbits and leaves no probe where it ends.
  await page.mouse.move(origin.x + 80.5, origin.y + 60.5);
  await page.mouse.down();
  for (let k = 1; k <= 4; ++k) await page.mouse.move(origin.x + 80.5 + 5 * k, origin.y + 60.5);
  await page.mouse.up();
  await t.settle(page);
  t.ok('a drag sets no probe', !(await probe()), JSON.stringify(await probe()));
  await page.close();

  // Every shape: scenes/primitives.json at 320x240, clicked at pixels whose 3x3 neighbourhood
  // the CPU renderer draws in one colour (away from edges): the probe's sum is that pixel.
  const p2 = await t.open('scene=scenes/primitives.json&width=320&height=240');
  if (!t.ok('primitives.json loads', p2.ready, p2.error || '')) return;
  const file = join(t.scratch, 'primitives.png');
  t.render('scenes/primitives.json', 320, 240, ['-q'], file);
  const img = readPng(file), o2 = await t.canvasOrigin(p2.page);
  const flat = (x, y) => [-1, 0, 1].every((dy) => [-1, 0, 1].every((dx) =>
    pixel(img, x + dx, y + dy).every((v, i) => Math.abs(v - pixel(img, x, y)[i]) <= 2)));
  const background = [0.05, 0.05, 0.08].map((v) => Math.round(v * 255));
  let probed = 0;
  for (let y = 20; y < 240 && probed < 8; y += 23)
    for (let x = 17; x < 320 && probed < 8; x += 41) {
      const px = pixel(img, x, y);
      if (px.every((v, i) => v === background[i]) || !flat(x, y)) continue;
      await p2.page.mouse.click(o2.x + x + 0.5, o2.y + y + 0.5);
      await t.settle(p2.page);
      const p = await p2.page.evaluate(() => window.illumProbe ?? null);
      const sum = p && Array.isArray(p.sum) ? bytes(p.sum) : null;
      t.ok(`primitives (${x}, ${y}): the probe's sum is illum render's pixel`, sum && sum.every((v, i) => Math.abs(v - px[i]) <= 2),
           `probe object ${p && p.object}, sum ${sum}, CPU ${px}`);
      ++probed;
    }
  t.ok('primitives: eight points probed', probed === 8, String(probed));
});
