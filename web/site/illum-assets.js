// The files a scene names (its OBJ meshes, their .mtl material files, its images), written
// into the module's in-memory file system (emscripten's MEMFS, Module.FS) where the page's
// C++ reads them (web/src/assets.h): fetched from the site at the paths illum_asset_paths
// gives, or taken from the files the user opened or dropped with the scene. A file that cannot
// be had is not written (and an older copy is removed), so that loading the scene then says
// what the command line says of a missing file: `cannot read file: No such file or directory`.
'use strict';
(function () {
  // The folders of `path` (relative to the module's working folder, "/"), made as needed; ".."
  // leaves a folder, as the C++ side resolves it.
  function makeFolders(FS, path) {
    const parts = path.split('/');
    parts.pop();
    let at = path.startsWith('/') ? '' : '.';
    for (const part of parts) {
      if (part === '' || part === '.') continue;
      at += '/' + part;
      if (part === '..') continue;
      if (!FS.analyzePath(at).exists) FS.mkdir(at);
    }
  }

  function remove(FS, path) {
    const info = FS.analyzePath(path);
    if (info.exists && info.object && !FS.isDir(info.object.mode)) FS.unlink(path);
  }

  function write(FS, path, bytes) {
    makeFolders(FS, path);
    FS.writeFile(path, bytes);
  }

  // Fetches each of `paths` (relative to the page: illum_asset_paths has put the scene's folder
  // in front of them) and writes it at that path; resolves to the paths written. `sceneUrl` is
  // the scene's own URL, for the console message about a file that could not be fetched.
  async function illumFetchAssets(Module, sceneUrl, paths) {
    const get = window.illumFetch || fetch;
    const written = [];
    await Promise.all(
      paths.map(async (path) => {
        let bytes = null;
        try {
          const response = await get(path);
          if (response.ok) bytes = new Uint8Array(await response.arrayBuffer());
        } catch (e) {
          bytes = null;
        }
        if (bytes) {
          write(Module.FS, path, bytes);
          written.push(path);
        } else {
          remove(Module.FS, path);
          console.info('illum: ' + sceneUrl + ' names ' + path + ', which the site does not have');
        }
      })
    );
    return written;
  }

  // Everything the scene `text` (named `name`, its files under `baseDir`) reads, fetched in
  // rounds: the files it names, then the material files of the OBJ files just written (their
  // "mtllib" lines), until a round finds nothing new. Resolves to the paths written.
  async function illumFetchSceneAssets(Module, name, text, baseDir) {
    const tried = new Set();
    const written = [];
    for (let round = 0; round < 4; ++round) {
      const listed = Module.ccall('illum_asset_paths', 'string', ['string', 'string', 'string'], [
        name,
        text,
        baseDir,
      ]);
      const paths = listed.split('\n').filter((p) => p && !tried.has(p));
      if (paths.length === 0) break;
      paths.forEach((p) => tried.add(p));
      written.push(...(await illumFetchAssets(Module, name, paths)));
    }
    return written;
  }

  // The files of `files` (a FileList or an array of File: a scene and the files it names, side
  // by side), written at their names in the module's working folder: a scene loaded with
  // baseDir "." then finds them. The files written by the previous call are removed first.
  // Resolves to the paths written.
  let local = [];
  async function illumWriteLocalFiles(Module, files) {
    for (const path of local) remove(Module.FS, path);
    local = [];
    for (const file of Array.from(files)) {
      const path = file.name;
      if (!path || path.includes('/')) continue;
      write(Module.FS, path, new Uint8Array(await file.arrayBuffer()));
      local.push(path);
    }
    return local.slice();
  }

  window.illumFetchAssets = illumFetchAssets;
  window.illumFetchSceneAssets = illumFetchSceneAssets;
  window.illumWriteLocalFiles = illumWriteLocalFiles;
})();
