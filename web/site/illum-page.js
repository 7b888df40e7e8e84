// The page around the WebAssembly module (docs/web.md): reads the URL's parameters, fetches
// the scene, and calls the module's illum_start / illum_load / illum_draw. No formula lives
// here: the module draws with illum's OpenGL renderer and its shaders.
'use strict';
(function () {
  const params = new URLSearchParams(window.location.search);
  const sceneUrl = params.get('scene') || 'scenes/sphere.json';
  const canvas = document.getElementById('illum-canvas');
  const status = document.getElementById('illum-status');
  // width and height as `illum view` takes them: whole numbers from 1 to 16384.
  const size = (key, fallback) => {
    const text = params.get(key) || String(fallback);
    const n = /^[0-9]{1,5}$/.test(text) ? Number(text) : NaN;
    return n >= 1 && n <= 16384 ? n : { bad: key + ' must be a whole number from 1 to 16384, got "' + text + '"' };
  };
  const w = size('width', 800), h = size('height', 600);
  const bad = typeof w === 'object' ? w.bad : typeof h === 'object' ? h.bad : null;
  const width = bad ? 1 : w, height = bad ? 1 : h;
  // W x H canvas pixels shown as W x H CSS pixels (device pixel ratio 1 in the tests).
  canvas.width = width;
  canvas.height = height;
  canvas.style.width = width + 'px';
  canvas.style.height = height + 'px';

  const menu = document.getElementById('illum-scene');
  if (![...menu.options].some((o) => o.value === sceneUrl)) menu.add(new Option(sceneUrl));
  menu.value = sceneUrl;
  menu.addEventListener('change', () => {
    params.set('scene', menu.value);
    window.location.search = params.toString();
  });

  function fail(message) {
    window.illumError = message;
    status.textContent = message;
    status.className = 'error';
  }

  async function run() {
    if (bad) return fail(bad);
    const call = (name, types, args) => Module.ccall(name, 'number', types, args);
    const error = () => Module.ccall('illum_error', 'string', [], []);
    if (call('illum_start', ['number', 'number'], [width, height]) !== 0) return fail(error());
    let text;
    try {
      const response = await fetch(sceneUrl);
      if (!response.ok) return fail(sceneUrl + ': cannot fetch it (HTTP ' + response.status + ')');
      text = await response.text();
    } catch (e) {
      return fail(sceneUrl + ': cannot fetch it (' + e.message + ')');
    }
    if (call('illum_load', ['string', 'string'], [sceneUrl, text]) !== 0) return fail(error());
    const args = ['model', 'components', 'shading'].map((k) => params.get(k) || '');
    if (call('illum_draw', ['string', 'string', 'string'], args) !== 0) return fail(error());
    if (params.get('readback') === '1') {
      // For tests that read the DOM (chromium --dump-dom): the canvas as a PNG data URL.
      const out = document.getElementById('illum-png');
      out.textContent = canvas.toDataURL('image/png');
      out.hidden = false;
    }
    status.textContent = sceneUrl + ' (' + width + 'x' + height + ')';
    window.illumReady = true;
  }

  window.Module = {
    canvas: canvas,
    onRuntimeInitialized: () => run().catch((e) => fail(String(e))),
    print: (t) => console.log(t),
    printErr: (t) => console.warn(t),
  };
  const script = document.createElement('script');
  script.src = 'illum.js';
  script.onerror = () => fail('illum.js: cannot load the WebAssembly module');
  document.body.appendChild(script);
})();
