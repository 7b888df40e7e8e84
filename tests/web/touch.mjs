// Touch on the canvas (issue 13 item 2: the viewer's mouse on a touch screen): one finger
// drags as the left button (orbit: θ −= 0.005·dx, φ += 0.005·dy, docs/model.md §6), two
// fingers pinch to zoom (fingers moved apart by a ratio r bring the camera r times nearer,
// in libg3x's wheel steps of 1.05). Touch events through the DevTools protocol
// (Input.dispatchTouchEvent), which chromium turns into touch and pointer events as a screen
// would; the state read back with window.illum.state() (contract.md).
//
// Usage: node touch.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { run } from './lib/harness.mjs';

const W = 400, H = 300;
const close = (a, b, eps = 1e-3) => Math.abs(a - b) <= eps;

await run('touch', async (t) => {
  const { page, ready, error } = await t.open(`scene=scenes/sphere.json&width=${W}&height=${H}`, { touch: true });
  if (!t.ok('sphere.json loads on a touch screen', ready, error || '')) return;
  const s0 = await t.state(page);
  if (!s0) return;
  const o = await t.canvasOrigin(page);
  const cdp = await page.context().newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: points.map(([x, y], id) => ({ x: o.x + x, y: o.y + y, id, radiusX: 1, radiusY: 1, force: 1 })) });

  // One finger from the centre by (+60, +40) in six moves: θ −0.3, φ +0.2.
  await touch('touchStart', [[200, 150]]);
  for (let k = 1; k <= 6; ++k) await touch('touchMove', [[200 + 10 * k, 150 + 20 * k / 3]]);
  await touch('touchEnd', []);
  await t.settle(page);
  let s = await t.state(page);
  t.ok('one finger (+60,+40): θ −= 0.005·dx, φ += 0.005·dy', close(s.camera.theta, s0.camera.theta - 0.3) && close(s.camera.phi, s0.camera.phi + 0.2),
       `θ ${s0.camera.theta} → ${s.camera.theta}, φ ${s0.camera.phi} → ${s.camera.phi}`);
  t.ok('one finger: dist unchanged', close(s.camera.dist, s0.camera.dist), `${s.camera.dist}`);

  // Two fingers 100 px apart moved to 200 px apart (about the centre): the camera 2 times nearer.
  const d1 = s.camera.dist, th1 = s.camera.theta;
  await touch('touchStart', [[150, 150]]);
  await touch('touchStart', [[150, 150], [250, 150]]);
  for (let k = 1; k <= 5; ++k) await touch('touchMove', [[150 - 10 * k, 150], [250 + 10 * k, 150]]);
  await touch('touchEnd', []);
  await t.settle(page);
  s = await t.state(page);
  t.ok('pinch apart ×2: dist ÷ 2', close(s.camera.dist, d1 / 2, 1e-3 * d1), `dist ${d1} → ${s.camera.dist} (expected ${d1 / 2})`);
  t.ok('pinch: no orbit', close(s.camera.theta, th1), `θ ${th1} → ${s.camera.theta}`);
  const err = await page.evaluate(() => window.illumError ?? null);
  t.ok('no error after the touches', !err, String(err));
});
