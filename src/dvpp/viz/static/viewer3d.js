// dvpp 3D boat view (plotly.js gl3d), shared by the replay page (dvpp view) and the
// interactive session (dvpp play). Frames (docs/conventions.md): R0 earth x North, y West,
// z up; Rb body x forward, y port, z up, origin at the CG; R_0b = Rz(psi) Ry(theta) Rx(phi).
// The display frame follows the CG horizontally and is turned by -psi_ref (the run's first
// heading) so that the bow points along +X: X = Rz(-psi_ref) (r_0 - (x0, y0, 0)), Z = z_0.
// SI everywhere (m, rad, N); degrees and knots only in the labels.
"use strict";

function dvppB64(s, kind) {
  const bin = atob(s);
  const buf = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) buf[i] = bin.charCodeAt(i);
  return kind === "f8" ? new Float64Array(buf.buffer) : new Float32Array(buf.buffer);
}

// R_0b = Rz(psi) Ry(theta) Rx(phi), row-major 3x3 (dvpp.core.frames.rotation_zyx)
function dvppRot(phi, theta, psi) {
  const cf = Math.cos(phi), sf = Math.sin(phi), ct = Math.cos(theta), st = Math.sin(theta);
  const cp = Math.cos(psi), sp = Math.sin(psi);
  return [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
          sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
          -st, ct * sf, ct * cf];
}

function dvppMul(R, v) {
  return [R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]];
}

// control rotation of dvpp.core.appendage.control_rotation: rudder about axis, then Ry(-rake)
function dvppCtrlRot(a, delta, rake) {
  const [ax, ay, az] = a, c = Math.cos(delta), s = Math.sin(delta), t = 1 - c;
  const r = [ax * ax * t + c, ax * ay * t - az * s, ax * az * t + ay * s,
             ax * ay * t + az * s, ay * ay * t + c, ay * az * t - ax * s,
             ax * az * t - ay * s, ay * az * t + ax * s, az * az * t + c];
  const cr = Math.cos(rake), sr = Math.sin(rake);
  return [cr * r[0] - sr * r[6], cr * r[1] - sr * r[7], cr * r[2] - sr * r[8],
          r[3], r[4], r[5],
          sr * r[0] + cr * r[6], sr * r[1] + cr * r[7], sr * r[2] + cr * r[8]];
}

// Sea: linear Airy components (dvpp.core.waves): eta = S(t) sum A cos(k (x cx + y cy) - w t + eps)
function dvppSea(sea) {
  const comps = sea && sea.components ? sea.components : [];
  const ramp = sea ? sea.ramp : 0;
  return function (x, y, t) {
    if (comps.length === 0) return 0;
    let s = 1;
    if (ramp > 0) { const u = t / ramp; s = u <= 0 ? 0 : (u >= 1 ? 1 : u * u * (3 - 2 * u)); }
    if (s === 0) return 0;
    let eta = 0;
    for (let i = 0; i < comps.length; i++) {
      const c = comps[i];
      eta += c[0] * Math.cos(c[2] * (x * c[3] + y * c[4]) - c[1] * t + c[5]);
    }
    return s * eta;
  };
}

