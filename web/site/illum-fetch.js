// The page's one way to read a file of the site (docs/web.md): fetch, or — when the page was
// opened from a folder on disk (file://), where browsers refuse fetch — the example scenes
// and their files embedded in examples.js (loaded then only, by a script tag, which file://
// allows). Resolves to {ok, status, text(), arrayBuffer()}.
'use strict';
(function () {
  let examples = null;  // the promise of examples.js
  const loadExamples = () =>
    examples ||
    (examples = new Promise((resolve) => {
      const s = document.createElement('script');
      s.src = 'examples.js';
      s.onload = () => resolve(window.illumExamples || {});
      s.onerror = () => resolve({});
      document.head.appendChild(s);
    }));
  window.illumFetch = async function (url) {
    if (location.protocol === 'file:') {
      const embedded = (await loadExamples())[url.replace(/^\.\//, '')];
      if (embedded !== undefined) {
        const bytes = Uint8Array.from(atob(embedded), (c) => c.charCodeAt(0));
        return {
          ok: true,
          status: 200,
          text: async () => new TextDecoder().decode(bytes),
          arrayBuffer: async () => bytes.buffer,
        };
      }
    }
    return fetch(url);
  };
})();
