// dvpp play page: websocket to the session (dvpp.visual.play), gauges, strip chart, 3D view,
// controls. Angles travel in degrees from the page, everything else SI; the server's state
// is SI (rad, m/s). window.dvpp exposes the connection for tests.
"use strict";
(function () {
  const DEG = 180 / Math.PI, KN = 3600 / 1852, WINDOW_S = 60;
  const api = {connected: false, state: null, meta: null, states: 0, draws: 0, recorded: []};
  window.dvpp = api;
  let ws = null, view = null, drawing = false, sliding = null;
  const $ = id => document.getElementById(id);
  const gaugeDefs = [
    ["speed", "boat speed [kn]", s => (s.boat_speed * KN).toFixed(2)],
    ["vmg", "VMG to wind [kn]", s => (s.vmg * KN).toFixed(2)],
    ["awa", "AWA [deg]", s => s.awa === null ? "-" : (s.awa * DEG).toFixed(1)],
    ["heel", "heel [deg]", s => (s.heel * DEG).toFixed(2)],
    ["ride", "ride height [m]", s => s.ride_height.toFixed(3)],
    ["heading", "heading [deg]", s => (s.pose[5] * DEG).toFixed(1)],
    ["trim", "trim [deg]", s => (s.trim * DEG).toFixed(2)],
    ["tws", "TWS [kn]", s => (s.tws * KN).toFixed(1)],
    ["time", "time [s]", s => s.t.toFixed(1)],
  ];
  $("gauges").innerHTML = gaugeDefs.map(([id, label]) =>
    `<div class="gauge"><div class="v" id="g_${id}">-</div><div class="l">${label}</div></div>`)
    .join("");
  const stripNames = [["ride height [m]", s => s.ride_height, "y"],
                      ["heel [deg]", s => s.heel * DEG, "y2"],
                      ["heading [deg]", s => s.pose[5] * DEG, "y3"],
                      ["rudder [deg]", s => api.rudderDeg(s), "y4"]];
  function initStrip() {
    const traces = stripNames.map(([name, , ax]) => ({x: [], y: [], name: name, yaxis: ax,
      type: "scatter", mode: "lines", line: {width: 1.3}}));
    const lay = {margin: {l: 50, r: 10, t: 6, b: 24}, showlegend: true,
                 legend: {orientation: "h", font: {size: 9}, y: 1.08},
                 paper_bgcolor: "#f4f6f8", plot_bgcolor: "#fff", xaxis: {title: "t [s]"}};
    stripNames.forEach(([name], k) => {
      const key = "yaxis" + (k ? k + 1 : "");
      lay[key] = {domain: [1 - (k + 1) / 4 + 0.02, 1 - k / 4 - 0.02], tickfont: {size: 9},
                  title: {text: name, font: {size: 9}}};
    });
    return Plotly.newPlot($("strip"), traces, lay, {displaylogo: false});
  }
  api.rudderDeg = s => {
    const i = api.meta.controls.findIndex(n => n.endsWith(".rudder_angle"));
    return i < 0 ? 0 : s.controls[i] * DEG;
  };
  function send(msg) { if (ws && ws.readyState === 1) ws.send(JSON.stringify(msg)); }
  api.send = send;

  function onHello(meta) {
    api.meta = meta;
    $("status").textContent = `${meta.boat}, scenario ${meta.scenario}`;
    if (view) return;
    view = new DvppScene($("view3d"), meta.scene, meta.sea, meta.controls, meta.elements,
                         meta.psi_ref);
    Promise.all([view.plot(), initStrip()]).then(() => { api.ready = true; });
  }
  function syncControls(c) {
    if (sliding !== "rudder") $("rudder").value = (c.rudder * DEG).toFixed(1);
    if (sliding !== "rake") $("rake").value = (c.rake * DEG).toFixed(2);
    if (sliding !== "flat") $("flat").value = c.flat.toFixed(2);
    $("rudder_v").textContent = (c.rudder * DEG).toFixed(1);
    $("rake_v").textContent = (c.rake >= 0 ? "+" : "") + (c.rake * DEG).toFixed(2);
    $("flat_v").textContent = c.flat.toFixed(2);
    $("hold").checked = !!c.heading_hold;
  }
  function onState(s) {
    api.state = s; api.states += 1;
    for (const [id, , f] of gaugeDefs) $("g_" + id).textContent = f(s);
    syncControls(s.commands);
    $("pause").textContent = s.paused ? "resume" : "pause";
    $("record").className = s.recording ? "rec" : "";
    $("record").innerHTML = s.recording ? "&#9632; stop recording" : "&#9679; record";
    const margin = s.realtime_margin === null ? "-" : s.realtime_margin.toFixed(3);
    $("status").textContent = `${api.meta.boat} | ${s.status}${s.paused ? " (paused)" : ""} | ` +
      `${s.clients} page(s) | wall/sim time ${margin}`;
    for (const m of s.messages) $("log").textContent = m;
    if (!api.ready) return;
    if (api.lastT !== undefined && s.t < api.lastT - 0.5) {  // a reset: the chart restarts
      stripBuf.length = 0;
      Plotly.restyle($("strip"), {x: stripNames.map(() => []), y: stripNames.map(() => [])});
    }
    api.lastT = s.t;
    stripBuf.push(s);
  }
  // rendering at most every DRAW_MS (the 3D view) and STRIP_MS (the strip chart): a slow
  // renderer (software WebGL) skips states rather than queueing them
  const DRAW_MS = 100, STRIP_MS = 250;
  const stripBuf = [];
  let lastDraw = 0, lastStrip = 0;
  function render(now) {
    requestAnimationFrame(render);
    const s = api.state;
    if (!api.ready || !s) return;
    if (now - lastStrip > STRIP_MS && stripBuf.length) {
      lastStrip = now;
      const pts = stripBuf.splice(0, stripBuf.length);
      Plotly.extendTraces($("strip"), {x: stripNames.map(() => pts.map(q => q.t)),
                                        y: stripNames.map(([, f]) => pts.map(f))},
                          stripNames.map((_, k) => k), WINDOW_S * 20);
    }
    if (drawing || now - lastDraw < DRAW_MS) return;
    drawing = true; lastDraw = now;
    const p = s.pose;
    view.update({t: s.t, x0: p[0], y0: p[1], z0: p[2], phi: p[3], theta: p[4], psi: p[5],
                 ctrl: s.controls, force: s.force, awa: s.awa, tackSign: api.meta.tack_sign,
                 fmax: 2e5})
      .then(() => { drawing = false; api.draws += 1; });
  }
  requestAnimationFrame(render);
  function connect() {
    ws = new WebSocket(`ws://${location.host}/ws`);
    ws.onopen = () => { api.connected = true; };
    ws.onclose = () => { api.connected = false; setTimeout(connect, 1000); };
    ws.onmessage = ev => {
      const m = JSON.parse(ev.data);
      if (m.type === "hello") onHello(m);
      else if (m.type === "state") onState(m);
      else if (m.type === "recorded") { api.recorded.push(m.path); $("log").textContent = `recorded ${m.path}`; }
    };
  }
  connect();

  // --- controls ---------------------------------------------------------------------------
  for (const [id, key] of [["rudder", "rudder_deg"], ["rake", "rake_deg"], ["flat", "flat"]]) {
    const el = $(id);
    el.addEventListener("input", () => { sliding = id; send({cmd: "set", [key]: parseFloat(el.value)}); });
    el.addEventListener("change", () => { sliding = null; });
  }
  $("hold").onchange = ev => send({cmd: "set", heading_hold: ev.target.checked});
  $("pause").onclick = () => send({cmd: "pause"});
  $("reset").onclick = () => send({cmd: "reset"});
  $("gust").onclick = () => send({cmd: "gust"});
  $("record").onclick = () => send({cmd: "record"});
  $("speed").onchange = ev => send({cmd: "speed", value: parseFloat(ev.target.value)});
  for (const b of document.querySelectorAll("[data-cam]"))
    b.onclick = () => view && view.setCamera(b.dataset.cam);
  // keys act on the last value this page asked for (for a second after a key), so that
  // presses faster than the state messages add up; then on the session's (another page's)
  let localCmd = null, localAt = 0;
  document.addEventListener("keydown", ev => {
    const s = api.state;
    if (!s || ev.target.tagName === "SELECT") return;
    const fresh = localCmd && performance.now() - localAt < 1000;
    const c = fresh ? localCmd : Object.assign({heading_target: s.heading_target}, s.commands);
    const key = ev.key.toLowerCase();
    let msg = null;
    if (ev.key === "ArrowLeft" || ev.key === "ArrowRight") {
      ev.preventDefault();
      const sgn = ev.key === "ArrowLeft" ? 1 : -1;  // left: to port, psi increases
      if (c.heading_hold) {
        c.heading_target += sgn * 2 / DEG;
        msg = {cmd: "set", heading_target_deg: c.heading_target * DEG};
      } else {
        c.rudder = Math.max(-10, Math.min(10, Math.round(c.rudder * DEG) + sgn)) / DEG;
        msg = {cmd: "set", rudder_deg: c.rudder * DEG};
      }
    } else if (ev.key === "ArrowUp" || ev.key === "ArrowDown") {
      ev.preventDefault();
      c.rake += (ev.key === "ArrowUp" ? 0.25 : -0.25) / DEG;
      msg = {cmd: "set", rake_deg: c.rake * DEG};
    } else if (key === "q" || key === "a") {
      c.flat = Math.max(0, Math.min(1, c.flat + (key === "q" ? 0.05 : -0.05)));
      msg = {cmd: "set", flat: c.flat};
    } else if (key === "h") {
      c.heading_hold = !c.heading_hold; c.heading_target = s.pose[5];
      msg = {cmd: "set", heading_hold: c.heading_hold};
    } else if (ev.code === "Space") { ev.preventDefault(); send({cmd: "pause"}); }
    else if (key === "g") send({cmd: "gust"});
    else if (key === "r") send({cmd: "record"});
    else if (key === "0") { localCmd = null; send({cmd: "reset"}); }
    if (msg) { localCmd = c; localAt = performance.now(); send(msg); }
  });
})();
