// The tests' own statement of the model, written from the course's formulas as
// ../shared/SPEC.md §1-§4 and docs/model.md §1-§4, §7 give them, without illum's code: the
// page's pixels and probe are checked against these numbers. Double precision; the renderers
// compute in single precision, so the tests allow 1/255 on a pixel and 1e-4 on a number.

export const add = (a, b) => a.map((x, i) => x + b[i]);
export const sub = (a, b) => a.map((x, i) => x - b[i]);
export const mul = (a, b) => a.map((x, i) => x * b[i]);  // per channel
export const scale = (a, k) => a.map((x) => x * k);
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const norm = (a) => Math.hypot(a[0], a[1], a[2]);
export const unit = (a) => scale(a, 1 / norm(a));
const clamp01 = (c) => c.map((x) => Math.min(1, Math.max(0, x)));

/** docs/model.md §7: c ≤ 0 → 0, c ≥ 1 → 255, else round(255·c) with halves up. */
export const toByte = (c) => (c <= 0 || Number.isNaN(c) ? 0 : c >= 1 ? 255 : Math.floor(255 * c + 0.5));

/** The camera's position from libg3x's spherical coordinates (SPEC §4). */
export const orbitPosition = (target, theta, phi, dist) =>
  add(target, scale([Math.cos(theta) * Math.cos(phi), Math.sin(theta) * Math.cos(phi), Math.sin(phi)], dist));

/** SPEC §4: θ, φ, dist of a position about a target. */
export function orbitOf(position, target) {
  const d = sub(position, target), dist = norm(d);
  return { theta: Math.atan2(d[1], d[0]), phi: Math.asin(d[2] / dist), dist };
}

/**
 * The ray through image point (x, y) (pixels, (0,0) the top-left corner), docs/model.md §7:
 * f = normalize(target − position), s = normalize(f × up), t = s × f, direction
 * normalize(f + x'·tan(fovy/2)·aspect·s + y'·tan(fovy/2)·t), x' = 2x/W − 1, y' = 1 − 2y/H.
 */
export function ray(camera, x, y, width, height) {
  const up = camera.up || [0, 0, 1];
  const f = unit(sub(camera.target, camera.position)), s = unit(cross(f, up)), t = cross(s, f);
  const k = Math.tan((camera.fovy ?? 40) * Math.PI / 360), aspect = width / height;
  const xs = 2 * x / width - 1, ys = 1 - 2 * y / height;
  return { origin: camera.position, dir: unit(add(f, add(scale(s, xs * k * aspect), scale(t, ys * k)))) };
}

/** The image point (x, y) whose ray passes through the world point P: ray()'s inverse. */
export function project(camera, P, width, height) {
  const up = camera.up || [0, 0, 1];
  const f = unit(sub(camera.target, camera.position)), s = unit(cross(f, up)), t = cross(s, f);
  const k = Math.tan((camera.fovy ?? 40) * Math.PI / 360), aspect = width / height;
  const d = sub(P, camera.position), z = dot(d, f);
  const xs = dot(d, s) / z / (k * aspect), ys = dot(d, t) / z / k;
  return [(xs + 1) * width / 2, (1 - ys) * height / 2];
}

/** The nearest point where a ray meets a sphere, or null. */
export function hitSphere({ origin, dir }, center, radius) {
  const oc = sub(origin, center), b = dot(oc, dir), c = dot(oc, oc) - radius * radius, disc = b * b - c;
  if (disc < 0) return null;
  const r = Math.sqrt(disc);
  const t = -b - r > 0 ? -b - r : -b + r > 0 ? -b + r : null;
  if (t === null) return null;
  const position = add(origin, scale(dir, t));
  return { position, normal: unit(sub(position, center)) };
}

/** The course's exponent 1/(1 − shine) (SPEC §2); Infinity at shine = 1. */
export const courseExponent = (shine) => (shine >= 1 ? Infinity : 1 / (1 - shine));
// x^(1/(1−shine)); at shine = 1 the limit x^∞: 1 for x ≥ 1, 0 below (docs/model.md §2).
const coursePow = (x, shine) => (shine >= 1 ? (x >= 1 ? 1 : 0) : Math.pow(x, 1 / (1 - shine)));

/**
 * The terms at P (docs/model.md §2, §3): {ambient, diffuse, specular, sum, N, w, wr, toEye}
 * (the vectors for the first light). m: {color, ambi, diff, spec, shine}; lights:
 * [{position, ambient, diffuse, specular}] (white when left out); components: a subset of
 * 'ambient', 'diffuse', 'specular'; viewer: the opengl model's infinite viewer (−forward).
 */
export function shade({ model = 'course', m, P, normal, eye, lights, sceneAmbient = [1, 1, 1], components = ['ambient', 'diffuse', 'specular'], viewer }) {
  const white = [1, 1, 1], col = m.color;
  const v = unit(sub(eye, P));
  const N = dot(normal, v) < 0 ? scale(normal, -1) : normal;  // the side facing the viewer (§7)
  let ambient = [0, 0, 0], diffuse = [0, 0, 0], specular = [0, 0, 0];
  let first = null;
  if (model === 'opengl') ambient = scale(col, 0.2 * m.ambi);  // OpenGL's global ambient 0.2
  else ambient = scale(mul(col, sceneAmbient), m.ambi);        // ① once per point
  for (const L of lights) {
    const La = L.ambient || white, Ld = L.diffuse || white, Ls = L.specular || white;
    const w = unit(sub(L.position, P)), nw = dot(N, w);
    const wr = sub(scale(N, 2 * nw), w);  // w_r = 2(N·w)N − w
    if (!first) first = { N, w, wr, toEye: v };
    if (model === 'opengl') ambient = add(ambient, scale(mul(La, col), m.ambi));  // La·ambi·col
    if (nw <= 0) continue;  // the light below the horizon: no diffuse, no highlight
    diffuse = add(diffuse, scale(mul(col, Ld), m.diff * nw));  // ② diff·(N·w)·col·Ld
    let hl = 0, tint = white;
    if (model === 'course') {
      const x = dot(v, wr);  // −u·w_r
      hl = x > 0 ? m.spec * m.shine * coursePow(x, m.shine) : 0;  // ③ spec·shine·(−u·w_r)^(1/(1−shine))
    } else if (model === 'phong') {
      hl = m.spec * Math.pow(Math.max(dot(v, wr), 0), 128 * m.shine);
    } else if (model === 'blinn-phong') {
      hl = m.spec * Math.pow(Math.max(dot(N, unit(add(w, v))), 0), 128 * m.shine);
    } else if (model === 'opengl') {
      hl = m.spec * Math.pow(Math.max(dot(N, unit(add(w, viewer))), 0), 128 * m.shine);
      tint = col;  // GL_SPECULAR = spec·col: tinted by the object's colour
    }
    specular = add(specular, scale(mul(tint, Ls), hl));
  }
  const keep = (name, c) => (components.includes(name) ? c : [0, 0, 0]);
  ambient = keep('ambient', ambient);
  diffuse = keep('diffuse', diffuse);
  specular = keep('specular', specular);
  return { ambient, diffuse, specular, sum: clamp01(add(add(ambient, diffuse), specular)), ...first };
}

/** The 8-bit pixel of a colour. */
export const bytes = (c) => c.map(toByte);
