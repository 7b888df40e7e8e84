// The page's mouse and keys are libg3x's, as the desktop viewer's (issue 13 item 4; docs/model.md
// §6, SPEC §6; the desktop twin is tests/cli/viewer.sh): on scenes/primitives.json at 400x300,
// real mouse and key events through Playwright, the state read back with window.illum.state()
// and the #illum-* fields (contract.md):
// - left drag by (+100, +50): θ −= 0.005·dx, φ += 0.005·dy; wheel one notch up: dist × 1.05;
//   the picture is then `illum render` of the scene with that camera (spherical keys);
// - middle drag: the point under the cursor at the target's depth follows it (pan);
// - x x Y Z: the light by −0.25 x, +0.125 y, +0.125 z (and back with X X y z);
// - TAB wireframe, Ctrl+r axes, Ctrl+w black/white background, ? help, SPACE animation;
// - right click: the mouse moves the light (θ += 0.005·dx, φ −= 0.005·dy about the origin;
//   the wheel scales its distance by 1.05), right click again: the camera.
//
// Usage: node mouse_keys.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { compare, describe, pixel, readPng } from './lib/png.mjs';
import { dot, norm, orbitOf, project, sub, unit } from './lib/model.mjs';

const W = 400, H = 300;
const close = (a, b, eps = 1e-3) => Math.abs(a - b) <= eps;
// An angle's change, within (−π, π] (atan2 wraps at ±π).
const turn = (from, to) => { const d = (to - from) % (2 * Math.PI); return d > Math.PI ? d - 2 * Math.PI : d <= -Math.PI ? d + 2 * Math.PI : d; };
const closeV = (a, b, eps = 1e-3) => Array.isArray(a) && a.every((x, i) => close(x, b[i], eps));
const fmt = (a) => (Array.isArray(a) ? '(' + a.map((x) => Number(x).toFixed(4)).join(', ') + ')' : String(a));

