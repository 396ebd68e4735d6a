// sailtrim design explorer: small SVG charts drawn in the page (no library).
// `Charts.line` draws x–y line charts with nice ticks, a legend and optional
// limit lines; `Charts.attitude` draws three orthographic views of the sail
// at its trim attitude. Both draw at the container's pixel width, so text
// keeps its size on any window, and redraw when the container is resized.
"use strict";

const Charts = (() => {
  const NS = "http://www.w3.org/2000/svg";
  const MINUS = "\u2212";

  function el(tag, attrs, parent) {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v !== undefined && v !== null) e.setAttribute(k, String(v));
    }
    if (parent) parent.appendChild(e);
    return e;
  }

  function text(parent, x, y, s, attrs) {
    const t = el("text", Object.assign({ x, y }, attrs || {}), parent);
    t.textContent = s;
    return t;
  }

  /** A 1-2-5 step giving about `target` intervals over `span`. */
  function niceStep(span, target) {
    const raw = span / Math.max(1, target);
    const mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const f = raw / mag;
    const m = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    return m * mag;
  }

  /** Rounded axis limits and tick values that contain [min, max]. */
  function ticks(min, max, target) {
    if (!isFinite(min) || !isFinite(max)) { min = 0; max = 1; }
    if (min === max) {
      const d = min === 0 ? 1 : Math.abs(min) * 0.1;
      min -= d; max += d;
    }
    const step = niceStep(max - min, target);
    const lo = Math.floor(min / step + 1e-9) * step;
    const hi = Math.ceil(max / step - 1e-9) * step;
    const values = [];
    for (let v = lo; v <= hi + step * 1e-6; v += step) values.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return { min: lo, max: hi, step, values };
  }

  /** A tick label with as many decimals as the step needs. */
  function fmtTick(v, step) {
    const decimals = Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
    let s = Math.abs(v).toFixed(decimals);
    if (Math.abs(v) >= 10000 && decimals === 0) s = s.replace(/\B(?=(\d{3})+(?!\d))/g, "\u202f");
    return (v < 0 && Number(s.replace(/\u202f/g, "")) !== 0 ? MINUS : "") + s;
  }

  // Redraw a chart when its container changes width.
  const drawn = new WeakMap();
  const observer = typeof ResizeObserver === "function"
    ? new ResizeObserver((entries) => {
      for (const entry of entries) {
        if (!entry.target.isConnected) { observer.unobserve(entry.target); continue; }
        const d = drawn.get(entry.target);
        if (d && Math.abs(entry.target.clientWidth - d.width) > 2) d.redraw();
      }
    })
    : null;

  function mount(container, draw) {
    const redraw = () => {
      const width = Math.max(160, container.clientWidth || 320);
      container.replaceChildren();
      draw(width);
      drawn.set(container, { width, redraw });
    };
    if (observer && !drawn.has(container)) observer.observe(container);
    redraw();
  }

  /**
   * An x–y chart. spec: {height, x: {label, min, max, zero}, y: {...},
   * series: [{name, cls, points: [[x, y]], line, markers, failed: [x]}],
   * limits: [{y, label}], legend, empty, desc}.
   */
  function line(container, spec) {
    mount(container, (width) => drawLine(container, spec, width));
  }

  function extent(values, axis) {
    let lo = Infinity, hi = -Infinity;
    for (const v of values) { if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }
    if (axis.zero) { lo = Math.min(lo, 0); hi = Math.max(hi, 0); }
    if (axis.min !== undefined) lo = axis.min;
    if (axis.max !== undefined) hi = axis.max;
    if (lo === Infinity) { lo = 0; hi = 1; }
    return [lo, hi];
  }

  function drawLine(container, spec, width) {
    const height = spec.height || 220;
    const series = spec.series || [];
    const xs = [], ys = [];
    for (const s of series) {
      for (const [x, y] of s.points) { xs.push(x); ys.push(y); }
      for (const x of s.failed || []) xs.push(x);
    }
    for (const l of spec.limits || []) if (l.show !== false) ys.push(l.y);
    const [x0, x1] = extent(xs, spec.x || {});
    const [y0, y1] = extent(ys, spec.y || {});
    const xt = ticks(x0, x1, Math.max(2, Math.round(width / 85)));
    const yt = ticks(y0, y1, Math.max(2, Math.round(height / 48)));
    const yLabels = yt.values.map((v) => fmtTick(v, yt.step));
    const legendH = spec.legend && series.length > 0 ? 18 : 0;
    const m = {
      l: 14 + 6.4 * Math.max(...yLabels.map((s) => s.length)) + (spec.y && spec.y.label ? 14 : 0),
      r: 10,
      t: 8 + legendH,
      b: 20 + (spec.x && spec.x.label ? 16 : 0),
    };
    const pw = Math.max(40, width - m.l - m.r);
    const ph = Math.max(40, height - m.t - m.b);
    const sx = (v) => m.l + ((v - xt.min) / (xt.max - xt.min)) * pw;
    const sy = (v) => m.t + ph - ((v - yt.min) / (yt.max - yt.min)) * ph;

    const svg = el("svg", {
      class: "ch", width, height, viewBox: `0 0 ${width} ${height}`, role: "img",
      "aria-label": spec.desc || "chart",
    }, container);
    if (spec.desc) el("title", {}, svg).textContent = spec.desc;

    const g = el("g", {}, svg);
    yt.values.forEach((v, i) => {
      const y = sy(v);
      el("line", { class: "gridline", x1: m.l, x2: m.l + pw, y1: y, y2: y }, g);
      text(g, m.l - 6, y + 3.5, yLabels[i], { "text-anchor": "end" });
    });
    xt.values.forEach((v) => {
      const x = sx(v);
      el("line", { class: "gridline", x1: x, x2: x, y1: m.t, y2: m.t + ph }, g);
      text(g, x, m.t + ph + 14, fmtTick(v, xt.step), { "text-anchor": "middle" });
    });
    if (yt.min < 0 && yt.max > 0) el("line", { class: "zero", x1: m.l, x2: m.l + pw, y1: sy(0), y2: sy(0) }, g);
    if (xt.min < 0 && xt.max > 0) el("line", { class: "zero", x1: sx(0), x2: sx(0), y1: m.t, y2: m.t + ph }, g);
    el("line", { class: "axisline", x1: m.l, x2: m.l + pw, y1: m.t + ph, y2: m.t + ph }, g);
    el("line", { class: "axisline", x1: m.l, x2: m.l, y1: m.t, y2: m.t + ph }, g);
    if (spec.x && spec.x.label) text(g, m.l + pw / 2, height - 4, spec.x.label, { class: "axis-label", "text-anchor": "middle" });
    if (spec.y && spec.y.label) {
      text(g, 0, 0, spec.y.label, {
        class: "axis-label", "text-anchor": "middle",
        transform: `translate(11 ${m.t + ph / 2}) rotate(-90)`,
      });
    }

    for (const l of spec.limits || []) {
      if (l.show === false || l.y < yt.min || l.y > yt.max) continue;
      el("line", { class: "limit", x1: m.l, x2: m.l + pw, y1: sy(l.y), y2: sy(l.y) }, g);
      if (l.label) text(g, m.l + pw - 2, sy(l.y) - 3, l.label, { class: "limit-label", "text-anchor": "end" });
    }

    const clipId = "clip" + Math.random().toString(36).slice(2);
    const clip = el("clipPath", { id: clipId }, el("defs", {}, svg));
    el("rect", { x: m.l - 4, y: m.t - 4, width: pw + 8, height: ph + 8 }, clip);
    const plot = el("g", { "clip-path": `url(#${clipId})` }, svg);
    let any = false;
    series.forEach((s, i) => {
      const cls = s.cls || `c${(i % 6) + 1}`;
      const pts = s.points.filter(([x, y]) => isFinite(x) && isFinite(y));
      if (pts.length) any = true;
      if (s.line !== false && pts.length > 1) {
        const d = pts.map(([x, y], k) => `${k ? "L" : "M"}${sx(x).toFixed(1)} ${sy(y).toFixed(1)}`).join("");
        el("path", { class: `series ${cls}`, d, "stroke-dasharray": s.dash }, plot);
      }
      if (s.markers) {
        for (const [x, y] of pts) {
          el("circle", { class: `pt ${cls}`, cx: sx(x).toFixed(1), cy: sy(y).toFixed(1), r: s.r || 3.6, "data-x": x, "data-y": y }, plot);
        }
      }
      for (const x of s.failed || []) {
        if (isFinite(x)) any = true;
        el("circle", { class: `pt failed ${cls}`, cx: sx(x).toFixed(1), cy: (m.t + ph - 5).toFixed(1), r: 3.6, "data-x": x }, plot);
      }
      for (const mk of s.marks || []) {
        el("circle", { class: `${mk.cls || "tp"}`, cx: sx(mk.x), cy: sy(mk.y), r: mk.r || 4 }, plot);
        if (mk.label) {
          // Beside the mark, on the side with room.
          const left = sx(mk.x) > m.l + pw * 0.55;
          text(plot, sx(mk.x) + (left ? -8 : 8), sy(mk.y) + (mk.dy || 4), mk.label, { class: "hint", "text-anchor": left ? "end" : "start" });
        }
      }
    });
    if (!any && spec.empty) {
      text(svg, m.l + pw / 2, m.t + ph / 2, spec.empty, { class: "empty", "text-anchor": "middle" });
    }

    if (legendH) {
      const lg = el("g", { class: "legend" }, svg);
      let x = m.l;
      series.forEach((s, i) => {
        if (!s.name) return;
        const cls = s.cls || `c${(i % 6) + 1}`;
        el("line", { class: `series ${cls}`, x1: x, x2: x + 16, y1: 9, y2: 9, "stroke-dasharray": s.dash }, lg);
        if (s.markers) el("circle", { class: `pt ${cls}`, cx: x + 8, cy: 9, r: 3 }, lg);
        text(lg, x + 21, 13, s.name);
        x += 21 + 6.4 * s.name.length + 14;
      });
    }
  }

  // ---- the attitude sketch ----

  /** O-frame coordinates of a geometry-axes point relative to the tether point. */
  function toO(p, tp, R) {
    // G → F is a half-turn about the normal; then W[c]F and O[c]W.
    const f = [-(p[0] - tp[0]), -(p[1] - tp[1]), p[2] - tp[2]];
    return [
      R[0][0] * f[0] + R[0][1] * f[1] + R[0][2] * f[2],
      R[1][0] * f[0] + R[1][1] * f[1] + R[1][2] * f[2],
      R[2][0] * f[0] + R[2][1] * f[1] + R[2][2] * f[2],
    ];
  }

  function mul(a, b) {
    return a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));
  }
  const rx = (a) => [[1, 0, 0], [0, Math.cos(a), -Math.sin(a)], [0, Math.sin(a), Math.cos(a)]];
  const ry = (a) => [[Math.cos(a), 0, Math.sin(a)], [0, 1, 0], [-Math.sin(a), 0, Math.cos(a)]];
  const rz = (a) => [[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [0, 0, 1]];

  /** O[c]F = Ry(ψ)·Rz(θz)·Ry(θy)·Rx(θx) (frames.rs), angles in degrees. */
  function attitudeMatrix(thetaX, thetaY, thetaZ, psi) {
    const d = Math.PI / 180;
    return mul(ry(psi * d), mul(rz(thetaZ * d), mul(ry(thetaY * d), rx(thetaX * d))));
  }

  /**
   * Front, side and top views of the sail at its attitude. spec: {outlines:
   * [{cls, pts: [[x, y, z]]}] in geometry axes, tetherPoint, cm, theta: [x, y, z]
   * and psi in degrees, tetherDir: O-frame direction from the tether point to
   * the balloon, desc}.
   */
  function attitude(container, spec) {
    mount(container, (width) => drawAttitude(container, spec, width));
  }

  function arrow(parent, x1, y1, x2, y2, cls) {
    el("line", { class: cls || "arrow", x1, y1, x2, y2 }, parent);
    const a = Math.atan2(y2 - y1, x2 - x1), L = 6, W = 3.2;
    const p = [
      [x2, y2],
      [x2 - L * Math.cos(a) + W * Math.sin(a), y2 - L * Math.sin(a) - W * Math.cos(a)],
      [x2 - L * Math.cos(a) - W * Math.sin(a), y2 - L * Math.sin(a) + W * Math.cos(a)],
    ];
    el("path", { class: (cls || "arrow") === "arrow" ? "arrowhead" : cls + "head", d: `M${p[0]}L${p[1]}L${p[2]}Z` }, parent);
  }

  function drawAttitude(container, spec, width) {
    const R = attitudeMatrix(spec.theta[0], spec.theta[1], spec.theta[2], spec.psi || 0);
    const tp = spec.tetherPoint;
    const shapes = spec.outlines.map((o) => ({ cls: o.cls, pts: o.pts.map((p) => toO(p, tp, R)) }));
    const cm = spec.cm ? toO(spec.cm, tp, R) : null;
    const all = shapes.flatMap((s) => s.pts).concat(cm ? [cm] : [], [[0, 0, 0]]);
    // Screen axes of each view (h right, v up), in the O frame (x downwind, y up, z right of the wind).
    const front = { title: "Front", hint: "looking downwind", h: (p) => p[2], v: (p) => p[1], dir: "right of wind \u2192", vertical: true };
    const side = { title: "Side", hint: "seen from the right of the wind", h: (p) => p[0], v: (p) => p[1], dir: "downwind \u2192", vertical: true };
    const top = { title: "Top", hint: "seen from above", h: (p) => p[0], v: (p) => -p[2], dir: "downwind \u2192", wind: true };
    const views = [front, side, top];
    const range = (f) => { const v = all.map(f); return [Math.min(...v), Math.max(...v)]; };
    for (const view of views) { view.hr = range(view.h); view.vr = range(view.v); }

    // One scale for every view, so that lengths compare between them.
    const pad = 16, gap = 10, titleH = 30, maxTall = 200;
    const span = (r) => Math.max(r[1] - r[0], 0.3);
    const frontW = Math.round(width * 0.34);
    const sideW = width - frontW - gap;
    const tallM = Math.max(span(front.vr), span(side.vr));
    const scale = Math.min(
      (frontW - 2 * pad) / span(front.hr),
      (sideW - 2 * pad) / span(side.hr),
      (width - 2 * pad - 90) / span(top.hr),
      maxTall / tallM,
    );
    const tallPx = Math.round(tallM * scale + 2 * pad + 10);
    const topPx = Math.round(Math.max(span(top.vr) * scale + 2 * pad, 56));
    const height = titleH + tallPx + gap + titleH + topPx + 2;
    const svg = el("svg", {
      class: "ch", width, height, viewBox: `0 0 ${width} ${height}`, role: "img",
      "aria-label": spec.desc || "attitude of the sail",
    }, container);
    if (spec.desc) el("title", {}, svg).textContent = spec.desc;
    const boxes = [
      { view: front, x: 0, y: titleH, w: frontW, h: tallPx },
      { view: side, x: frontW + gap, y: titleH, w: sideW, h: tallPx },
      { view: top, x: 0, y: titleH + tallPx + gap + titleH, w: width, h: topPx },
    ];
    for (const b of boxes) {
      const v = b.view;
      el("rect", { class: "view-frame", x: b.x + 0.5, y: b.y + 0.5, width: b.w - 1, height: b.h - 1, rx: 5 }, svg);
      text(svg, b.x + 2, b.y - 17, v.title, { class: "view-title" });
      text(svg, b.x + 2, b.y - 5, v.hint, { class: "hint" });
      text(svg, b.x + b.w - 6, b.y + b.h - 6, v.dir, { class: "hint", "text-anchor": "end" });
      const cx = b.x + b.w / 2 - ((v.hr[0] + v.hr[1]) / 2) * scale;
      const cy = b.y + b.h / 2 + ((v.vr[0] + v.vr[1]) / 2) * scale - (v.vertical ? 5 : 0);
      const X = (p) => cx + v.h(p) * scale;
      const Y = (p) => cy - v.v(p) * scale;
      const clipId = "clip" + Math.random().toString(36).slice(2);
      el("rect", { x: b.x, y: b.y, width: b.w, height: b.h }, el("clipPath", { id: clipId }, el("defs", {}, svg)));
      const g = el("g", { "clip-path": `url(#${clipId})` }, svg);
      const o = [0, 0, 0];
      if (v.vertical) el("line", { class: "vertical", x1: X(o), x2: X(o), y1: b.y, y2: b.y + b.h }, g);
      if (spec.tetherDir) {
        const d = spec.tetherDir, L = 1000;
        el("line", { class: "tether", x1: X(o), y1: Y(o), x2: X([d[0] * L, d[1] * L, d[2] * L]), y2: Y([d[0] * L, d[1] * L, d[2] * L]) }, g);
      }
      for (const s of shapes) {
        const d = s.pts.map((p, k) => `${k ? "L" : "M"}${X(p).toFixed(1)} ${Y(p).toFixed(1)}`).join("") + "Z";
        el("path", { class: s.cls, d }, g);
      }
      if (cm) el("circle", { class: "cm", cx: X(cm), cy: Y(cm), r: 3 }, g);
      el("circle", { class: "tp", cx: X(o), cy: Y(o), r: 3.5 }, g);
      if (v.wind) {
        // The air's velocity relative to the sail: −x of the wind frame, O[c]W = Ry(ψ).
        const psi = ((spec.psi || 0) * Math.PI) / 180;
        const w = [-Math.cos(psi), 0, Math.sin(psi)];
        // Drawn in the title row, right-aligned, so it never covers the sail.
        const L = 34, ax = b.x + b.w - 4 - L * Math.max(0, w[0]), ay = b.y - 9;
        arrow(svg, ax, ay, ax + w[0] * L, ay + w[2] * L);
        text(svg, b.x + b.w - L - 12, ay + 3.5, "relative wind", { class: "hint", "text-anchor": "end" });
      }
    }
  }

  return { line, attitude, ticks, fmtTick, attitudeMatrix };
})();
