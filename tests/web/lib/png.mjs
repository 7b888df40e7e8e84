// A small PNG reader (8-bit RGB or RGBA, non-interlaced, any filter; node's zlib only), the
// node twin of tests/cli/png.py, and the comparison the desktop GL renderer is held to
// (docs/model.md §7: at least 99 % of pixels within 3/255 of the CPU picture).
import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';

/** Decodes PNG bytes to {width, height, rgb}: rgb holds R,G,B per pixel, row 0 at the top. */
export function decodePng(bytes, name = 'PNG') {
  const b = Buffer.from(bytes);
  if (b.subarray(0, 8).toString('latin1') !== '\x89PNG\r\n\x1a\n') throw new Error(name + ': not a PNG');
  let pos = 8, width = 0, height = 0, channels = 3;
  const idat = [];
  while (pos < b.length) {
    const n = b.readUInt32BE(pos), kind = b.toString('latin1', pos + 4, pos + 8);
    const body = b.subarray(pos + 8, pos + 8 + n);
    if (kind === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || (body[9] !== 2 && body[9] !== 6) || body[12] !== 0)
        throw new Error(name + ': not 8-bit RGB or RGBA, non-interlaced');
      channels = body[9] === 2 ? 3 : 4;
    } else if (kind === 'IDAT') {
      idat.push(body);
    }
    pos += 12 + n;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels, rgb = new Uint8Array(width * height * 3);
  let prev = new Uint8Array(stride), i = 0;
  for (let y = 0; y < height; ++y) {
    const filter = raw[i], line = Uint8Array.from(raw.subarray(i + 1, i + 1 + stride));
    i += 1 + stride;
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? line[x - channels] : 0, up = prev[x];
      const c = x >= channels ? prev[x - channels] : 0;
      let add = 0;
      if (filter === 1) add = a;
      else if (filter === 2) add = up;
      else if (filter === 3) add = (a + up) >> 1;
      else if (filter === 4) {
        const p = a + up - c, pa = Math.abs(p - a), pb = Math.abs(p - up), pc = Math.abs(p - c);
        add = pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
      }
      line[x] = (line[x] + add) & 255;
    }
    for (let x = 0; x < width; ++x)
      for (let k = 0; k < 3; ++k) rgb[3 * (y * width + x) + k] = line[channels * x + k];
    prev = line;
  }
  return { width, height, rgb };
}

export const readPng = (path) => decodePng(readFileSync(path), path);

/** A data: URL of a PNG (canvas.toDataURL) decoded. */
export const decodeDataUrl = (url) =>
  decodePng(Buffer.from(url.replace(/^data:image\/png;base64,/, ''), 'base64'), 'canvas');

/** [r, g, b] of pixel (x, y). */
export const pixel = (img, x, y) => Array.from(img.rgb.subarray(3 * (y * img.width + x), 3 * (y * img.width + x) + 3));

/** The w x h part of a picture whose top-left corner is (x0, y0). */
export function crop(img, x0, y0, w, h) {
  const rgb = new Uint8Array(w * h * 3);
  for (let y = 0; y < h; ++y)
    rgb.set(img.rgb.subarray(3 * ((y0 + y) * img.width + x0), 3 * ((y0 + y) * img.width + x0 + w)), 3 * y * w);
  return { width: w, height: h, rgb };
}

/**
 * Two pictures of the same size: {within: fraction of pixels whose every channel differs by at
 * most tolerance/255, identical: fraction equal, worst: largest difference}; null when the
 * sizes differ.
 */
export function compare(a, b, tolerance = 3) {
  if (a.width !== b.width || a.height !== b.height) return null;
  let within = 0, identical = 0, worst = 0;
  for (let p = 0; p < a.width * a.height; ++p) {
    let d = 0;
    for (let k = 0; k < 3; ++k) d = Math.max(d, Math.abs(a.rgb[3 * p + k] - b.rgb[3 * p + k]));
    within += d <= tolerance;
    identical += d === 0;
    worst = Math.max(worst, d);
  }
  const n = a.width * a.height;
  return { within: within / n, identical: identical / n, worst };
}

export const describe = (c) =>
  c ? `${(100 * c.within).toFixed(2)} % within 3/255, ${(100 * c.identical).toFixed(2)} % identical, largest difference ${c.worst}/255`
    : 'sizes differ';
