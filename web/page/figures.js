// The notes' interpolation section as figures: points to drag, and every number from the
// library's lerp, inverse lerp and barycentric functions (through window.phongLab). The figure
// draws; it computes nothing but where to put what the library answered.
'use strict';

window.PhongFigures = (() => {
  const NS = 'http://www.w3.org/2000/svg';
  const svgEl = (tag, attrs = {}) => {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const fmt = (v) => Array.isArray(v) ? '(' + v.map(fmt).join(', ') + ')' : String(+Number(v).toPrecision(6));
  // Figure coordinates are the notes' (y up); SVG's y runs down.
  const sx = (p) => p[0], sy = (p) => -p[1];

  // A figure: an SVG with a grid, draggable named points (mouse, touch, arrow keys), and a
  // redraw called with the points whenever one moves.
  function figure(svg, points, redraw) {
    const vb = svg.viewBox.baseVal;
    const grid = svgEl('g', { class: 'grid' });
    for (let x = Math.ceil(vb.x); x <= vb.x + vb.width; ++x) grid.append(svgEl('line', { x1: x, y1: vb.y, x2: x, y2: vb.y + vb.height }));
    for (let y = Math.ceil(vb.y); y <= vb.y + vb.height; ++y) grid.append(svgEl('line', { x1: vb.x, y1: y, x2: vb.x + vb.width, y2: y }));
    grid.append(svgEl('line', { class: 'axis', x1: vb.x, y1: 0, x2: vb.x + vb.width, y2: 0 }));
    grid.append(svgEl('line', { class: 'axis', x1: 0, y1: vb.y, x2: 0, y2: vb.y + vb.height }));
    svg.append(grid);
    const layer = svgEl('g');
    svg.append(layer);
    const handles = {};
    const update = () => {
      for (const [name, h] of Object.entries(handles)) {
        h.circle.setAttribute('cx', sx(points[name]));
        h.circle.setAttribute('cy', sy(points[name]));
        h.label.setAttribute('x', sx(points[name]) + 0.12);
        h.label.setAttribute('y', sy(points[name]) - 0.12);
        h.circle.setAttribute('aria-label', `${name} at ${fmt(points[name])}; arrow keys move it`);
      }
      redraw(layer, points);
    };
    for (const name of Object.keys(points)) {
      const circle = svgEl('circle', { r: 0.13, class: 'handle', tabindex: 0, role: 'slider', 'data-point': name });
      const label = svgEl('text', { class: 'handle-label' });
      label.textContent = name;
      svg.append(circle, label);
      handles[name] = { circle, label };
      circle.addEventListener('pointerdown', (e) => {
        circle.setPointerCapture(e.pointerId);
        const move = (ev) => {
          const m = svg.getScreenCTM().inverse();
          const pt = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(m);
          points[name] = [Math.round(pt.x * 20) / 20, Math.round(-pt.y * 20) / 20];
          update();
        };
        const up = () => { circle.removeEventListener('pointermove', move); circle.removeEventListener('pointerup', up); };
        circle.addEventListener('pointermove', move);
        circle.addEventListener('pointerup', up);
      });
      circle.addEventListener('keydown', (e) => {
        const d = { ArrowLeft: [-0.1, 0], ArrowRight: [0.1, 0], ArrowUp: [0, 0.1], ArrowDown: [0, -0.1] }[e.key];
        if (!d) return;
        e.preventDefault();
        const p = points[name];
        points[name] = [Math.round((p[0] + d[0]) * 100) / 100, Math.round((p[1] + d[1]) * 100) / 100];
        update();
      });
    }
    return { points, update };
  }

  function line(layer, a, b, cls) { layer.append(svgEl('line', { x1: sx(a), y1: sy(a), x2: sx(b), y2: sy(b), class: cls })); }
  function dot(layer, p, cls, r = 0.09) { layer.append(svgEl('circle', { cx: sx(p), cy: sy(p), r, class: cls })); }
  // The line through a and b, long enough to leave the figure.
  function fullLine(layer, a, b, cls) {
    const d = [b[0] - a[0], b[1] - a[1]];
    line(layer, [a[0] - 20 * d[0], a[1] - 20 * d[1]], [b[0] + 20 * d[0], b[1] + 20 * d[1]], cls);
  }
  function readout(out, rows) {
    out.textContent = '';
    for (const [k, v, cls] of rows) {
      const row = document.createElement('div');
      if (cls) row.className = cls;
      row.textContent = `${k} = ${v}`;
      out.append(row);
    }
  }

  function install(lab) {
    // Lerp and extrapolation.
    const alpha = document.getElementById('lerp-alpha');
    const lerpOut = document.getElementById('lerp-out');
    const lerpFig = figure(document.querySelector('#fig-lerp svg'), { x1: [1, 0], x2: [4, 1] }, (layer, p) => {
      layer.textContent = '';
      const a = Number(alpha.value);
      fullLine(layer, p.x1, p.x2, 'extended');
      line(layer, p.x1, p.x2, 'segment');
      try {
        const r = lab.lerp(p.x1, p.x2, a);
        const outside = a < 0 || a > 1;
        dot(layer, r.point, outside ? 'result outside' : 'result');
        readout(lerpOut, [['x₁', fmt(p.x1)], ['x₂', fmt(p.x2)], ['α', fmt(a)],
          ['x(α)', fmt(r.point), 'answer'], [outside ? 'extrapolation' : 'interpolation', outside ? 'α outside [0, 1]' : 'α in [0, 1]']]);
      } catch (e) { readout(lerpOut, [['error', e.message]]); }
    });
    alpha.addEventListener('input', lerpFig.update);

    // Inverse lerp with its closest point.
    const invOut = document.getElementById('inverse-out');
    const invFig = figure(document.querySelector('#fig-inverse svg'), { x1: [1, 0], x2: [4, 1], u: [2, 1 / 3] }, (layer, p) => {
      layer.textContent = '';
      fullLine(layer, p.x1, p.x2, 'extended');
      line(layer, p.x1, p.x2, 'segment');
      try {
        const r = lab.inverseLerp(p.x1, p.x2, p.u);
        line(layer, p.u, r.closest, 'perpendicular');
        dot(layer, r.closest, 'result');
        const rows = [['x₁', fmt(p.x1)], ['x₂', fmt(p.x2)], ['u', fmt(p.u)], ['α', fmt(r.alpha), 'answer'],
          ['closest point', fmt(r.closest), 'answer'], ['distance', fmt(r.distance)]];
        if (r.degenerate) rows.push(['degenerate', r.degenerate, 'warning']);
        readout(invOut, rows);
      } catch (e) { readout(invOut, [['error', e.message]]); }
    });

    // Barycentric coordinates and the colour they interpolate.
    const baryOut = document.getElementById('bary-out');
    const colours = { a: [1, 0.15, 0.1], b: [0.1, 0.85, 0.2], c: [0.15, 0.3, 1] };
    const css = (c) => `rgb(${c.map((x) => Math.round(255 * Math.max(0, Math.min(1, x)))).join(',')})`;
    // Gouraud on one triangle: each small triangle of a subdivision is filled with the colour at
    // its centroid, the vertex colours weighted by the library's coordinates of that point.
    const kSubdivisions = 12;
    const gouraud = (coords) => [0, 1, 2].map((i) => coords[0] * colours.a[i] + coords[1] * colours.b[i] + coords[2] * colours.c[i]);
    const fill = (node, colour) => { node.style.fill = css(colour); return node; };
    function shadedTriangle(layer, p) {
      const n = kSubdivisions;
      const at = (i, j) => [0, 1].map((k) => p.a[k] + (i / n) * (p.b[k] - p.a[k]) + (j / n) * (p.c[k] - p.a[k]));
      const g = svgEl('g', { class: 'gouraud-triangle' });
      const piece = (q) => {
        const centroid = [0, 1].map((k) => (q[0][k] + q[1][k] + q[2][k]) / 3);
        const coords = lab.barycentric(p.a, p.b, p.c, centroid).coords;
        // A hair's outline of the same colour hides the seams between the pieces.
        const t = svgEl('polygon', { points: q.map((v) => `${sx(v)},${sy(v)}`).join(' '), class: 'piece' });
        t.style.stroke = css(gouraud(coords));
        g.append(fill(t, gouraud(coords)));
      };
      for (let i = 0; i < n; ++i)
        for (let j = 0; i + j < n; ++j) {
          piece([at(i, j), at(i + 1, j), at(i, j + 1)]);
          if (i + j + 1 < n) piece([at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
      layer.append(g);
    }
    const baryFig = figure(document.querySelector('#fig-bary svg'), { a: [0, 0], b: [4, 0], c: [0, 3], p: [1, 1] }, (layer, p) => {
      layer.textContent = '';
      try { shadedTriangle(layer, p); } catch (e) { /* a degenerate triangle: its outline only */ }
      layer.append(svgEl('polygon', { points: [p.a, p.b, p.c].map((q) => `${sx(q)},${sy(q)}`).join(' '), class: 'triangle' }));
      for (const k of ['a', 'b', 'c']) { dot(layer, p[k], 'vertex', 0.2); fill(layer.lastChild, colours[k]); }
      try {
        const r = lab.barycentric(p.a, p.b, p.c, p.p);
        const [al, be, ga] = r.coords;
        const colour = gouraud(r.coords);
        dot(layer, p.p, 'result swatch', 0.22);
        fill(layer.lastChild, colour);
        layer.lastChild.id = 'bary-swatch';
        const rows = [['α (of a)', fmt(al), 'answer'], ['β (of b)', fmt(be), 'answer'], ['γ (of c)', fmt(ga), 'answer'],
          ['α + β + γ', fmt(al + be + ga)], ['p', r.inside ? 'inside' : 'outside', r.inside ? 'answer' : 'warning'],
          ['α a + β b + γ c', fmt(r.point)], ['colour α c_a + β c_b + γ c_c', fmt(colour.map((x) => Math.round(x * 1000) / 1000))]];
        if (r.degenerate) rows.push(['degenerate', r.degenerate, 'warning']);
        readout(baryOut, rows);
      } catch (e) { readout(baryOut, [['error', e.message]]); }
    });

    const presets = {
      lerp: () => { lerpFig.points.x1 = [1, 0]; lerpFig.points.x2 = [4, 1]; alpha.value = 1 / 3; lerpFig.update(); },
      'inverse-third': () => { Object.assign(invFig.points, { x1: [1, 0], x2: [4, 1], u: [2, 1 / 3] }); invFig.update(); },
      'inverse-origin': () => { Object.assign(invFig.points, { x1: [1, 0], x2: [4, 1], u: [0, 0] }); invFig.update(); },
      bary: () => { Object.assign(baryFig.points, { a: [0, 0], b: [4, 0], c: [0, 3], p: [1, 1] }); baryFig.update(); },
    };
    for (const b of document.querySelectorAll('[data-preset]')) b.addEventListener('click', presets[b.dataset.preset]);
    lerpFig.update(); invFig.update(); baryFig.update();
  }

  return { install };
})();
