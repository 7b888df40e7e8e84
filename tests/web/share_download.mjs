// The page's share link and PNG download (issue 13 item 2, contract.md: #illum-share, a link
// holding the current state as a URL; #illum-download, the canvas as a PNG): after a slider, a
// model, an orbit, a light key and Ctrl+w, the link opened in a fresh page gives the same
// state and the same picture; the download (and Ctrl+p, libg3x's PNG snapshot key) is the
// canvas's picture, named as libg3x names snapshots: <name>-YYMMDD-HHMM.NN.png (docs/model.md §6).
//
// Usage: node share_download.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { compare, describe, readPng } from './lib/png.mjs';

const W = 161, H = 121;
const close = (a, b, eps = 1e-5) => Math.abs(a - b) <= eps;
const closeV = (a, b, eps = 1e-5) => Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, i) => close(x, b[i], eps));

await run('share_download', async (t) => {
  const { page, ready, error } = await t.open(`scene=test-data/probe-sphere.json&width=${W}&height=${H}`);
  if (!t.ok('the probe sphere loads', ready, error || '')) return;
  if (!(await t.controls(page, 'share and download', ['illum-share', 'illum-download', 'illum-shine', 'illum-model']))) return;
  const o = await t.canvasOrigin(page);

  // Changes of every kind the link carries: material, model, camera, light, background.
  await page.locator('#illum-shine').fill('0.3');
  await page.locator('#illum-model').selectOption('phong');
  await page.mouse.move(o.x + 80, o.y + 60);
  await page.mouse.down();
  for (let k = 1; k <= 4; ++k) await page.mouse.move(o.x + 80 + 8 * k, o.y + 60 + 5 * k);
  await page.mouse.up();
  await page.focus('#illum-canvas');
  await page.keyboard.press('x');
  await page.keyboard.press('Control+w');
  await t.settle(page);
  const s1 = await t.state(page);
  if (!s1) return;
  const picture = await t.canvas(page);

  const href = await page.locator('#illum-share').getAttribute('href');
  t.ok('#illum-share is a link to this page with the scene', typeof href === 'string' && href.startsWith(t.url + 'index.html?') &&
       new URL(href).searchParams.get('scene') === 'test-data/probe-sphere.json', String(href));
  if (href && href.startsWith(t.url)) {
    const again = await t.open(href.slice((t.url + 'index.html?').length));
    if (t.ok('the share link loads', again.ready, again.error || '')) {
      const s2 = await t.state(again.page);
      const c1 = s1.camera, c2 = s2.camera;
      t.ok('share link: the camera', close(c1.theta, c2.theta) && close(c1.phi, c2.phi) && close(c1.dist, c2.dist) && closeV(c1.target, c2.target),
           `${JSON.stringify([c1.theta, c1.phi, c1.dist])} → ${JSON.stringify([c2.theta, c2.phi, c2.dist])}`);
      t.ok('share link: the light', closeV(s1.lights[0].position, s2.lights[0].position), `${s1.lights[0].position} → ${s2.lights[0].position}`);
      t.ok('share link: the material', close(s1.objects[0].material.shine, s2.objects[0].material.shine) &&
           closeV(s1.objects[0].material.color, s2.objects[0].material.color), `${JSON.stringify(s1.objects[0].material)} → ${JSON.stringify(s2.objects[0].material)}`);
      t.ok('share link: the model', s1.model === s2.model && s2.model === 'phong', `${s1.model} → ${s2.model}`);
      t.ok('share link: the background', closeV(s1.background, s2.background), `${s1.background} → ${s2.background}`);
      const c = compare(picture, await t.canvas(again.page));
      t.ok('share link: the same picture', c && c.within >= 0.999, describe(c));
    }
    await again.page.close();
  }

  // The download button, then Ctrl+p: each a PNG of the canvas, named <name>-YYMMDD-HHMM.NN.png.
  const names = [];
  for (const [how, act] of [['#illum-download', () => page.locator('#illum-download').click()],
                            ['Ctrl+p', async () => { await page.focus('#illum-canvas'); await page.keyboard.press('Control+p'); }]]) {
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }).catch(() => null), act()]);
    if (!t.ok(`${how}: a download`, !!download)) continue;
    const name = download.suggestedFilename();
    names.push(name);
    t.ok(`${how}: named <name>-YYMMDD-HHMM.NN.png`, /^probe-sphere-\d{6}-\d{4}\.\d{2}\.png$/.test(name), name);
    const file = join(t.scratch, name);
    await download.saveAs(file);
    const c = compare(readPng(file), picture);
    t.ok(`${how}: the canvas's picture`, c && c.identical === 1, describe(c));
  }
  if (names.length === 2) t.ok('the snapshots are numbered .00, .01', names[0].endsWith('.00.png') && names[1].endsWith('.01.png'), names.join(' '));
});
