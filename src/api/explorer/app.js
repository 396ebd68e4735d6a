// sailtrim design explorer: the candidate editor, the analysis and the sweep.
//
// The page keeps one analysis request (`state.request`, the JSON that
// `POST /v1/analyze` takes). The form edits it field by field through JSON
// pointers (each input carries `data-pointer`), the JSON tab edits it whole,
// and the service's RFC 9457 problems point back at the inputs by the same
// pointers. Nothing is validated here beyond "is this a number": the service
// is the one authority on what a valid candidate is.
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const MINUS = "\u2212";
  const THIN = "\u202f";

  // ---------------------------------------------------------------- pointers

  function tokens(p) {
    if (p === "") return [];
    return p.slice(1).split("/").map((t) => t.replace(/~1/g, "/").replace(/~0/g, "~"));
  }
  function ptrGet(obj, p) {
    let o = obj;
    for (const t of tokens(p)) {
      if (o === null || typeof o !== "object") return undefined;
      o = o[t];
    }
    return o;
  }
  function ptrSet(obj, p, v) {
    const ts = tokens(p);
    let o = obj;
    ts.slice(0, -1).forEach((t, i) => {
      if (o[t] === null || typeof o[t] !== "object") o[t] = /^\d+$/.test(ts[i + 1]) ? [] : {};
      o = o[t];
    });
    o[ts[ts.length - 1]] = v;
  }
  function ptrDel(obj, p) {
    const ts = tokens(p);
    if (!ts.length) return;
    const parentP = ts.slice(0, -1).map((t) => "/" + esc(t)).join("");
    const parent = ptrGet(obj, parentP);
    if (!parent || typeof parent !== "object" || Array.isArray(parent)) return;
    delete parent[ts[ts.length - 1]];
    // A profile polar without its cd0 goes whole (cd0 is its one required field).
    if (ts[ts.length - 2] === "profile_polar" && Object.keys(parent).length === 0) ptrDel(obj, parentP);
  }
  function esc(t) { return String(t).replace(/~/g, "~0").replace(/\//g, "~1"); }
  function parentPtr(p) { return p.slice(0, p.lastIndexOf("/")); }
  const clone = (v) => JSON.parse(JSON.stringify(v));

  // -------------------------------------------------------------- formatting

  const SUPERSCRIPT = { "-": "\u207b", 0: "\u2070", 1: "\u00b9", 2: "\u00b2", 3: "\u00b3", 4: "\u2074", 5: "\u2075", 6: "\u2076", 7: "\u2077", 8: "\u2078", 9: "\u2079" };

  function group(s) {
    const [i, f] = s.split(".");
    const gi = i.length > 4 ? i.replace(/\B(?=(\d{3})+(?!\d))/g, THIN) : i;
    return f === undefined ? gi : `${gi}.${f}`;
  }

  /**
   * A number for reading: `sig` significant digits (default 4) or `dec`
   * fixed decimals; thin-space digit groups from 10 000; a true minus sign;
   * very small or large values as a × 10ⁿ.
   */
  function fmt(x, o = {}) {
    if (x === null || x === undefined || typeof x !== "number" || !isFinite(x)) return "\u2014";
    const ax = Math.abs(x);
    let s;
    if (o.dec !== undefined) {
      s = group(ax.toFixed(o.dec));
    } else {
      const sig = o.sig || 4;
      if (ax !== 0 && (ax < 1e-3 || ax >= 1e9 || o.exp)) {
        const [m, e] = ax.toExponential(Math.max(0, sig - 1)).split("e");
        const exp = String(Number(e)).split("").map((c) => SUPERSCRIPT[c]).join("");
        s = `${m} \u00d7 10${exp}`;
      } else if (ax >= Math.pow(10, sig)) {
        s = group(String(Number(ax.toPrecision(sig))));
      } else {
        s = group(ax === 0 ? "0" : ax.toPrecision(sig));
      }
    }
    const zero = /^[0.\s]*$/.test(s.replace(THIN, ""));
    return (x < 0 && !zero ? MINUS : "") + s;
  }

  /** Fills `node` with a number and its unit. */
  function setQ(node, x, unit, o) {
    if (typeof node === "string") node = $(node);
    node.replaceChildren();
    node.classList.add("q");
    const n = document.createElement("span");
    n.className = "num";
    n.textContent = fmt(x, o);
    node.appendChild(n);
    if (unit) {
      const u = document.createElement("span");
      u.className = /^[\u00b0\u2032]/.test(unit) ? "unit deg" : "unit";
      u.textContent = unit;
      node.appendChild(u);
    }
    node.title = isFinite(x) ? `${x} ${unit || ""}`.trim() : "";
    return node;
  }

  function qNode(x, unit, o) { return setQ(document.createElement("span"), x, unit, o); }

  function h(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null || v === false) continue;
      if (k === "class") e.className = v;
      else if (k === "text") e.textContent = v;
      else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v === true ? "" : String(v));
    }
    for (const c of children.flat()) {
      if (c === null || c === undefined || c === false) continue;
      e.appendChild(typeof c === "string" ? document.createTextNode(c) : c);
    }
    return e;
  }

  const COMPASS = ["north", "north-east", "east", "south-east", "south", "south-west", "west", "north-west"];
  function compass(east, north) {
    const bearing = ((Math.atan2(east, north) * 180) / Math.PI + 360) % 360;
    return COMPASS[Math.round(bearing / 45) % 8];
  }

  function toast(message) {
    const t = $("toast");
    t.textContent = message;
    t.hidden = false;
    clearTimeout(toast.timer);
    toast.timer = setTimeout(() => { t.hidden = true; }, 3200);
  }

  // --------------------------------------------------------------------- API

  const sleep = (ms, signal) => new Promise((resolve, reject) => {
    const timer = setTimeout(resolve, ms);
    if (signal) signal.addEventListener("abort", () => { clearTimeout(timer); reject(new DOMException("aborted", "AbortError")); }, { once: true });
  });

  /** Seconds to wait from a Retry-After header (seconds or an HTTP date). */
  function retryAfterSeconds(value) {
    if (!value) return 1;
    const n = Number(value);
    const s = isFinite(n) ? n : (Date.parse(value) - Date.now()) / 1000;
    return Math.min(30, Math.max(0.5, isFinite(s) ? s : 1));
  }

  /** fetch, retrying a 503 after its Retry-After (up to 5 times). */
  async function api(path, { method = "GET", body, accept = "application/json", signal, onWait } = {}) {
    const headers = { accept };
    if (body !== undefined) headers["content-type"] = "application/json";
    for (let attempt = 1; ; attempt++) {
      const res = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body), signal });
      if (res.status !== 503 || attempt > 5) return res;
      const wait = retryAfterSeconds(res.headers.get("retry-after"));
      if (onWait) onWait(wait, attempt);
      await res.body?.cancel();
      await sleep(wait * 1000, signal);
    }
  }

  async function problemOf(res) {
    let p = null;
    try { p = await res.json(); } catch (_) { /* not JSON */ }
    if (!p || typeof p !== "object") p = { title: `HTTP ${res.status}`, detail: res.statusText, status: res.status };
    return p;
  }

  // ------------------------------------------------------------------- state

  const state = {
    reference: null,
    request: null,
    sent: null, // the request of the result shown
    result: null,
    windForm: "en", // "en": east/north rows; "sd": speed and direction
    editTab: "form",
    resultTab: "analysis",
    analyzing: null,
    sweep: { results: [], axes: [], running: null, total: 0, y: "cross_wind_drift_mps" },
  };

  // -------------------------------------------------------------- form spec

  const NUM = "num", INT = "int", TEXT = "text";
  const WING = "/sail/geometry/parametric/wing";
  const TAIL = "/sail/geometry/parametric/tail";

  const SAIL_FIELDS = [
    { p: "/sail/mass_kg", label: "Sail mass", unit: "kg" },
    { p: "/sail/cl_max", label: "CL max", unit: "\u2013" },
    { p: "/sail/center_of_mass_m", label: "Centre of mass", unit: "m", vec: true, wide: true },
    { p: "/sail/tether_point_m", label: "Tether point", unit: "m", vec: true, wide: true },
    { p: "/sail/section_cl_max", label: "Section cl max", unit: "\u2013" },
    { p: "/sail/elevator_limit_deg", label: "Elevator limit", unit: "\u00b1\u00b0" },
  ];
  const WING_FIELDS = [
    { p: `${WING}/span_m`, label: "Span", unit: "m" },
    { p: `${WING}/root_chord_m`, label: "Root chord", unit: "m" },
    { p: `${WING}/tip_chord_m`, label: "Tip chord", unit: "m" },
    { p: `${WING}/quarter_chord_sweep_deg`, label: "Sweep of \u00bc chord", unit: "\u00b0", optional: true, placeholder: "0" },
    { p: `${WING}/tip_twist_deg`, label: "Tip twist", unit: "\u00b0", optional: true, placeholder: "0" },
    { p: `${WING}/naca`, label: "NACA camber", unit: "4 digits", type: TEXT, optional: true, placeholder: "flat plate" },
    { p: `${WING}/profile_polar/cd0`, label: "Profile cd\u2080", unit: "\u2013", optional: true, placeholder: "none" },
    { p: `${WING}/profile_polar/cd2`, label: "Profile cd\u2082 (\u00d7cl\u00b2)", unit: "\u2013", optional: true, placeholder: "0" },
    { p: `${WING}/chordwise_panels`, label: "Chordwise panels", unit: "", type: INT, optional: true, placeholder: "12" },
    { p: `${WING}/spanwise_panels`, label: "Spanwise panels", unit: "", type: INT, optional: true, placeholder: "40" },
  ];
  const TAIL_FIELDS = [
    { p: `${TAIL}/span_m`, label: "Span", unit: "m" },
    { p: `${TAIL}/chord_m`, label: "Chord", unit: "m" },
    { p: `${TAIL}/arm_m`, label: "Arm (root LE to tail LE)", unit: "m" },
    { p: `${TAIL}/spanwise_center_m`, label: "Spanwise centre", unit: "m", optional: true, placeholder: "mid-span" },
    { p: `${TAIL}/elevator_chord_fraction`, label: "Elevator chord fraction", unit: "\u2013", optional: true, placeholder: "0.35" },
    { p: `${TAIL}/normal_offset_m`, label: "Normal offset", unit: "m", optional: true, placeholder: "0" },
    { p: `${TAIL}/naca`, label: "NACA camber", unit: "4 digits", type: TEXT, optional: true, placeholder: "flat plate" },
    { p: `${TAIL}/profile_polar/cd0`, label: "Profile cd\u2080", unit: "\u2013", optional: true, placeholder: "none" },
    { p: `${TAIL}/chordwise_panels`, label: "Chordwise panels", unit: "", type: INT, optional: true, placeholder: "8" },
    { p: `${TAIL}/spanwise_panels`, label: "Spanwise panels", unit: "", type: INT, optional: true, placeholder: "16" },
  ];
  const TETHER_FIELDS = [
    { p: "/tether/length_m", label: "Length", unit: "m" },
    { p: "/tether/linear_density_kg_m", label: "Linear density", unit: "kg/m", optional: true, placeholder: "0 (massless)" },
    { p: "/tether/diameter_m", label: "Diameter", unit: "m", optional: true, placeholder: "0 (no drag)" },
    { p: "/tether/normal_drag_coefficient", label: "Cross-flow drag coeff.", unit: "\u2013", optional: true, placeholder: "1.2" },
    { p: "/tether/tangential_drag_coefficient", label: "Friction coeff.", unit: "\u2013", optional: true, placeholder: "0.02" },
    { p: "/tether/steps", label: "Integration steps", unit: "", type: INT, optional: true, placeholder: "default" },
  ];
  const BALLOON_FIELDS = {
    float_altitude_m: { p: "/balloon/float_altitude_m", label: "Float altitude", unit: "m" },
    mass_kg: { p: "/balloon/mass_kg", label: "Balloon mass", unit: "kg" },
    radius_m: { p: "/balloon/radius_m", label: "Radius", unit: "m" },
    volume_m3: { p: "/balloon/volume_m3", label: "Volume", unit: "m\u00b3" },
    drag: { p: "/balloon/drag_coefficient", label: "Drag coefficient", unit: "\u2013", optional: true, placeholder: "0.47" },
  };
  const CONTROL_MODES = [
    ["cl", "Lift coefficient CL", "\u2013", "CL"],
    ["alpha", "Angle of attack \u03b1", "\u00b0", "\u03b1"],
    ["elevator", "Elevator \u03b4e", "\u00b0", "\u03b4e"],
    ["max_cross_wind_drift", "Best setting: most cross-wind drift", "", "best setting"],
  ];
  const VEC_AXES = ["x aft", "y span", "z normal"];

  /** Every numeric field the sweep may vary, with its label and unit. */
  function sweepableFields() {
    const mode = CONTROL_MODES.find(([k]) => k === ptrGet(state.request, "/control/mode"));
    const out = mode && mode[0] !== "max_cross_wind_drift" ? [{ p: "/control/value", label: `Control: ${mode[1].replace(/^./, (c) => c.toLowerCase())}`, unit: mode[2] }] : [];
    const add = (group, list) => {
      for (const f of list) {
        if (f.type === TEXT || f.vec) continue;
        if (ptrGet(state.request, parentPtr(f.p)) === undefined) continue;
        out.push({ p: f.p, label: `${group}: ${f.label}`, unit: f.unit, int: f.type === INT });
      }
    };
    add("Sail", SAIL_FIELDS);
    for (const [i, axis] of VEC_AXES.entries()) {
      out.push({ p: `/sail/center_of_mass_m/${i}`, label: `Sail: centre of mass ${axis}`, unit: "m" });
      out.push({ p: `/sail/tether_point_m/${i}`, label: `Sail: tether point ${axis}`, unit: "m" });
    }
    add("Wing", WING_FIELDS);
    add("Tail", TAIL_FIELDS);
    add("Balloon", Object.values(BALLOON_FIELDS).filter((f) => f.optional || ptrGet(state.request, f.p) !== undefined));
    add("Tether", TETHER_FIELDS);
    return out;
  }

  function controlUnit() {
    const mode = ptrGet(state.request, "/control/mode");
    const m = CONTROL_MODES.find(([k]) => k === mode);
    return m ? m[2] : "";
  }

  // ------------------------------------------------------------- form build

  const idOf = (p) => "f" + p.replace(/[^A-Za-z0-9]+/g, "-");

  function parseNumber(raw) {
    const s = raw.trim().replace(/\u2212/g, "-");
    if (s === "") return { empty: true };
    const v = Number(s);
    return isFinite(v) && /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s) ? { value: v } : { bad: true };
  }

  function inputFor(f, id, pointer, describe) {
    const value = ptrGet(state.request, pointer);
    const input = h("input", {
      type: "text", id, "data-pointer": pointer, "data-kind": f.type || NUM,
      inputmode: f.type === TEXT ? "text" : f.type === INT ? "numeric" : "decimal",
      spellcheck: "false", placeholder: f.placeholder, "aria-describedby": describe,
      value: value === undefined || value === null ? "" : typeof value === "number" ? String(Number(value.toPrecision(10))) : String(value),
    });
    input.addEventListener("input", () => onInput(input, f));
    return input;
  }

  function onInput(input, f) {
    const p = input.dataset.pointer;
    clearFieldError(input);
    if ((f.type || NUM) === TEXT) {
      const s = input.value.trim();
      if (s === "" && f.optional) ptrDel(state.request, p);
      else ptrSet(state.request, p, s);
    } else {
      const r = parseNumber(input.value);
      if (r.empty && f.inArray) {
        input.dataset.bad = "1";
        markField(input, "enter a number");
        return;
      } else if (r.empty) {
        // A required field left empty is sent without it: the service says what is missing.
        ptrDel(state.request, p);
      } else if (r.bad) {
        input.dataset.bad = "1";
        markField(input, "enter a number, e.g. 12.5 or 1e-3");
        return;
      } else {
        ptrSet(state.request, p, r.value);
      }
    }
    delete input.dataset.bad;
    edited();
    if (p.startsWith(WING) || p.startsWith(TAIL)) updateGeometrySummary();
  }

  function field(f) {
    const id = idOf(f.p);
    const unitText = f.unit && f.unit !== "\u2013" ? `, ${f.unit}` : "";
    const label = h("label", { for: id }, f.label, h("span", { class: "sr-only", text: unitText }));
    if (f.vec) {
      const wrap = h("div", { class: "vec", "data-pointer": f.p, role: "group", "aria-labelledby": id + "-label" });
      VEC_AXES.forEach((axis, i) => {
        const input = inputFor({ ...f, type: NUM, inArray: true }, `${id}-${i}`, `${f.p}/${i}`);
        input.setAttribute("aria-label", `${f.label}, ${axis}, ${f.unit}`);
        wrap.appendChild(input);
      });
      wrap.appendChild(h("span", { class: "suffix", "aria-hidden": "true", text: f.unit }));
      return h("div", { class: "field wide", "data-field": f.p },
        h("span", { class: "label", id: id + "-label", text: f.label }),
        wrap,
        h("div", { class: "vec-axes", "aria-hidden": "true" }, VEC_AXES.map((a) => h("span", { text: a })), h("span")));
    }
    const input = inputFor(f, id, f.p);
    const inwrap = h("div", { class: "inwrap" }, input,
      f.unit ? h("span", { class: "suffix", "aria-hidden": "true", text: f.unit }) : null);
    return h("div", { class: "field" + (f.wide ? " wide" : ""), "data-field": f.p }, label, inwrap);
  }

  function select(id, pointer, options, value, onChange, labelText) {
    const s = h("select", { id, "data-pointer": pointer },
      options.map(([v, text]) => h("option", { value: v, selected: v === value, text })));
    s.addEventListener("change", () => { clearFieldError(s); onChange(s.value); });
    return h("div", { class: "field", "data-field": pointer }, h("label", { for: id, text: labelText }), s);
  }

  function groupBox(title, extraLegend, ...content) {
    return h("fieldset", { class: "group" },
      h("legend", {}, h("span", { text: title }), extraLegend || null),
      ...content);
  }

  function renderForm() {
    const form = $("form");
    const focused = document.activeElement && document.activeElement.id;
    form.replaceChildren();
    const r = state.request;

    form.appendChild(groupBox("Sail", null, h("div", { class: "fields" }, SAIL_FIELDS.map(field))));

    // Geometry: the parametric sail in the form; any other geometry in the JSON tab.
    const geometry = ptrGet(r, "/sail/geometry");
    const parametric = geometry && geometry.parametric;
    if (parametric) {
      form.appendChild(groupBox("Wing", h("span", { class: "muted", id: "geom-summary" }),
        h("div", { class: "fields" }, WING_FIELDS.map(field))));
      const tailOn = !!parametric.tail;
      const toggle = h("label", { class: "check" },
        h("input", { type: "checkbox", id: "tail-on", checked: tailOn, onchange: (e) => setTail(e.target.checked) }), "with a tail");
      form.appendChild(groupBox("Tail", toggle,
        tailOn ? h("div", { class: "fields" }, TAIL_FIELDS.map(field)) : h("p", { class: "group-note", text: "No tail: the wing alone (the elevator then needs another control surface)." })));
    } else {
      const what = !geometry ? "no geometry (the derivative model)" : geometry.avl ? `an AVL file (${geometry.avl.split("\n").length} lines)` : "explicit surfaces";
      form.appendChild(groupBox("Geometry", null,
        h("p", { class: "group-note", "data-pointer": "/sail/geometry" }, `The sail is given as ${what}. Edit it in the JSON tab.`),
        h("button", { type: "button", class: "btn small", onclick: useParametric, text: "Use the reference's parametric sail" })));
    }

    // Balloon: mass or float altitude; radius or volume.
    const b = r.balloon || {};
    const buoyancy = b.mass_kg !== undefined ? "mass_kg" : "float_altitude_m";
    const size = b.volume_m3 !== undefined ? "volume_m3" : "radius_m";
    form.appendChild(groupBox("Balloon", null, h("div", { class: "fields" },
      select("balloon-buoyancy", "/balloon", [["float_altitude_m", "floats at an altitude"], ["mass_kg", "has a given mass"]], buoyancy, setBuoyancy, "Balloon mass"),
      field(BALLOON_FIELDS[buoyancy]),
      select("balloon-size", "/balloon/size", [["radius_m", "radius"], ["volume_m3", "volume"]], size, setSize, "Size given as"),
      field(BALLOON_FIELDS[size]),
      field(BALLOON_FIELDS.drag))));

    const cable = (r.tether && (r.tether.linear_density_kg_m > 0 || r.tether.diameter_m > 0));
    form.appendChild(groupBox("Tether", null,
      h("p", { class: "group-note", text: cable ? "A cable with weight and drag (its shape is solved)." : "Straight and massless; give it a density or a diameter to make it a cable." }),
      h("div", { class: "fields" }, TETHER_FIELDS.map(field),
        h("label", { class: "check wide", "data-field": "/tether/compare_massless" },
          h("input", {
            type: "checkbox", id: "f-compare", "data-pointer": "/tether/compare_massless", checked: !!(r.tether && r.tether.compare_massless),
            onchange: (e) => { if (e.target.checked) ptrSet(r, "/tether/compare_massless", true); else ptrDel(r, "/tether/compare_massless"); edited(); },
          }), "also solve with a massless line (the guidance it costs)"))));

    form.appendChild(windGroup());

    // Control.
    const mode = ptrGet(r, "/control/mode");
    const controlFields = [select("control-mode", "/control/mode", CONTROL_MODES.map(([v, t]) => [v, t]), mode, setControlMode, "Mode")];
    if (mode === "max_cross_wind_drift") {
      controlFields.push(select("control-variable", "/control/variable", [["cl", "CL"], ["alpha", "\u03b1"], ["elevator", "elevator"]],
        ptrGet(r, "/control/variable") || "cl", (v) => { ptrSet(r, "/control/variable", v); edited(); }, "Search over"));
    } else {
      controlFields.push(field({ p: "/control/value", label: "Value", unit: controlUnit() }));
    }
    form.appendChild(groupBox("Control", null, h("div", { class: "fields" }, controlFields)));

    updateGeometrySummary();
    if (focused && $(focused)) $(focused).focus();
  }

  function updateGeometrySummary() {
    const s = $("geom-summary");
    const w = ptrGet(state.request, WING);
    if (!s || !w) return;
    const area = 0.5 * (w.root_chord_m + w.tip_chord_m) * w.span_m;
    const ar = (w.span_m * w.span_m) / area;
    s.textContent = isFinite(area) && area > 0 ? `${fmt(area, { sig: 3 })} m\u00b2 \u00b7 AR ${fmt(ar, { sig: 3 })}` : "";
  }

  function setTail(on) {
    const p = ptrGet(state.request, "/sail/geometry/parametric");
    if (on) p.tail = clone(state.lastTail || ptrGet(state.reference, TAIL) || { span_m: 3, chord_m: 0.8, arm_m: 4 });
    else { state.lastTail = p.tail; delete p.tail; }
    edited();
    renderForm();
  }

  function useParametric() {
    state.request.sail.geometry = clone(state.reference.sail.geometry);
    edited();
    renderForm();
  }

  function setBuoyancy(v) {
    const b = state.request.balloon;
    if (v === "mass_kg") {
      delete b.float_altitude_m;
      const m = state.result && state.result.state.balloon_mass_kg;
      b.mass_kg = m ? Number(m.toPrecision(6)) : 1000;
    } else {
      delete b.mass_kg;
      b.float_altitude_m = 35000;
    }
    edited();
    renderForm();
  }

  function setSize(v) {
    const b = state.request.balloon;
    if (v === "volume_m3" && b.radius_m !== undefined) {
      b.volume_m3 = Number(((4 / 3) * Math.PI * Math.pow(b.radius_m, 3)).toPrecision(6));
      delete b.radius_m;
    } else if (v === "radius_m" && b.volume_m3 !== undefined) {
      b.radius_m = Number(Math.cbrt((3 * b.volume_m3) / (4 * Math.PI)).toPrecision(6));
      delete b.volume_m3;
    }
    edited();
    renderForm();
  }

  function setControlMode(mode) {
    const c = state.request.control;
    const old = c.mode;
    c.mode = mode;
    if (mode === "max_cross_wind_drift") {
      delete c.value;
      c.variable = c.variable || "cl";
    } else {
      delete c.variable;
      if (old !== mode || c.value === undefined) {
        const t = state.result && state.result.trim;
        const fromResult = t && { cl: state.result.aero.coefficients.CL, alpha: t.alpha_deg, elevator: t.elevator_deg }[mode];
        c.value = fromResult !== undefined ? Number(fromResult.toFixed(3)) : { cl: 0.8, alpha: 5, elevator: 0 }[mode];
      }
    }
    edited();
    renderForm();
    refreshSweepFields();
  }

  // ------------------------------------------------------------- wind table

  const DEG = Math.PI / 180;
  const tidy = (v) => Number(v.toPrecision(10));
  /** Meteorological: `direction_deg` is where the wind blows from, clockwise from north. */
  function toEastNorth(row) {
    if (row.east_mps !== undefined || row.north_mps !== undefined) return row;
    const s = row.speed_mps, d = row.direction_deg * DEG;
    return { altitude_m: row.altitude_m, east_mps: tidy(-s * Math.sin(d)) + 0, north_mps: tidy(-s * Math.cos(d)) + 0 };
  }
  function toSpeedDirection(row) {
    if (row.speed_mps !== undefined || row.direction_deg !== undefined) return row;
    const e = row.east_mps, n = row.north_mps;
    const speed = Math.hypot(e, n);
    const dir = speed === 0 ? 0 : ((Math.atan2(-e, -n) / DEG) + 360) % 360;
    return { altitude_m: row.altitude_m, speed_mps: tidy(speed), direction_deg: tidy(dir) % 360 };
  }

  function setWindForm(form) {
    state.windForm = form;
    const rows = ptrGet(state.request, "/wind/profile") || [];
    ptrSet(state.request, "/wind/profile", rows.map(form === "en" ? toEastNorth : toSpeedDirection));
    edited();
    renderForm();
  }

  function windGroup() {
    const rows = ptrGet(state.request, "/wind/profile") || [];
    const form = state.windForm;
    const cols = form === "en"
      ? [["altitude_m", "Altitude", "m"], ["east_mps", "East", "m/s"], ["north_mps", "North", "m/s"]]
      : [["altitude_m", "Altitude", "m"], ["speed_mps", "Speed", "m/s"], ["direction_deg", "From", "\u00b0"]];
    const seg = h("span", { class: "seg", role: "group", "aria-label": "Wind given as" },
      h("button", { type: "button", "aria-pressed": String(form === "en"), onclick: () => setWindForm("en"), text: "east / north" }),
      h("button", { type: "button", "aria-pressed": String(form === "sd"), onclick: () => setWindForm("sd"), text: "speed / from" }));
    const table = h("table", { class: "wind", "data-pointer": "/wind/profile" },
      h("caption", { class: "sr-only", text: "Wind table, one row per altitude" }),
      h("thead", {}, h("tr", {}, cols.map(([, l, u]) => h("th", { scope: "col" }, l, " ", h("span", { class: "u", text: u }))), h("th", {}, h("span", { class: "sr-only", text: "Remove" })))),
      h("tbody", {}, rows.map((row, i) => h("tr", { "data-pointer": `/wind/profile/${i}` },
        cols.map(([k, l, u]) => {
          const f = { p: `/wind/profile/${i}/${k}`, type: NUM, inArray: true };
          const input = inputFor(f, idOf(f.p), f.p);
          input.setAttribute("aria-label", `Row ${i + 1} ${l.toLowerCase()}, ${u}`);
          return h("td", { "data-field": f.p }, input);
        }),
        h("td", {}, h("button", {
          type: "button", class: "btn icon", "aria-label": `Remove row ${i + 1}`, title: "Remove this row", text: "\u00d7",
          onclick: () => { rows.splice(i, 1); edited(); renderForm(); },
        }))))));
    const csv = h("textarea", { id: "wind-csv", class: "code", rows: 5, spellcheck: "false", placeholder: "altitude_m,east_mps,north_mps\n20000,10,0\n35000,30,0\n\nor altitude_m,speed_mps,direction_deg" });
    const csvError = h("p", { class: "field-error", id: "wind-csv-error", hidden: true });
    const csvBox = h("div", { class: "csv-box", hidden: true, id: "wind-csv-box" },
      h("label", { for: "wind-csv", class: "hint" }, "Paste CSV (a header names the form; without one, the columns are as shown above):"),
      csv, csvError,
      h("div", { class: "row" },
        h("button", { type: "button", class: "btn small", text: "Replace the table", onclick: () => applyCsv(csv.value, csvError) }),
        h("button", { type: "button", class: "btn small ghost", text: "Cancel", onclick: () => { csvBox.hidden = true; } })));
    return groupBox("Wind", seg,
      h("p", { class: "group-note", text: form === "en" ? "Wind towards the east and north; linear between rows, held outside." : "Speed, and the direction the wind blows from (meteorological: 270\u00b0 is a west wind)." }),
      table,
      h("div", { class: "wind-tools" },
        h("button", { type: "button", class: "btn small", text: "Add a row", onclick: addWindRow }),
        h("button", { type: "button", class: "btn small ghost", text: "Paste CSV\u2026", onclick: () => { csvBox.hidden = false; csv.focus(); } })),
      csvBox);
  }

  function addWindRow() {
    const rows = ptrGet(state.request, "/wind/profile") || [];
    const last = rows[rows.length - 1];
    const row = last ? { ...last, altitude_m: last.altitude_m + 1000 } : (state.windForm === "en" ? { altitude_m: 20000, east_mps: 10, north_mps: 0 } : { altitude_m: 20000, speed_mps: 10, direction_deg: 270 });
    rows.push(row);
    ptrSet(state.request, "/wind/profile", rows);
    edited();
    renderForm();
  }

  /** Rows from CSV text: `altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`. */
  function parseWindCsv(text, form) {
    const lines = text.split(/\r?\n/).map((l) => l.trim()).filter((l) => l && !l.startsWith("#"));
    if (!lines.length) throw new Error("no rows");
    const split = (l) => l.split(/\s*[,;\t]\s*|\s+/).filter((c) => c !== "");
    let cols = form === "en" ? ["altitude_m", "east_mps", "north_mps"] : ["altitude_m", "speed_mps", "direction_deg"];
    const first = split(lines[0]);
    if (first.some((c) => isNaN(Number(c)))) {
      cols = first.map((c) => c.toLowerCase().replace(/^"|"$/g, ""));
      lines.shift();
      const en = ["altitude_m", "east_mps", "north_mps"].every((c) => cols.includes(c));
      const sd = ["altitude_m", "speed_mps", "direction_deg"].every((c) => cols.includes(c));
      if (!en && !sd) throw new Error("the header needs altitude_m with east_mps and north_mps, or with speed_mps and direction_deg");
      form = en ? "en" : "sd";
    }
    const want = form === "en" ? ["altitude_m", "east_mps", "north_mps"] : ["altitude_m", "speed_mps", "direction_deg"];
    const rows = lines.map((l, i) => {
      const cells = split(l);
      const row = {};
      for (const k of want) {
        const j = cols.indexOf(k);
        const v = Number(cells[j]);
        if (j < 0 || cells[j] === undefined || !isFinite(v)) throw new Error(`row ${i + 1}: ${k} is not a number`);
        row[k] = v;
      }
      return row;
    });
    return { form, rows };
  }

  function applyCsv(text, errorNode) {
    try {
      const { form, rows } = parseWindCsv(text, state.windForm);
      state.windForm = form;
      ptrSet(state.request, "/wind/profile", rows);
      edited();
      renderForm();
      toast(`Wind table: ${rows.length} rows`);
    } catch (e) {
      errorNode.textContent = `Could not read the CSV: ${e.message}.`;
      errorNode.hidden = false;
    }
  }

  function detectWindForm() {
    const rows = ptrGet(state.request, "/wind/profile") || [];
    const sd = rows.length && rows.every((r) => r.speed_mps !== undefined);
    state.windForm = sd ? "sd" : "en";
    // A table mixing both forms shows (and then sends) all rows in the first form.
    ptrSet(state.request, "/wind/profile", rows.map(sd ? toSpeedDirection : toEastNorth));
  }

  // ----------------------------------------------------------- field errors

  function cssEscape(s) { return window.CSS && CSS.escape ? CSS.escape(s) : s.replace(/["\\]/g, "\\$&"); }

  function clearFieldError(input) {
    const box = input.closest("[data-field]") || input.parentNode;
    for (const e of box.querySelectorAll(":scope > .field-error.server, :scope > .field-error.local")) e.remove();
    input.removeAttribute("aria-invalid");
    const d = (input.getAttribute("aria-describedby") || "").split(" ").filter((x) => x && !x.startsWith("err-"));
    if (d.length) input.setAttribute("aria-describedby", d.join(" ")); else input.removeAttribute("aria-describedby");
  }

  let errorCount = 0;
  /** Shows `message` beside the input (or group) `target`. */
  function markField(target, message, kind = "local") {
    const box = target.closest("[data-field]") || target.closest("fieldset") || target.parentNode;
    const id = `err-${++errorCount}`;
    const p = h("p", { class: `field-error ${kind}`, id, text: message });
    box.appendChild(p);
    const inputs = target.matches("input, select, textarea") ? [target] : [...target.querySelectorAll("input, select, textarea")];
    for (const i of inputs) {
      i.setAttribute("aria-invalid", "true");
      const d = (i.getAttribute("aria-describedby") || "").split(" ").filter(Boolean);
      d.push(id);
      i.setAttribute("aria-describedby", d.join(" "));
    }
    return p;
  }

  function clearServerErrors(root) {
    for (const e of root.querySelectorAll(".field-error.server")) e.remove();
    for (const i of root.querySelectorAll("[aria-invalid]")) {
      if (!i.dataset.bad) clearFieldError(i);
    }
  }

  /** The element of `root` that shows errors for `pointer`, walking up to a parent. */
  function targetOf(root, pointer, message) {
    const candidates = [];
    const missing = /missing field `([^`]+)`/.exec(message || "");
    if (missing) candidates.push(`${pointer}/${esc(missing[1])}`);
    for (let p = pointer; p !== ""; p = parentPtr(p)) candidates.push(p);
    for (const p of candidates) {
      const e = root.querySelector(`[data-pointer="${cssEscape(p)}"]`);
      if (e && e.offsetParent !== null) return e;
    }
    return null;
  }

  /** Places each field error of a problem; returns those with no place in the form. */
  function placeErrors(errors, { prefix = "", root = $("form") } = {}) {
    const unplaced = [];
    let first = null;
    for (const e of errors) {
      const pointer = prefix && e.pointer.startsWith(prefix) ? e.pointer.slice(prefix.length) : e.pointer;
      const t = state.editTab === "form" || root !== $("form") ? targetOf(root, pointer, e.message) : null;
      if (t) {
        markField(t, e.message, "server");
        first = first || t;
      } else {
        unplaced.push({ pointer, message: e.message });
      }
    }
    if (first) {
      const i = first.matches("input, select") ? first : first.querySelector("input, select");
      if (i) i.scrollIntoView({ block: "nearest" });
    }
    return unplaced;
  }

  // ------------------------------------------------------------- analysis

  function edited() {
    if (state.result) $("result-status").textContent = "Inputs changed since this analysis: press Analyze to update.";
  }

  function busy(text) {
    const b = $("busy");
    b.textContent = text || "";
    b.classList.toggle("on", !!text);
  }

  /** Reads the JSON tab into the request; false (with the error shown) if it is not JSON. */
  function syncFromJson() {
    if (state.editTab !== "json") return true;
    const err = $("json-error");
    try {
      const v = JSON.parse($("json-text").value);
      if (!v || typeof v !== "object" || Array.isArray(v)) throw new Error("the request is a JSON object");
      state.request = v;
      detectWindForm();
      err.hidden = true;
      $("json-text").removeAttribute("aria-invalid");
      return true;
    } catch (e) {
      err.textContent = `Not valid JSON: ${e.message}`;
      err.hidden = false;
      $("json-text").setAttribute("aria-invalid", "true");
      return false;
    }
  }

  function localErrors() {
    const bad = [...$("form").querySelectorAll("input[data-bad]")];
    if (bad.length && state.editTab === "form") { bad[0].focus(); return true; }
    return false;
  }

  async function analyze(event) {
    const fromUser = !!(event && event.isTrusted);
    if (!syncFromJson() || localErrors()) return;
    if (state.analyzing) state.analyzing.abort();
    const ctl = new AbortController();
    state.analyzing = ctl;
    const request = clone(state.request);
    clearServerErrors($("form"));
    $("json-error").hidden = true;
    busy("Analysing\u2026");
    $("analyze").disabled = true;
    const started = performance.now();
    try {
      const res = await api("/v1/analyze", {
        method: "POST", body: request, signal: ctl.signal,
        onWait: (s, n) => busy(`The service is busy: retrying in ${fmt(s, { sig: 2 })} s (attempt ${n + 1})\u2026`),
      });
      if (res.ok) {
        const result = await res.json();
        state.result = result;
        state.sent = request;
        $("problem").hidden = true;
        $("analysis").classList.remove("stale");
        renderResult(result, request, (performance.now() - started) / 1000);
        // On a narrow window the results are below the form: show them.
        if (fromUser && window.matchMedia("(max-width: 860px)").matches) $("tab-analysis").scrollIntoView({ behavior: "smooth" });
      } else {
        showProblem(await problemOf(res));
      }
    } catch (e) {
      if (e.name !== "AbortError") showProblem({ title: "The service could not be reached", detail: String(e.message || e) });
    } finally {
      if (state.analyzing === ctl) {
        state.analyzing = null;
        busy("");
        $("analyze").disabled = false;
      }
    }
  }

  const REASONS = {
    max_iterations: "The solver ran out of iterations before every equation balanced.",
    stalled: "The solver stalled: no step made the equations balance better.",
    diverged: "The solver diverged: the iterates ran away from any balance.",
    slack_tether: "The tether would have to push: the lift asked for is more than a taut tether can balance. Ask for less lift (a lower CL or \u03b1) or make the sail heavier.",
    balloon_cannot_float: "The balloon cannot float with this mass and size in this atmosphere.",
    outside_atmosphere: "An altitude fell outside the standard atmosphere (0\u201386 km).",
    sail_above_balloon: "The sail would fly above the balloon.",
    aerodynamics: "The aerodynamic model failed at the trim being sought.",
    no_relative_wind: "The sail meets no relative wind: the wind is the same at the sail and at the balloon. The sail needs wind shear between the two altitudes.",
    invalid_input: "The input describes no physical problem.",
  };
  const EQUATION_WORDS = {
    sail_force_x: "sail force balance (x)", sail_force_y: "sail force balance (y)", sail_force_z: "sail force balance (z)",
    sail_moment_x: "sail moment balance (x)", sail_moment_y: "sail moment balance (y)", sail_moment_z: "sail moment balance (z)",
    balloon_force_east: "balloon force balance (east)", balloon_force_north: "balloon force balance (north)", balloon_force_up: "balloon force balance (up)",
    tether_geometry: "tether length and direction", control: "the control setting",
  };

  function diagnosticsNodes(d) {
    const out = [];
    if (!d) return out;
    if (REASONS[d.reason]) out.push(h("p", { text: REASONS[d.reason] }));
    const facts = [];
    if (d.iterations !== undefined) facts.push(`${d.iterations} iterations`);
    if (d.residual_norm !== undefined) facts.push(`largest scaled residual ${fmt(d.residual_norm, { sig: 2, exp: true })} (an answer needs \u2264 10\u207b\u2079)`);
    if (d.vertical_pull_n !== undefined) facts.push(`vertical pull on the balloon ${fmt(d.vertical_pull_n)} N`);
    if (facts.length) out.push(h("p", { class: "muted", text: facts.join("; ") + "." }));
    if (d.residuals && typeof d.residuals === "object") {
      const entries = Object.entries(d.residuals).map(([k, v]) => [k, typeof v === "number" ? Math.abs(v) : Infinity]);
      const worst = entries.slice().sort((a, b) => b[1] - a[1]);
      const top = worst.filter(([, v]) => v > 1e-9).slice(0, 3).map(([k]) => EQUATION_WORDS[k] || k);
      if (top.length) out.push(h("p", { text: `Furthest from balance: ${top.join(", ")}.` }));
      const max = Math.max(...entries.map(([, v]) => (isFinite(v) ? v : 0)), 1e-300);
      out.push(h("div", { class: "residuals", role: "table", "aria-label": "Scaled residual of each equation" },
        entries.flatMap(([k, v]) => [
          h("span", { role: "cell", text: EQUATION_WORDS[k] || k }),
          h("span", { role: "cell", class: "q", text: isFinite(v) ? fmt(v, { sig: 2, exp: true }) : "not finite" }),
          h("span", { role: "cell" }, h("span", { class: "bar", "data-w": isFinite(v) ? v / max : 1 })),
        ])));
    }
    return out;
  }

  /** A link that brings the field of `pointer` into view and focuses it. */
  function fieldLink(pointer, text) {
    return h("a", {
      href: "#", text,
      onclick: (ev) => {
        ev.preventDefault();
        if (state.editTab !== "form") { $("tab-form").click(); placeErrors(state.lastErrors || []); }
        const t = targetOf($("form"), pointer, "");
        const i = t && (t.matches("input, select") ? t : t.querySelector("input, select"));
        if (i) { i.scrollIntoView({ block: "center" }); i.focus(); }
      },
    });
  }

  function showProblem(p) {
    const box = $("problem");
    const nodes = [h("h3", { text: p.title || "Error" })];
    if (p.diagnostics) {
      nodes.push(...diagnosticsNodes(p.diagnostics));
      if (p.detail) nodes.push(h("details", {}, h("summary", { text: "The service's message" }), h("p", { class: "muted", text: p.detail })));
    } else if (p.detail) {
      nodes.push(h("p", { text: p.detail }));
    }
    if (Array.isArray(p.errors) && p.errors.length) {
      state.lastErrors = p.errors;
      const unplaced = placeErrors(p.errors);
      nodes.push(h("ul", {}, p.errors.map((e) => {
        const placed = !unplaced.some((u) => u.pointer === e.pointer && u.message === e.message);
        const linkable = placed || state.editTab === "json";
        const where = e.pointer ? (linkable ? fieldLink(e.pointer, e.pointer) : h("code", { text: e.pointer })) : null;
        return h("li", {}, where, where ? ": " : null, e.message);
      })));
      if (unplaced.length < p.errors.length) nodes.push(h("p", { class: "muted", text: "Each message is also shown beside its field." }));
      if (state.editTab === "json") {
        const err = $("json-error");
        err.textContent = p.errors.map((e) => `${e.pointer || "(document)"}: ${e.message}`).join("\n");
        err.hidden = false;
      }
    }
    box.replaceChildren(...nodes);
    for (const bar of box.querySelectorAll(".bar[data-w]")) bar.style.width = `${Math.max(1, 100 * Number(bar.dataset.w))}%`;
    box.hidden = false;
    if (state.result) {
      $("analysis").classList.add("stale");
      $("result-status").textContent = "Showing the last successful analysis, not the current inputs.";
    }
  }

  // -------------------------------------------------------------- results

  function kv(tableId, rows) {
    const t = $(tableId);
    t.replaceChildren(...rows.filter(Boolean).map(([label, value]) =>
      h("tr", {}, h("th", { scope: "row", text: label }), h("td", {}, typeof value === "string" ? document.createTextNode(value) : value))));
  }

  function windWords(en) {
    const speed = Math.hypot(en[0], en[1]);
    if (speed === 0) return "calm";
    const from = ((Math.atan2(-en[0], -en[1]) / DEG) + 360) % 360;
    return `${fmt(speed)} m/s from ${fmt(from, { dec: 0 })}\u00b0`;
  }

  const CONSTRAINT_WORDS = {
    none: "none: the drift peaks inside the limits",
    cl_max: "CL max", section_cl_max: "a section's cl max", elevator_limit: "the elevator limit",
    taut_tether: "a taut tether", control_range: "the end of the control's range",
  };

  function renderResult(r, request, seconds) {
    const g = r.guidance, d = r.drift, t = r.trim, s = r.stability, st = r.state, a = r.aero;
    $("result-status").textContent = `Analysed in ${fmt(seconds, { sig: 2 })} s \u00b7 ${r.solver.converged ? "converged" : "not converged"} in ${r.solver.iterations} iterations \u00b7 residual ${fmt(r.solver.residual_norm, { sig: 2, exp: true })}`;

    setQ("out-guidance-force", g.cross_wind_force_n, "N");
    const windAtBalloon = st.wind_at_balloon_mps;
    const rightOfWind = [windAtBalloon[1], -windAtBalloon[0]]; // O-frame z in east, north
    const sign = Math.sign(g.cross_wind_force_n);
    const towards = sign === 0 || Math.hypot(...windAtBalloon) === 0 ? "" : ` (towards the ${compass(sign * rightOfWind[0], sign * rightOfWind[1])})`;
    $("out-guidance-side").replaceChildren(h("span", { class: "side", id: "out-side", text: g.side }), `${towards}, looking downwind`);

    setQ("out-drift-cross", d.cross_wind_mps, "m/s");
    setQ("out-drift-along", d.along_wind_mps, "m/s");
    $("out-ground").replaceChildren(
      setQ(h("span", { id: "out-ground-east" }), d.ground_velocity_east_mps, "m/s"), " east, ",
      setQ(h("span", { id: "out-ground-north" }), d.ground_velocity_north_mps, "m/s"), " north");

    setQ("out-alpha", t.alpha_deg, "\u00b0", { dec: 2 });
    setQ("out-elevator", t.elevator_deg, "\u00b0", { dec: 2 });
    setQ("out-cl", a.coefficients.CL, "", { sig: 3 });
    const c = request.control;
    let control = "";
    if (r.optimum) {
      const o = r.optimum;
      control = `best ${o.variable === "cl" ? "CL" : o.variable} = ${fmt(o.value, { sig: 4 })}${o.variable === "cl" ? "" : "\u00b0"}, limited by ${CONSTRAINT_WORDS[o.binding_constraint] || o.binding_constraint}`;
    } else if (c && c.mode) {
      const m = CONTROL_MODES.find(([k]) => k === c.mode);
      control = `control: ${m ? m[3] : c.mode} = ${c.value}${m && m[2] === "\u00b0" ? "\u00b0" : ""}`;
    }
    $("out-control").textContent = control;

    setQ("out-margin", s.static_margin, "c\u0304", { dec: 3 });
    setQ("out-margin-cf", s.closed_form_static_margin, "c\u0304", { dec: 3 });
    $("out-stable").replaceChildren(s.stable
      ? h("span", { class: "verdict good", text: "Statically stable in all three axes" })
      : h("span", { class: "verdict bad", text: "Not statically stable in every axis" }));

    const f = r.flags;
    const flags = [
      [f.stall, "CL above CL max (stall)", "CL within CL max"],
      [f.section_stall, "a section's cl above its max", "section cl within its max"],
      [f.elevator_saturated, "elevator at its limit", "elevator within its limit"],
      [f.outside_wind_table, "an altitude outside the wind table", "altitudes inside the wind table"],
      [f.slack_tether, "tether slack", "tether taut"],
    ];
    $("flags").replaceChildren(...flags.map(([on, bad, ok]) => h("li", { class: on ? "on" : "ok", text: on ? bad : ok })));

    kv("tbl-trim", [
      ["Angle of attack \u03b1", qNode(t.alpha_deg, "\u00b0", { dec: 2 })],
      ["Sideslip \u03b2", qNode(t.beta_deg, "\u00b0", { dec: 2 })],
      ["Elevator \u03b4e", qNode(t.elevator_deg, "\u00b0", { dec: 2 })],
      ["Roll of the span \u03b8x", qNode(t.theta_x_deg, "\u00b0", { dec: 2 })],
      ["Chord about the span \u03b8y", qNode(t.theta_y_deg, "\u00b0", { dec: 2 })],
      ["Fore\u2013aft swing \u03b8z", qNode(t.theta_z_deg, "\u00b0", { dec: 2 })],
      ["Relative-wind heading \u03c8", qNode(t.psi_deg, "\u00b0", { dec: 2 })],
    ]);
    kv("tbl-state", [
      ["Balloon altitude", qNode(st.balloon_altitude_m, "m", { dec: 0 })],
      ["Sail altitude (CM)", qNode(st.sail_altitude_m, "m", { dec: 0 })],
      ["Balloon mass", qNode(st.balloon_mass_kg, "kg")],
      ["Dynamic pressure", qNode(st.dynamic_pressure_pa, "Pa")],
      ["Airspeed", qNode(st.airspeed_mps, "m/s")],
      ["Tether tension", qNode(g.tether_tension_n, "N")],
      ["Tether from vertical", qNode(st.tether_inclination_deg, "\u00b0", { dec: 2 })],
      ["Sail offset along / across", h("span", {}, qNode(st.sail_offset_m[0], "m", { sig: 4 }), " / ", qNode(st.sail_offset_m[1], "m", { sig: 4 }))],
      ["Chord Reynolds number", qNode(st.chord_reynolds_number, "", { sig: 3 })],
      ["Mach", qNode(st.mach, "", { sig: 3 })],
      ["Wind at the balloon", windWords(st.wind_at_balloon_mps)],
      ["Wind at the sail", windWords(st.wind_at_sail_mps)],
    ]);
    const co = a.coefficients;
    kv("tbl-aero", [
      ["CL", qNode(co.CL, "", { sig: 4 })],
      ["CD (induced + profile)", qNode(co.CD, "", { sig: 3 })],
      ["CDi, Trefftz plane", qNode(co.CDi, "", { sig: 3 })],
      ["Lift / drag", qNode(co.CL / co.CD, "", { sig: 3 })],
      ["Span efficiency", qNode(a.span_efficiency, "", { sig: 3 })],
      ["Largest section cl", qNode(a.max_section_cl, "", { sig: 3 })],
      ["Cm about the CM", qNode(co.Cm, "", { sig: 3 })],
      a.reference_area_m2 !== undefined ? ["Reference area", qNode(a.reference_area_m2, "m\u00b2", { sig: 4 })] : null,
    ]);
    kv("tbl-stability", [
      ["Static margin (full model)", qNode(s.static_margin, "c\u0304", { dec: 3 })],
      ["Closed form (physics.md \u00a78)", qNode(s.closed_form_static_margin, "c\u0304", { dec: 3 })],
      ["Cm\u03b1, aero + tether", qNode(s.cm_alpha_per_rad, "/rad", { sig: 3 })],
      ["CL\u03b1", qNode(s.cl_alpha_per_rad, "/rad", { sig: 3 })],
      ["Neutral point x", qNode(s.neutral_point_x_m, "m", { sig: 3 })],
      ["Effective pivot x", qNode(s.effective_pivot_x_m, "m", { sig: 3 })],
      ["Lift / mass arm", h("span", {}, qNode(s.lift_arm_m, "m", { sig: 3 }), " / ", qNode(s.mass_arm_m, "m", { sig: 3 }))],
      ["Stiffness eigenvalues", (s.stiffness_eigenvalues || []).map(([re, im]) => fmt(re, { sig: 3 }) + (Math.abs(im) > 0 ? ` ${im < 0 ? MINUS : "+"} ${fmt(Math.abs(im), { sig: 3 })}i` : "")).join(", ") + " N\u00b7m/rad"],
    ]);
    $("sec-tether").hidden = !r.tether;
    if (r.tether) {
      const tt = r.tether;
      kv("tbl-tether", [
        ["Tension at the balloon", qNode(tt.top_tension_magnitude_n, "N")],
        ["Tension at the sail", qNode(tt.bottom_tension_magnitude_n, "N")],
        ["Weight", qNode(tt.weight_n, "N")],
        ["Air force on the line", qNode(tt.drag_n, "N")],
        ["From vertical, top / bottom", h("span", {}, qNode(tt.top_inclination_deg, "\u00b0", { dec: 2 }), " / ", qNode(tt.bottom_inclination_deg, "\u00b0", { dec: 2 }))],
        tt.guidance_lost_n !== undefined && tt.guidance_lost_n !== null ? ["Guidance the line costs", qNode(tt.guidance_lost_n, "N")] : null,
      ]);
    }
    $("sec-optimum").hidden = !r.optimum;
    if (r.optimum) {
      const o = r.optimum;
      kv("tbl-optimum", [
        ["Control searched", o.variable],
        ["Best setting", qNode(o.value, o.variable === "cl" ? "" : "\u00b0", { sig: 4 })],
        ["Limited by", CONSTRAINT_WORDS[o.binding_constraint] || o.binding_constraint],
        ["Solves", String(o.solves)],
      ]);
    }
    kv("tbl-solver", [
      ["Converged", r.solver.converged ? "yes" : "no"],
      ["Reason", r.solver.reason],
      ["Iterations", String(r.solver.iterations)],
      ["Largest scaled residual", fmt(r.solver.residual_norm, { sig: 2, exp: true })],
      ["Continuation steps", String(r.solver.continuation_steps)],
      ["Equation evaluations", String(r.solver.evaluations)],
    ]);

    drawSpanLoading(r, request);
    drawTether(r);
    drawAttitude(r, request);
  }

  // -------------------------------------------------------------- pictures

  function surfaceNames(r, request) {
    if (Array.isArray(r.aero.surfaces)) return r.aero.surfaces;
    const p = ptrGet(request, "/sail/geometry/parametric");
    return p ? ["wing", "tail"] : [];
  }

  function drawSpanLoading(r, request) {
    const strips = r.aero && r.aero.strips;
    const box = $("chart-span");
    const note = $("span-note");
    if (!Array.isArray(strips) || strips.length === 0) {
      box.replaceChildren();
      box.hidden = true;
      note.hidden = false;
      note.textContent = "The span loading is drawn from the strips of the analysis (aero.strips), which this version of the service does not return.";
      return;
    }
    box.hidden = false;
    note.hidden = true;
    const names = surfaceNames(r, request);
    const bySurface = new Map();
    for (const s of strips) {
      if (!bySurface.has(s.surface)) bySurface.set(s.surface, []);
      bySurface.get(s.surface).push(s);
    }
    const series = (key) => [...bySurface.entries()].map(([i, list]) => ({
      name: names[i] || `surface ${i + 1}`,
      cls: `c${(i % 6) + 1}`,
      points: list.slice().sort((a, b) => a.position_m[1] - b.position_m[1]).map((s) => [s.position_m[1], s[key]]),
      markers: list.length <= 12,
    }));
    const top = h("div"), bottom = h("div");
    box.replaceChildren(top, bottom);
    Charts.line(top, {
      height: 150, legend: true, desc: "Span loading c·cl against the spanwise station",
      x: {}, y: { label: "c\u00b7cl, m", zero: true }, series: series("c_cl_m"),
    });
    const sectionMax = ptrGet(request, "/sail/section_cl_max") ?? 1.2;
    Charts.line(bottom, {
      height: 150, desc: "Section lift coefficient against the spanwise station",
      x: { label: "spanwise station y from the root, m" }, y: { label: "cl", zero: true },
      series: series("cl"), limits: [{ y: sectionMax, label: `section cl max ${fmt(sectionMax, { sig: 3 })}` }],
    });
  }

  function drawTether(r) {
    const st = r.state;
    let pts;
    let note = "straight, massless line";
    if (r.tether && Array.isArray(r.tether.shape) && r.tether.shape.length) {
      pts = r.tether.shape.map((p) => [p.altitude_m, p.along_wind_offset_m, p.cross_wind_offset_m]);
      note = "cable with mass and drag";
    } else {
      pts = [[st.tether_point_altitude_m, st.sail_offset_m[0], st.sail_offset_m[1]], [st.balloon_altitude_m, 0, 0]];
    }
    const maxOffset = Math.max(...pts.map((p) => Math.max(Math.abs(p[1]), Math.abs(p[2]))));
    const km = maxOffset >= 2000;
    const k = km ? 1e-3 : 1;
    const unit = km ? "km" : "m";
    const bottom = pts.reduce((a, b) => (a[0] < b[0] ? a : b));
    const topP = pts.reduce((a, b) => (a[0] > b[0] ? a : b));
    const mk = (idx) => [
      { x: topP[idx] * k, y: topP[0] / 1000, cls: "balloon", r: 5, label: "balloon", dy: -5 },
      { x: bottom[idx] * k, y: bottom[0] / 1000, cls: "sail-mark", r: 4.5, label: "sail", dy: 4 },
    ];
    const yr = { label: "altitude, km", min: undefined };
    const common = (idx, label, desc) => ({
      height: 260, desc, x: { label, zero: true }, y: yr,
      series: [{ name: note, cls: "c6", points: pts.map((p) => [p[idx] * k, p[0] / 1000]), marks: mk(idx) }],
    });
    Charts.line($("chart-tether-cross"), common(2, `cross-wind offset, ${unit}`, "Tether: altitude against the cross-wind offset from the balloon"));
    Charts.line($("chart-tether-along"), common(1, `along-wind offset, ${unit}`, "Tether: altitude against the along-wind offset from the balloon"));
  }

  /** Outlines of the surfaces in geometry axes: the parametric sail, else the strips. */
  function outlines(r, request) {
    const p = ptrGet(request, "/sail/geometry/parametric");
    if (p && p.wing) {
      const w = p.wing;
      const sweep = (w.quarter_chord_sweep_deg || 0) * DEG;
      const le = (y, c) => 0.25 * w.root_chord_m + y * Math.tan(sweep) - 0.25 * c;
      const tipLe = le(w.span_m, w.tip_chord_m);
      const out = [{ cls: "wing", pts: [[0, 0, 0], [tipLe, w.span_m, 0], [tipLe + w.tip_chord_m, w.span_m, 0], [w.root_chord_m, 0, 0]] }];
      if (p.tail) {
        const t = p.tail;
        const yc = t.spanwise_center_m ?? w.span_m / 2;
        const z = t.normal_offset_m || 0;
        const f = t.elevator_chord_fraction ?? 0.35;
        const hinge = t.arm_m + (1 - f) * t.chord_m;
        const y0 = yc - t.span_m / 2, y1 = yc + t.span_m / 2;
        out.push({ cls: "tail", pts: [[t.arm_m, y0, z], [t.arm_m, y1, z], [hinge, y1, z], [hinge, y0, z]] });
        // The elevator, deflected: positive puts the trailing edge towards −z.
        const de = (r.trim.elevator_deg || 0) * DEG, dc = f * t.chord_m;
        const te = [hinge + dc * Math.cos(de), z - dc * Math.sin(de)];
        out.push({ cls: "tail", pts: [[hinge, y0, z], [hinge, y1, z], [te[0], y1, te[1]], [te[0], y0, te[1]]] });
      }
      return out;
    }
    const strips = r.aero && r.aero.strips;
    if (!Array.isArray(strips)) return [];
    const by = new Map();
    for (const s of strips) { if (!by.has(s.surface)) by.set(s.surface, []); by.get(s.surface).push(s); }
    return [...by.entries()].map(([i, list]) => {
      const l = list.slice().sort((a, b) => a.position_m[1] - b.position_m[1]);
      const lead = l.map((s) => [s.position_m[0] - 0.25 * s.chord_m, s.position_m[1], s.position_m[2]]);
      const trail = l.map((s) => [s.position_m[0] + 0.75 * s.chord_m, s.position_m[1], s.position_m[2]]).reverse();
      return { cls: i === 0 ? "wing" : "tail", pts: lead.concat(trail) };
    });
  }

  function drawAttitude(r, request) {
    const st = r.state, t = r.trim;
    let dir;
    if (r.tether && Array.isArray(r.tether.bottom_tension_n)) {
      dir = r.tether.bottom_tension_n; // the line's pull on the sail points up the line
    } else {
      dir = [-st.sail_offset_m[0], st.balloon_altitude_m - st.tether_point_altitude_m, -st.sail_offset_m[1]];
    }
    const n = Math.hypot(...dir) || 1;
    const shapes = outlines(r, request);
    const box = $("chart-attitude");
    if (!shapes.length) {
      box.replaceChildren(h("p", { class: "note", text: "No outline to draw for this geometry." }));
      return;
    }
    Charts.attitude(box, {
      outlines: shapes,
      tetherPoint: request.sail.tether_point_m,
      cm: request.sail.center_of_mass_m,
      theta: [t.theta_x_deg, t.theta_y_deg, t.theta_z_deg],
      psi: t.psi_deg,
      tetherDir: dir.map((v) => v / n),
      desc: `The sail at its trim: roll ${fmt(t.theta_x_deg, { dec: 1 })}°, chord ${fmt(t.theta_y_deg, { dec: 1 })}°, swing ${fmt(t.theta_z_deg, { dec: 1 })}°`,
    });
  }

  // ---------------------------------------------------------------- sweep

  const SUMMARY_FIELDS = [
    ["cross_wind_drift_mps", "Cross-wind drift", "m/s"],
    ["cross_wind_force_n", "Guidance (cross-wind force)", "N"],
    ["along_wind_drift_mps", "Along-wind drift", "m/s"],
    ["alpha_deg", "Angle of attack \u03b1", "\u00b0"],
    ["elevator_deg", "Elevator \u03b4e", "\u00b0"],
    ["theta_x_deg", "Roll of the span \u03b8x", "\u00b0"],
    ["tether_tension_n", "Tether tension", "N"],
    ["static_margin", "Static margin", "c\u0304"],
    ["closed_form_static_margin", "Static margin, closed form", "c\u0304"],
    ["max_section_cl", "Largest section cl", ""],
    ["airspeed_mps", "Airspeed", "m/s"],
    ["dynamic_pressure_pa", "Dynamic pressure", "Pa"],
    ["sail_altitude_m", "Sail altitude", "m"],
    ["balloon_altitude_m", "Balloon altitude", "m"],
    ["mass_arm_m", "Mass arm", "m"],
    ["lift_arm_m", "Lift arm", "m"],
  ];

  function refreshSweepFields() {
    const fields = sweepableFields();
    state.sweepFields = fields;
    for (const i of [0, 1]) {
      const s = $(`sw-field-${i}`);
      const keep = s.value;
      s.replaceChildren(...fields.map((f) => h("option", { value: f.p, text: `${f.label}${f.unit && f.unit !== "\u2013" ? `, ${f.unit}` : ""}` })));
      if (fields.some((f) => f.p === keep)) s.value = keep;
      updateSweepUnits(i);
    }
  }

  function fieldInfo(p) { return (state.sweepFields || []).find((f) => f.p === p) || { p, label: p, unit: "" }; }

  function updateSweepUnits(i) {
    const f = fieldInfo($(`sw-field-${i}`).value);
    for (const u of document.querySelectorAll(`[data-unit-of="${i}"]`)) u.textContent = f.unit && f.unit !== "\u2013" ? f.unit : "";
  }

  function defaultRange(i) {
    const p = $(`sw-field-${i}`).value;
    let v = ptrGet(state.request, p);
    let from, to;
    if (p === "/control/value") {
      const mode = ptrGet(state.request, "/control/mode");
      [from, to] = { cl: [0.2, 1.0], alpha: [0, 10], elevator: [-10, 10] }[mode] || [0, 1];
    } else if (typeof v === "number" && v !== 0) {
      [from, to] = [v * 0.5, v * 1.5];
    } else {
      [from, to] = [0, 1];
    }
    const tidyV = (x) => Number(x.toPrecision(4));
    $(`sw-from-${i}`).value = String(tidyV(from));
    $(`sw-to-${i}`).value = String(tidyV(to));
    if (!$(`sw-count-${i}`).value) $(`sw-count-${i}`).value = i === 0 ? "5" : "3";
    updateSweepUnits(i);
  }

  function setupSweep() {
    refreshSweepFields();
    $("sw-field-0").value = "/control/value";
    $("sw-field-1").value = "/sail/mass_kg";
    defaultRange(0);
    defaultRange(1);
    for (const i of [0, 1]) $(`sw-field-${i}`).addEventListener("change", () => defaultRange(i));
    const use1 = () => { $("axis-1-row").hidden = !$("sw-use-1").checked; };
    $("sw-use-1").addEventListener("change", use1);
    use1();
    $("sw-y").replaceChildren(...SUMMARY_FIELDS.map(([k, l, u]) => h("option", { value: k, text: u ? `${l}, ${u}` : l })));
    $("sw-y").addEventListener("change", () => { state.sweep.y = $("sw-y").value; drawSweep(); });
    $("sw-run").addEventListener("click", runSweep);
    $("sw-cancel").addEventListener("click", () => state.sweep.running && state.sweep.running.abort());
    $("sw-csv").addEventListener("click", downloadCsv);
    drawSweep();
  }

  function linspace(a, b, n, int) {
    const out = [];
    for (let k = 0; k < n; k++) {
      const v = n === 1 ? a : a + ((b - a) * k) / (n - 1);
      out.push(int ? Math.round(v) : Number(v.toPrecision(12)));
    }
    return [...new Set(out)];
  }

  /** The sweep request of the form, or null with the errors shown. */
  function sweepRequest() {
    const axes = [];
    let ok = true;
    for (const i of $("sw-use-1").checked ? [0, 1] : [0]) {
      const errNode = $(`sw-error-${i}`);
      errNode.hidden = true;
      const p = $(`sw-field-${i}`).value;
      const from = parseNumber($(`sw-from-${i}`).value), to = parseNumber($(`sw-to-${i}`).value);
      const count = parseNumber($(`sw-count-${i}`).value);
      const problems = [];
      if (from.value === undefined) problems.push("From needs a number");
      if (to.value === undefined) problems.push("To needs a number");
      if (!(count.value >= 1 && Number.isInteger(count.value))) problems.push("Points needs a whole number \u2265 1");
      if (problems.length) { errNode.textContent = problems.join("; ") + "."; errNode.hidden = false; ok = false; continue; }
      axes.push({ ui: i, pointer: p, values: linspace(from.value, to.value, count.value, fieldInfo(p).int) });
    }
    if (axes.length === 2 && axes[0].pointer === axes[1].pointer) {
      $("sw-error-1").textContent = "Choose a field other than the x axis's.";
      $("sw-error-1").hidden = false;
      ok = false;
    }
    if (!ok) return null;
    // The x axis is the grid's last (fastest) axis: neighbouring points then
    // differ in it alone, and along the control they warm-start each other.
    const grid = axes.slice().reverse();
    grid.forEach((a, k) => {
      $(`sw-field-${a.ui}`).setAttribute("data-pointer", `/grid/${k}/pointer`);
      $(`axis-${a.ui}`).setAttribute("data-pointer", `/grid/${k}`);
    });
    return { axes, body: { base: clone(state.request), grid: grid.map(({ pointer, values }) => ({ pointer, values })), output: "summary" } };
  }

  async function runSweep() {
    if (!syncFromJson() || localErrors()) return;
    const sw = state.sweep;
    if (sw.running) sw.running.abort();
    clearServerErrors($("form"));
    clearServerErrors($("sweep-form"));
    $("sw-error").hidden = true;
    const plan = sweepRequest();
    if (!plan) return;
    const ctl = new AbortController();
    sw.running = ctl;
    sw.axes = plan.axes;
    sw.results = [];
    sw.total = plan.axes.reduce((n, a) => n * a.values.length, 1);
    sw.failed = 0;
    sw.started = performance.now();
    $("sw-run").disabled = true;
    $("sw-cancel").disabled = false;
    $("sw-csv").disabled = true;
    progress();
    drawSweep();
    try {
      const res = await api("/v1/sweep", {
        method: "POST", body: plan.body, accept: "application/x-ndjson", signal: ctl.signal,
        onWait: (s) => { $("sw-status").textContent = `The service is busy: retrying in ${fmt(s, { sig: 2 })} s\u2026`; },
      });
      if (!res.ok) {
        sweepProblem(await problemOf(res));
        return;
      }
      const reader = res.body.getReader();
      const decoder = new TextDecoder();
      let buffer = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffer += decoder.decode(value, { stream: true });
        let nl;
        while ((nl = buffer.indexOf("\n")) >= 0) {
          const line = buffer.slice(0, nl).trim();
          buffer = buffer.slice(nl + 1);
          if (line) addSweepPoint(JSON.parse(line));
        }
      }
      if (buffer.trim()) addSweepPoint(JSON.parse(buffer));
      progress(true);
    } catch (e) {
      if (e.name === "AbortError") {
        $("sw-status").textContent = `Cancelled after ${sw.results.length} of ${sw.total} points (the points not started were dropped).`;
      } else {
        $("sw-status").textContent = `The sweep failed: ${e.message || e}`;
      }
    } finally {
      if (sw.running === ctl) {
        sw.running = null;
        $("sw-run").disabled = false;
        $("sw-cancel").disabled = true;
        $("sw-csv").disabled = sw.results.length === 0;
        drawSweep();
      }
    }
  }

  function addSweepPoint(point) {
    const sw = state.sweep;
    sw.results.push(point);
    if (point.error) sw.failed++;
    progress();
    if (!sw.frame) sw.frame = requestAnimationFrame(() => { sw.frame = 0; drawSweep(); });
  }

  function progress(done) {
    const sw = state.sweep;
    const bar = $("sw-progress");
    bar.max = sw.total || 1;
    bar.value = sw.results.length;
    const secs = (performance.now() - sw.started) / 1000;
    const failed = sw.failed ? `, ${sw.failed} without an equilibrium or invalid` : "";
    $("sw-status").textContent = done
      ? `Done: ${sw.results.length} of ${sw.total} points in ${fmt(secs, { sig: 2 })} s${failed}.`
      : `${sw.results.length} of ${sw.total} points${failed}\u2026`;
  }

  function sweepProblem(p) {
    const box = $("sw-error");
    const lines = [p.title + (p.detail ? `: ${p.detail}` : "")];
    if (Array.isArray(p.errors)) {
      const base = p.errors.filter((e) => e.pointer.startsWith("/base"));
      const rest = p.errors.filter((e) => !e.pointer.startsWith("/base"));
      const unplacedBase = placeErrors(base, { prefix: "/base" });
      const unplacedRest = placeErrors(rest, { root: $("sweep-form") });
      for (const e of unplacedBase.concat(unplacedRest)) lines.push(`${e.pointer || "(sweep)"}: ${e.message}`);
      if (base.length > unplacedBase.length) lines.push("The candidate's fields with errors are marked in the form.");
    }
    box.textContent = lines.join("\n");
    box.hidden = false;
    $("sw-status").textContent = "Not run.";
  }

  function drawSweep() {
    const sw = state.sweep;
    const yKey = $("sw-y").value || sw.y;
    const yInfo = SUMMARY_FIELDS.find(([k]) => k === yKey) || [yKey, yKey, ""];
    const axes = sw.axes;
    const chart = $("sweep-chart");
    if (!axes.length) {
      Charts.line(chart, { height: 300, x: { label: "" }, y: { label: "" }, series: [], empty: "Choose a field and a range, then run the sweep." });
      $("sweep-table").replaceChildren();
      return;
    }
    const x = axes[0], s = axes[1];
    const xInfo = fieldInfo(x.pointer);
    const unitOf = (f) => (f.unit && f.unit !== "\u2013" ? f.unit : "");
    const seriesKeys = s ? s.values : [null];
    const series = seriesKeys.map((sv, k) => {
      const mine = sw.results.filter((r) => !s || r.coordinates[s.pointer] === sv);
      const ok = mine.filter((r) => r.summary).map((r) => [r.coordinates[x.pointer], r.summary[yKey]]).sort((a, b) => a[0] - b[0]);
      const failed = mine.filter((r) => r.error).map((r) => r.coordinates[x.pointer]);
      const sInfo = s && fieldInfo(s.pointer);
      return {
        name: s ? `${sInfo.label.replace(/^[^:]+: /, "")} ${fmt(sv)} ${unitOf(sInfo)}`.trim() : "",
        cls: `c${(k % 6) + 1}`, points: ok, failed, markers: true,
      };
    });
    $("sweep-caption").textContent = `${yInfo[1]} against ${xInfo.label.replace(/^[^:]+: /, "").toLowerCase()}`;
    Charts.line(chart, {
      height: 320, legend: !!s, desc: `Sweep: ${yInfo[1]} against ${xInfo.label}`,
      x: { label: `${xInfo.label}${unitOf(xInfo) ? `, ${unitOf(xInfo)}` : ""}`, min: Math.min(...x.values), max: Math.max(...x.values) },
      y: { label: `${yInfo[1]}${yInfo[2] ? `, ${yInfo[2]}` : ""}` },
      series, empty: sw.running ? "Waiting for the first point\u2026" : "No point has an answer.",
    });
    // The table, in input order.
    const rows = sw.results.slice().sort((a, b) => a.index - b.index);
    const head = ["#", ...axes.map((a) => fieldInfo(a.pointer).label.replace(/^[^:]+: /, "")), "drift", "guidance", "\u03b1", "\u03b4e", "margin", ""];
    $("sweep-table").replaceChildren(
      h("thead", {}, h("tr", {}, head.map((t) => h("th", { scope: "col", text: t })))),
      h("tbody", {}, rows.map((r) => h("tr", {},
        h("td", { text: String(r.index) }),
        axes.map((a) => h("td", { text: String(r.coordinates[a.pointer]).replace("-", MINUS) })),
        r.summary
          ? [
            h("td", {}, qNode(r.summary.cross_wind_drift_mps, "m/s")),
            h("td", {}, qNode(r.summary.cross_wind_force_n, "N")),
            h("td", {}, qNode(r.summary.alpha_deg, "\u00b0", { dec: 2 })),
            h("td", {}, qNode(r.summary.elevator_deg, "\u00b0", { dec: 2 })),
            h("td", {}, qNode(r.summary.static_margin, "", { dec: 3 })),
            h("td", { text: r.summary.stable ? "stable" : "unstable" }),
          ]
          : h("td", { class: "err", colspan: 6, text: pointError(r.error) })))));
  }

  function pointError(e) {
    if (!e) return "";
    let s = e.title || e.type;
    if (e.diagnostics && REASONS[e.diagnostics.reason]) s += `: ${REASONS[e.diagnostics.reason]}`;
    else if (e.detail) s += `: ${e.detail}`;
    if (Array.isArray(e.errors) && e.errors.length) s += " " + e.errors.map((x) => `${x.pointer}: ${x.message}`).join("; ");
    return s;
  }

  function csvCell(v) {
    if (v === undefined || v === null) return "";
    const s = typeof v === "string" ? v : JSON.stringify(v);
    return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  }

  function downloadCsv() {
    const sw = state.sweep;
    const rows = sw.results.slice().sort((a, b) => a.index - b.index);
    const first = rows.find((r) => r.summary);
    const keys = first ? Object.keys(first.summary) : SUMMARY_FIELDS.map(([k]) => k);
    const pointers = sw.axes.map((a) => a.pointer);
    const lines = [["index", ...pointers, ...keys, "error_type", "error_detail"].map(csvCell).join(",")];
    for (const r of rows) {
      lines.push([
        r.index, ...pointers.map((p) => r.coordinates[p]),
        ...keys.map((k) => (r.summary ? r.summary[k] : "")),
        r.error ? r.error.type : "", r.error ? pointError(r.error) : "",
      ].map(csvCell).join(","));
    }
    const blob = new Blob([lines.join("\n") + "\n"], { type: "text/csv" });
    const url = URL.createObjectURL(blob);
    const a = h("a", { href: url, download: "sailtrim-sweep.csv" });
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }

  // ------------------------------------------------------------------ curl

  function shellQuote(s) { return `'${s.replace(/'/g, "'\\''")}'`; }

  function curlCommand() {
    const origin = window.location.origin;
    if (state.resultTab === "sweep") {
      const plan = sweepRequest();
      const body = plan ? plan.body : { base: state.request, grid: [], output: "summary" };
      return `curl -sN -X POST ${shellQuote(origin + "/v1/sweep")} \\\n  -H 'content-type: application/json' -H 'accept: application/x-ndjson' \\\n  -d ${shellQuote(JSON.stringify(body))}`;
    }
    return `curl -s -X POST ${shellQuote(origin + "/v1/analyze")} \\\n  -H 'content-type: application/json' \\\n  -d ${shellQuote(JSON.stringify(state.request))}`;
  }

  async function copyCurl() {
    if (!syncFromJson()) return;
    const cmd = curlCommand();
    const what = state.resultTab === "sweep" ? "POST /v1/sweep" : "POST /v1/analyze";
    try {
      if (!navigator.clipboard || !window.isSecureContext) throw new Error("no clipboard");
      await navigator.clipboard.writeText(cmd);
      toast(`Copied: curl for ${what}`);
    } catch (_) {
      const dlg = $("curl-dialog");
      $("curl-text").value = cmd;
      dlg.showModal();
      $("curl-text").select();
    }
  }

  // ------------------------------------------------------------------ tabs

  function setupTabs(tabIds, onChange) {
    const tabs = tabIds.map((id) => $(id));
    const select = (tab, focus) => {
      for (const t of tabs) {
        const on = t === tab;
        t.setAttribute("aria-selected", String(on));
        t.tabIndex = on ? 0 : -1;
        $(t.getAttribute("aria-controls")).hidden = !on;
      }
      if (focus) tab.focus();
    };
    tabs.forEach((t, i) => {
      t.addEventListener("click", () => { if (onChange(t.id) !== false) select(t); });
      t.addEventListener("keydown", (e) => {
        const d = e.key === "ArrowRight" ? 1 : e.key === "ArrowLeft" ? -1 : 0;
        if (!d) return;
        const next = tabs[(i + d + tabs.length) % tabs.length];
        if (onChange(next.id) !== false) select(next, true);
        e.preventDefault();
      });
    });
  }

  function onEditTab(id) {
    if (id === "tab-json" && state.editTab !== "json") {
      $("json-text").value = JSON.stringify(state.request, null, 2);
      state.editTab = "json";
    } else if (id === "tab-form" && state.editTab !== "form") {
      if (!syncFromJson()) return false;
      state.editTab = "form";
      renderForm();
      refreshSweepFields();
    }
    return true;
  }

  function onResultTab(id) {
    state.resultTab = id === "tab-sweep" ? "sweep" : "analysis";
    if (state.resultTab === "sweep") refreshSweepFields();
    return true;
  }

  // ------------------------------------------------------------------ start

  function reset() {
    state.request = clone(state.reference);
    detectWindForm();
    if (state.editTab === "json") $("json-text").value = JSON.stringify(state.request, null, 2);
    $("json-error").hidden = true;
    renderForm();
    refreshSweepFields();
    edited();
  }

  function applyAvl() {
    const text = $("avl-text").value;
    if (!text.trim()) { toast("Paste the AVL file's text first."); return; }
    if (!syncFromJson()) return;
    state.request.sail.geometry = { avl: text };
    $("json-text").value = JSON.stringify(state.request, null, 2);
    edited();
    toast("The sail's geometry is now the AVL file: press Analyze.");
  }

  async function start() {
    const analysis = $("analysis");
    analysis.insertBefore(h("p", { id: "result-status", class: "muted result-status", "aria-live": "polite" }), analysis.firstChild);
    setupTabs(["tab-form", "tab-json"], onEditTab);
    setupTabs(["tab-analysis", "tab-sweep"], onResultTab);
    $("analyze").addEventListener("click", analyze);
    $("reset").addEventListener("click", reset);
    $("copy-curl").addEventListener("click", copyCurl);
    $("curl-close").addEventListener("click", () => $("curl-dialog").close());
    $("avl-apply").addEventListener("click", applyAvl);
    $("avl-file").addEventListener("change", async (e) => {
      const file = e.target.files && e.target.files[0];
      if (file) $("avl-text").value = await file.text();
    });
    document.addEventListener("keydown", (e) => {
      if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) { e.preventDefault(); analyze(e); }
    });
    busy("Loading the reference design\u2026");
    try {
      const res = await api("/v1/examples/reference");
      if (!res.ok) throw new Error(`HTTP ${res.status}`);
      state.reference = await res.json();
    } catch (e) {
      busy("");
      showProblem({ title: "The reference design could not be loaded", detail: String(e.message || e) });
      return;
    }
    state.request = clone(state.reference);
    detectWindForm();
    renderForm();
    setupSweep();
    await analyze();
    document.body.dataset.ready = "1";
  }

  document.addEventListener("DOMContentLoaded", start);
})();
