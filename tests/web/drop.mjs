// Scene files dropped on the page or opened with #illum-file (issue 13 item 4, contract.md):
// a bad one shows the command line's own located message (`illum render FILE` on the same
// file, word for word, without its "illum: " prefix) in #illum-status (class "error") and in
// window.illumError, and the last good scene stays drawn; a good one is drawn as `illum
// render` draws it (>= 99 % of pixels within 3/255, the desktop GL renderer's tolerance),
// also with the mesh and image files it names dropped beside it. The drop is a DataTransfer
// holding Files, dispatched as a 'drop' event on the canvas.
//
// Usage: node drop.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { compare, describe, readPng } from './lib/png.mjs';

const W = 160, H = 120;
// Bad scenes, each refused by the scene reader with a place in the file.
const BAD = {
  'bad-value.json': '{\n  "lights": [{"position": [1, 2, "three"]}]\n}\n',
  'bad-syntax.json': '{"objects": [\n  {"shape": "sphere",}\n]}\n',
  'bad-range.json': '{"objects": [{"shape": "sphere", "material": {"shine": 1.5}}]}\n',
};

await run('drop', async (t) => {
  const dir = join(t.scratch, 'files');
  mkdirSync(dir, { recursive: true });
  // The command line's message for FILE (named as the page names a dropped file: its name).
  const cliMessage = (name) => {
    writeFileSync(join(dir, name), BAD[name]);
    const r = t.illum(['render', name, '-o', 'never.png', '-q'], dir);
    if (r.status !== 1) throw new Error(`illum render ${name}: exit ${r.status}, expected 1 (bad input)`);
    return r.stderr.trim().replace(/^illum: /, '');
  };

  const { page, ready, error } = await t.open(`scene=scenes/sphere.json&width=${W}&height=${H}`);
  if (!t.ok('sphere.json loads', ready, error || '')) return;
  const before = await t.canvas(page);
  const status = () => page.evaluate(() => {
    const s = document.getElementById('illum-status');
    return { text: s.textContent, error: s.classList.contains('error'), illumError: window.illumError ?? null };
  });
  // drop(NAME, TEXT, MORE): a File in a DataTransfer, with the files MORE ([name, Buffer]...)
  // beside it, dropped on the canvas (dragenter, dragover, drop).
  const drop = async (name, text, more = []) => {
    const files = [[name, Buffer.from(text).toString('base64')], ...more.map(([n, b]) => [n, b.toString('base64')])];
    const dt = await page.evaluateHandle((list) => {
      const d = new DataTransfer();
      for (const [n, b64] of list) d.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], n));
      return d;
    }, files);
    for (const type of ['dragenter', 'dragover', 'drop']) await page.dispatchEvent('#illum-canvas', type, { dataTransfer: dt });
    await dt.dispose();
  };
  // expectRefused(NAME, HOW): the page's message is the command line's; the picture stays.
  const expectRefused = async (name, how) => {
    const want = cliMessage(name);
    // The page reads the file asynchronously: wait for its message (10 s at most).
    await page.waitForFunction((w) => window.illumError === w, want, { timeout: 10000 }).catch(() => {});
    const s = await status();
    t.ok(`${how} ${name}: window.illumError is the command line's message`, s.illumError === want, `page "${s.illumError}", illum render "${want}"`);
    t.ok(`${how} ${name}: #illum-status shows it as an error`, s.text.trim() === want && s.error, `"${s.text}" (class error: ${s.error})`);
    await t.settle(page);
    let c = compare(await t.canvas(page), before);
    t.ok(`${how} ${name}: the last good scene stays drawn`, c && c.identical === 1, describe(c));
    // And it stays after a frame drawn on demand (window.illum.draw(), contract.md).
    const drew = await page.evaluate(() => { if (!window.illum || !window.illum.draw) return false; window.illum.draw(); return true; });
    if (t.ok(`${how} ${name}: window.illum.draw() exists`, drew)) {
      c = compare(await t.canvas(page), before);
      t.ok(`${how} ${name}: ... and after window.illum.draw()`, c && c.identical === 1, describe(c));
    }
  };

  await drop('bad-value.json', BAD['bad-value.json']);
  await expectRefused('bad-value.json', 'dropped');
  await drop('bad-syntax.json', BAD['bad-syntax.json']);
  await expectRefused('bad-syntax.json', 'dropped');

  // A good scene dropped: drawn as `illum render` draws it, and the error cleared.
  const good = readFileSync(join(t.src, 'scenes', 'two-lights.json'), 'utf8');
  await drop('two-lights.json', good);
  // Loaded when the page clears window.illumError (contract.md: it is set when refused).
  await page.waitForFunction(() => window.illumError === undefined || window.illumError === null, null, { timeout: 10000 }).catch(() => {});
  await t.settle(page);
  const cpuFile = join(t.scratch, 'two-lights.cpu.png');
  t.render('scenes/two-lights.json', W, H, ['-q'], cpuFile);
  let c = compare(await t.canvas(page), readPng(cpuFile));
  t.ok('dropped two-lights.json: drawn as illum render draws it', c && c.within >= 0.99, describe(c));
  const s = await status();
  t.ok('dropped two-lights.json: no error shown', !s.error && !s.illumError, JSON.stringify(s));

  // A scene dropped with the mesh and image files it names (tests/web/data/mesh-scene.json:
  // two OBJ files and a PNG): drawn as `illum render` draws it (the page's renderer=auto
  // ray-traces it with the CPU renderer's tracer, since the GL renderer would leave out its
  // texture).
  const data = join(t.src, 'tests', 'web', 'data');
  const meshScene = readFileSync(join(data, 'mesh-scene.json'), 'utf8');
  const named = ['torus.obj', 'cube.obj', 'materials.mtl', 'checker.png'].map((n) => [n, readFileSync(join(data, n))]);
  await drop('mesh-scene.json', meshScene, named);
  await page.waitForFunction(() => /^mesh-scene\.json/.test(document.getElementById('illum-status').textContent), null, { timeout: 10000 }).catch(() => {});
  await t.settle(page);
  const meshFile = join(t.scratch, 'mesh-scene.cpu.png');
  t.render('test-data/mesh-scene.json', W, H, ['-q'], meshFile);
  c = compare(await t.canvas(page), readPng(meshFile));
  t.ok('dropped mesh-scene.json with its OBJ and PNG files: drawn as illum render draws it', c && c.within >= 0.99,
       `${describe(c)}; status "${(await status()).text}"`);

  // The same scene dropped alone: its mesh is not there, and the message is the command
  // line's for the scene without its files.
  const alone = join(dir, 'alone');
  mkdirSync(alone, { recursive: true });
  writeFileSync(join(alone, 'mesh-scene.json'), meshScene);
  const wantAlone = t.illum(['render', 'mesh-scene.json', '-o', 'never.png', '-q'], alone).stderr.trim().replace(/^illum: /, '');
  const shown = await t.canvas(page);
  await drop('mesh-scene.json', meshScene);
  await page.waitForFunction((w) => window.illumError === w, wantAlone, { timeout: 10000 }).catch(() => {});
  const sa = await status();
  t.ok('dropped mesh-scene.json alone: the command line\'s message for its missing mesh', sa.illumError === wantAlone && sa.error,
       `page "${sa.illumError}", illum render "${wantAlone}"`);
  c = compare(await t.canvas(page), shown);
  t.ok('dropped mesh-scene.json alone: the last good scene stays drawn', c && c.identical === 1, describe(c));

  // The file input: a bad file refused the same way, the dropped good scene staying.
  if (await t.controls(page, 'file input', ['illum-file'])) {
    const after = await t.canvas(page);
    // The file written (by cliMessage) before the page is given it: a file changed after the
    // browser took it cannot be read (NotReadableError).
    const want = cliMessage('bad-range.json');
    await page.locator('#illum-file').setInputFiles(join(dir, 'bad-range.json'));
    await page.waitForFunction((w) => window.illumError === w, want, { timeout: 10000 }).catch(() => {});
    const s2 = await status();
    t.ok('#illum-file bad-range.json: the command line\'s message', s2.illumError === want && s2.text.trim() === want && s2.error,
         `page "${s2.illumError}" / "${s2.text}", illum render "${want}"`);
    await t.settle(page);
    c = compare(await t.canvas(page), after);
    t.ok('#illum-file bad-range.json: the last good scene stays drawn', c && c.identical === 1, describe(c));
    // Several files opened at once: the scene and the files it names.
    await page.locator('#illum-file').setInputFiles(['mesh-scene.json', ...named.map(([n]) => n)].map((n) => join(data, n)));
    await page.waitForFunction(() => !window.illumError, null, { timeout: 10000 }).catch(() => {});
    await t.settle(page);
    c = compare(await t.canvas(page), readPng(meshFile));
    t.ok('#illum-file mesh-scene.json with its files: drawn as illum render draws it', c && c.within >= 0.99,
         `${describe(c)}; status "${(await status()).text}"`);
  }
});