class DvppScene {
  // scene: dvpp.viz.scene.scene_json; sea: {components, ramp}; controlNames: "elem.control"
  constructor(div, scene, sea, controlNames, elementNames, psiRef) {
    this.div = div; this.scene = scene; this.eta = dvppSea(sea); this.psiRef = psiRef || 0;
    this.colourMode = "immersion"; this.arrowsOn = {}; this.forceScale = 1e-4;
    this.ctrlIdx = scene.appendages.map(a => ({
      rake: controlNames.indexOf(a.name + ".rake"),
      rudder: controlNames.indexOf(a.name + ".rudder_angle"),
      ext: controlNames.indexOf(a.name + ".extension")}));
    this.elemIdx = {};
    elementNames.forEach((n, i) => { this.elemIdx[n] = i; });
    let R = 10;
    for (const h of scene.hulls) for (const v of h.verts) R = Math.max(R, Math.hypot(v[0], v[1]));
    for (const s of scene.sails) for (const v of s.verts) R = Math.max(R, Math.hypot(v[0], v[1]));
    this.R = Math.ceil(R + 4);
    let zTop = 10;
    for (const s of scene.sails) for (const v of s.verts) zTop = Math.max(zTop, v[2] + 6);
    this.zRange = [-10, zTop];
    const n = 41; this.gridN = n;
    this.gx = []; for (let i = 0; i < n; i++) this.gx.push(-this.R + 2 * this.R * i / (n - 1));
    this.traces = []; this.idx = {};
    const T = this.traces;
    // the sea: an n x n grid, node (a, b) at (X, Y) = (gx[b], gx[a]) is vertex a n + b, coloured
    // by its elevation; a mesh3d rather than a surface trace, whose own shaders (which the
    // boat's meshes do not share) took about half the time spent linking for the first drawing
    this.idx.sea = T.length;
    const grid = {type: "mesh3d", x: [], y: [], z: [], i: [], j: [], k: [], intensity: [],
                 intensitymode: "vertex", colorscale: [[0, "#1f5a8f"], [1, "#7fbfe6"]],
                 cmin: -2, cmax: 2, showscale: false, opacity: 0.85, hoverinfo: "skip",
                 name: "sea", lighting: {ambient: 1, diffuse: 0.5, specular: 0.2}};
    for (let a = 0; a < n; a++) for (let b = 0; b < n; b++) {
      grid.x.push(this.gx[b]); grid.y.push(this.gx[a]); grid.z.push(0); grid.intensity.push(0);
      if (a + 1 < n && b + 1 < n) {
        const v = a * n + b;
        grid.i.push(v, v + 1); grid.j.push(v + 1, v + n + 1); grid.k.push(v + n, v + n);
      }
    }
    T.push(grid);
    // One mesh3d trace per kind, every element's vertices at its offset (this.mesh[kind]):
    // plotly links about eight WebGL programs per mesh3d trace, which made the eleven traces
    // of one per element the costliest part of a software-rendered first drawing.
    this.mesh = {};
    const group = (kind, elems, colour, extra) => {
      const tr = {type: "mesh3d", x: [], y: [], z: [], i: [], j: [], k: [], text: [],
                  color: colour, name: kind, hoverinfo: "text", flatshading: true,
                  lighting: {ambient: 0.6, diffuse: 0.6}, ...extra};
      const offsets = [];
      for (const e of elems) {
        const o = tr.x.length;
        offsets.push(o);
        for (const v of e.verts) {
          tr.x.push(v[0]); tr.y.push(v[1]); tr.z.push(v[2]); tr.text.push(e.name); }
        for (const f of e.faces) { tr.i.push(o + f[0]); tr.j.push(o + f[1]); tr.k.push(o + f[2]); }
      }
      this.mesh[kind] = {trace: elems.length ? T.length : -1, offsets: offsets};
      if (elems.length) T.push(tr);
    };
    group("hulls", scene.hulls, "#f2f2f2", {});
    const nApp = scene.appendages.reduce((s, a) => s + a.verts.length, 0);
    group("appendages", scene.appendages, "#999", {
      intensity: new Array(nApp).fill(0), intensitymode: "vertex", cmin: -1, cmax: 1,
      colorscale: DvppScene.immersionColours, showscale: false});
    group("sails", scene.sails, "#fafafa", {opacity: 0.8});
    this.idx.waterline = T.length;
    T.push({type: "scatter3d", mode: "lines", x: [], y: [], z: [], name: "waterline",
            line: {color: "#ffffff", width: 5}, hoverinfo: "skip", connectgaps: false});
    this.arrowElems = [];
    for (const kind of ["hulls", "appendages", "sails"]) for (const e of scene[kind])
      if (e.name in this.elemIdx) this.arrowElems.push({name: e.name, kind: kind});
    this.idx.arrows = this.arrowElems.map(e => {
      T.push({type: "scatter3d", mode: "lines+markers", x: [], y: [], z: [], name: "F " + e.name,
              line: {color: "#d62728", width: 6}, marker: {size: [0, 5], color: "#d62728"},
              visible: false, hoverinfo: "name"});
      this.arrowsOn[e.name] = false; return T.length - 1; });
    this.layout = {
      margin: {l: 0, r: 0, t: 0, b: 0}, showlegend: false, uirevision: "keep",
      paper_bgcolor: "#dde6ee",
      scene: {xaxis: {range: [-this.R, this.R], title: "X fwd [m]"},
              yaxis: {range: [-this.R, this.R], title: "Y port [m]"},
              zaxis: {range: this.zRange, title: "z [m]"},
              aspectmode: "manual",
              aspectratio: {x: 1, y: 1, z: (this.zRange[1] - this.zRange[0]) / (2 * this.R)},
              camera: DvppScene.cameras.front, dragmode: "turntable"}};
  }

