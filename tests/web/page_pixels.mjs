// The page draws the pixels the command line draws (issue 13 item 4): every scene of scenes/
// (and tests/web/data/mesh-scene.json: OBJ meshes, an image texture) at 160x120 and 400x300,
// the four models, the components, per-vertex shading, both frame paths and the decomposition
// view, loaded through the page's URL contract (docs/web.md) in headless chromium, the canvas
// read back as a PNG and compared with `illum render` (the CPU renderer, the reference) and
// `illum render --renderer gl` (the desktop OpenGL renderer, whose code and shaders the page
// runs).
//
// The tolerance is the desktop GL renderer's (docs/model.md §7): at least 99 % of pixels
// within 3/255. Where the GL renderer says it leaves something out of a scene (its "illum:
// note: the OpenGL renderer ..." lines: shadows, mirrors, textures; gl::glOmissions), the
// page, which runs the same renderer, is held to the desktop GL picture, and its fraction
// against the CPU picture is reported, not asserted.
//
// Usage: node page_pixels.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { compare, crop, describe, readPng } from './lib/png.mjs';

const MIN = 0.99;  // the desktop GL renderer's tolerance against the CPU picture

await run('page_pixels', async (t) => {
  const summary = [];
  // check(NAME, SCENE, QUERY, OPTIONS, W, H, CPU): the page at SCENE&QUERY against `illum
  // render SCENE OPTIONS`; CPU: 'assert' | 'report' | 'none' (the CPU renderer has no such
  // picture: per-vertex shading), 'auto' (assert unless the GL renderer notes an omission).
  async function check(name, scene, query, options, w, h, cpu = 'auto') {
    const { page, ready, error, logs } = await t.open(`scene=${scene}&width=${w}&height=${h}${query}`);
    try {
      if (!ready) {
        t.ok(name, false, `the page drew nothing: ${error}\n  ${logs.join('\n  ')}`);
        summary.push([name, 'refused', '', '']);
        return;
      }
      const web = await t.canvas(page);
      const glFile = join(t.scratch, `${name}.gl.png`), cpuFile = join(t.scratch, `${name}.cpu.png`);
      // Without -q: the GL renderer's notes on what it leaves out come on stderr.
      const gl = t.render(scene, w, h, ['--renderer', 'gl', ...options], glFile);
      const omissions = gl.stderr.split('\n').filter((l) => l.startsWith('illum: note: the OpenGL renderer'));
      const vsGl = compare(web, readPng(glFile));
      t.ok(`${name} against illum render --renderer gl`, vsGl && vsGl.within >= MIN, describe(vsGl));
      let vsCpu = null;
      if (cpu !== 'none') {
        // The CPU renderer shades per pixel only: --shading is the GL renderer's option.
        const cpuOptions = options.filter((o, i) => o !== '--shading' && options[i - 1] !== '--shading');
        t.render(scene, w, h, ['-q', ...cpuOptions], cpuFile);
        vsCpu = compare(web, readPng(cpuFile));
        if (cpu === 'assert' || (cpu === 'auto' && omissions.length === 0)) {
          t.ok(`${name} against illum render (CPU)`, vsCpu && vsCpu.within >= MIN, describe(vsCpu));
        } else {
          const why = omissions.length ? omissions.map((l) => l.replace(/^illum: note: /, '')).join('; ')
                                       : 'the CPU renderer has no such picture';
          t.note(`${name} against illum render (CPU)`, `${describe(vsCpu)} (reported, not asserted: ${why})`);
        }
      }
      summary.push([name, vsCpu ? (100 * vsCpu.within).toFixed(2) + ' %' : '—',
                    vsCpu ? (100 * vsCpu.identical).toFixed(2) + ' %' : '—', (100 * vsGl.within).toFixed(2) + ' %']);
    } finally {
      if (!page.isClosed()) await page.close();
    }
  }

  const scenes = readdirSync(join(t.src, 'scenes')).filter((f) => f.endsWith('.json')).sort().map((f) => `scenes/${f}`);
  // And the tests' scene of OBJ meshes and an image texture (tests/web/data, served as test-data/).
  scenes.push('test-data/mesh-scene.json');
  for (const [w, h] of [[160, 120], [400, 300]])
    for (const f of scenes) await check(`${f.replace(/^.*\//, '').replace(/\.json$/, '')}@${w}x${h}`, f, '', [], w, h);

  // The four models (&model= as --model), on one sphere and on the scene of every shape.
  for (const scene of ['sphere', 'primitives'])
    for (const model of ['course', 'opengl', 'phong', 'blinn-phong'])
      await check(`${scene}.${model}`, `scenes/${scene}.json`, `&model=${model}`, ['--model', model], 160, 120);
  // The components (&components= as --components), each alone and in pairs.
  for (const c of ['ambient', 'diffuse', 'specular', 'ambient,diffuse', 'diffuse,specular'])
    await check(`decompose.${c}`, 'scenes/decompose.json', `&components=${c}`, ['--components', c], 160, 120);
  // Per-vertex (Gouraud) shading: the desktop GL renderer's picture only (the CPU renderer
  // shades per pixel: its fraction is reported). With the opengl model: libg3x's own look.
  await check('sphere.per-vertex', 'scenes/sphere.json', '&shading=per-vertex', ['--shading', 'per-vertex'], 160, 120, 'report');
  await check('primitives.opengl.per-vertex', 'scenes/primitives.json', '&model=opengl&shading=per-vertex',
              ['--model', 'opengl', '--shading', 'per-vertex'], 160, 120, 'report');
  await check('two-lights.per-vertex@400x300', 'scenes/two-lights.json', '&shading=per-vertex',
              ['--shading', 'per-vertex'], 400, 300, 'report');

  // The frame through the read-back path (&present=cpu: the module's to8bit on the CPU, then
  // the bytes onto the canvas) instead of the default GPU pass that rounds as to8bit does.
  for (const scene of ['sphere', 'primitives'])
    await check(`${scene}.present=cpu`, `scenes/${scene}.json`, '&present=cpu', [], 160, 120);

  // The decomposition view (&view=decompose: four W x H panels side by side, ambient | diffuse
  // | specular | sum, contract.md), each panel against `illum render --components` of its term
  // (`illum decompose` draws the same terms, with separators and labels over its pictures; the
  // page labels its panels in HTML).
  for (const [scene, w, h] of [['decompose', 160, 120], ['primitives', 160, 120], ['two-lights', 200, 150]]) {
    const name = `${scene}.view=decompose@${w}x${h}`;
    const { page, ready, error } = await t.open(`scene=scenes/${scene}.json&width=${w}&height=${h}&view=decompose`);
    const img = ready ? await t.canvas(page) : null;
    await page.close();
    if (!t.ok(`${name} loads`, ready, error || '') ||
        !t.ok(`${name}: the canvas is 4W x H`, img.width === 4 * w && img.height === h, `${img.width}x${img.height}`))
      continue;
    for (const [k, term] of ['ambient', 'diffuse', 'specular', 'all'].entries()) {
      const file = join(t.scratch, `${name}.${term}.cpu.png`);
      t.render(`scenes/${scene}.json`, w, h, ['-q', '--components', term === 'all' ? 'ambient,diffuse,specular' : term], file);
      const c = compare(crop(img, k * w, 0, w, h), readPng(file));
      t.ok(`${name} panel ${k + 1} against illum render --components ${term} (CPU)`, c && c.within >= MIN, describe(c));
      if (c) summary.push([`${name} panel ${k + 1} (${term})`, (100 * c.within).toFixed(2) + ' %', (100 * c.identical).toFixed(2) + ' %', '—']);
    }
  }

  // Every file of the site the pages asked the server for is there (a script the page names
  // and the build does not copy is a 404 here). Not counted: /favicon.ico (the browser's own
  // asking) and the tests' data (the page also asks for the .mtl named after an OBJ file, where
  // assimp looks too: test-data/cube.mtl is not there, and the desktop does without it).
  const missing = [...new Set(t.notFound)].filter((p) => p !== '/favicon.ico' && !p.startsWith('/test-data/'));
  t.ok('the site has every file the pages asked for', missing.length === 0, missing.length ? 'HTTP 404: ' + missing.join(', ') : '');

  console.log('\n| picture | within 3/255 of CPU | identical to CPU | within 3/255 of desktop GL |');
  console.log('|---|---|---|---|');
  for (const row of summary) console.log(`| ${row.join(' | ')} |`);
});
