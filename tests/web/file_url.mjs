// The site opened from a folder on disk (file://, no server), where browsers refuse fetch:
// the page takes the example scenes from the site's own copy (docs/web.md) and draws them as
// `illum render` does (>= 99 % of pixels within 3/255, the desktop GL renderer's tolerance);
// a scene it cannot read there is refused with a message, not a hang.
//
// Usage: node file_url.mjs SOURCE_DIR ILLUM SITE SCRATCH_DIR
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { run } from './lib/harness.mjs';
import { compare, describe, readPng } from './lib/png.mjs';

const W = 160, H = 120;

await run('file_url', async (t) => {
  const base = pathToFileURL(t.root).href + '/';  // the site's copy, as a folder on disk
  for (const name of ['sphere', 'primitives', 'two-lights']) {
    const { page, ready, error, logs } = await t.open(`scene=scenes/${name}.json&width=${W}&height=${H}`, { base });
    if (t.ok(`file:// ${name}.json loads`, ready, ready ? "" : `${error} ${logs.join("; ")}`)) {
      const file = join(t.scratch, `${name}.cpu.png`);
      t.render(`scenes/${name}.json`, W, H, ['-q'], file);
      const c = compare(await t.canvas(page), readPng(file));
      t.ok(`file:// ${name}.json: drawn as illum render draws it`, c && c.within >= 0.99, describe(c));
    }
    await page.close();
  }
  // A scene that is not among the site's examples: a message naming it.
  const { page, ready, error } = await t.open(`scene=test-data/probe-sphere.json&width=${W}&height=${H}`, { base });
  t.ok('file:// a scene outside the examples: refused with a message naming it', !ready && typeof error === 'string' &&
       error.startsWith('test-data/probe-sphere.json'), String(error));
  await page.close();
});