  // The WebGL canvas at the screen's pixel ratio (plotly's default plotGlPixelRatio is 2: a
  // 1x screen would render four times its pixels, the costliest part of a software-rendered
  // first frame), at most 2.
  static config() {
    return {displaylogo: false,
            plotGlPixelRatio: Math.min(2, Math.max(1, window.devicePixelRatio || 1))};
  }

  // first drawing (of the pose set by the last update or pose call, if any)
  plot() { return Plotly.newPlot(this.div, this.traces, this.layout, DvppScene.config()); }

  setCamera(name) {
    const cam = DvppScene.cameras[name];
    return Plotly.relayout(this.div, {"scene.camera": cam,
                                      "scene.dragmode": name === "orbit" ? "orbit" : "turntable"});
  }

  // st: {t, x0, y0, z0, phi, theta, psi, ctrl (array), force (n_elem x 3, Rb), awa, fmax}:
  // the traces posed and redrawn
  update(st) {
    this.pose(st);
    this.layout.datarevision = (this.layout.datarevision || 0) + 1;
    return Plotly.react(this.div, this.traces, this.layout, DvppScene.config());
  }

  // the traces posed at st (see update), not drawn: before plot, the first drawing is st's
  pose(st) {
    const M = dvppRot(st.phi, st.theta, st.psi - this.psiRef);
    const cps = Math.cos(this.psiRef), sps = Math.sin(this.psiRef);
    const eta = (X, Y) => this.eta(st.x0 + cps * X - sps * Y, st.y0 + sps * X + cps * Y, st.t);
    const place = v => { const p = dvppMul(M, v); p[2] += st.z0; return p; };
    const T = this.traces;
    // sea surface
    const sea = T[this.idx.sea], n = this.gridN;
    for (let a = 0; a < n; a++) for (let b = 0; b < n; b++)
      sea.z[a * n + b] = sea.intensity[a * n + b] = eta(this.gx[b], this.gx[a]);
    // hulls and waterline
    const wl = {x: [], y: [], z: []};
    this.scene.hulls.forEach((h, k) => {
      const P = h.verts.map(place); this._put("hulls", k, P);
      for (const side of [-1, 1]) {
        for (const ring of h.rings) {
          let best = null;
          for (let j = 0; j + 1 < ring.length; j++) {
            const a = ring[j], b = ring[j + 1];
            if (side * (h.verts[a][1] + h.verts[b][1]) < 0) continue;
            const fa = P[a][2] - eta(P[a][0], P[a][1]), fb = P[b][2] - eta(P[b][0], P[b][1]);
            if ((fa <= 0) !== (fb <= 0)) {
              const s = fa / (fa - fb);
              best = [P[a][0] + s * (P[b][0] - P[a][0]), P[a][1] + s * (P[b][1] - P[a][1]),
                      P[a][2] + s * (P[b][2] - P[a][2])];
            }
          }
          if (best) { wl.x.push(best[0]); wl.y.push(best[1]); wl.z.push(best[2] + 0.02); }
          else { wl.x.push(null); wl.y.push(null); wl.z.push(null); }
        }
        wl.x.push(null); wl.y.push(null); wl.z.push(null);
      }
    });
    Object.assign(T[this.idx.waterline], wl);
    // appendages at their controls, coloured by immersion or load
    this.placedApps = this.scene.appendages.map((a, k) => {
      const ci = this.ctrlIdx[k];
      const rake = ci.rake >= 0 ? st.ctrl[ci.rake] : 0;
      const rud = ci.rudder >= 0 ? st.ctrl[ci.rudder] : 0;
      const ext = ci.ext >= 0 ? st.ctrl[ci.ext] : 1;
      const C = dvppCtrlRot(a.axis, rud, rake);
      const ca = dvppMul(C, a.axis), ret = (1 - ext) * a.l1;
      const P = a.verts.map(v => {
        const r = dvppMul(C, v);
        return place([a.root[0] + r[0] - ret * ca[0], a.root[1] + r[1] - ret * ca[1],
                      a.root[2] + r[2] - ret * ca[2]]);
      });
      this._put("appendages", k, P);
      const tr = T[this.mesh.appendages.trace], o = this.mesh.appendages.offsets[k];
      const e = this.elemIdx[a.name];
      if (this.colourMode === "load" && st.force && e !== undefined) {
        const f = st.force[e], mag = Math.hypot(f[0], f[1], f[2]) / (st.fmax || 1);
        for (let q = 0; q < P.length; q++) tr.intensity[o + q] = Math.min(1, mag) * 2 - 1;
      } else {
        for (let q = 0; q < P.length; q++)
          tr.intensity[o + q] = Math.max(-1, Math.min(1, eta(P[q][0], P[q][1]) - P[q][2]));
      }
      return P;
    });
    if (this.mesh.appendages.trace >= 0)
      T[this.mesh.appendages.trace].colorscale = this.colourMode === "load" ?
        DvppScene.loadColours : DvppScene.immersionColours;
    // sails: sheeted about the luff by half the apparent wind angle, to leeward
    this.scene.sails.forEach((s, k) => {
      const awa = st.awa || 0.5, tack = st.tackSign || 1;
      const ang = -tack * Math.max(0.08, Math.min(1.4, 0.5 * Math.abs(awa)));
      const c = Math.cos(ang), sn = Math.sin(ang), l = s.verts[0];
      const P = s.verts.map(v => {
        const dx = v[0] - l[0], dy = v[1] - l[1];
        return place([l[0] + c * dx - sn * dy, l[1] + sn * dx + c * dy, v[2]]);
      });
      this._put("sails", k, P);
    });
    // force arrows (Rb force turned into the display frame, forceScale [m/N])
    this.arrowElems.forEach((e, k) => {
      const tr = T[this.idx.arrows[k]];
      tr.visible = !!this.arrowsOn[e.name];
      const f = st.force ? st.force[this.elemIdx[e.name]] : null;
      if (!tr.visible || !f) return;
      let o;
      if (e.kind === "appendages") {
        const i = this.scene.appendages.findIndex(a => a.name === e.name);
        const P = this.placedApps[i];
        o = [0, 1, 2].map(c => P.reduce((s, p) => s + p[c], 0) / P.length);
      } else if (e.kind === "hulls") {
        const h = this.scene.hulls.find(a => a.name === e.name);
        const mx = h.verts.reduce((s, v) => s + v[0], 0) / h.verts.length;
        o = place([mx, h.position[1], h.position[2]]);
      } else {
        o = place(this.scene.sails.find(a => a.name === e.name).ce);
      }
      const d = dvppMul(M, f).map(c => c * this.forceScale);
      tr.x = [o[0], o[0] + d[0]]; tr.y = [o[1], o[1] + d[1]]; tr.z = [o[2], o[2] + d[2]];
    });
  }

