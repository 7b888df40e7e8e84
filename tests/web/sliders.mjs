// The page's material, model and light controls change the picture as the course's formula
// says (issue 13 item 4): on tests/web/data/probe-sphere.json at 161x121, whose centre pixel
// sees P = (1,0,0) with N = −u = (1,0,0), w = (1,0,1)/√2, w_r = (1,0,−1)/√2 in closed form,
// each control is moved (Playwright's fill, which fires 'input' and 'change', and the real
// mouse on the shine slider) and the pixel under that point is checked against the tests'
// own formulas (lib/model.mjs, SPEC §2-§3): within 1/255 per channel. The controls' ids are
// contract.md's; a missing control is a FAIL that names it.
//
// Usage: node sliders.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { run } from './lib/harness.mjs';
import { pixel } from './lib/png.mjs';
import { bytes, courseExponent, shade } from './lib/model.mjs';

const W = 161, H = 121, CX = 80, CY = 60;  // the centre pixel: its ray is the view axis
// The closed-form point (tests/web/data/probe-sphere.json's comment).
const P = [1, 0, 0], EYE = [5, 0, 0], VIEWER = [1, 0, 0];
const scene = { m: { color: [0.4, 0.2, 0.1], ambi: 0.1, diff: 0.5, spec: 0.6, shine: 0.8 }, lights: [{ position: [5, 0, 4] }] };