await run('mouse_keys', async (t) => {
  const sceneFile = 'scenes/primitives.json';
  const sceneJson = JSON.parse(readFileSync(join(t.root, sceneFile), 'utf8'));
  const { page, ready, error } = await t.open(`scene=${sceneFile}&width=${W}&height=${H}`);
  if (!t.ok('primitives.json loads', ready, error || '')) return;
  const s0 = await t.state(page);
  if (!s0) return;
  const o = await t.canvasOrigin(page);
  const at = (x, y) => [o.x + x, o.y + y];
  const field = (id) => page.evaluate((i) => { const e = document.getElementById(i); return e ? Number(e.value) : null; }, id);
  // The camera as the scene file gives it (SPEC §4): θ0, φ0, dist0 about its target.
  const c0 = orbitOf(sceneJson.camera.position, sceneJson.camera.target);
  t.ok('the state\'s camera is the file\'s', close(s0.camera.theta, c0.theta) && close(s0.camera.phi, c0.phi) && close(s0.camera.dist, c0.dist),
       `state θ ${s0.camera.theta} φ ${s0.camera.phi} dist ${s0.camera.dist}, file θ ${c0.theta} φ ${c0.phi} dist ${c0.dist}`);

  // drag(BUTTON, FROM, BY): press, five moves, release (the events libg3x's drag sees).
  async function drag(button, [x, y], [dx, dy]) {
    await page.mouse.move(...at(x, y));
    await page.mouse.down({ button });
    for (let k = 1; k <= 5; ++k) await page.mouse.move(...at(x + dx * k / 5, y + dy * k / 5));
    await page.mouse.up({ button });
    await t.settle(page);
  }

  // Left drag (+100, +50) from the centre: θ −0.5, φ +0.25 (docs/model.md §6).
  await drag('left', [200, 150], [100, 50]);
  let s = await t.state(page);
  const theta = c0.theta - 0.005 * 100, phi = c0.phi + 0.005 * 50;
  t.ok('left drag (+100,+50): θ −= 0.005·dx, φ += 0.005·dy', close(s.camera.theta, theta) && close(s.camera.phi, phi),
       `θ ${s.camera.theta} (expected ${theta}), φ ${s.camera.phi} (expected ${phi})`);
  if (await t.controls(page, 'camera fields', ['illum-theta', 'illum-phi', 'illum-dist']))
    t.ok('left drag: #illum-theta and #illum-phi show them', close(await field('illum-theta'), theta) && close(await field('illum-phi'), phi),
         `${await field('illum-theta')}, ${await field('illum-phi')}`);

  // One wheel notch up over the canvas: dist × 1.05.
  await page.mouse.move(...at(200, 150));
  await page.mouse.wheel(0, -100);
  await t.settle(page);
  s = await t.state(page);
  const dist = c0.dist * 1.05;
  t.ok('wheel one notch up: dist × 1.05', close(s.camera.dist, dist), `dist ${s.camera.dist} (expected ${dist})`);
  if (await field('illum-dist') !== null) t.ok('wheel: #illum-dist shows it', close(await field('illum-dist'), dist), String(await field('illum-dist')));

  // The picture with that camera is the command line's (the camera in spherical form).
  const moved = { ...sceneJson, camera: { target: sceneJson.camera.target, fovy: sceneJson.camera.fovy, theta, phi, dist } };
  writeFileSync(join(t.root, 'test-data', 'orbited.json'), JSON.stringify(moved));
  const cpuFile = join(t.scratch, 'orbited.cpu.png');
  t.render('test-data/orbited.json', W, H, ['-q'], cpuFile);
  const cmp = compare(await t.canvas(page), readPng(cpuFile));
  t.ok('after the drag and the wheel: the picture is illum render\'s with that camera', cmp && cmp.within >= 0.99, describe(cmp));

  // Middle drag (+40, −30) from the centre: the target (under the cursor at the centre, at the
  // target's depth) ends under the cursor; the view's direction and distance do not change.
  const before = await t.state(page);
  await drag('middle', [200, 150], [40, -30]);
  s = await t.state(page);
  const cam = { position: s.camera.position, target: s.camera.target, fovy: s.camera.fovy ?? 40, up: s.camera.up };
  if (t.ok('middle drag: the state gives the camera\'s position and target', Array.isArray(cam.position) && Array.isArray(cam.target))) {
    const seen = project(cam, before.camera.target, W, H);
    t.ok('middle drag (+40,−30): the old target follows the cursor to (240, 120)', close(seen[0], 240, 0.05) && close(seen[1], 120, 0.05), fmt(seen));
    const d0 = sub(before.camera.position, before.camera.target), d1 = sub(cam.position, cam.target);
    t.ok('middle drag: the view direction and distance stay', closeV(unit(d0), unit(d1)) && close(norm(d0), norm(d1)), `${fmt(d0)} → ${fmt(d1)}`);
  }

  // Keys, with the canvas focused (it takes them: tabindex=0).
  await page.focus('#illum-canvas');
  const L0 = s0.lights[0].position;
  const press = async (...keys) => {
    for (const k of keys) await page.keyboard.press(k);
    await t.settle(page);
  };
  await press('x', 'x', 'Shift+Y', 'Shift+Z');
  s = await t.state(page);
  let want = [L0[0] - 0.25, L0[1] + 0.125, L0[2] + 0.125];
  t.ok('keys x x Y Z: the light by (−0.25, +0.125, +0.125)', closeV(s.lights[0].position, want, 1e-5), `${fmt(s.lights[0].position)}, expected ${fmt(want)}`);
  if (await t.controls(page, 'light fields', ['illum-light-x', 'illum-light-y', 'illum-light-z']))
    t.ok('keys: #illum-light-x, -y, -z show it', closeV([await field('illum-light-x'), await field('illum-light-y'), await field('illum-light-z')], want, 1e-4),
         fmt([await field('illum-light-x'), await field('illum-light-y'), await field('illum-light-z')]));
  await press('Shift+X', 'Shift+X', 'y', 'z');
  s = await t.state(page);
  t.ok('keys X X y z: the light back', closeV(s.lights[0].position, L0, 1e-5), fmt(s.lights[0].position));

  // TAB: wireframe (and the focus stays on the canvas: the page takes the key).
  await press('Tab');
  s = await t.state(page);
  t.ok('TAB: wireframe on (state().wireframe)', s.wireframe === true, String(s.wireframe));
  t.ok('TAB: the canvas keeps the focus', await page.evaluate(() => document.activeElement && document.activeElement.id) === 'illum-canvas',
       String(await page.evaluate(() => document.activeElement && (document.activeElement.id || document.activeElement.tagName))));
  await page.focus('#illum-canvas');
  await press('Tab');
  t.ok('TAB again: wireframe off', (await t.state(page)).wireframe === false);

  // Ctrl+r: axes.
  await press('Control+r');
  s = await t.state(page);
  t.ok('Ctrl+r: axes on (state().axes)', s.axes === true, String(s.axes));
  const axesBox = await page.evaluate(() => document.getElementById('illum-axes')?.checked ?? null);
  if (axesBox !== null) t.ok('Ctrl+r: #illum-axes is checked', axesBox === true);
  await press('Control+r');

  // Ctrl+w: black ↔ white background (libg3x), and the page is not closed by the browser.
  await press('Control+w');
  t.ok('Ctrl+w: the page is still open', !page.isClosed());
  s = await t.state(page);
  t.ok('Ctrl+w: a white background', closeV(s.background, [1, 1, 1], 1e-6), fmt(s.background));
  const corner = pixel(await t.canvas(page), 0, 0);
  t.ok('Ctrl+w: the canvas\'s corner is white', corner.every((v) => v === 255), String(corner));
  await press('Control+w');
  s = await t.state(page);
  t.ok('Ctrl+w again: black', closeV(s.background, [0, 0, 0], 1e-6), fmt(s.background));

  // ?: the help (the keys, as the desktop's overlay lists them).
  await press('?');
  const help = await page.evaluate(() => { const e = document.getElementById('illum-help'); return e ? { shown: !e.hidden && e.offsetParent !== null, text: e.textContent } : null; });
  t.ok('?: #illum-help is shown', help && help.shown, JSON.stringify(help && help.shown));
  if (help) t.ok('?: the help lists the keys', /Ctrl\+w|ctrl\+w/i.test(help.text) && /TAB|Tab/.test(help.text), JSON.stringify(help.text.slice(0, 200)));
  await press('?');

  // SPACE: the animation (the light turns about +Z), and SPACE again stops it.
  await press(' ');
  t.ok('SPACE: animate on', (await t.state(page)).animate === true);
  const La = (await t.state(page)).lights[0].position;
  await page.waitForTimeout(300);
  await t.settle(page);
  const Lb = (await t.state(page)).lights[0].position;
  t.ok('SPACE: the light turns about +Z (z kept, distance to the axis kept)', !closeV(La, Lb, 1e-6) && close(La[2], Lb[2], 1e-5) &&
       close(Math.hypot(La[0], La[1]), Math.hypot(Lb[0], Lb[1]), 1e-4), `${fmt(La)} → ${fmt(Lb)}`);
  await press(' ');
  t.ok('SPACE again: animate off', (await t.state(page)).animate === false);

  // Right click: the mouse moves the light. A left drag (+40, −20) orbits it about the origin
  // (θ += 0.005·dx, φ −= 0.005·dy), the wheel scales its distance; the camera does not move.
  const camBefore = (await t.state(page)).camera;
  await page.mouse.click(...at(200, 150), { button: 'right' });
  await t.settle(page);
  s = await t.state(page);
  t.ok('right click: the mouse moves the light (state().mouseMovesLight)', s.mouseMovesLight === true, String(s.mouseMovesLight));
  const l0 = orbitOf(s.lights[0].position, [0, 0, 0]);
  await drag('left', [200, 150], [40, -20]);
  s = await t.state(page);
  const l1 = orbitOf(s.lights[0].position, [0, 0, 0]);
  const lphi = Math.max(-Math.PI / 2, Math.min(Math.PI / 2, l0.phi + 0.005 * 20));
  t.ok('light mode, left drag (+40,−20): the light\'s θ += 0.2, φ += 0.1, distance kept',
       close(turn(l0.theta, l1.theta), 0.2) && close(l1.phi, lphi) && close(l1.dist, l0.dist),
       `θ ${l0.theta} → ${l1.theta}, φ ${l0.phi} → ${l1.phi}, dist ${l0.dist} → ${l1.dist}`);
  t.ok('light mode: the camera stays', close(s.camera.theta, camBefore.theta) && close(s.camera.phi, camBefore.phi) && close(s.camera.dist, camBefore.dist));
  await page.mouse.move(...at(200, 150));
  await page.mouse.wheel(0, -100);
  await t.settle(page);
  s = await t.state(page);
  const l2 = orbitOf(s.lights[0].position, [0, 0, 0]);
  t.ok('light mode, wheel one notch up: the light\'s distance × 1.05', close(l2.dist, l1.dist * 1.05) && close(turn(l1.theta, l2.theta), 0),
       `dist ${l1.dist} → ${l2.dist}`);
  await page.mouse.click(...at(200, 150), { button: 'right' });
  await t.settle(page);
  t.ok('right click again: the mouse moves the camera', (await t.state(page)).mouseMovesLight === false);

  // No mouse or key event left the page with an error.
  const err = await page.evaluate(() => window.illumError ?? null);
  t.ok('no error after the events', !err, String(err));
});
