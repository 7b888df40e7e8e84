// The peer of illum's web page for bench/web/frame_times.mjs (docs/performance.md, "The web
// page"): the same scene file drawn with three.js as a web developer would, MeshPhongMaterial
// and point lights, in the same browser. Served by the benchmark's loopback server: three.js
// comes from web/node_modules/three (npm `three`, pinned in web/package.json), nothing from the
// internet.
//
//   three.html?scene=URL&width=W&height=H[&mapping=literal|matched][&target=float]
//
// target=float draws as illum's page does, for the comparison of what that costs: into an RGBA32F
// render target, then a pass that copies it onto the canvas rounded to 8 bits (texelFetch).
//
// sets window.threeReady after the first complete frame (window.threeError otherwise) and
// exposes window.threeDraw(): one frame, drawn synchronously and finished (a 1-pixel
// readPixels waits for the rasteriser), returning its time in milliseconds.
//
// How a scene maps onto three.js (the choices, each the closest three.js has; the differences
// are in docs/performance.md):
// - camera: PerspectiveCamera(fovy, W/H, near, far) at `position` (or theta/phi/dist about
//   `target`), up as docs/scene-format.md says (+Z; −Z when cos φ < 0; +Y when looking along it);
// - light: PointLight(diffuse × intensity, π, distance 0, decay 0): no fall-off, as illum's
//   lights; the π undoes three's BRDF_Lambert 1/π, so that the diffuse term is
//   diff·(N·w)·col·Ld exactly. three has one colour per light: the highlight takes Ld, not Ls;
// - material: MeshPhongMaterial with color = diff·col, emissive = ambi·col·Amb (the course's
//   ambient term ①, once per point; an AmbientLight would be multiplied by diff·col/π, not
//   ambi·col), specular = spec·shine (the course's factor, untinted) and shininess = the course
//   exponent 1/(1−shine). three's specular is Blinn-Phong, (N·H)^s with a normalisation and a
//   Schlick Fresnel factor, where the course has (v·w_r)^n: there is no Phong (v·w_r) form in
//   three.js. mapping=matched tunes it instead: shininess 4n (about the width of (v·w_r)^n near
//   the peak) and specular spec·shine·4/(2n+1), which cancels three's (s/2+1)/4 at the peak;
// - shapes: the same segment counts as illum's tessellations (src/core/primitives.cpp): an exact
//   sphere becomes SphereGeometry(r, 32, 16), illum's per-vertex sphere (DrawOptions::
//   sphereResolution = 32: 32 segments, 16 rings); cube BoxGeometry(size, res), cylinder and
//   cone res segments and res/4 rows along Z, torus res × res/2, plane res × res. Closed shapes
//   are drawn front faces only (three's default), planes double-sided;
// - overlays: LineSegments (arrow heads as illum draws them: four lines, 15 % of the length)
//   and 6-pixel Points, unlit, depth-tested;
// - colour: no colour management, linear output, no tone mapping, no antialiasing: the values
//   are written as computed and clamped, as illum writes them.
import * as THREE from '/three/build/three.module.js';

const V = (a, fallback) => (Array.isArray(a) ? new THREE.Vector3(a[0], a[1], a[2]) : fallback.clone());
const C = (a) => new THREE.Color(a[0], a[1], a[2]);
const num = (x, fallback) => (typeof x === 'number' ? x : fallback);

