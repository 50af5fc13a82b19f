// The Phong lab page: controls, views, the pixel probe and window.phongLab (docs/web.md).
// Every image and every number comes from phong's library (phong_lab.js, bindings.cpp); this
// file only edits the scene-file object, moves the camera and lays out pixels.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);

  // The library's answers are {"value": ...} or {"error": message}.
  function unwrap(text) {
    const r = JSON.parse(text);
    if (r.error !== undefined) throw new Error(r.error);
    return r.value;
  }
  const clone = (x) => JSON.parse(JSON.stringify(x));

  let module = null;  // the emscripten module
  let lab = null;     // its Lab: the scene, the renderer, the probe
  // The scene format's defaults, as the library has them (scene_defaults_json): what a key the
  // scene leaves out means, so that a control shows the value the library draws with.
  let defaults = null;
  const state = {
    scene: null,          // the scene-file object the page edits (lights include those off)
    lightOn: [],          // per light of scene.lights: drawn or not
    committed: null,      // the last scene text the library accepted
    width: 640, height: 360,
    view: 'image', wipe: 0.5, diffScale: 8,
    dragging: false, dragSmall: true,
    material: 0, light: 0,
    undo: [],             // snapshots to go back to, the latest last
    opened: null,         // the snapshot of the scene as it was opened, for Reset
    lastFrame: null,      // {width, height, shading, view, ms}
    cursor: null,         // keyboard probe cursor {x, y}
    probe: null,          // the pixel the probe panel explains {x, y, shading}
    sceneName: 'scene.json',
  };

  // ---------------------------------------------------------------- status and errors
  function showError(message) {
    const box = $('error');
    box.textContent = message;
    box.hidden = false;
  }
  // Only when shown: every commit (a drag's frame) clears it, and a write to the page makes the
  // browser lay it out again.
  function clearError() { if (!$('error').hidden || $('error').textContent) { $('error').hidden = true; $('error').textContent = ''; } }
  // Writes text only when it changes, for what every frame sets (the same reason).
  function setText(element, text) { if (element.textContent !== text) element.textContent = text; }
  // The library's warnings for the scene drawn (a texture map whose image was not opened, an
  // MTL statement not applied, ...), one a line, until the next scene replaces them.
  function showWarnings(warnings) {
    const box = $('warnings');
    box.textContent = '';
    for (const w of warnings) box.append(el('li', { textContent: w }));
    box.hidden = !warnings.length;
  }
  function setStatus(text) { $('status').textContent = text; }

  // ---------------------------------------------------------------- the scene
  // The scene as the library and a saved file get it: lights that are off left out, the page's
  // image size written in, so `phong render saved.json` draws what the page shows.
  function sceneForLibrary(scene = state.scene, lightOn = state.lightOn) {
    const s = clone(scene);
    placeLampMarkers(s, lightOn);
    s.lights = (s.lights || []).filter((_, i) => lightOn[i] !== false);
    s.image = Object.assign({}, s.image || {}, { width: state.width, height: state.height });
    return s;
  }

  // ---------------------------------------------------------------- undo, reset and links
  // What the page shows, as plain data: the scene it edits (with the lights that are off and
  // the lamp markers' lights) and the view. A link carries it; undo and reset restore it.
  function snapshot() {
    return { scene: clone(state.scene), lightOn: state.lightOn.slice(), lampOwners: (state.lampOwners || []).slice(),
             view: state.view, width: state.width, height: state.height, wipe: state.wipe, diffScale: state.diffScale };
  }
  function restore(snap) {
    state.lampOwners = snap.lampOwners.slice();
    state.view = snap.view; state.width = snap.width; state.height = snap.height;
    state.wipe = snap.wipe; state.diffScale = snap.diffScale;
    $('view').value = state.view;
    $('wipe').value = state.wipe;
    $('diff-scale').value = state.diffScale;
    $('diff-scale-out').textContent = state.diffScale;
    $('wipe-label').hidden = state.view !== 'wipe';
    $('diff-label').hidden = state.view !== 'difference';
    if ([...$('size').options].some((o) => o.value === `${state.width}x${state.height}`)) $('size').value = `${state.width}x${state.height}`;
    const samples = snap.scene.image && snap.scene.image.samples;
    $('samples').value = samples && [...$('samples').options].some((o) => o.value === String(samples)) ? String(samples) : '0';
    state.restoring = true;
    try { commit(clone(snap.scene), snap.lightOn.slice()); } finally { state.restoring = false; }
    buildControls();
    probeAgainInView();
  }
  // A burst of edits (a drag, a slider held down) is one step to undo: the state before it.
  const kUndoBurstMs = 400;
  function rememberForUndo() {
    if (state.restoring || !state.committed) return;
    const now = performance.now();
    if (state.lastEditAt && now - state.lastEditAt < kUndoBurstMs) { state.lastEditAt = now; return; }
    state.lastEditAt = now;
    state.undo.push(state.committedSnapshot);
    if (state.undo.length > 200) state.undo.shift();
    $('undo').disabled = false;
  }
  function undo() {
    const snap = state.undo.pop();
    $('undo').disabled = !state.undo.length;
    if (snap) restore(snap);
  }
  // The state as URL text: JSON, UTF-8, base64url, after "#lab=".
  function linkOf(snap) {
    const bytes = new TextEncoder().encode(JSON.stringify(snap));
    let text = '';
    for (let i = 0; i < bytes.length; i += 32768) text += String.fromCharCode.apply(null, bytes.subarray(i, i + 32768));
    return location.href.split('#')[0] + '#lab=' + btoa(text).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }
  // A link carries what the page draws over the image too: the wireframe, the probe (its mark,
  // its vectors and the light whose curves are shown) and the lights whose arrows are hidden.
  // Undo and reset leave these as they are.
  function linkState() {
    return Object.assign(snapshot(), { wireframe: state.wireframe, probe: state.probe ? state.probedAt : null,
                                       vectorsOff: [...state.vectorsOff], curveLight: $('curve-light').value });
  }
  function snapshotOfLink(hash) {
    const b64 = hash.slice('#lab='.length).replace(/-/g, '+').replace(/_/g, '/');
    const text = atob(b64 + '='.repeat((4 - b64.length % 4) % 4));
    return JSON.parse(new TextDecoder().decode(Uint8Array.from(text, (ch) => ch.charCodeAt(0))));
  }

  // Hands the scene to the library; on an error the previous scene stays, here and there.
  function commit(scene = state.scene, lightOn = state.lightOn, name = 'scene.json') {
    const text = JSON.stringify(sceneForLibrary(scene, lightOn), null, 2);
    let result;
    try {
      result = unwrap(lab.setScene(text, name));
    } catch (e) {
      showError(e.message);
      if (state.committed) {  // undo the edit in the page too
        state.scene = JSON.parse(state.committed.scene);
        state.lightOn = state.committed.lightOn.slice();
        buildControls();
      }
      throw e;
    }
    rememberForUndo();
    state.scene = scene;
    state.lightOn = lightOn.slice();
    state.committed = { scene: JSON.stringify(scene), lightOn: lightOn.slice() };
    state.committedSnapshot = snapshot();
    clearError();
    // Every edit commits (a drag many times a second): the list and the status change only
    // when the warnings do.
    if (result.warnings.join('\n') !== warningsShown().join('\n')) {
      showWarnings(result.warnings);
      if (result.warnings.length) setStatus(`Loaded with ${result.warnings.length} warning(s), listed below.`);
    }
    updateRulesInForce();
    scheduleRender();
    return result;
  }

  function setSceneObject(obj, name = 'scene.json') {
    if (typeof obj !== 'object' || obj === null || Array.isArray(obj))
      throw new Error(name + ': a scene is a JSON object');
    const scene = clone(obj);
    const on = (scene.lights || []).map(() => true);
    const owners = state.lampOwners;
    state.lampOwners = findLampMarkers(scene);
    try { commit(scene, on, name); } catch (e) { state.lampOwners = owners; throw e; }
    if (scene.image && scene.image.samples) $('samples').value = String(scene.image.samples);
    state.material = 0;
    state.light = 0;
    state.opened = snapshot();
    buildControls();
  }

  // A lamp marker: a small sphere (radius at most 0.2) translated to exactly a point or spot
  // light's position when the scene is opened, as the default scene's glowing spheres are. It
  // is that light's: it moves with the light and is left out while the light is off. Returns
  // the light's index per object (or -1).
  function findLampMarkers(scene) {
    const lights = scene.lights || [];
    return (scene.objects || []).map((o) => {
      const t = o.transform && o.transform.translate;
      if (o.primitive !== 'sphere' || !t || !(o.radius <= 0.2) || o.transform.rotate_deg || o.transform.scale) return -1;
      return lights.findIndex((l) => l.position && l.position.every((x, k) => x === t[k]));
    });
  }
  function placeLampMarkers(s, lightOn) {
    const owners = state.lampOwners || [];
    s.objects = (s.objects || []).filter((o, i) => {
      const light = owners[i] >= 0 ? s.lights[owners[i]] : null;
      if (!light) return true;
      if (lightOn[owners[i]] === false || !light.position) return false;
      o.transform.translate = light.position.slice();
      return true;
    });
  }

  // ---------------------------------------------------------------- built-in scenes
  function builtinScene() { return JSON.parse(module.builtinScene()); }

  function primitiveScene(kind) {
    const s = builtinScene();
    const floor = s.objects[0];
    const objects = {
      sphere: { primitive: 'sphere', radius: 1, segments: 64, material: 'red_plastic', transform: { translate: [0, 1, 0] } },
      teapot: { primitive: 'teapot', size: 1.6, segments: 48, material: 'red_plastic', transform: { rotate_deg: [0, -25, 0] } },
      torus: { primitive: 'torus', radius: 0.9, minor_radius: 0.35, segments: 64, material: 'gold', transform: { translate: [0, 1, 0], rotate_deg: [60, 0, 0] } },
      cube: { primitive: 'cube', size: 1.4, material: 'jade', transform: { translate: [0, 0.7, 0], rotate_deg: [0, 35, 0] } },
      plane: { primitive: 'plane', size: 4, segments: 8, material: 'blue_gloss', transform: { translate: [0, 0.01, 0] } },
    };
    const lamps = s.objects.filter((o) => o.material === 'lamp');
    if (kind === 'fresnel') {
      // Schlick's Fresnel shows where rho_s is small, as a dielectric's (0.04): a dark glossy
      // floor seen at a grazing angle with a low light behind it, whose reflection
      // rho_s' = (1 - beta) rho_s + beta brightens towards the horizon. Compare Fresnel none.
      s.materials.dielectric = { ambient: [0.02, 0.02, 0.03], diffuse: [0.05, 0.06, 0.08], specular: [0.04, 0.04, 0.04], shininess: 24 };
      s.objects = [{ primitive: 'plane', size: 30, segments: 8, material: 'dielectric' },
                   { primitive: 'sphere', radius: 0.8, segments: 48, material: 'dielectric', transform: { translate: [0, 0.8, 0] } },
                   { primitive: 'sphere', radius: 0.15, segments: 16, material: 'lamp', transform: { translate: [0, 0.9, -9] } }];
      s.lights = [{ type: 'point', position: [0, 0.9, -9], diffuse: [1, 0.95, 0.85], specular: [1, 0.95, 0.85] }];
      s.lighting = { profile: 'notes', global_ambient: [0.02, 0.02, 0.02], fresnel: 'schlick' };
      s.camera = { eye: [0, 0.7, 7], target: [0, 0.4, 0], up: [0, 1, 0], fov_y_deg: 40 };
      return s;
    }
    if (kind === 'gouraud-test') {
      // A coarse sphere under a narrow spotlight: Gouraud misses the highlight between vertices.
      s.objects = [floor, { primitive: 'sphere', radius: 1, segments: 12, material: 'blue_gloss', transform: { translate: [0, 1, 0] } }];
      s.lights = [{ type: 'spot', position: [0.6, 4, 2.5], direction: [-0.15, -1, -0.6], cutoff_deg: 14, exponent: 10,
                    diffuse: [1, 1, 1], specular: [1, 1, 1] }];
      s.camera = { eye: [0, 2.2, 5], target: [0, 0.9, 0], up: [0, 1, 0], fov_y_deg: 38 };
      return s;
    }
    s.objects = [floor, objects[kind], ...lamps];
    // Far enough back that the default scene's two lamps are in the picture.
    s.camera = { eye: [0, 2.3, 6.4], target: [0, 0.8, 0], up: [0, 1, 0], fov_y_deg: 40 };
    return s;
  }

  // ---------------------------------------------------------------- rendering
  let renderPending = false;
  function scheduleRender() {
    if (renderPending) return;
    renderPending = true;
    requestAnimationFrame(() => {
      renderPending = false;
      try { renderNow({ small: state.dragging && state.dragSmall }); } catch (e) { showError(e.message); }
    });
  }

  // The comparison views are two renders in the library; which the canvas composes.
  const libraryView = { side: 'gouraud', wipe: 'gouraud', three: 'image' };
  // The shading of each panel of the side-by-side views, left to right.
  const panelShadings = { side: ['gouraud', 'phong'], three: ['flat', 'gouraud', 'phong'] };
  const panelsOf = (view) => (panelShadings[view] || [null]).length;
  const canvas = () => $('canvas');
  let smallCanvas = null;
  // The canvas's size on the page and place in its box, read once and again only when they
  // change (the ResizeObserver in installPointer, or a new canvas size): read after a frame's
  // writes to the page, they would make the browser lay it out again in every frame.
  let canvasLayout = null;
  function layoutOfCanvas() {
    if (!canvasLayout) {
      const c = canvas();
      canvasLayout = { width: c.clientWidth, height: c.clientHeight, left: c.offsetLeft, top: c.offsetTop };
    }
    return canvasLayout;
  }

  function renderNow({ small = false } = {}) {
    const t0 = performance.now();
    const scale = small ? 2 : 1;
    const w = Math.max(1, Math.round(state.width / scale)), h = Math.max(1, Math.round(state.height / scale));
    const shading = state.scene.shading || defaults.shading;
    const view = state.view;
    // The size, shading and samples are overrides, which the library checks (as --size does).
    const overrides = { width: w, height: h, shading, samples: small ? 1 : undefined };
    const overlay = state.wireframe ? 'wireframe' : '';
    // The three shadings side by side: three frames of the library, flat, Gouraud, Phong last.
    const thirds = [];
    if (view === 'three')
      for (const mode of panelShadings.three.slice(0, 2)) {
        unwrap(lab.render(JSON.stringify(Object.assign({}, overrides, { shading: mode })), 'image', 1, overlay));
        thirds.push(lab.viewPixels().slice());
      }
    const own = view === 'three' ? Object.assign({}, overrides, { shading: 'phong' }) : overrides;
    const stats = unwrap(lab.render(JSON.stringify(own), libraryView[view] || view, state.diffScale, overlay));
    const viewPixels = lab.viewPixels();
    const colorPixels = lab.colorPixels();
    if (view === 'three') thirds.push(viewPixels);  // with the overlay, if any

    const c = canvas();
    const panels = panelsOf(view);
    const cw = panels * state.width;
    if (c.width !== cw || c.height !== state.height) { c.width = cw; c.height = state.height; canvasLayout = null; }
    const iw = panels * w;
    if (!renderNow.image || renderNow.image.width !== iw || renderNow.image.height !== h) renderNow.image = new ImageData(iw, h);
    const image = renderNow.image;
    const out = image.data;
    if (view === 'three') {
      for (let y = 0; y < h; ++y)
        thirds.forEach((pixels, k) => out.set(pixels.subarray(y * w * 4, (y + 1) * w * 4), (y * 3 * w + k * w) * 4));
    } else if (view === 'side') {
      for (let y = 0; y < h; ++y) {
        out.set(viewPixels.subarray(y * w * 4, (y + 1) * w * 4), y * 2 * w * 4);
        out.set(colorPixels.subarray(y * w * 4, (y + 1) * w * 4), (y * 2 * w + w) * 4);
      }
    } else if (view === 'wipe') {
      const cut = Math.round(state.wipe * w);
      for (let y = 0; y < h; ++y) {
        const row = y * w * 4;
        out.set(viewPixels.subarray(row, row + cut * 4), row);
        out.set(colorPixels.subarray(row + cut * 4, row + w * 4), row + cut * 4);
      }
    } else {
      out.set(viewPixels);
    }
    const ctx = c.getContext('2d');
    if (small) {
      if (!smallCanvas) smallCanvas = document.createElement('canvas');
      smallCanvas.width = image.width; smallCanvas.height = image.height;
      smallCanvas.getContext('2d').putImageData(image, 0, 0);
      ctx.imageSmoothingEnabled = true;
      ctx.drawImage(smallCanvas, 0, 0, c.width, c.height);
    } else {
      ctx.putImageData(image, 0, 0);
    }
    showPanelLabels(view);
    if (view === 'wipe') {
      ctx.fillStyle = '#fff';
      ctx.fillRect(Math.round(state.wipe * c.width) - 1, 0, 2, c.height);
    }
    const ms = performance.now() - t0;
    state.lastFrame = { width: w, height: h, shading, view, small, ms, stats };
    $('frame-time').textContent =
      `frame: ${ms.toFixed(1)} ms (${(1000 / ms).toFixed(0)} fps) at ${w}×${h}${small ? ', smaller while dragging' : ''}; ` +
      `${stats.triangles} triangles, ${stats.triangles_drawn} drawn`;
    setText($('caption'), captionOf(view, shading));
    // The arrows are the last probe's until it is explained again (after the frame, below).
    if (small) $('vectors').textContent = ''; else drawVectors();
    if (state.cursor) showCursor();  // the canvas may have changed size (a side-by-side view)
    // The panel follows the scene, once the controls have settled (a table is slower to lay
    // out than a frame to draw).
    if (!small && state.probe) {
      clearTimeout(renderNow.probeTimer);
      renderNow.probeTimer = setTimeout(() => { if (state.probe) explainProbe(); }, 150);
    }
    return { width: w, height: h, colorPixels, viewPixels };
  }

  // Each half (or third) of a side-by-side view labelled with its shading, over the image.
  function showPanelLabels(view) {
    const box = $('panel-labels');
    box.style.width = layoutOfCanvas().width + 'px';
    const names = view === 'wipe' ? ['Gouraud', 'Phong'] : (panelShadings[view] || []).map((m) => ({ flat: 'flat', gouraud: 'Gouraud', phong: 'Phong' })[m]);
    const key = view + names.join();
    if (box.dataset.key === key) return;
    box.dataset.key = key;
    box.textContent = '';
    names.forEach((name, k) => {
      const label = el('span', { className: 'panel-label', textContent: name });
      label.style.left = view === 'wipe' ? (k === 0 ? '0.4em' : 'auto') : `calc(${(100 * k) / names.length}% + 0.4em)`;
      if (view === 'wipe' && k === 1) label.style.right = '0.4em';
      box.append(label);
    });
  }

  function captionOf(view, shading) {
    const names = {
      image: `The image, ${shading} shading.`,
      emissive: 'The emissive term I_e alone.',
      ambient: 'The ambient terms alone: ρ_a I_a,global + Σ A ρ_a I_a,i S_i.',
      diffuse: 'The diffuse terms alone: Σ S_i SP_i ρ_d I_d,i max(0, l·n).',
      specular: 'The specular terms alone: Σ S_i SP_i ρ_s I_s,i max(0, h·n)^f (or r·v).',
      normal: 'The interpolated world-space normal n, shown as 0.5 n + 0.5 (background: grey).',
      side: 'Left: Gouraud (lit per vertex, colours interpolated). Right: Phong (lit per pixel).',
      three: 'Flat (lit once per triangle, at its centroid) | Gouraud (lit per vertex, interpolated) | Phong (lit per pixel).',
      wipe: 'Gouraud left of the line, Phong right of it; move the wipe.',
      difference: `|Gouraud − Phong| per channel, ×${state.diffScale}: where Gouraud's interpolation misses the lighting.`,
    };
    return names[view];
  }

  // ---------------------------------------------------------------- camera: orbit, pan, zoom
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const mul = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
  const len = (a) => Math.hypot(a[0], a[1], a[2]);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => mul(a, 1 / (len(a) || 1));

  function camera() {
    const c = state.scene.camera || (state.scene.camera = {});
    c.eye = c.eye || clone(defaults.camera.eye);
    c.target = c.target || clone(defaults.camera.target);
    return c;
  }
  // The camera orbits its target about the world's y axis (the scenes' up).
  function orbit(dAzimuth, dElevation) {
    const c = camera();
    const off = sub(c.eye, c.target);
    const r = len(off);
    let az = Math.atan2(off[0], off[2]);
    let el = Math.asin(Math.max(-1, Math.min(1, off[1] / r)));
    az += dAzimuth;
    el = Math.max(-1.5, Math.min(1.5, el + dElevation));
    c.eye = add(c.target, [r * Math.cos(el) * Math.sin(az), r * Math.sin(el), r * Math.cos(el) * Math.cos(az)]);
    cameraChanged();
  }
  function zoom(factor) {
    const c = camera();
    const off = sub(c.eye, c.target);
    const r = Math.max(0.05, Math.min(500, len(off) * factor));
    c.eye = add(c.target, mul(norm(off), r));
    cameraChanged();
  }
  function pan(dx, dy) {
    const c = camera();
    const forward = norm(sub(c.target, c.eye));
    const right = norm(cross(forward, c.up || defaults.camera.up));
    const up = cross(right, forward);
    const r = len(sub(c.eye, c.target));
    const move = add(mul(right, -dx * r * 0.002), mul(up, dy * r * 0.002));
    c.eye = add(c.eye, move);
    c.target = add(c.target, move);
    cameraChanged();
  }
  function cameraChanged() {
    try { commit(); } catch (e) { /* shown; scene kept */ }
  }

  function installPointer() {
    const c = canvas();
    // A new size of the canvas on the page (the window's, the one-column layout's): read again,
    // and what is drawn over the canvas follows it.
    new ResizeObserver(() => {
      canvasLayout = null;
      if (!state.lastFrame) return;
      showPanelLabels(state.view);
      if (state.cursor) showCursor();
      if (!state.lastFrame.small) drawVectors();
    }).observe(c);
    const pointers = new Map();
    let start = null, moved = false, pinch = null;
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      start = { x: e.clientX, y: e.clientY, button: e.button, shift: e.shiftKey };
      moved = false;
      if (e.button === 0 && !e.shiftKey && pointers.size === 1) start.light = lightUnder(e.clientX, e.clientY);
      if (pointers.size === 2) {
        const [a, b] = [...pointers.values()];
        pinch = { d: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
      }
    });
    c.addEventListener('pointermove', (e) => {
      if (!pointers.has(e.pointerId)) return;
      const last = pointers.get(e.pointerId);
      const dx = e.clientX - last.x, dy = e.clientY - last.y;
      pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (!moved && Math.hypot(e.clientX - start.x, e.clientY - start.y) < 4) return;
      moved = true;
      state.dragging = true;
      if (start.light) {
        dragLight(start.light, e.clientX - start.x, e.clientY - start.y);
      } else if (pointers.size === 2 && pinch) {
        const [a, b] = [...pointers.values()];
        const d = Math.hypot(a.x - b.x, a.y - b.y), mx = (a.x + b.x) / 2, my = (a.y + b.y) / 2;
        if (d > 0) zoom(pinch.d / d);
        pan(mx - pinch.x, my - pinch.y);
        pinch = { d, x: mx, y: my };
      } else if (start.button === 2 || start.shift) {
        pan(dx, dy);
      } else {
        orbit(-dx * 0.01, dy * 0.01);
      }
    });
    const end = (e) => {
      if (!pointers.has(e.pointerId)) return;
      pointers.delete(e.pointerId);
      if (pointers.size < 2) pinch = null;
      if (pointers.size === 0) {
        if (!moved && e.type === 'pointerup' && start.button === 0) probeAtClient(e.clientX, e.clientY);
        if (state.dragging) { state.dragging = false; scheduleRender(); }
        if (start.light && moved) buildLightControls();
      }
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      state.dragging = true;
      zoom(Math.exp(e.deltaY * 0.001));
      clearTimeout(installPointer.wheelTimer);
      installPointer.wheelTimer = setTimeout(() => { state.dragging = false; scheduleRender(); }, 150);
    }, { passive: false });
    c.addEventListener('keydown', (e) => {
      const step = 0.05;
      if (e.shiftKey && e.key.startsWith('Arrow')) {
        const f = state.lastFrame;
        const cur = state.cursor || { x: state.width >> 1, y: state.height >> 1 };
        const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
        cur.x = Math.max(0, Math.min(c.width - 1, cur.x + d[0] * 4));
        cur.y = Math.max(0, Math.min(c.height - 1, cur.y + d[1] * 4));
        state.cursor = cur;
        showCursor();
        e.preventDefault();
        return;
      }
      const actions = {
        ArrowLeft: () => orbit(step, 0), ArrowRight: () => orbit(-step, 0),
        ArrowUp: () => orbit(0, step), ArrowDown: () => orbit(0, -step),
        '+': () => zoom(0.9), '=': () => zoom(0.9), '-': () => zoom(1.1),
        Enter: () => { const cur = state.cursor || { x: state.width >> 1, y: state.height >> 1 }; state.cursor = cur; showCursor(); probeCanvasPixel(cur.x, cur.y); },
      };
      if (actions[e.key]) { actions[e.key](); e.preventDefault(); }
    });
  }

  // ---------------------------------------------------------------- dragging a light
  // A point or spot light (on) whose position the camera puts within 10 CSS pixels of the
  // pointer: {index, position (where it was), panel}, or null.
  function lightUnder(clientX, clientY) {
    const c = canvas(), rect = c.getBoundingClientRect(), k = c.width / rect.width;
    const x = (clientX - rect.left) * k, y = (clientY - rect.top) * k;
    const lights = state.scene.lights || [];
    const placed = lights.map((l) => (l.position && state.lightOn[lights.indexOf(l)] !== false ? l.position : null));
    const where = unwrap(lab.project(JSON.stringify(placed.map((p) => p || [0, 0, 0]))));
    const panel = Math.floor(x / state.width);
    let best = null;
    placed.forEach((p, i) => {
      if (!p || !where[i]) return;
      const d = Math.hypot(where[i][0] + panel * state.width - x, where[i][1] - y) / k;
      if (d <= 10 && (!best || d < best.d)) best = { index: i, position: p.slice(), d };
    });
    return best;
  }
  // The light moves in the plane through where it was, parallel to the image, so that it stays
  // under the pointer: dx, dy CSS pixels from where the drag began.
  function dragLight(drag, dx, dy) {
    const cam = camera(), c = canvas(), k = c.width / c.getBoundingClientRect().width;
    const forward = norm(sub(cam.target, cam.eye));
    const right = norm(cross(forward, cam.up || defaults.camera.up));
    const up = cross(right, forward);
    const depth = Math.abs(sub(drag.position, cam.eye).reduce((a, x, i) => a + x * forward[i], 0));
    const fov = (cam.fov_y_deg || defaults.camera.fov_y_deg) * Math.PI / 180;
    // An orthographic camera spans ortho_height whatever the depth (without one, the scene
    // reader takes what the perspective view spans at the target).
    const span = cam.projection !== 'orthographic' ? 2 * depth * Math.tan(fov / 2)
      : cam.ortho_height || 2 * Math.hypot(...sub(cam.target, cam.eye)) * Math.tan(fov / 2);
    const perPixel = span / state.height;
    const light = state.scene.lights[drag.index];
    light.position = add(drag.position, add(mul(right, dx * k * perPixel), mul(up, -dy * k * perPixel)));
    try { commit(); } catch (e) { /* shown; scene kept */ }
  }

  function showCursor() {
    const box = $('cursor'), c = canvas(), cur = state.cursor, at = layoutOfCanvas();
    const k = at.width / c.width;
    box.hidden = false;
    // The box (9 px with its border) centred on the pixel's centre.
    box.style.left = (at.left + (cur.x + 0.5) * k - 4.5) + 'px';
    box.style.top = (at.top + (cur.y + 0.5) * k - 4.5) + 'px';
  }

  // ---------------------------------------------------------------- the pixel probe
  function probeAtClient(clientX, clientY) {
    const c = canvas(), rect = c.getBoundingClientRect();
    const x = Math.floor((clientX - rect.left) * c.width / rect.width);
    const y = Math.floor((clientY - rect.top) * c.height / rect.height);
    probeCanvasPixel(x, y);
  }

  // A canvas pixel: in the side-by-side view the left half is Gouraud's, the right Phong's.
  function probeCanvasPixel(x, y, { selectMaterial = true } = {}) {
    state.cursor = { x, y };  // the mark on the image, of the keyboard's cursor and of a click
    state.probedAt = [x, y];  // the canvas's pixel, for a link
    showCursor();
    let shading = '';
    if (panelShadings[state.view]) { shading = panelShadings[state.view][Math.floor(x / state.width)] || 'phong'; x %= state.width; }
    if (state.view === 'wipe') shading = x < state.wipe * state.width ? 'gouraud' : 'phong';
    if (state.view === 'difference') shading = 'gouraud';  // its section shows both
    state.probe = { x, y, shading };
    if (!state.lastFrame || state.lastFrame.small) renderNow();
    const e = explainProbe();
    // The Material controls edit what was clicked: the probed object's material, when the
    // scene names it (a model's own MTL materials are not the scene's).
    if (e && e.covered && selectMaterial) {
      const i = materialNames().indexOf(e.material);
      if (i >= 0 && i !== state.material) { state.material = i; buildMaterialControls(); }
    }
    return e;
  }

  // A new view: the probe's pixel again, in the panel that shows the probed shading (or in the
  // image), so that its mark, its arrows and its text stay on one point of one image.
  function probeAgainInView() {
    if (!state.probe) return;
    const { x, y, shading } = state.probe;
    const panels = panelShadings[state.view];
    const k = panels ? Math.max(0, panels.indexOf(shading || state.scene.shading || defaults.shading)) : 0;
    renderNow();
    probeCanvasPixel(x + k * state.width, y, { selectMaterial: false });
  }

  function explainProbe() {
    const { x, y, shading } = state.probe;
    if (x >= state.lastFrame.width || y >= state.lastFrame.height) { state.probe = null; state.explained = null; drawVectors(); return null; }
    try {
      const e = unwrap(lab.explain(x, y, shading));
      showProbe(e, unwrap(lab.explainText(x, y, shading)));
      return e;
    } catch (err) { showError(err.message); return null; }
  }

  const symbols = {
    n_dot_l: 'l·n', h_dot_n: 'h·n', r_dot_v: 'r·v', specular_power: '(h·n)^f or (r·v)^f',
    S: 'S (attenuation)', SP: 'SP (spot factor)', A: 'A (spot on ambient)', beta: 'β (Fresnel)',
    rho_s_effective: "ρ_s' (with Fresnel)", d: 'd (distance)', l: 'l (to the light)',
    h: 'h (halfway)', r: 'r (reflected l)', ambient: 'ambient term', diffuse: 'diffuse term',
    specular: 'specular term', emissive: 'emissive I_e', global_ambient: 'global ambient ρ_a I_a,global',
    color: 'colour (clamped)', unclamped: 'sum before the clamp', n: 'n (normal)', v: 'v (to the eye)',
    barycentric: 'barycentric (α, β, γ)', position: 'position x', normal: 'normal n',
    pixel_color: 'colour drawn', vertex_colors: 'lit vertex colours', interpolated: 'interpolated (Gouraud)',
    per_pixel: 'lit per pixel (Phong)', error: 'Gouraud − Phong',
  };
  const show = (v) => Array.isArray(v)
    ? (v.length && Array.isArray(v[0]) ? v.map(show).join(', ') : '(' + v.join(', ') + ')')
    : v === null ? '∞ (directional)' : String(v);

  function table(entries) {
    const t = document.createElement('table');
    for (const [k, v] of entries) {
      if (v !== null && typeof v === 'object' && !Array.isArray(v)) continue;
      const tr = t.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = symbols[k] || k;
      tr.appendChild(th);
      tr.insertCell().textContent = show(v);
    }
    return t;
  }

  // The probe as `phong explain` prints it (report::explain_text: the formulas with their numbers,
  // the table's digits rounded to six), then every value of `phong explain --json` in full.
  function showProbe(e, text) {
    state.explained = e;
    drawVectors();
    drawCurves();
    const body = $('probe-body');
    body.textContent = '';
    body.append(el('pre', { id: 'probe-text', textContent: text }));
    const full = el('details', { id: 'probe-full' }, [el('summary', { textContent: 'Every value in full (phong explain --json)' })]);
    body.append(full);
    showProbeValues(e, full);
  }

  function showProbeValues(e, body) {
    const head = document.createElement('p');
    const [px, py] = e.pixel;
    if (!e.covered) {
      head.textContent = `Pixel (${px}, ${py}): the background; no triangle covers its centre.`;
      body.appendChild(head);
      body.appendChild(table(Object.entries(e)));
      return;
    }
    head.textContent = `Pixel (${px}, ${py}), ${e.shading} shading: object ${e.object} (${e.object_source}), ` +
                       `triangle ${e.triangle} (${e.triangle_in_object} of its object), material “${e.material}”.`;
    body.appendChild(head);
    body.appendChild(table(Object.entries(e).filter(([k]) => !['object', 'object_source', 'material', 'triangle', 'triangle_in_object', 'shading', 'pixel', 'covered'].includes(k))));
    if (e.gouraud) {
      const h = document.createElement('h3'); h.textContent = 'Gouraud at this pixel'; body.appendChild(h);
      body.appendChild(table(Object.entries(e.gouraud)));
    }
    const L = e.lighting;
    const h = document.createElement('h3'); h.textContent = 'The lighting at the interpolated point'; body.appendChild(h);
    body.appendChild(table(Object.entries(L).filter(([k]) => k !== 'lights' && k !== 'options')));
    for (const light of L.lights) {
      const hl = document.createElement('h4');
      // The library numbers the lights it was given; the page's list also has those turned off.
      const pageIndex = state.scene.lights.map((_, i) => i).filter((i) => state.lightOn[i] !== false)[light.index];
      hl.textContent = `Light ${pageIndex ?? light.index} (${light.type})`;
      body.appendChild(hl);
      body.appendChild(table(Object.entries(light).filter(([k]) => k !== 'index' && k !== 'type')));
    }
    const ho = document.createElement('h4'); ho.textContent = 'Rules'; body.appendChild(ho);
    body.appendChild(table(Object.entries(L.options)));
  }

  // ---------------------------------------------------------------- the vectors at the probed point
  // n and v, and per light l and h (or r), as arrows from the probed point x to x + L * vector,
  // projected by the library with the scene's camera; L is a fifth of the eye's distance, so
  // the arrows keep their size on the screen as the camera zooms.
  const NS = 'http://www.w3.org/2000/svg';
  const svgEl = (tag, attrs = {}) => {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const lightColours = ['#ffd27a', '#ff7a6b', '#7ab8ff', '#9dff8a', '#e59bff', '#7affea'];
  const subscript = (i) => String(i).split('').map((d) => '₀₁₂₃₄₅₆₇₈₉'[d]).join('');
  state.vectorsOff = new Set();  // the lights whose vectors the toggles hide

  function vectorArrows(e) {
    const L = e.lighting, x = e.position;
    const eye = camera().eye;
    const length = 0.2 * len(sub(eye, x));
    const arrows = [{ name: 'n', label: 'n', vector: L.n, light: null, colour: '#ffffff' },
                    { name: 'v', label: 'v', vector: L.v, light: null, colour: '#bbbbbb' }];
    for (const light of L.lights) {
      if (state.vectorsOff.has(light.index)) continue;
      const colour = lightColours[light.index % lightColours.length];
      arrows.push({ name: 'l', label: 'l' + subscript(light.index), vector: light.l, light: light.index, colour });
      const hr = light.h ? 'h' : 'r';
      arrows.push({ name: hr, label: hr + subscript(light.index), vector: light[hr], light: light.index, colour });
    }
    return { x, length, arrows };
  }

  function drawVectors() {
    const svg = $('vectors'), c = canvas(), e = state.explained, at = layoutOfCanvas();
    if (svg.firstChild) svg.textContent = '';
    const place = [at.width, at.height, `0 0 ${c.width} ${c.height}`, at.left + 'px', at.top + 'px'];
    if (svg.dataset.place !== place.join()) {
      svg.dataset.place = place.join();
      svg.setAttribute('width', place[0]);
      svg.setAttribute('height', place[1]);
      svg.setAttribute('viewBox', place[2]);
      svg.style.left = place[3];
      svg.style.top = place[4];
    }
    buildVectorToggles(e);
    if (!e || !e.covered || state.view === 'wipe') return;
    const { x, length, arrows } = vectorArrows(e);
    const ends = arrows.map((a) => add(x, mul(a.vector, length)));
    const placed = unwrap(lab.project(JSON.stringify([x, ...ends])));
    // In the side-by-side view the probed half is the one the arrows go on.
    const probed = state.probe.shading || state.scene.shading || defaults.shading;
    const dx = panelShadings[state.view] ? Math.max(0, panelShadings[state.view].indexOf(probed)) * state.width : 0;
    const from = placed[0];
    if (!from) return;
    const defs = svgEl('defs');
    svg.append(defs);
    arrows.forEach((a, i) => {
      const to = placed[i + 1];
      if (!to) return;
      const id = 'arrow-' + i;
      const head = svgEl('marker', { id, viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse' });
      head.append(svgEl('path', { d: 'M0,0 L10,5 L0,10 z', fill: a.colour }));
      defs.append(head);
      svg.append(svgEl('line', { x1: from[0] + dx, y1: from[1], x2: to[0] + dx, y2: to[1], stroke: a.colour,
                                 'marker-end': `url(#${id})`, 'data-vector': a.name, 'data-light': a.light === null ? '' : a.light,
                                 'data-length': length }));
      const label = svgEl('text', { x: to[0] + dx + 4, y: to[1] - 4, fill: a.colour });
      label.textContent = a.label;
      svg.append(label);
    });
  }

  function buildVectorToggles(e) {
    const box = $('vector-toggles');
    const lights = e && e.covered ? e.lighting.lights : [];
    const key = lights.map((l) => l.index).join(',');
    if (box.dataset.key === key) return;
    box.dataset.key = key;
    box.textContent = '';
    if (!lights.length) return;
    box.append('Vectors at the probe (n, v and per light l and h or r):');
    for (const light of lights) {
      const on = el('input', { type: 'checkbox', checked: !state.vectorsOff.has(light.index) });
      on.dataset.light = light.index;
      on.addEventListener('change', () => {
        if (on.checked) state.vectorsOff.delete(light.index); else state.vectorsOff.add(light.index);
        drawVectors();
      });
      const swatch = el('span', { textContent: '■ ' });
      swatch.style.color = lightColours[light.index % lightColours.length];
      box.append(el('label', {}, [on, ' ', swatch, `light ${light.index} (${light.type})`]));
    }
  }

  // ---------------------------------------------------------------- the curves
  // Each factor of the chosen light against its angle or distance, sampled by the library's
  // lighting code (web/lighting_curves.cpp), with the probed point's value marked.
  function drawCurves() {
    const e = state.explained, box = $('curve-plots'), select = $('curve-light');
    box.textContent = '';
    const lights = e && e.covered ? e.lighting.lights : [];
    const key = lights.map((l) => l.index + l.type).join(',');
    if (select.dataset.key !== key) {
      select.dataset.key = key;
      const chosen = select.value;
      select.textContent = '';
      for (const l of lights) select.append(el('option', { value: l.index, textContent: `${l.index}: ${l.type}` }));
      // A light that reaches the point first: its curves have marks.
      const lit = lights.find((l) => l.n_dot_l > 0 && l.SP > 0);
      select.value = lights.some((l) => String(l.index) === chosen) ? chosen : String(lit ? lit.index : 0);
    }
    if (!lights.length) { box.append(el('p', { className: 'hint', textContent: 'Probe a lit pixel to see its light\'s curves.' })); return; }
    const { x, y, shading } = state.probe;
    const curves = unwrap(lab.curves(x, y, shading))[Number(select.value)];
    for (const c of curves) box.append(plotCurve(c));
  }

  function plotCurve(c) {
    const W = 200, H = 120, xMax = c.samples[c.samples.length - 1][0];
    const yMax = Math.max(1e-6, ...c.samples.map((p) => p[1]), c.mark ? c.mark[1] : 0);
    const px = (x) => (x / xMax) * W, py = (y) => H - (y / yMax) * H;
    const svg = svgEl('svg', { viewBox: `-4 -6 ${W + 8} ${H + 12}`, role: 'img', 'aria-label': c.y_label + ' against ' + c.x_label, 'data-curve': c.name });
    svg.append(svgEl('line', { class: 'axis', x1: 0, y1: H, x2: W, y2: H }), svgEl('line', { class: 'axis', x1: 0, y1: 0, x2: 0, y2: H }));
    const colour = c.name.startsWith('blinn') ? '#7ab8ff' : c.name.startsWith('phong') ? '#ff9a6b' : '#e6e6ea';
    svg.append(svgEl('polyline', { points: c.samples.map((p) => `${px(p[0])},${py(p[1])}`).join(' '), stroke: colour }));
    // The spot's cone: SP is 0 beyond the cutoff psi.
    if (c.cutoff_deg !== undefined && c.cutoff_deg <= xMax) {
      svg.append(svgEl('line', { class: 'cutoff', x1: px(c.cutoff_deg), y1: 0, x2: px(c.cutoff_deg), y2: H, 'data-x': c.cutoff_deg }));
      const psi = svgEl('text', { class: 'cutoff-label', x: px(c.cutoff_deg) + 3, y: 10 });
      psi.textContent = 'ψ';
      svg.append(psi);
    }
    let markText = 'the probed point is not on this curve (the rule is not in force, or the light does not reach it)';
    if (c.mark) {
      svg.append(svgEl('circle', { class: 'mark', cx: px(c.mark[0]), cy: py(c.mark[1]), r: 4, 'data-x': c.mark[0], 'data-y': c.mark[1] }));
      markText = `probe: ${+c.mark[0].toPrecision(4)} → ${+c.mark[1].toPrecision(4)}`;
    }
    const cone = c.cutoff_deg === undefined ? '' : ` Cutoff ψ = ${+c.cutoff_deg.toPrecision(4)}°, exponent c = ${c.exponent}.`;
    const caption = el('figcaption', {}, [el('strong', { textContent: c.name }), `: ${c.y_label} against ${c.x_label}, 0 to ${+xMax.toPrecision(3)}; top ${+yMax.toPrecision(3)}.${cone} `,
                                        el('span', { className: 'mark-text', textContent: markText })]);
    return el('figure', {}, [svg, caption]);
  }

  // ---------------------------------------------------------------- controls
  let controlId = 0;
  function el(tag, props = {}, children = []) {
    const e = document.createElement(tag);
    Object.assign(e, props);
    for (const c of children) e.append(c);
    return e;
  }

  // A number: a slider and a box, labelled with the notes' symbol.
  function numberControl(symbol, name, value, { min, max, step }, onChange) {
    const id = 'c' + (++controlId);
    const range = el('input', { type: 'range', id, min, max, step, value: Math.min(max, Math.max(min, value)) });
    const box = el('input', { type: 'number', min, step, value, className: 'num' });
    box.setAttribute('aria-label', `${symbol} ${name}`);
    const label = el('label', { htmlFor: id, className: 'sym' }, [el('span', { className: 'symbol', textContent: symbol }), ' ' + name]);
    range.addEventListener('input', () => { box.value = range.value; onChange(Number(range.value)); });
    box.addEventListener('change', () => {
      const v = Number(box.value);
      if (!Number.isFinite(v)) return;
      range.value = v;
      onChange(v);
    });
    return el('div', { className: 'row' }, [label, range, box]);
  }

  // A colour: a brightness slider (the largest component) and a hue, and the three components
  // as number fields for exact entry.
  function colorControl(symbol, name, value, max, onChange) {
    const id = 'c' + (++controlId);
    let c = (Array.isArray(value) ? value : [value, value, value]).slice();
    const k0 = Math.max(c[0], c[1], c[2]);
    let hue = k0 > 0 ? c.map((x) => x / k0) : [1, 1, 1];
    const range = el('input', { type: 'range', id, min: 0, max, step: 0.01, value: k0 });
    const picker = el('input', { type: 'color', value: toHex(hue) });
    picker.setAttribute('aria-label', `${symbol} ${name}: hue`);
    const fields = [0, 1, 2].map((i) => {
      const f = el('input', { type: 'number', min: 0, step: 0.01, className: 'num component' });
      f.setAttribute('aria-label', `${symbol} ${name} ${'RGB'[i]}`);
      f.addEventListener('change', () => {
        const x = Number(f.value);
        if (!Number.isFinite(x) || f.value === '') return;
        c = c.slice();
        c[i] = x;
        const k = Math.max(c[0], c[1], c[2]);
        if (k > 0) hue = c.map((y) => y / k);
        range.value = k;
        picker.value = toHex(hue);
        onChange(c);
      });
      return f;
    });
    const label = el('label', { htmlFor: id, className: 'sym' }, [el('span', { className: 'symbol', textContent: symbol }), ' ' + name]);
    const update = () => { fields.forEach((f, i) => { f.value = +c[i].toFixed(4); }); };
    const round = (x) => Math.round(x * 10000) / 10000;
    range.addEventListener('input', () => { const k = Number(range.value); c = hue.map((x) => round(x * k)); update(); onChange(c); });
    picker.addEventListener('input', () => {
      hue = fromHex(picker.value);
      const m = Math.max(...hue);
      hue = m > 0 ? hue.map((x) => x / m) : [1, 1, 1];
      const k = Number(range.value);
      c = hue.map((x) => round(x * k));
      update(); onChange(c);
    });
    update();
    return el('div', { className: 'row' }, [label, range, picker, el('span', { className: 'components' }, fields)]);
  }
  const toHex = (c) => '#' + c.map((x) => Math.round(Math.max(0, Math.min(1, x)) * 255).toString(16).padStart(2, '0')).join('');
  const fromHex = (h) => [1, 3, 5].map((i) => parseInt(h.substr(i, 2), 16) / 255);

  function vectorControl(symbol, name, value, onChange) {
    const v = (value || [0, 0, 0]).slice();
    const boxes = [0, 1, 2].map((i) => {
      const b = el('input', { type: 'number', step: 0.1, value: v[i], className: 'num' });
      b.setAttribute('aria-label', `${symbol} ${name} ${'xyz'[i]}`);
      b.addEventListener('change', () => { const x = Number(b.value); if (Number.isFinite(x)) { v[i] = x; onChange(v.slice()); } });
      return b;
    });
    return el('div', { className: 'row' }, [el('span', { className: 'sym' }, [el('span', { className: 'symbol', textContent: symbol }), ' ' + name]), ...boxes]);
  }

  function edit(fn) {
    fn();
    try { commit(); } catch (e) { /* shown; scene kept */ }
  }

  function materialNames() { return Object.keys(state.scene.materials || {}); }

  function buildMaterialControls() {
    const select = $('material-choice');
    const names = materialNames();
    select.textContent = '';
    names.forEach((n, i) => select.append(el('option', { value: i, textContent: n })));
    state.material = Math.min(state.material, Math.max(0, names.length - 1));
    select.value = state.material;
    const box = $('material-controls');
    box.textContent = '';
    if (!names.length) { box.append(el('p', { className: 'hint', textContent: 'This scene names no materials: its models use their own (MTL) or the default.' })); return; }
    const m = state.scene.materials[names[state.material]];
    const get = (k) => (m[k] !== undefined ? m[k] : defaults.material[k]);
    box.append(
      colorControl('ρ_a', 'ambient reflectance', get('ambient'), 1, (c) => edit(() => { m.ambient = c; })),
      colorControl('ρ_d', 'diffuse reflectance', get('diffuse'), 1, (c) => edit(() => { m.diffuse = c; })),
      colorControl('ρ_s', 'specular reflectance', get('specular'), 1, (c) => edit(() => { m.specular = c; })),
      colorControl('I_e', 'emissive', get('emissive'), 2, (c) => edit(() => { m.emissive = c; })),
      numberControl('f', 'shininess', get('shininess'), { min: 0, max: 256, step: 1 }, (v) => edit(() => { m.shininess = v; })));
  }

  // Where the page places a new light, or one whose type changes (the page's choice, not the
  // format's defaults: a point light at the origin would sit inside the scene).
  const lightStart = {
    point: { position: [2, 3, 2] },
    spot: { position: [0, 4, 2], direction: [0, -1, -0.4], cutoff_deg: 25, exponent: 10 },
    directional: { direction: [-0.4, -1, -0.6] },
  };
  // The library's light of a type has exactly the keys that apply to it.
  const lightDefaults = (type) => defaults.lights[type] || {};
  const lightKeys = () => new Set(Object.values(defaults.lights).flatMap((l) => Object.keys(l)));

  function setLightType(light, type) {
    light.type = type;
    for (const k of lightKeys()) if (k !== 'type' && !(k in lightDefaults(type))) delete light[k];
    const start = Object.assign({ attenuation: lightDefaults(type).attenuation }, lightStart[type]);
    for (const [k, v] of Object.entries(start)) if (k in lightDefaults(type) && light[k] === undefined) light[k] = clone(v);
  }

  function buildLightControls() {
    const select = $('light-choice');
    const lights = state.scene.lights || (state.scene.lights = []);
    select.textContent = '';
    lights.forEach((l, i) => select.append(el('option', { value: i, textContent: `${i}: ${l.type}${state.lightOn[i] === false ? ' (off)' : ''}` })));
    state.light = Math.min(state.light, Math.max(0, lights.length - 1));
    select.value = state.light;
    $('remove-light').disabled = !lights.length;
    const box = $('light-controls');
    box.textContent = '';
    if (!lights.length) { box.append(el('p', { className: 'hint', textContent: 'No lights: only the emissive and global ambient terms remain.' })); return; }
    const i = state.light, l = lights[i];
    const on = el('input', { type: 'checkbox', checked: state.lightOn[i] !== false });
    on.addEventListener('change', () => {
      const lightOn = state.lightOn.slice();
      lightOn[i] = on.checked;
      try { commit(state.scene, lightOn); } catch (e) { /* shown */ }
      buildLightControls();
    });
    const type = el('select', {}, ['directional', 'point', 'spot'].map((t) => el('option', { value: t, textContent: t })));
    type.value = l.type;
    type.addEventListener('change', () => { edit(() => setLightType(l, type.value)); buildLightControls(); });
    box.append(el('label', { className: 'row' }, [on, ' on']), el('label', { className: 'row' }, ['type ', type]));
    const D = lightDefaults(l.type);
    const get = (k) => (l[k] !== undefined ? l[k] : D[k]);
    if ('position' in D)
      box.append(vectorControl('p', 'position', get('position'), (v) => edit(() => { l.position = v; })));
    if ('direction' in D)
      box.append(vectorControl('s', 'direction (travel)', get('direction'), (v) => edit(() => { l.direction = v; })));
    box.append(
      colorControl('I_a', 'ambient intensity', get('ambient'), 2, (c) => edit(() => { l.ambient = c; })),
      colorControl('I_d', 'diffuse intensity', get('diffuse'), 2, (c) => edit(() => { l.diffuse = c; })),
      colorControl('I_s', 'specular intensity', get('specular'), 2, (c) => edit(() => { l.specular = c; })));
    if ('attenuation' in D) {
      const att = () => l.attenuation || (l.attenuation = clone(D.attenuation));
      const a = Object.assign({}, D.attenuation, att());
      box.append(
        numberControl('k_c', 'constant attenuation', a.constant, { min: 0, max: 4, step: 0.01 }, (v) => edit(() => { att().constant = v; })),
        numberControl('k_l', 'linear attenuation', a.linear, { min: 0, max: 2, step: 0.005 }, (v) => edit(() => { att().linear = v; })),
        numberControl('k_q', 'quadratic attenuation', a.quadratic, { min: 0, max: 2, step: 0.005 }, (v) => edit(() => { att().quadratic = v; })));
    }
    if ('cutoff_deg' in D) {
      // The default cutoff, 180, is no cone at all (OpenGL's); a cone is 0 to 90 degrees.
      const noCone = D.cutoff_deg;
      const cone = el('input', { type: 'checkbox', checked: get('cutoff_deg') === noCone });
      box.append(
        numberControl('ψ', 'cutoff (degrees, 0 to 90)', Math.min(90, get('cutoff_deg')), { min: 0, max: 90, step: 0.5 },
                      (v) => edit(() => { l.cutoff_deg = v; cone.checked = false; })),
        el('label', { className: 'row' }, [cone, ` no cone (cutoff ${noCone})`]),
        numberControl('c', 'spot exponent', get('exponent'), { min: 0, max: 128, step: 1 }, (v) => edit(() => { l.exponent = v; })));
      cone.addEventListener('change', () => { edit(() => { l.cutoff_deg = cone.checked ? noCone : 45; }); buildLightControls(); });
    }
  }

  function buildRuleControls() {
    const L = state.scene.lighting || (state.scene.lighting = {});
    $('profile').value = L.profile || defaults.lighting.profile;
    for (const s of document.querySelectorAll('[data-rule]')) {
      const v = L[s.dataset.rule];
      s.value = v === undefined ? '' : String(v);
    }
    const box = $('global-ambient');
    box.textContent = '';
    // Left out, it is the profile's: the library's rules in force say which.
    const inForce = JSON.parse(lab.rules()) || {};
    box.append(colorControl('I_a,global', 'global ambient', L.global_ambient !== undefined ? L.global_ambient : inForce.global_ambient, 1,
                            (c) => edit(() => { L.global_ambient = c; })));
  }

  function updateRulesInForce() {
    const o = JSON.parse(lab.rules());
    if (!o) return;
    setText($('rules-in-force'), `In force: specular ${o.specular}, Fresnel ${o.fresnel}, viewer ${o.viewer}, ` +
      `spot on ambient ${o.spot_on_ambient ? 'yes' : 'no'}, strict cone edge ${o.strict_cone_edge ? 'yes' : 'no'}, ` +
      `two-sided ${o.two_sided ? 'yes' : 'no'}, clamp ${o.clamp ? 'yes' : 'no'}.`);
  }

  function buildControls() {
    buildRuleControls();
    buildMaterialControls();
    buildLightControls();
    for (const r of document.querySelectorAll('input[name=shading]')) r.checked = r.value === (state.scene.shading || defaults.shading);
  }

  function installStaticControls() {
    $('view').addEventListener('change', () => {
      state.lastEditAt = 0;
      rememberForUndo();
      state.view = $('view').value;
      $('wipe-label').hidden = state.view !== 'wipe';
      $('diff-label').hidden = state.view !== 'difference';
      state.committedSnapshot = snapshot();
      probeAgainInView();
      scheduleRender();
    });
    $('wipe').addEventListener('input', () => { state.wipe = Number($('wipe').value); scheduleRender(); });
    $('diff-scale').addEventListener('input', () => {
      state.diffScale = Number($('diff-scale').value);
      $('diff-scale-out').textContent = state.diffScale;
      scheduleRender();
    });
    for (const r of document.querySelectorAll('input[name=shading]'))
      r.addEventListener('change', () => edit(() => { state.scene.shading = r.value; }));
    $('size').addEventListener('change', () => {
      const [w, h] = $('size').value.split('x').map(Number);
      state.width = w; state.height = h;
      try { commit(); } catch (e) { /* shown */ }
    });
    $('samples').addEventListener('change', () => edit(() => {
      const n = Number($('samples').value);
      state.scene.image = state.scene.image || {};
      if (n > 0) state.scene.image.samples = n; else delete state.scene.image.samples;
    }));
    $('drag-small').addEventListener('change', () => { state.dragSmall = $('drag-small').checked; });
    $('wireframe').addEventListener('change', () => { state.wireframe = $('wireframe').checked; scheduleRender(); });
    $('profile').addEventListener('change', () => edit(() => { state.scene.lighting.profile = $('profile').value; }));
    for (const s of document.querySelectorAll('[data-rule]'))
      s.addEventListener('change', () => edit(() => {
        const L = state.scene.lighting;
        if (s.value === '') delete L[s.dataset.rule];
        else L[s.dataset.rule] = s.value === 'true' ? true : s.value === 'false' ? false : s.value;
      }));
    $('material-choice').addEventListener('change', () => { state.material = Number($('material-choice').value); buildMaterialControls(); });
    $('curve-light').addEventListener('change', drawCurves);
    $('tessellation').addEventListener('input', () => edit(() => {
      const n = Number($('tessellation').value);
      state.scene.objects[Number($('tessellation').dataset.object)].segments = n;
      $('tessellation-out').textContent = n;
    }));
    $('undo').addEventListener('click', undo);
    $('reset').addEventListener('click', () => { if (state.opened) { state.lastEditAt = 0; rememberForUndo(); restore(state.opened); } });
    $('make-link').addEventListener('click', () => {
      const link = linkOf(linkState());
      history.replaceState(null, '', link);
      $('link').value = link;
      $('link').hidden = false;
      $('link').select();
    });
    $('light-choice').addEventListener('change', () => { state.light = Number($('light-choice').value); buildLightControls(); });
    $('add-light').addEventListener('click', () => {
      const lights = state.scene.lights;  // the library refuses more than its limit, and says so
      const l = { type: 'point', diffuse: [0.8, 0.8, 0.8], specular: [1, 1, 1] };
      setLightType(l, 'point');
      lights.push(l);
      const on = state.lightOn.concat([true]);
      try { commit(state.scene, on); } catch (e) { lights.pop(); }
      state.light = lights.length - 1;
      buildLightControls();
    });
    $('remove-light').addEventListener('click', () => {
      const i = state.light;
      const lights = state.scene.lights.slice();
      lights.splice(i, 1);
      const on = state.lightOn.slice();
      on.splice(i, 1);
      // The light's marker goes with it; the others keep their lights.
      const owners = state.lampOwners || [];
      const objects = (state.scene.objects || []).filter((_, k) => owners[k] !== i);
      const keptOwners = owners.filter((o) => o !== i).map((o) => (o > i ? o - 1 : o));
      const scene = Object.assign(clone(state.scene), { lights, objects });
      const before = state.lampOwners;
      state.lampOwners = keptOwners;
      try { commit(scene, on); } catch (e) { state.lampOwners = before; }
      state.light = Math.max(0, i - 1);
      buildLightControls();
    });
    $('scene-choice').addEventListener('change', () => {
      const v = $('scene-choice').value;
      try { setSceneObject(v === 'builtin' ? builtinScene() : primitiveScene(v)); } catch (e) { return; /* shown */ }
      // The weak spot's sphere has a tessellation slider: Gouraud's miss shrinks as it grows.
      const sphere = v === 'gouraud-test' ? 1 : -1;
      $('tessellation-label').hidden = sphere < 0;
      if (sphere >= 0) {
        $('tessellation').dataset.object = sphere;
        $('tessellation').value = state.scene.objects[sphere].segments;
        $('tessellation-out').textContent = $('tessellation').value;
      }
      // The probe, and the Material controls, start on what the image's centre shows (in the
      // Fresnel scene, on the floor's grazing reflection).
      renderNow();
      probeCanvasPixel(state.width >> 1, Math.round(state.height * (v === 'fresnel' ? 0.8 : 0.55)));
    });
    $('save-scene').addEventListener('click', () => {
      const blob = new Blob([savedSceneText()], { type: 'application/json' });
      const a = el('a', { href: URL.createObjectURL(blob), download: 'phong-lab-scene.json' });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(a.href), 1000);
    });
    $('scene-file').addEventListener('change', async () => {
      const f = $('scene-file').files[0];
      if (f) await openSceneFile(f);
      $('scene-file').value = '';
    });
    $('model-file').addEventListener('change', async () => {
      await openModelFiles([...$('model-file').files]);
      $('model-file').value = '';
    });
    const drop = $('viewer');
    drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('dropping'); });
    drop.addEventListener('dragleave', () => drop.classList.remove('dropping'));
    drop.addEventListener('drop', async (e) => {
      e.preventDefault();
      drop.classList.remove('dropping');
      const files = [...e.dataTransfer.files];
      const scene = files.find((f) => /\.json$/i.test(f.name));
      if (scene) {
        // The images its materials' diffuse_map name may come with it: added to those opened
        // before (by name), so a scene the library refuses leaves the one drawn as it was.
        const problems = await addImages(files);
        if (await openSceneFile(scene) && problems.length) showWarnings(problems.concat(warningsShown()));
      } else {
        await openModelFiles(files);
      }
    });
  }

  function savedSceneText() { return JSON.stringify(sceneForLibrary(), null, 2) + '\n'; }

  // ---------------------------------------------------------------- files
  async function openSceneFile(file) {
    const text = await file.text();
    // The library reads the text first, so a syntax error is reported as the command line does.
    try {
      unwrap(lab.setScene(text, file.name));
    } catch (e) {
      showError(e.message);
      if (state.committed) unwrap(lab.setScene(JSON.stringify(sceneForLibrary()), state.sceneName));
      return false;
    }
    try { setSceneObject(JSON.parse(text), file.name); } catch (e) { return false; }
    setStatus(`Opened ${file.name}.`);
    return true;
  }

  // Images for texture maps: the browser decodes them (what it can show, it can decode) to
  // RGBA8 rows, top row first, and hands the bytes to the library, which matches them to the
  // maps by file name and says which maps found no image. Returns the images it could not
  // decode, as warnings.
  const imagePattern = /\.(png|jpe?g|gif|webp|bmp)$/i;
  async function decodeImage(file) {
    // No colour-space conversion and no premultiplication: the file's own 8-bit values, as the
    // command line's decoders give them (a canvas keeps premultiplied pixels, exact where
    // alpha is 255).
    const bitmap = await createImageBitmap(file, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(bitmap, 0, 0);
    bitmap.close();
    return ctx.getImageData(0, 0, canvas.width, canvas.height);
  }
  async function addImages(files) {
    const problems = [];
    for (const f of files.filter((f) => imagePattern.test(f.name))) {
      let image;
      try {
        image = await decodeImage(f);
      } catch (e) {
        problems.push(`${f.name}: the browser could not decode this image (${e.message})`);
        continue;
      }
      try { unwrap(lab.addImage(f.name, image.width, image.height, image.data)); } catch (e) { problems.push(e.message); }
    }
    return problems;
  }

  // Model files go into the module's file system (/models), where scene files' "mesh" paths
  // are read; a model, its MTL and the images its maps name are opened together. A model
  // replaces the images of the one before; images opened alone are added to them, for the
  // model drawn.
  async function openModelFiles(files) {
    const models = files.filter((f) => /\.(obj|ply|stl|gltf|glb)$/i.test(f.name));
    const images = files.filter((f) => imagePattern.test(f.name));
    if (!models.length && images.length && state.committed) {
      const problems = await addImages(images);
      try { commit(); } catch (e) { return false; }
      const warnings = problems.concat(warningsShown());
      showWarnings(warnings);
      setStatus(`Opened ${images.length} image(s)${warnings.length ? `, with ${warnings.length} warning(s), listed below` : ''}.`);
      return true;
    }
    if (!models.length) { showError('Open an .obj (with its .mtl and images), .ply, .stl, .gltf (with its .bin and images) or .glb file.'); return false; }
    const dir = module.modelDir();
    for (const f of files.filter((f) => !imagePattern.test(f.name))) {
      const name = f.name.replace(/[\/\\]/g, '_');
      module.FS.writeFile(dir + '/' + name, new Uint8Array(await f.arrayBuffer()));
    }
    lab.forgetWorld();
    const model = models[0].name.replace(/[\/\\]/g, '_');
    let scene;
    try {
      scene = JSON.parse(unwrap(lab.sceneForModel(model, state.width, state.height)));
    } catch (e) {
      showError(e.message);
      return false;
    }
    // Only a model that loads replaces the images (the scene drawn keeps its own otherwise).
    lab.clearImages();
    const problems = await addImages(images);
    try { setSceneObject(scene, model); } catch (e) { return false; }
    const warnings = problems.concat(warningsShown());
    showWarnings(warnings);
    setStatus(`Opened ${model}${warnings.length ? `, with ${warnings.length} warning(s), listed below` : ''}.`);
    return true;
  }
  function warningsShown() { return [...$('warnings').children].map((li) => li.textContent); }

  // ---------------------------------------------------------------- window.phongLab
  let resolveReady, rejectReady;
  const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });

  const api = {
    ready,
    setScene(object) { setSceneObject(object); return api.scene(); },
    scene() { return sceneForLibrary(); },
    savedSceneText,
    link: () => linkOf(linkState()),
    undo,
    render({ width, height, shading } = {}) {
      // The library's check and message, as the command line's and Python's; nothing changes
      // when it refuses.
      unwrap(lab.check(JSON.stringify({ width, height, shading })));
      if (width !== undefined) state.width = width;
      if (height !== undefined) state.height = height;
      const previous = state.scene.shading;
      if (shading !== undefined) state.scene.shading = shading;
      try { commit(); } catch (e) { state.scene.shading = previous; throw e; }
      for (const r of document.querySelectorAll('input[name=shading]')) r.checked = r.value === (state.scene.shading || defaults.shading);
      const f = renderNow();
      return { width: f.width, height: f.height, rgba: new Uint8ClampedArray(f.colorPixels) };
    },
    explain(x, y) {
      if (!state.lastFrame || state.lastFrame.small) renderNow();
      return unwrap(lab.explain(x, y, ''));
    },
    // `phong explain`'s text form of a pixel of the last frame.
    explainText(x, y) {
      if (!state.lastFrame || state.lastFrame.small) renderNow();
      return unwrap(lab.explainText(x, y, ''));
    },
    // The curves of each light at a pixel of the last frame, the probe's values marked.
    curves(x, y) {
      if (!state.lastFrame || state.lastFrame.small) renderNow();
      return unwrap(lab.curves(x, y, ''));
    },
    // World points to pixels of the last frame, with the scene's camera (null: behind the eye).
    project: (points) => unwrap(lab.project(JSON.stringify(points))),
    lerp: (x1, x2, alpha) => unwrap(module.lerp(JSON.stringify(x1), JSON.stringify(x2), alpha)),
    inverseLerp: (x1, x2, u) => unwrap(module.inverseLerp(JSON.stringify(x1), JSON.stringify(x2), JSON.stringify(u))),
    barycentric: (a, b, c, p) => unwrap(module.barycentric(JSON.stringify(a), JSON.stringify(b), JSON.stringify(c), JSON.stringify(p))),
    openModelFiles, openSceneFile,
    // Renders `frames` frames while orbiting, as a drag does, and returns what they took.
    measureFrameRate({ frames = 60, small = false } = {}) {
      const times = [], sceneTimes = [], libraryTimes = [];
      for (let i = 0; i < frames; ++i) {
        const t0 = performance.now();
        orbit(0.01, 0);
        const t1 = performance.now();
        renderNow({ small });
        const t2 = performance.now();
        times.push(t2 - t0);
        sceneTimes.push(t1 - t0);
        const s = state.lastFrame.stats;
        libraryTimes.push(1000 * (s.seconds_vertices + s.seconds_setup + s.seconds_raster));
      }
      const median = (v) => v.slice().sort((a, b) => a - b)[v.length >> 1];
      const total = times.reduce((a, b) => a + b, 0);
      return { frames, fps: 1000 * frames / total, median_ms: median(times), median_scene_ms: median(sceneTimes),
               median_renderer_ms: median(libraryTimes), width: state.lastFrame.width, height: state.lastFrame.height,
               samples: small ? 1 : (state.scene.image && state.scene.image.samples) || 1 };
    },
  };
  window.phongLab = api;

  // The browser compiles the module's code fast first, then again, optimised, for the functions
  // that run hot. Frames drawn before "ready" (each shading, small, then the frame itself) make
  // the renderer's functions hot, so the first frames after it run at full speed.
  const kWarmUpFrames = { small: 6, full: 2 };
  function warmUp() {
    const modes = ['phong', 'gouraud', 'flat'];
    for (let i = 0; i < kWarmUpFrames.small; ++i)
      unwrap(lab.render(JSON.stringify({ width: 320, height: 180, shading: modes[i % 3], samples: 1 }), 'image', 1, ''));
    const own = { width: state.width, height: state.height, shading: state.scene.shading || defaults.shading };
    for (let i = 0; i < kWarmUpFrames.full; ++i) unwrap(lab.render(JSON.stringify(own), 'image', 1, ''));
  }

  async function start() {
    try {
      module = await createPhongModule();
      defaults = JSON.parse(module.sceneDefaults());
      lab = new module.Lab();
      module.FS.mkdirTree(module.modelDir());
      installStaticControls();
      installPointer();
      window.PhongFigures.install(api);
      setSceneObject(builtinScene(), '<built-in scene>');
      // A link's state over the default scene: its scene, lights and view.
      let linked = null;
      if (location.hash.startsWith('#lab=')) {
        try {
          linked = snapshotOfLink(location.hash);
          restore(linked);
          state.wireframe = $('wireframe').checked = !!linked.wireframe;
          state.vectorsOff = new Set(linked.vectorsOff || []);
        } catch (e) { linked = null; showError('The link does not hold a state the page can show: ' + e.message); }
        state.undo = [];
      }
      warmUp();
      renderNow();
      if (linked && linked.probe) {
        probeCanvasPixel(linked.probe[0], linked.probe[1]);
        if ([...$('curve-light').options].some((o) => o.value === linked.curveLight)) { $('curve-light').value = linked.curveLight; drawCurves(); }
      } else if (!linked || linked.probe === undefined) {
        probeCanvasPixel(Math.round(state.width * 0.52), Math.round(state.height * 0.6));  // an example
      }
      setStatus('Ready. Drag to orbit, shift-drag to pan, wheel to zoom, click a pixel to explain it.');
      api.readyAt = performance.now();  // ms from the start of the page's navigation
      resolveReady(api);
    } catch (e) {
      showError('The library failed to load: ' + e.message);
      rejectReady(e);
    }
  }
  start();
})();