  // element k of a kind's trace drawn at the points P (display frame)
  _put(kind, k, P) {
    const tr = this.traces[this.mesh[kind].trace], o = this.mesh[kind].offsets[k];
    for (let q = 0; q < P.length; q++) {
      tr.x[o + q] = P[q][0]; tr.y[o + q] = P[q][1]; tr.z[o + q] = P[q][2]; }
  }

  // vertex q of element k of a kind as plotly holds it (what is drawn): [x, y, z, intensity]
  drawn(kind, k, q) {
    const tr = this.div.data[this.mesh[kind].trace], i = this.mesh[kind].offsets[k] + (q || 0);
    return [tr.x[i], tr.y[i], tr.z[i], tr.intensity ? tr.intensity[i] : null];
  }
}

DvppScene.immersionColours = [[0, "#e4572e"], [0.5, "#f3d34a"], [0.5001, "#76c7f0"],
                              [1, "#08306b"]];
DvppScene.loadColours = [[0, "#fff5eb"], [0.5, "#fd8d3c"], [1, "#7f2704"]];

DvppScene.cameras = {
  front: {eye: {x: 1.5, y: 0.0, z: 0.2}, up: {x: 0, y: 0, z: 1}, center: {x: 0, y: 0, z: 0}},
  side: {eye: {x: 0.0, y: -2.0, z: 0.25}, up: {x: 0, y: 0, z: 1}, center: {x: 0, y: 0, z: 0}},
  top: {eye: {x: 0.0, y: 0.0, z: 2.6}, up: {x: 1, y: 0, z: 0}, center: {x: 0, y: 0, z: 0}},
  orbit: {eye: {x: 1.3, y: -1.3, z: 0.8}, up: {x: 0, y: 0, z: 1}, center: {x: 0, y: 0, z: 0}},
};