// A transform of docs/scene-format.md: {translate, rotate, scale} = T·R·S, {matrix} (row-major),
// or an array of such objects applied in order.
function transformMatrix(t) {
  const m = new THREE.Matrix4();
  if (t === undefined) return m;
  if (Array.isArray(t)) {
    for (const step of t) m.premultiply(transformMatrix(step));
    return m;
  }
  if (t.matrix) return m.set(...t.matrix);
  const T = new THREE.Matrix4(), R = new THREE.Matrix4(), S = new THREE.Matrix4();
  if (t.translate) T.makeTranslation(t.translate[0], t.translate[1], t.translate[2]);
  if (t.rotate !== undefined) {
    const r = t.rotate;
    const angle = Array.isArray(r) ? r[0] : r.angle;
    const axis = Array.isArray(r) ? new THREE.Vector3(r[1], r[2], r[3]) : V(r.axis, new THREE.Vector3(0, 0, 1));
    R.makeRotationAxis(axis.normalize(), (angle * Math.PI) / 180);
  }
  if (t.scale !== undefined) {
    const s = typeof t.scale === 'number' ? [t.scale, t.scale, t.scale] : t.scale;
    S.makeScale(s[0], s[1], s[2]);
  }
  return m.multiply(T).multiply(R).multiply(S);
}

function camera(json, width, height) {
  const c = json.camera || {};
  const target = V(c.target, new THREE.Vector3(0, 0, 0));
  let position, up;
  if (c.position) {
    position = V(c.position);
    up = V(c.up, new THREE.Vector3(0, 0, 1));
  } else {
    const theta = num(c.theta, Math.PI / 4), phi = num(c.phi, Math.asin(1 / Math.sqrt(3)));
    const dist = num(c.dist, 5 * Math.sqrt(3));
    position = target.clone().add(new THREE.Vector3(
        Math.cos(theta) * Math.cos(phi), Math.sin(theta) * Math.cos(phi), Math.sin(phi)).multiplyScalar(dist));
    up = V(c.up, new THREE.Vector3(0, 0, Math.cos(phi) < 0 ? -1 : 1));
  }
  const f = target.clone().sub(position).normalize();
  if (f.clone().cross(up.clone().normalize()).length() < 1e-6) up = new THREE.Vector3(0, 1, 0);
  const cam = new THREE.PerspectiveCamera(num(c.fovy, 40), width / height, num(c.near, 1), num(c.far, 100));
  cam.position.copy(position);
  cam.up.copy(up.normalize());
  cam.lookAt(target);
  cam.updateMatrixWorld(true);
  return cam;
}

function material(json, m, model, sceneAmbient, lights, mapping) {
  const col = m.color || (m.texture ? [1, 1, 1] : [1, 0, 0]);
  const ambi = num(m.ambi, 0.1), diff = num(m.diff, 0.5), spec = num(m.spec, 0.5), shine = num(m.shine, 0.8);
  const course = model === 'course';
  // The exponent: the course's 1/(1−shine) (at shine 1 a highlight of zero width: a large one),
  // OpenGL's 128·shine for the other models.
  const n = course ? (shine >= 1 ? 1e4 : 1 / (1 - shine)) : 128 * shine;
  let ks = course ? spec * shine : spec;
  let s = n;
  if (mapping === 'matched') {
    s = 4 * n;
    ks *= 4 / (s / 2 + 1);
  }
  // The ambient term as an emissive colour: ambi·col·Amb (opengl: (0.2 + Σ La)·ambi·col).
  let amb = sceneAmbient.clone();
  if (model === 'opengl') {
    amb = new THREE.Color(0.2, 0.2, 0.2);
    for (const L of lights) amb.add(L.ambient);
  }
  const c = C(col);
  const specular = model === 'opengl' ? c.clone().multiplyScalar(ks) : new THREE.Color(ks, ks, ks);
  return new THREE.MeshPhongMaterial({
    color: c.clone().multiplyScalar(diff),
    emissive: c.clone().multiply(amb).multiplyScalar(ambi),
    specular,
    shininess: Math.min(s, 1e4),
  });
}

