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
// note: the OpenGL renderer ..." lines: shadows, mirrors, textures; gl::glOmissions), the two
// pictures differ: the page is held to the picture of the renderer it runs there (by default,
// renderer=auto, the CPU renderer's tracer; with &renderer=gl, WebGL2), and its fraction
// against the other is reported, not asserted. Each scene is also drawn with &renderer=gl and
// &renderer=cpu.
//
// Usage: node page_pixels.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { run } from './lib/harness.mjs';
import { compare, crop, describe, readPng } from './lib/png.mjs';

const MIN = 0.99;  // the desktop GL renderer's tolerance against the CPU picture

await run('page_pixels', async (t) => {
  const summary = [];
  // check(NAME, SCENE, QUERY, OPTIONS, W, H, DRAWN): the page at SCENE&QUERY against `illum
  // render SCENE OPTIONS` (CPU) and `... --renderer gl` (GL). DRAWN says how the page draws it:
  // 'auto' (its default renderer=auto: the CPU renderer's tracer where the GL renderer notes
  // an omission, WebGL2 elsewhere), 'gl' (&renderer=gl), 'traced' (&renderer=cpu), 'vertex'
  // (per-vertex shading on WebGL2: the CPU renderer has no such picture). The page is held to
  // the picture of the renderer it runs, and to both where they agree (no omission noted); the
  // other fraction is reported.
  async function check(name, scene, query, options, w, h, drawn = 'auto') {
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
      const omissions = gl.stderr.split('\n').filter((l) => l.startsWith('illum: note: the OpenGL renderer'))
        .map((l) => l.replace(/^illum: note: /, ''));
      // The CPU renderer shades per pixel only: --shading is the GL renderer's option.
      const cpuOptions = options.filter((o, i) => o !== '--shading' && options[i - 1] !== '--shading');
      t.render(scene, w, h, ['-q', ...cpuOptions], cpuFile);
      const vsGl = compare(web, readPng(glFile)), vsCpu = compare(web, readPng(cpuFile));
      const traced = drawn === 'traced' || (drawn === 'auto' && omissions.length > 0);
      const why = omissions.length ? omissions.join('; ') : '';
      // held(WHICH): the page must match that renderer's picture.
      const heldCpu = traced || (drawn !== 'vertex' && omissions.length === 0);
      const heldGl = !traced || omissions.length === 0;
      const report = (label, c, held, reason) => {
        if (held) t.ok(`${name} against ${label}`, c && c.within >= MIN, describe(c));
        else t.note(`${name} against ${label}`, `${describe(c)} (reported, not asserted: ${reason})`);
      };
      report('illum render (CPU)', vsCpu, heldCpu, drawn === 'vertex' ? 'the CPU renderer shades per pixel only' : why);
      report('illum render --renderer gl', vsGl, heldGl, `the page ray-traces this scene (${why})`);
      summary.push([name + (traced ? ' (traced)' : ''), (100 * vsCpu.within).toFixed(2) + ' %', (100 * vsCpu.identical).toFixed(2) + ' %',
                    (100 * vsGl.within).toFixed(2) + ' %']);
    } finally {
      if (!page.isClosed()) await page.close();
    }
  }

  const scenes = readdirSync(join(t.src, 'scenes')).filter((f) => f.endsWith('.json')).sort().map((f) => `scenes/${f}`);
  // And the tests' scene of OBJ meshes and an image texture (tests/web/data, served as test-data/).
  scenes.push('test-data/mesh-scene.json');
  const short = (f) => f.replace(/^.*\//, '').replace(/\.json$/, '');
  for (const [w, h] of [[160, 120], [400, 300]])
    for (const f of scenes) await check(`${short(f)}@${w}x${h}`, f, '', [], w, h);
  // Each renderer asked for by name: WebGL2 (&renderer=gl) and the tracer (&renderer=cpu).
  for (const f of scenes) {
    await check(`${short(f)}.renderer=gl`, f, '&renderer=gl', [], 160, 120, 'gl');
    await check(`${short(f)}.renderer=cpu`, f, '&renderer=cpu', [], 160, 120, 'traced');
  }

  // The four models (&model= as --model), on one sphere and on the scene of every shape.
  for (const scene of ['sphere', 'primitives'])
    for (const model of ['course', 'opengl', 'phong', 'blinn-phong'])
      await check(`${scene}.${model}`, `scenes/${scene}.json`, `&model=${model}`, ['--model', model], 160, 120);
  // The components (&components= as --components), each alone and in pairs.
  for (const c of ['ambient', 'diffuse', 'specular', 'ambient,diffuse', 'diffuse,specular'])
    await check(`decompose.${c}`, 'scenes/decompose.json', `&components=${c}`, ['--components', c], 160, 120);
  // Per-vertex (Gouraud) shading: the desktop GL renderer's picture only (the CPU renderer
  // shades per pixel: its fraction is reported). With the opengl model: libg3x's own look.
  await check('sphere.per-vertex', 'scenes/sphere.json', '&shading=per-vertex', ['--shading', 'per-vertex'], 160, 120, 'vertex');
  await check('primitives.opengl.per-vertex', 'scenes/primitives.json', '&model=opengl&shading=per-vertex',
              ['--model', 'opengl', '--shading', 'per-vertex'], 160, 120, 'vertex');
  await check('two-lights.per-vertex@400x300', 'scenes/two-lights.json', '&shading=per-vertex',
              ['--shading', 'per-vertex'], 400, 300, 'vertex');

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
