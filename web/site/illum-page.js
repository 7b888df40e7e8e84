// The page around the WebAssembly module (docs/web.md): reads the URL's parameters, fetches
// the scene and its files, calls the module's illum_* functions, and keeps the HTML controls
// in step with the module's state (illum_state). No formula lives here: the module draws with
// illum's OpenGL renderer and its shaders, probes with the core's code, and computes the
// falloff plot's values; keys and the mouse go through the desktop viewer's table.
'use strict';
(function () {
  const params = new URLSearchParams(window.location.search);
  const $ = (id) => document.getElementById(id);
  const canvas = $('illum-canvas');
  const status = $('illum-status');

  // ---- The URL's size: whole numbers from 1 to 16384, as `illum view` takes them. ----
  const size = (key, fallback) => {
    const text = params.get(key) || String(fallback);
    const n = /^[0-9]{1,5}$/.test(text) ? Number(text) : NaN;
    return n >= 1 && n <= 16384 ? n : { bad: key + ' must be a whole number from 1 to 16384, got "' + text + '"' };
  };
  const w = size('width', 800), h = size('height', 600);
  const badSize = typeof w === 'object' ? w.bad : typeof h === 'object' ? h.bad : null;
  const width = badSize ? 1 : w, height = badSize ? 1 : h;
  // W x H canvas pixels shown as W x H CSS pixels (device pixel ratio 1 in the tests); the
  // decomposition view is four views wide.
  function sizeCanvas(decompose) {
    const cw = decompose ? 4 * width : width;
    canvas.width = cw;
    canvas.height = height;
    canvas.style.width = cw + 'px';
    canvas.style.height = height + 'px';
    $('illum-decompose-labels').hidden = !decompose;
    $('illum-decompose-labels').style.width = cw + 'px';
  }
  sizeCanvas(params.get('view') === 'decompose');

  // ---- Calls into the module. ----
  const num = (name, types, args) => Module.ccall(name, 'number', types || [], args || []);
  const str = (name, types, args) => Module.ccall(name, 'string', types || [], args || []);
  const moduleError = () => str('illum_error');
  let state = null;   // the module's state after the last change (illum_state)
  let loaded = null;  // the state right after the scene was loaded (the share link's reference)
  let sceneUrl = params.get('scene') || 'scenes/sphere.json';
  let sceneIsUrl = true;  // false for a file opened or dropped here (the link cannot name it)

  function showStatus(text, isError) {
    status.textContent = text;
    status.className = isError ? 'error' : '';
  }
  let errorShown = false, sceneName = '';
  function fail(message) {
    window.illumError = message;
    errorShown = true;
    showStatus(message, true);
  }
  // The scene's name and size, and what the OpenGL renderer leaves out of it, if anything.
  function showSceneStatus() {
    if (errorShown || !state) return;
    const notes = !state.omissions.length ? '' : traced()
      ? '\nray traced by the CPU renderer\'s tracer (OpenGL would leave out: ' + state.omissions.join('; ') + ')'
      : '\n' + state.omissions.join('\n') + ' (renderer: ray traced draws them)';
    showStatus(sceneName + ' (' + width + 'x' + height + ')' + notes, false);
  }
  const refresh = () => { state = JSON.parse(str('illum_state')); };

  // ---- Frames: one synchronous draw, or one per animation frame when asked. ----
  const illum = { lastFrameMs: 0, frames: 0 };
  window.illum = illum;
  // One frame, complete on the canvas when it returns (for tests and timings).
  // renderer=gl (WebGL2), cpu (the CPU renderer's tracer: shadows, mirrors, textures, ...), or
  // auto (default): the tracer for the scenes that need it (those the GL renderer notes it
  // leaves something out of), WebGL2 for the others.
  let renderer = params.get('renderer') || 'auto';
  const traced = () => renderer === 'cpu' || (renderer === 'auto' && state && state.omissions.length > 0);
  const drawCall = () => (traced() ? 'illum_draw_traced' : 'illum_draw');
  illum.draw = function () {
    const t0 = performance.now();
    const rc = num(drawCall());
    num('illum_finish');
    illum.lastFrameMs = performance.now() - t0;
    if (rc !== 0) throw new Error(moduleError());
    illum.frames++;
  };
  // A frame for the screen: the browser shows it when the GPU is done.
  function drawFrame() {
    if (num(drawCall()) !== 0) throw new Error(moduleError());
    illum.frames++;
  }
  illum.state = () => (refresh(), JSON.parse(JSON.stringify(state)));
  let pending = false, lastTick = 0;
  function requestDraw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame((now) => {
      pending = false;
      if (state && state.animate) {
        num('illum_tick', ['number'], [lastTick ? (now - lastTick) / 1000 : 0]);
        lastTick = now;
      } else {
        lastTick = 0;
      }
      try { drawFrame(); } catch (e) { return fail(e.message); }
      syncControls();
      if (state.animate) requestDraw();
    });
  }

  // ---- Colours: <input type=color> holds 8-bit hex; the module holds floats in [0,1]. ----
  const hex = (c) => '#' + c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, '0')).join('');
  const rgb = (text) => [1, 3, 5].map((i) => parseInt(text.substr(i, 2), 16) / 255);
  // Writes a control unless the user is typing in it.
  function put(id, value) {
    const el = $(id);
    if (document.activeElement === el && el.type === 'number') return;
    if (el.type === 'checkbox') el.checked = value; else el.value = value;
  }
  const round = (v) => String(Math.round(v * 1e4) / 1e4);

  function fillSelect(sel, labels, selected) {
    if (sel.options.length !== labels.length || [...sel.options].some((o, i) => o.text !== labels[i])) {
      sel.innerHTML = '';
      labels.forEach((l, i) => sel.add(new Option(l, String(i))));
    }
    sel.value = String(selected);
  }

  // The controls from the module's state (after every change, so keys and the mouse show).
  function syncControls() {
    refresh();
    const s = state;
    put('illum-model', s.model);
    put('illum-ambient', (s.components & 1) !== 0);
    put('illum-diffuse', (s.components & 2) !== 0);
    put('illum-specular', (s.components & 4) !== 0);
    put('illum-shading', s.shading);
    put('illum-renderer', renderer);
    put('illum-decompose', s.decompose);
    put('illum-axes', s.axes);
    put('illum-mouse-light', s.mouseMovesLight);
    put('illum-animate', s.animate);
    put('illum-background', hex(s.background));
    fillSelect($('illum-object'), s.objects.map((o, i) => i + ': ' + o.name), s.selectedObject);
    const o = s.objects[s.selectedObject];
    for (const el of ['illum-color', 'illum-ambi', 'illum-diff', 'illum-spec', 'illum-shine', 'illum-alpha'])
      $(el).disabled = !o;
    if (o) {
      const m = o.material;
      put('illum-color', hex(m.color));
      for (const k of ['ambi', 'diff', 'spec', 'shine', 'alpha']) {
        put('illum-' + k, m[k]);
        $('illum-' + k + '-value').value = m[k].toFixed(3);
      }
      plotFalloff(m.shine);
    }
    fillSelect($('illum-light'), s.lights.map((_, i) => 'light ' + i), s.selectedLight);
    const L = s.lights[s.selectedLight];
    if (L) {
      ['x', 'y', 'z'].forEach((a, i) => put('illum-light-' + a, round(L.position[i])));
      for (const k of ['ambient', 'diffuse', 'specular']) put('illum-light-' + k, hex(L[k]));
    }
    put('illum-theta', round(s.camera.theta));
    put('illum-phi', round(s.camera.phi));
    put('illum-dist', round(s.camera.dist));
    ['x', 'y', 'z'].forEach((a, i) => put('illum-target-' + a, round(s.camera.target[i])));
    showProbe();
    updateShareLink();
    showSceneStatus();
  }

  // ---- The falloff plot: values from the module (the shaders' own functions). ----
  function plotFalloff(shine) {
    const f = JSON.parse(str('illum_falloff', ['number'], [shine]));
    $('illum-exponent').value = f.exponent === null ? '∞' : f.exponent.toPrecision(4);
    const c = $('illum-falloff'), g = c.getContext('2d');
    const left = 24, right = c.width - 6, top = 6, bottom = c.height - 18;
    g.clearRect(0, 0, c.width, c.height);
    g.strokeStyle = '#ddd';
    g.fillStyle = '#555';
    g.font = '10px sans-serif';
    for (let d = 0; d <= 90; d += 30) {
      const x = left + (right - left) * d / 90;
      g.beginPath(); g.moveTo(x, top); g.lineTo(x, bottom); g.stroke();
      g.fillText(d + '°', x - 6, c.height - 5);
    }
    g.fillText('1', 8, top + 8);
    g.fillText('0', 8, bottom);
    g.strokeStyle = '#c33';
    g.lineWidth = 2;
    g.beginPath();
    f.values.forEach((v, d) => {
      const x = left + (right - left) * d / 90, y = bottom - (bottom - top) * v;
      if (d === 0) g.moveTo(x, y); else g.lineTo(x, y);
    });
    g.stroke();
    g.lineWidth = 1;
  }

  // ---- The probe: its numbers from the module (the core's pointTerms and lightTerms). ----
  function showProbe() {
    const p = state.probe;
    window.illumProbe = p;
    if (!p) {
      $('illum-probe').textContent = 'click a surface point (left click without dragging)';
      return;
    }
    const v = (a) => '(' + a.map((x) => x.toFixed(4)).join(', ') + ')';
    const lines = [
      'object ' + p.object + ': ' + state.objects[p.object].name,
      'P        ' + v(p.position),
      'N        ' + v(p.normal),
    ];
    if (p.w) {
      lines.push('w        ' + v(p.w) + '  (light ' + p.light + ')');
      lines.push('w_r      ' + v(p.wr));
      lines.push('-u       ' + v(p.toEye));
    }
    lines.push('ambient  ' + v(p.ambient), 'diffuse  ' + v(p.diffuse), 'specular ' + v(p.specular),
      'sum      ' + v(p.sum));
    $('illum-probe').textContent = lines.join('\n');
  }

  // ---- The share link: the scene, the view, and what differs from the scene file. ----
  const list = (a) => a.map((x) => String(x)).join(',');
  const componentNames = (mask) => mask === 7 ? '' : mask === 0 ? 'none' :
    ['ambient', 'diffuse', 'specular'].filter((_, i) => mask & (1 << i)).join(',');
  function shareUrl() {
    const s = state, q = new URLSearchParams();
    q.set('scene', sceneUrl);
    q.set('width', String(width));
    q.set('height', String(height));
    if (s.model !== s.sceneModel) q.set('model', s.model);
    if (s.components !== 7) q.set('components', componentNames(s.components));
    if (s.shading !== 'per-pixel') q.set('shading', s.shading);
    if (renderer !== 'auto') q.set('renderer', renderer);
    if (s.decompose) q.set('view', 'decompose');
    const c = s.camera, c0 = loaded.camera;
    if (JSON.stringify([c.theta, c.phi, c.dist, c.target]) !== JSON.stringify([c0.theta, c0.phi, c0.dist, c0.target]))
      q.set('camera', list([c.theta, c.phi, c.dist, ...c.target]));
    s.lights.forEach((L, i) => {
      if (JSON.stringify(L) !== JSON.stringify(loaded.lights[i]))
        q.set('light' + i, list([...L.position, ...L.ambient, ...L.diffuse, ...L.specular]));
    });
    s.objects.forEach((o, i) => {
      const m = o.material;
      if (JSON.stringify(m) !== JSON.stringify(loaded.objects[i].material))
        q.set('mat' + i, list([...m.color, m.ambi, m.diff, m.spec, m.shine, m.alpha]));
    });
    if (JSON.stringify(s.background) !== JSON.stringify(loaded.background)) q.set('background', list(s.background));
    if (s.axes) q.set('axes', '1');
    if (s.selectedObject) q.set('object', String(s.selectedObject));
    return location.origin + location.pathname + '?' + q.toString();
  }
  function updateShareLink() {
    const a = $('illum-share');
    if (!sceneIsUrl) {
      a.removeAttribute('href');
      a.textContent = 'link: (a local file — open it from a server to share it)';
      return;
    }
    a.href = shareUrl();
    a.textContent = 'link to this view';
  }

  // The share link's parameters, applied after the scene is loaded: numbers the module checks.
  function numbers(key, text, count) {
    const parts = text.split(',');
    const v = parts.map((t) => (/^\s*-?[0-9.eE+-]+\s*$/.test(t) ? Number(t) : NaN));
    if (parts.length !== count || v.some((x) => !Number.isFinite(x)))
      throw new Error(key + ': expected ' + count + ' comma-separated numbers, got "' + text + '"');
    return v;
  }
  function applyLinkState(q) {
    const call = (key, name, args) => {
      if (num(name, args.map(() => 'number'), args) !== 0) throw new Error(key + ': ' + moduleError());
    };
    for (const [key, text] of q) {
      let m;
      if (key === 'camera') call(key, 'illum_set_camera', numbers(key, text, 6));
      else if (key === 'background') call(key, 'illum_set_background', numbers(key, text, 3));
      else if ((m = /^light([0-9]+)$/.exec(key))) call(key, 'illum_set_light', [Number(m[1]), ...numbers(key, text, 12)]);
      else if ((m = /^mat([0-9]+)$/.exec(key))) call(key, 'illum_set_material', [Number(m[1]), ...numbers(key, text, 8)]);
    }
    if (q.get('axes') === '1' && !state.axes) str('illum_key', ['number', 'number', 'number'], [82, 1, 0]);
    if (q.has('object')) num('illum_select', ['number', 'number'], [Number(q.get('object')) || 0, 0]);
  }

  // ---- Loading scenes: from a URL (with its files) or from files opened or dropped. ----
  const dirname = (path) => (path.includes('/') ? path.slice(0, path.lastIndexOf('/')) : '.');
  async function fetchScene(url) {
    let response;
    try {
      response = await window.illumFetch(url);
    } catch (e) {
      throw new Error(url + ': cannot fetch it (' + e.message + ')');
    }
    if (!response.ok) throw new Error(url + ': cannot fetch it (HTTP ' + response.status + ')');
    const text = await response.text();
    // The mesh and image files it names, into the module's file system (illum-assets.js).
    // (rounds: the scene's meshes and images, then the .mtl files those OBJ files name).
    await window.illumFetchSceneAssets(Module, url, text, dirname(url));
    return text;
  }
  // Loads scene text; on success the page shows it, on failure the last good scene stays.
  function loadText(name, text, baseDir) {
    if (num('illum_load', ['string', 'string', 'string'], [name, text, baseDir]) !== 0) {
      throw new Error(moduleError());
    }
    window.illumError = undefined;
    refresh();
    loaded = JSON.parse(JSON.stringify(state));
    sceneName = name;
    errorShown = false;
    showSceneStatus();
  }
  async function loadUrl(url) {
    const text = await fetchScene(url);
    loadText(url, text, dirname(url));
    sceneUrl = url;
    sceneIsUrl = true;
  }
  async function loadFiles(files) {
    const all = [...files];
    const scene = all.find((f) => /\.json$/i.test(f.name));
    if (!scene) throw new Error('no scene file (.json) among ' + all.map((f) => f.name).join(', '));
    if (window.illumWriteLocalFiles) await window.illumWriteLocalFiles(Module, all);
    loadText(scene.name, await scene.text(), '.');
    sceneIsUrl = false;
  }
  // Runs a load; a refused scene shows its message and keeps the last good one on the canvas.
  async function guardedLoad(run) {
    try {
      await run();
    } catch (e) {
      fail(e.message);
      return false;
    }
    requestDraw();
    return true;
  }

  // ---- The controls. ----
  function setView() {
    const c = ['ambient', 'diffuse', 'specular'].filter((k) => $('illum-' + k).checked);
    const comps = c.length === 0 ? 'none' : c.length === 3 ? 'all' : c.join(',');
    if (num('illum_set_view', ['string', 'string', 'string'], [$('illum-model').value, comps, $('illum-shading').value]) !== 0)
      fail(moduleError());
  }
  function onChange(ids, f) {
    for (const id of ids) {
      $(id).addEventListener('input', f);
      $(id).addEventListener('change', f);
    }
  }
  function change(f) {
    return () => {
      if (!state) return;
      f();
      requestDraw();
    };
  }
  function wireControls() {
    $('illum-scene').addEventListener('change', () => {
      guardedLoad(() => loadUrl($('illum-scene').value));
    });
    $('illum-file').addEventListener('change', (e) => {
      if (e.target.files.length) guardedLoad(() => loadFiles(e.target.files));
    });
    document.addEventListener('dragover', (e) => e.preventDefault());
    document.addEventListener('drop', (e) => {
      e.preventDefault();
      if (e.dataTransfer && e.dataTransfer.files.length) guardedLoad(() => loadFiles(e.dataTransfer.files));
    });
    onChange(['illum-model', 'illum-ambient', 'illum-diffuse', 'illum-specular', 'illum-shading'], change(setView));
    onChange(['illum-renderer'], change(() => { renderer = $('illum-renderer').value; }));
    onChange(['illum-decompose'], change(() => {
      num('illum_set_decompose', ['number'], [$('illum-decompose').checked ? 1 : 0]);
      sizeCanvas($('illum-decompose').checked);
    }));
    // The check boxes that mirror a key: the key's action, so both stay one.
    const toggle = (id, key, ctrl, char) => onChange([id], change(() => {
      if ($(id).checked === state[key]) return;
      if (char) str('illum_char', ['number', 'number'], [char, 0]);
      else str('illum_key', ['number', 'number', 'number'], [ctrl, 1, 0]);
    }));
    toggle('illum-axes', 'axes', 82);            // Ctrl+r
    toggle('illum-mouse-light', 'mouseMovesLight', 0, 108);  // l
    $('illum-animate').addEventListener('change', () => {
      if ($('illum-animate').checked !== state.animate) str('illum_key', ['number', 'number', 'number'], [32, 0, 0]);
      requestDraw();
    });
    onChange(['illum-background'], change(() => num('illum_set_background', ['number', 'number', 'number'], rgb($('illum-background').value))));
    onChange(['illum-object'], change(() => num('illum_select', ['number', 'number'], [Number($('illum-object').value), state.selectedLight])));
    onChange(['illum-light'], change(() => num('illum_select', ['number', 'number'], [state.selectedObject, Number($('illum-light').value)])));
    onChange(['illum-color', 'illum-ambi', 'illum-diff', 'illum-spec', 'illum-shine', 'illum-alpha'], change(() => {
      const i = state.selectedObject;
      const v = ['ambi', 'diff', 'spec', 'shine', 'alpha'].map((k) => Number($('illum-' + k).value));
      if (num('illum_set_material', Array(9).fill('number'), [i, ...rgb($('illum-color').value), ...v]) !== 0) fail(moduleError());
    }));
    const lightIds = ['x', 'y', 'z'].map((a) => 'illum-light-' + a).concat(['ambient', 'diffuse', 'specular'].map((k) => 'illum-light-' + k));
    onChange(lightIds, change(() => {
      const i = state.selectedLight;
      const p = ['x', 'y', 'z'].map((a) => Number($('illum-light-' + a).value));
      const colours = ['ambient', 'diffuse', 'specular'].flatMap((k) => rgb($('illum-light-' + k).value));
      if (num('illum_set_light', Array(13).fill('number'), [i, ...p, ...colours]) !== 0) fail(moduleError());
    }));
    const cameraIds = ['illum-theta', 'illum-phi', 'illum-dist', 'illum-target-x', 'illum-target-y', 'illum-target-z'];
    onChange(cameraIds, change(() => {
      if (num('illum_set_camera', Array(6).fill('number'), cameraIds.map((id) => Number($(id).value))) !== 0) fail(moduleError());
    }));
    $('illum-download').addEventListener('click', () => snapshot('png'));
  }

  // ---- Snapshots, named as libg3x names them: name-YYMMDD-HHMM.NN.png. ----
  let snapshots = 0;
  function snapshot(kind) {
    const d = new Date(), two = (n) => String(n).padStart(2, '0');
    const base = (sceneUrl.split('/').pop() || 'illum').replace(/\.json$/i, '');
    const name = base + '-' + two(d.getFullYear() % 100) + two(d.getMonth() + 1) + two(d.getDate()) + '-' +
      two(d.getHours()) + two(d.getMinutes()) + '.' + two(snapshots++) + '.' + kind;
    canvas.toBlob((blob) => {
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = name;
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(a.href), 1000);
    }, kind === 'png' ? 'image/png' : 'image/jpeg', 0.95);
  }

  // What the module leaves to the page after a key or the mouse.
  function after(result) {
    if (result === 'help') {
      $('illum-help').hidden = !$('illum-help').hidden;
    } else if (result === 'fullscreen') {
      if (document.fullscreenElement) document.exitFullscreen(); else canvas.requestFullscreen().catch(() => {});
    } else if (result === 'snapshot-png' || result === 'snapshot-jpg') {
      snapshot(result === 'snapshot-png' ? 'png' : 'jpg');
    } else if (result === 'quit') {
      $('illum-help').hidden = true;  // a page does not close itself: ESC closes the help
    }
    if (result) requestDraw();
    return result !== '';
  }

  // ---- Keys: DOM events as GLFW key codes (US layout, as GLFW's) and characters. ----
  function glfwKey(e) {
    const c = e.code;
    if (/^Key[A-Z]$/.test(c)) return c.charCodeAt(3);
    if (/^Digit[0-9]$/.test(c)) return c.charCodeAt(5);
    if (/^F([1-9]|1[0-2])$/.test(c)) return 289 + Number(c.slice(1));
    return { Space: 32, Escape: 256, Enter: 257, Tab: 258, Backspace: 259 }[c] || -1;
  }
  function wireKeys() {
    document.addEventListener('keydown', (e) => {
      if (!state) return;
      const t = e.target;
      if (t && t !== canvas && t !== document.body && /^(INPUT|SELECT|TEXTAREA|BUTTON)$/.test(t.tagName)) return;
      const ctrl = e.ctrlKey || e.metaKey;
      const key = glfwKey(e);
      let handled = key >= 0 && after(str('illum_key', ['number', 'number', 'number'], [key, ctrl ? 1 : 0, e.repeat ? 1 : 0]));
      if (!handled && !ctrl && e.key.length === 1)
        handled = after(str('illum_char', ['number', 'number'], [e.key.codePointAt(0), e.repeat ? 1 : 0]));
      if (handled) e.preventDefault();
    });
  }

  // ---- The mouse and touch: one finger as the left button, two fingers pinch (zoom). ----
  function wirePointer() {
    const touches = new Map();
    let pinch = 0;  // the fingers' distance at the last move
    // Canvas pixels from its top-left pixel: the bounding box includes the CSS border.
    const at = (e) => {
      const r = canvas.getBoundingClientRect();
      return [e.clientX - r.left - canvas.clientLeft, e.clientY - r.top - canvas.clientTop];
    };
    const glfwButton = (b) => [0, 2, 1][b] ?? b;  // DOM 0 left, 1 middle, 2 right
    const pointer = (kind, button, e) => after(str('illum_pointer', ['number', 'number', 'number', 'number'], [kind, button, ...at(e)]));
    const spread = () => { const [a, b] = [...touches.values()]; return Math.hypot(a[0] - b[0], a[1] - b[1]); };
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
    canvas.addEventListener('pointerdown', (e) => {
      if (!state) return;
      canvas.focus();
      canvas.setPointerCapture(e.pointerId);
      if (e.pointerType === 'touch') {
        touches.set(e.pointerId, at(e));
        if (touches.size === 2) {  // the second finger: the one-finger drag ends, the pinch starts
          pointer(3, 0, e);
          pinch = spread();
          return;
        }
        if (touches.size > 2) return;
      }
      pointer(0, glfwButton(e.button), e);
      e.preventDefault();
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!state) return;
      if (e.pointerType === 'touch' && touches.has(e.pointerId)) {
        touches.set(e.pointerId, at(e));
        if (touches.size === 2) {
          const d = spread();
          // Fingers apart by a ratio r bring the camera r times nearer: wheel steps of 1.05.
          if (pinch > 0 && d > 0) after(str('illum_wheel', ['number'], [-Math.log(d / pinch) / Math.log(1.05)]));
          pinch = d;
          return;
        }
        if (touches.size > 2) return;
      }
      pointer(1, 0, e);
    });
    const up = (e) => {
      if (!state) return;
      if (e.pointerType === 'touch') {
        const wasPinch = touches.size >= 2;
        touches.delete(e.pointerId);
        if (wasPinch || touches.size > 0) return;
      }
      pointer(e.type === 'pointercancel' ? 3 : 2, glfwButton(e.button), e);
    };
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', up);
    canvas.addEventListener('wheel', (e) => {
      if (!state) return;
      e.preventDefault();
      // A notch is 100 pixels (Chrome, Firefox), 3 lines or one page; up is positive (GLFW's).
      const unit = e.deltaMode === 1 ? 3 : e.deltaMode === 2 ? 1 : 100;
      after(str('illum_wheel', ['number'], [-e.deltaY / unit]));
    }, { passive: false });
  }

  // ---- Start: context, scene, the URL's view and state, the first frame. ----
  async function run() {
    if (badSize) return fail(badSize);
    if (num('illum_start', ['number', 'number'], [width, height]) !== 0) return fail(moduleError());
    $('illum-help').textContent = str('illum_help');
    const menu = $('illum-scene');
    if (![...menu.options].some((o) => o.value === sceneUrl)) menu.add(new Option(sceneUrl));
    menu.value = sceneUrl;
    try {
      await loadUrl(sceneUrl);
    } catch (e) {
      return fail(e.message);
    }
    const view = ['model', 'components', 'shading'].map((k) => params.get(k) || '');
    if (num('illum_set_view', ['string', 'string', 'string'], view) !== 0) return fail(moduleError());
    // present=direct (default: drawn into the canvas), gpu (a float target and a rounding
    // pass) or cpu (read back and rounded on the CPU: the tests' reference): the same bytes.
    const present = params.get('present') || 'direct';
    if (!/^(direct|cpu|gpu)$/.test(present))
      return fail('present: expected "direct", "gpu" or "cpu", got "' + present + '"');
    num('illum_set_present', ['number'], [{ direct: 0, cpu: 1, gpu: 2 }[present]]);
    if (!/^(auto|gl|cpu)$/.test(renderer)) return fail('renderer: expected "auto", "gl" or "cpu", got "' + renderer + '"');
    if (params.get('view') === 'decompose') num('illum_set_decompose', ['number'], [1]);
    else if (params.has('view')) return fail('view: expected "decompose", got "' + params.get('view') + '"');
    refresh();
    try {
      applyLinkState(params);
    } catch (e) {
      return fail(e.message);
    }
    try {
      illum.draw();
    } catch (e) {
      return fail(e.message);
    }
    wireControls();
    wireKeys();
    wirePointer();
    syncControls();
    if (params.get('readback') === '1') {
      // For tests that read the DOM (chromium --dump-dom): the canvas as a PNG data URL.
      const out = $('illum-png');
      out.textContent = canvas.toDataURL('image/png');
      out.hidden = false;
    }
    window.illumReady = true;
  }

  window.Module = {
    canvas: canvas,
    onRuntimeInitialized: () => run().catch((e) => fail(String(e && e.message || e))),
    print: (t) => console.log(t),
    printErr: (t) => console.warn(t),
  };
  const script = document.createElement('script');
  script.src = 'illum.js';
  script.onerror = () => fail('illum.js: cannot load the WebAssembly module');
  document.body.appendChild(script);
})();