function geometry(o, sphereResolution) {
  const res = o.resolution;
  switch (o.shape) {
    case 'sphere': {
      const r = res === undefined ? sphereResolution : res;
      return new THREE.SphereGeometry(1, Math.max(3, r), Math.max(2, Math.floor(r / 2)));
    }
    case 'cube': {
      const r = Math.max(1, num(res, 1)), s = num(o.size, 1);
      return new THREE.BoxGeometry(s, s, s, r, r, r);
    }
    case 'cylinder': {
      const r = Math.max(3, num(res, 32)), rad = num(o.radius, 1), h = num(o.height, 2);
      return new THREE.CylinderGeometry(rad, rad, h, r, Math.max(1, Math.floor(r / 4))).rotateX(Math.PI / 2);
    }
    case 'cone': {  // base disc at the centre, apex at +height
      const r = Math.max(3, num(res, 32)), rad = num(o.radius, 1), h = num(o.height, 2);
      return new THREE.ConeGeometry(rad, h, r, Math.max(1, Math.floor(r / 4))).rotateX(Math.PI / 2).translate(0, 0, h / 2);
    }
    case 'torus': {
      const r = Math.max(3, num(res, 32));
      return new THREE.TorusGeometry(num(o.major, 1), num(o.minor, 0.25), Math.max(3, Math.floor(r / 2)), r);
    }
    case 'plane': {
      const r = Math.max(1, num(res, 1)), s = num(o.size, 10);
      return new THREE.PlaneGeometry(s, s, r, r);
    }
    default:
      throw new Error('shape "' + o.shape + '" is not drawn by this three.js page');
  }
}

// Unlit overlays as illum builds them (src/core/overlay.cpp).
function overlays(items) {
  const lines = [], lineColors = [], points = [], pointColors = [];
  const line = (a, b, c) => { lines.push(...a.toArray(), ...b.toArray()); lineColors.push(...c, ...c); };
  const arrow = (origin, vector, c) => {
    const len = vector.length();
    if (len <= 0) return;
    const tip = origin.clone().add(vector), d = vector.clone().divideScalar(len);
    const helper = Math.abs(d.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
    const a = d.clone().cross(helper).normalize(), b = d.clone().cross(a);
    const h = 0.15 * len, w = 0.06 * len;
    line(origin, tip, c);
    for (const side of [a, a.clone().negate(), b, b.clone().negate()])
      line(tip, tip.clone().addScaledVector(d, -h).addScaledVector(side, w), c);
  };
  const zero = new THREE.Vector3(0, 0, 0);
  for (const it of items) {
    const c = it.color || [1, 1, 1];
    if (it.type === 'line') line(V(it.from, zero), V(it.to), c);
    else if (it.type === 'arrow') arrow(V(it.from, zero), V(it.to).sub(V(it.from, zero)), c);
    else if (it.type === 'point') { points.push(...it.position); pointColors.push(...c); }
    else if (it.type === 'axes') {
      const o = V(it.origin, zero), l = num(it.length, 1);
      arrow(o, new THREE.Vector3(l, 0, 0), [1, 0.2, 0.2]);
      arrow(o, new THREE.Vector3(0, l, 0), [0.2, 1, 0.2]);
      arrow(o, new THREE.Vector3(0, 0, l), [0.3, 0.3, 1]);
    }
  }
  const out = [];
  const geom = (p, c) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(c, 3));
    return g;
  };
  if (lines.length) out.push(new THREE.LineSegments(geom(lines, lineColors), new THREE.LineBasicMaterial({ vertexColors: true })));
  if (points.length)
    out.push(new THREE.Points(geom(points, pointColors), new THREE.PointsMaterial({ vertexColors: true, size: 6, sizeAttenuation: false })));
  for (const o of out) o.renderOrder = 1;  // after the surfaces, hidden where one is in front
  return out;
}