await run('sliders', async (t) => {
  const { page, ready, error } = await t.open(`scene=test-data/probe-sphere.json&width=${W}&height=${H}`);
  if (!t.ok('the probe sphere loads', ready, error || '')) return;
  const state = { model: 'course', components: ['ambient', 'diffuse', 'specular'], m: { ...scene.m }, lights: scene.lights.map((l) => ({ ...l })) };
  // expect(NAME): the centre pixel against the formula for `state`.
  async function expectPixel(name) {
    await t.settle(page);
    const got = pixel(await t.canvas(page), CX, CY);
    const want = bytes(shade({ model: state.model, m: state.m, P, normal: P, eye: EYE, lights: state.lights, components: state.components, viewer: VIEWER }).sum);
    return t.ok(`${name}: pixel (${CX},${CY})`, got.every((v, i) => Math.abs(v - want[i]) <= 1), `page ${got}, formula ${want}`);
  }
  await expectPixel('as loaded (shine 0.8: exponent 5)');

  // The shine slider through fill(): shine 0 (no highlight), the course figure's values, and
  // shine 1 (the limit: no highlight where −u·w_r < 1, docs/model.md §2).
  if (await t.controls(page, 'material sliders', ['illum-ambi', 'illum-diff', 'illum-spec', 'illum-shine', 'illum-shine-value', 'illum-exponent'])) {
    for (const shine of [0, 0.2, 0.5, 0.8, 0.99, 1]) {
      await page.locator('#illum-shine').fill(String(shine));
      state.m.shine = shine;
      await expectPixel(`shine ${shine}`);
      const shown = await page.evaluate(() => [document.getElementById('illum-shine-value').value || document.getElementById('illum-shine-value').textContent,
                                               document.getElementById('illum-exponent').value || document.getElementById('illum-exponent').textContent]);
      const e = courseExponent(shine);  // 1/(1 − shine): 1.25, 2, 5, 100 (SPEC §2)
      t.ok(`shine ${shine}: #illum-shine-value shows it`, Math.abs(Number(shown[0]) - shine) < 5e-4, `"${shown[0]}"`);
      t.ok(`shine ${shine}: #illum-exponent shows 1/(1-shine) = ${e}`,
           e === Infinity ? /∞|inf/i.test(shown[1]) : Math.abs(Number(shown[1]) - e) <= 1e-3 * e, `"${shown[1]}"`);
    }
    // The real mouse: a click at 30 % of the slider's track, then a drag to 70 %; the value
    // the slider takes (the thumb's width makes it approximate) is the one the pixel must show.
    const box = await page.locator('#illum-shine').boundingBox();
    const mouseTo = async (f, name, drag) => {
      const x = box.x + f * box.width, y = box.y + box.height / 2;
      if (drag) {
        await page.mouse.down();
        for (let k = 1; k <= 5; ++k) await page.mouse.move(drag + (x - drag) * k / 5, y);
        await page.mouse.up();
      } else {
        await page.mouse.click(x, y);
      }
      const value = Number(await page.locator('#illum-shine').inputValue());
      t.ok(`${name}: the slider's value`, Math.abs(value - f) < 0.08, `${value}`);
      const s = await t.state(page);
      if (s) t.ok(`${name}: window.illum.state() has the material's shine`, Math.abs(s.objects[0].material.shine - value) < 5e-4, `${s.objects[0].material.shine}`);
      state.m.shine = value;
      await expectPixel(`${name} (shine ${value})`);
      return x;
    };
    const x30 = await mouseTo(0.3, 'mouse click at 30 % of #illum-shine');
    await page.mouse.move(x30, box.y + box.height / 2);
    await mouseTo(0.7, 'mouse drag to 70 % of #illum-shine', x30);

    // The other coefficients.
    await page.locator('#illum-shine').fill('0.5');
    state.m.shine = 0.5;
    for (const [key, value] of [['spec', 0.3], ['diff', 0.9], ['ambi', 0.5]]) {
      await page.locator(`#illum-${key}`).fill(String(value));
      state.m[key] = value;
      await expectPixel(`${key} ${value}`);
    }
  }

  // The colour: #illum-color is 8-bit hex, so the colour the formula takes is that.
  if (await t.controls(page, 'colour', ['illum-color'])) {
    await page.locator('#illum-color').fill('#336699');
    state.m.color = [0x33, 0x66, 0x99].map((v) => v / 255);
    await expectPixel('colour #336699');
  }

  // The models (SPEC §2-§3), with a low shine so that 128·shine leaves a highlight to see.
  if (await t.controls(page, 'model', ['illum-model', 'illum-shine'])) {
    await page.locator('#illum-shine').fill('0.05');
    state.m.shine = 0.05;
    for (const model of ['opengl', 'phong', 'blinn-phong', 'course']) {
      await page.locator('#illum-model').selectOption(model);
      state.model = model;
      await expectPixel(`model ${model} (shine 0.05)`);
    }
  }

  // The renderer control (#illum-renderer: auto, gl, cpu): the CPU renderer's tracer draws
  // the same formula at that point, in every model.
  if (await t.controls(page, 'renderer', ['illum-renderer'])) {
    await page.locator('#illum-renderer').selectOption('cpu');
    for (const model of ['opengl', 'phong', 'blinn-phong', 'course']) {
      await page.locator('#illum-model').selectOption(model);
      state.model = model;
      await expectPixel(`ray traced (#illum-renderer cpu), model ${model} (shine 0.05)`);
    }
    await page.locator('#illum-renderer').selectOption('auto');
  }

  // The components' check boxes.
  if (await t.controls(page, 'components', ['illum-ambient', 'illum-diffuse', 'illum-specular'])) {
    for (const [id, name] of [['illum-specular', 'specular'], ['illum-ambient', 'ambient']]) {
      await page.locator('#' + id).setChecked(false);
      state.components = state.components.filter((c) => c !== name);
      await expectPixel(`without ${name}`);
    }
    for (const id of ['illum-specular', 'illum-ambient']) await page.locator('#' + id).setChecked(true);
    state.components = ['ambient', 'diffuse', 'specular'];
    await expectPixel('all components again');
  }

  // The light's position: straight above the eye's axis, at (5,0,0), so w = N = (1,0,0).
  if (await t.controls(page, 'light position', ['illum-light-x', 'illum-light-y', 'illum-light-z'])) {
    await page.locator('#illum-light-z').fill('0');
    state.lights[0].position = [5, 0, 0];
    await expectPixel('light at (5,0,0)');
    await page.locator('#illum-light-y').fill('3');
    state.lights[0].position = [5, 3, 0];
    await expectPixel('light at (5,3,0)');
  }

  // The decomposition view: four panels W x H side by side, ambient | diffuse | specular | sum
  // (contract.md), each the term alone at the same point.
  if (await t.controls(page, 'decomposition', ['illum-decompose'])) {
    await page.locator('#illum-decompose').setChecked(true);
    await t.settle(page);
    const img = await t.canvas(page);
    if (t.ok('decomposition: the canvas is 4W x H', img.width === 4 * W && img.height === H, `${img.width}x${img.height}`)) {
      const terms = shade({ model: state.model, m: state.m, P, normal: P, eye: EYE, lights: state.lights, viewer: VIEWER });
      ['ambient', 'diffuse', 'specular', 'sum'].forEach((term, k) => {
        const got = pixel(img, k * W + CX, CY), want = bytes(terms[term]);
        t.ok(`decomposition panel ${k + 1} (${term})`, got.every((v, i) => Math.abs(v - want[i]) <= 1), `page ${got}, formula ${want}`);
      });
    }
    await page.locator('#illum-decompose').setChecked(false);
  }
});
