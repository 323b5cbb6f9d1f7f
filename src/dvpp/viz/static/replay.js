// dvpp replay page: time slider, play/pause/speed, time series with a cursor, events.
// Data: dvpp.viz.replay.page_data (SI; base64 float arrays). window.dvpp exposes the state
// for tests: ready, complete, timing, n, frame, setFrame(i), pose().
// Load order: the 3D view is drawn first, at frame 0, and the controls wired; once the
// browser has shown that frame (two animation frames later) window.dvpp.ready is set (the
// page is interactive: the boat is drawn, the slider, keys and play button move it). The
// time-series panels are built after that; window.dvpp.complete is set when they are drawn
// (their cursor follows the frame from then on). timing: milliseconds since navigation start
// (performance.now()) at which this script started and each of those steps ended.
"use strict";
(function () {
  const timing = {script_ms: performance.now()};
  const D = JSON.parse(document.getElementById("dvpp-data").textContent);
  const n = D.n;
  const t = dvppB64(D.t, "f8"), pose = dvppB64(D.pose, "f8");
  const S = {};
  for (const k in D.series) S[k] = dvppB64(D.series[k]);
  const force = dvppB64(D.force);
  // the controls, rebuilt frames x channels from the constant channels and the moving ones
  const ctrl = new Float32Array(D.n * D.controls.length);
  {
    const mv = dvppB64(D.control_value), nm = D.control_moving.length, ncc = D.controls.length;
    for (let i = 0; i < D.n; i++) {
      for (let c = 0; c < ncc; c++) ctrl[i * ncc + c] = D.control_first[c];
      for (let m = 0; m < nm; m++) ctrl[i * ncc + D.control_moving[m]] = mv[i * nm + m];
    }
  }
  const diag = {};
  for (const k in D.diag) diag[k] = dvppB64(D.diag[k]);
  const ne = D.elements.length, nc = D.controls.length;
  const DEG = 180 / Math.PI, KN = 3600 / 1852;
  const fmaxAll = Math.max(1, ...Object.values(D.force_max));
  timing.decode_ms = performance.now();
  const view = new DvppScene(document.getElementById("view3d"), D.scene, D.sea, D.controls,
                             D.elements, pose[5]);
  view.forceScale = 12 / fmaxAll; // the largest force of the run drawn 12 m long
  document.getElementById("status").textContent =
    `status: ${D.status}; ${n} frames, t = ${t[0].toFixed(2)}..${t[n - 1].toFixed(2)} s` +
    (D.sea.components.length ? `; sea: ${D.sea.components.length} components` : "; calm water");

  function state(i) {
    const p = pose.subarray(6 * i, 6 * i + 6);
    const f = [];
    for (let e = 0; e < ne; e++) f.push([force[(i * ne + e) * 3], force[(i * ne + e) * 3 + 1],
                                         force[(i * ne + e) * 3 + 2]]);
    return {t: t[i], x0: p[0], y0: p[1], z0: p[2], phi: p[3], theta: p[4], psi: p[5],
            ctrl: Array.from(ctrl.subarray(i * nc, i * nc + nc)), force: f,
            fmax: fmaxAll, awa: S.awa ? S.awa[i] : 0.5, tackSign: D.tack_sign};
  }

  // --- time series panels (built after the page is interactive) ----------------------
  const tt = Array.from(t);
  const panels = [
    {title: "ride height [m]", lines: [["ride_height", 1, "ride height"],
                                       ["wave_elevation_cg", 1, "sea at CG"]]},
    {title: "angles [deg]", lines: [["heel", DEG, "heel"], ["trim", DEG, "trim"],
                                                ["leeway", DEG, "leeway"]]},
    {title: "speed [kn]", lines: [["boat_speed", KN, "boat speed"], ["aws", KN, "AWS"]]},
    {title: "forces [kN]", forces: true},
    {title: "controls", controls: true},
  ];
  // min-max decimation to at most 2 * NB points per trace (the panel is a few hundred px wide)
  const NB = 800;
  function decimate(y) {
    if (n <= 2 * NB) return {x: tt, y: Array.from(y)};
    const xs = [], ys = [], w = n / NB;
    for (let b = 0; b < NB; b++) {
      const i0 = Math.floor(b * w), i1 = Math.min(n, Math.floor((b + 1) * w));
      let lo = i0, hi = i0;
      for (let i = i0; i < i1; i++) { if (y[i] < y[lo]) lo = i; if (y[i] > y[hi]) hi = i; }
      for (const i of lo <= hi ? [lo, hi] : [hi, lo]) { xs.push(t[i]); ys.push(y[i]); }
    }
    return {x: xs, y: ys};
  }
  function column(arr, stride, off, scale) {
    const y = new Float64Array(n);
    for (let i = 0; i < n; i++) y[i] = arr[i * stride + off] * scale;
    return y;
  }
  function buildSeries() {
    const traces = [], fc = parseInt(document.getElementById("fcomp").value, 10);
    const np_ = panels.length, gap = 0.035, h = (1 - gap * (np_ - 1)) / np_;
    const layout = {margin: {l: 52, r: 120, t: 8, b: 30}, shapes: [], annotations: [],
                    paper_bgcolor: "#f4f6f8", plot_bgcolor: "#fff", hovermode: "x"};
    // controls shown: those that move during the run, and the first channel of each kind
    const shownCtrl = [], kindSeen = {};
    for (let c = 0; c < nc; c++) {
      const kind = D.controls[c].split(".").pop();
      let moves = false;
      for (let i = 1; i < n && !moves; i++) moves = ctrl[i * nc + c] !== ctrl[c];
      if (moves || (!kindSeen[kind] && kind !== "reef" && kind !== "extension")) shownCtrl.push(c);
      kindSeen[kind] = true;
    }
    panels.forEach((p, k) => {
      const ax = k === 0 ? "" : String(k + 1);
      const y0 = 1 - (k + 1) * h - k * gap;
      layout["yaxis" + ax] = {domain: [y0, y0 + h], title: {text: p.title, font: {size: 10}},
                              tickfont: {size: 9}, zeroline: false};
      layout["xaxis" + ax] = {anchor: "y" + ax, matches: k ? "x" : undefined,
                              showticklabels: k === np_ - 1, tickfont: {size: 9}};
      layout["legend" + ax] = {x: 1.01, y: y0 + h, yanchor: "top", font: {size: 8},
                               bgcolor: "rgba(255,255,255,0.5)", tracegroupgap: 0};
      const add = (y, name) => {
        const d = decimate(y);
        traces.push({x: d.x, y: d.y, name: name, type: "scatter", mode: "lines",
                     line: {width: 1.2}, xaxis: "x" + ax, yaxis: "y" + ax, legend: "legend" + ax});
      };
      if (p.lines) for (const [key, sc, name] of p.lines)
        if (S[key]) add(S[key].map(v => v * sc), name);
      if (p.forces) for (let e = 0; e < ne; e++) {
        if (["hull", "appendage"].indexOf(D.element_kinds[e]) < 0) continue;
        forceTraces.push([traces.length, e]);
        add(column(force, ne * 3, e * 3 + fc, 1e-3), D.elements[e]);
      }
      if (p.controls) for (const c of shownCtrl) {
        const name = D.controls[c], unit = /\.(rake|rudder_angle)$/.test(name) ? DEG : 1;
        add(column(ctrl, nc, c, unit), name);
      }
    });
    layout.shapes.push({type: "line", xref: "x", yref: "paper", x0: t[0], x1: t[0], y0: 0, y1: 1,
                        line: {color: "#d62728", width: 1.5}});
    for (const ev of D.events.slice(0, 300)) {
      layout.shapes.push({type: "line", xref: "x", yref: "paper", x0: ev.time_s, x1: ev.time_s,
                          y0: 0, y1: 1, line: {color: "#7f7f7f", width: 1, dash: "dot"}});
      layout.annotations.push({x: ev.time_s, y: 1, xref: "x", yref: "paper", showarrow: false,
                               text: `${ev.type}${ev.element ? " " + ev.element : ""}`,
                               textangle: -90, xanchor: "left", yanchor: "top",
                               font: {size: 8, color: "#555"}});
    }
    layout.shapes[0].x0 = layout.shapes[0].x1 = t[api.frame];  // the frame shown meanwhile
    return Plotly.newPlot(series, traces, layout, {displaylogo: false});
  }
  const series = document.getElementById("series");
  let seriesOn = false;  // the panels are drawn (after ready)
  const forceTraces = [];

  // --- frame control ---------------------------------------------------------------------
  const slider = document.getElementById("slider");
  slider.max = String(n - 1);
  const readout = document.getElementById("readout");
  const api = {ready: false, complete: false, n: n, frame: 0, errors: []};
  window.dvpp = api;
  let pending = null, drawing = false;
  function show(i, st) {  // frame number, slider and readout
    api.frame = i; api.lastState = st;
    slider.value = String(i);
    readout.textContent = `t ${st.t.toFixed(2)} s | speed ${(S.boat_speed[i] * KN).toFixed(2)}` +
      ` kn | heel ${(S.heel[i] * DEG).toFixed(2)} deg | trim ${(S.trim[i] * DEG).toFixed(2)} deg` +
      ` | leeway ${(S.leeway[i] * DEG).toFixed(2)} deg | ride height ${S.ride_height[i].toFixed(3)} m` +
      (S.awa ? ` | AWA ${(S.awa[i] * DEG).toFixed(1)} deg` : "");
  }

  function draw(i) {
    if (drawing) { pending = i; return Promise.resolve(); }
    drawing = true;
    const st = state(i);
    show(i, st);
    const p1 = view.update(st);
    const p2 = seriesOn ? Plotly.relayout(series, {"shapes[0].x0": st.t, "shapes[0].x1": st.t})
                        : null;
    return Promise.all([p1, p2]).then(() => {
      drawing = false;
      if (pending !== null) { const j = pending; pending = null; return draw(j); }
    });
  }
  api.setFrame = i => draw(Math.max(0, Math.min(n - 1, i | 0)));
  api.pose = function () {
    // what is drawn: the state of the frame and the drawn coordinates of the first vertex
    // of every appendage and hull (display frame, see viewer3d.js)
    const st = api.lastState;
    const first = kind => D.scene[kind].map((e, k) => view.drawn(kind, k).slice(0, 3));
    return {frame: api.frame, t: st.t, x0: st.x0, y0: st.y0, z0: st.z0, phi: st.phi,
            theta: st.theta, psi: st.psi, psi_ref: view.psiRef,
            appendages: first("appendages"), hulls: first("hulls"), controls: st.ctrl,
            appendage_intensity: Object.fromEntries(D.scene.appendages.map(
              (a, k) => [a.name, view.drawn("appendages", k)[3]]))};
  };
  api.seaAt = (X, Y) => {
    const st = api.lastState, c = Math.cos(view.psiRef), s = Math.sin(view.psiRef);
    return view.eta(st.x0 + c * X - s * Y, st.y0 + s * X + c * Y, st.t);
  };

  let playing = false, simT = 0, lastWall = 0;
  const playBtn = document.getElementById("play");
  function frameAt(time) {  // last frame with t <= time (binary search)
    let lo = 0, hi = n - 1;
    while (lo < hi) { const m = (lo + hi + 1) >> 1; if (t[m] <= time) lo = m; else hi = m - 1; }
    return lo;
  }
  function tick(now) {
    if (!playing) return;
    const speed = parseFloat(document.getElementById("speed").value);
    simT += (now - lastWall) / 1000 * speed; lastWall = now;
    if (simT >= t[n - 1]) { simT = t[n - 1]; setPlaying(false); }
    const i = frameAt(simT);
    if (i !== api.frame) draw(i);
    requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    playing = on;
    playBtn.innerHTML = on ? "&#10074;&#10074; pause" : "&#9654; play";
    if (on) {
      if (api.frame >= n - 1) api.frame = 0;
      simT = t[api.frame]; lastWall = performance.now(); requestAnimationFrame(tick);
    }
  }
  playBtn.onclick = () => setPlaying(!playing);
  document.addEventListener("keydown", ev => {
    if (ev.target.tagName === "SELECT") return;
    if (ev.code === "Space") { ev.preventDefault(); setPlaying(!playing); }
    if (ev.code === "ArrowRight") api.setFrame(api.frame + 1);
    if (ev.code === "ArrowLeft") api.setFrame(api.frame - 1);
  });
  slider.oninput = () => { setPlaying(false); draw(parseInt(slider.value, 10)); };
  for (const b of document.querySelectorAll("[data-cam]"))
    b.onclick = () => view.setCamera(b.dataset.cam);
  document.getElementById("colour").onchange = ev => {
    view.colourMode = ev.target.value; draw(api.frame); };
  document.getElementById("fcomp").onchange = ev => {
    if (!seriesOn) return;  // buildSeries reads the choice
    const c = parseInt(ev.target.value, 10);
    const ds = forceTraces.map(([, e]) => decimate(column(force, ne * 3, e * 3 + c, 1e-3)));
    Plotly.restyle(series, {x: ds.map(d => d.x), y: ds.map(d => d.y)},
                   forceTraces.map(([k]) => k));
  };
  const arrows = document.getElementById("arrows");
  for (const e of view.arrowElems) {
    const l = document.createElement("label");
    l.innerHTML = `<input type="checkbox" data-el="${e.name}"> ${e.name}`;
    l.firstChild.onchange = ev => { view.arrowsOn[e.name] = ev.target.checked; draw(api.frame); };
    arrows.appendChild(l);
  }

  // --- load: the 3D view at frame 0 first, then the panels ------------------------------
  const nextFrame = () => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  const st0 = state(0);
  show(0, st0);
  view.pose(st0);
  view.plot()
    .then(() => { timing.plot3d_ms = performance.now(); return nextFrame(); })
    .then(() => {
      timing.ready_ms = performance.now(); api.timing = timing; api.ready = true;
      // the panels' drawing is one long task: started a frame later, so that what waits for
      // ready in an animation frame (a test, the bench) sees it before that task, not after
      return new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
    })
    .then(() => buildSeries())
    .then(() => {
      seriesOn = true;
      series.on("plotly_click", ev => {
        if (ev.points && ev.points.length) { setPlaying(false); draw(frameAt(ev.points[0].x)); }
      });
      // a frame drawn while the panels were being built: the cursor follows
      return Plotly.relayout(series, {"shapes[0].x0": t[api.frame], "shapes[0].x1": t[api.frame]});
    })
    .then(() => { timing.complete_ms = performance.now(); api.complete = true; });
})();