// Builds the three.js scene and camera of a scene file's JSON.
export function buildScene(json, width, height, { mapping = 'literal', sphereResolution = 32 } = {}) {
  const scene = new THREE.Scene();
  scene.background = C(json.background || [0, 0, 0]);
  const model = json.model || 'course';
  const sceneAmbient = C(json.ambient || [1, 1, 1]);
  const lightList = (json.lights === undefined ? [{}] : json.lights).map((l) => {
    const k = num(l.intensity, 1);
    return {
      position: V(l.position, new THREE.Vector3(5, 5, 5)),
      ambient: C(l.ambient || [1, 1, 1]).multiplyScalar(k),
      diffuse: C(l.diffuse || [1, 1, 1]).multiplyScalar(k),
    };
  });
  for (const L of lightList) {
    const light = new THREE.PointLight(L.diffuse, Math.PI, 0, 0);
    light.position.copy(L.position);
    scene.add(light);
  }
  let triangles = 0;
  for (const o of json.objects || []) {
    const g = geometry(o, sphereResolution);
    triangles += g.index ? g.index.count / 3 : g.attributes.position.count / 3;
    const mesh = new THREE.Mesh(g, material(json, o.material || {}, model, sceneAmbient, lightList, mapping));
    if (o.shape === 'plane') mesh.material.side = THREE.DoubleSide;
    const place = transformMatrix(o.transform);
    const c = o.center || [0, 0, 0];
    place.multiply(new THREE.Matrix4().makeTranslation(c[0], c[1], c[2]));
    if (o.shape === 'sphere') {
      const r = num(o.radius, 1);
      place.multiply(new THREE.Matrix4().makeScale(r, r, r));
    }
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(place);
    scene.add(mesh);
  }
  for (const o of overlays(json.overlays || [])) scene.add(o);
  scene.updateMatrixWorld(true);
  return { scene, camera: camera(json, width, height), triangles };
}

// The page: three.html's parameters, the renderer, window.threeDraw / threeReady.
export async function runPage() {
  const params = new URLSearchParams(window.location.search);
  const sceneUrl = params.get('scene') || '/scenes/sphere.json';
  const width = Number(params.get('width') || 800), height = Number(params.get('height') || 600);
  const mapping = params.get('mapping') || 'literal';
  const canvas = document.getElementById('three-canvas');
  const status = document.getElementById('three-status');
  try {
    THREE.ColorManagement.enabled = false;  // colours are linear values, written as they are
    const response = await fetch(sceneUrl);
    if (!response.ok) throw new Error(sceneUrl + ': HTTP ' + response.status);
    const json = await response.json();
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height);
    renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    renderer.toneMapping = THREE.NoToneMapping;
    const { scene, camera, triangles } = buildScene(json, width, height, { mapping });
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    let render = () => renderer.render(scene, camera);
    if (params.get('target') === 'float') {
      const target = new THREE.WebGLRenderTarget(width, height, {
        type: THREE.FloatType, depthBuffer: true, minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter });
      const present = new THREE.Scene();
      present.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.ShaderMaterial({
        uniforms: { picture: { value: target.texture } },
        vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
        fragmentShader: `uniform sampler2D picture;
          void main() {
            vec3 c = clamp(texelFetch(picture, ivec2(gl_FragCoord.xy), 0).rgb, 0.0, 1.0);
            gl_FragColor = vec4(floor(c * 255.0 + 0.5) / 255.0, 1.0);
          }`,
      })));
      const flat = new THREE.OrthographicCamera();
      render = () => {
        renderer.setRenderTarget(target);
        renderer.render(scene, camera);
        renderer.setRenderTarget(null);
        renderer.render(present, flat);
      };
    }
    window.threeDraw = () => {
      const t0 = performance.now();
      render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);  // waits for the frame
      const ms = performance.now() - t0;
      window.threeLastFrameMs = ms;
      return ms;
    };
    window.threeDraw();
    window.threeInfo = {
      triangles,
      drawnTriangles: renderer.info.render.triangles,
      calls: renderer.info.render.calls,
      three: THREE.REVISION,
      renderer: (() => {  // WebGL masks GL_RENDERER; chromium still tells it through this extension
        const ext = gl.getExtension('WEBGL_debug_renderer_info');
        return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      })(),
    };
    status.textContent = sceneUrl + ' (' + width + 'x' + height + ', three.js r' + THREE.REVISION + ')';
    window.threeReady = true;
  } catch (e) {
    window.threeError = String(e && e.message ? e.message : e);
    status.textContent = window.threeError;
  }
}
