// The page: its messages, the summary and charts, the flight picker, and the controls that keep
// the replay, the plots and the read-out at one time. The read-out shows the recorded values of
// the row at or before the replay's time, and holds them in data-* attributes as well.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const messages = $("messages");

  function say(text, kind) {
    const p = document.createElement("p");
    p.className = "message " + (kind || "warning");
    p.textContent = text;
    messages.appendChild(p);
  }

  window.addEventListener("error", (e) => say("the page failed: " + e.message, "error"));

  let data;
  try {
    data = QuadData.load();
  } catch (e) {
    say("the page's data cannot be read: " + e.message, "error");
    return;
  }
  $("title").textContent = data.title;
  if (data.summary) $("summary").innerHTML = data.summary;

  const state = { flight: null, replay: null, plots: null, t: 0, row: -1, playing: false, speed: 1, last: null, vehicle: 0 };
  const slider = $("time-slider"), readout = $("readout");

  function fmt(v, digits) {
    return Number.isFinite(v) ? v.toFixed(digits) : String(v);
  }

  function showReadout() {
    const f = state.flight, times = f.values[0], row = state.row;
    readout.dataset.time = String(state.t);
    readout.dataset.row = String(row);
    readout.dataset.rowTime = row >= 0 ? String(times[row]) : "";
    let text = "t = " + fmt(state.t, 3) + " s";
    if (row >= 0) text += " (row " + (row + 1) + " of " + times.length + ", recorded at " + times[row] + " s)";
    const v = f.vehicles[state.vehicle];
    if (v && row >= 0) {
      const [x, y, z] = v.position.map((c) => f.values[c][row]);
      Object.assign(readout.dataset, { vehicle: v.instance, x: String(x), y: String(y), z: String(z) });
      text += "  ·  " + v.instance + ": x = " + fmt(x, 4) + " m, y = " + fmt(y, 4) + " m, altitude = " + fmt(-z, 4) + " m (z = " + fmt(z, 4) + ")";
      if (v.thrust) {
        const at = v.thrust.filter((c, i) => state.replay && state.replay.vehicles[state.vehicle].body.rings[i].visible).length;
        text += "  ·  thrusts " + v.thrust.map((c) => fmt(f.values[c][row], 3)).join(", ") + " N" + (at ? " (" + at + " at a limit)" : "");
      }
    }
    readout.textContent = text;
  }

  function seek(t) {
    const f = state.flight;
    if (!f || f.rows === 0) return;
    const times = f.values[0];
    state.t = Math.min(times[times.length - 1], Math.max(times[0], t));
    const row = QuadData.rowAt(times, state.t);
    if (row !== state.row) {
      state.row = row;
      if (state.replay) state.replay.setRow(row);
    }
    if (state.plots) state.plots.setTime(state.t);
    if (document.activeElement !== slider || !state.playing) slider.value = String(state.t);
    showReadout();
  }

  function setPlaying(on) {
    const f = state.flight;
    if (on && f && state.t >= f.values[0][f.rows - 1]) seek(f.values[0][0]);
    state.playing = on && !!f && f.rows > 1;
    state.last = null;
    $("play").textContent = state.playing ? "Pause" : "Play";
    document.body.dataset.playing = String(state.playing);
  }

  function tick(now) {
    if (state.playing) {
      if (state.last !== null) {
        const f = state.flight, end = f.values[0][f.rows - 1];
        seek(state.t + ((now - state.last) / 1000) * state.speed);
        if (state.t >= end) setPlaying(false);
      }
      state.last = now;
    }
    requestAnimationFrame(tick);
  }

  function step(by) {
    const f = state.flight;
    if (!f || f.rows === 0) return;
    setPlaying(false);
    const row = Math.min(f.rows - 1, Math.max(0, state.row + by));
    seek(f.values[0][row]);
  }

  function fillSelect(select, items, keepFirst) {
    while (select.options.length > (keepFirst ? 1 : 0)) select.remove(select.options.length - 1);
    for (const [value, text] of items) {
      const o = document.createElement("option");
      o.value = value; o.textContent = text;
      select.appendChild(o);
    }
  }

  function openFlight(k) {
    setPlaying(false);
    if (state.replay) { state.replay.renderer.dispose(); state.replay.renderer.domElement.remove(); state.replay = null; }
    if (state.plots) state.plots.clear();
    for (const p of messages.querySelectorAll(".flight-message")) p.remove();
    const f = data.flights[k];
    state.flight = f; state.row = -1; state.vehicle = 0;
    $("flight-select").value = String(k);
    for (const m of f.messages) { say(m, "warning"); messages.lastChild.classList.add("flight-message"); }
    const times = f.values[0];
    slider.min = String(f.rows ? times[0] : 0);
    slider.max = String(f.rows ? times[f.rows - 1] : 1);
    const names = f.vehicles.map((v, i) => [String(i), v.instance]);
    fillSelect($("follow"), names, true);
    fillSelect($("vehicle"), names, false);
    fillSelect($("variable-picker"), f.names.slice(1).map((n) => [n, n]), false);
    $("scene").hidden = f.vehicles.length === 0 || f.rows === 0;
    if (!$("scene").hidden) {
      try {
        state.replay = new QuadReplay($("scene"), f);
      } catch (e) {
        say(e.message, "error");
        messages.lastChild.classList.add("flight-message");
      }
    }
    $("scene").dataset.bodies = String(state.replay ? state.replay.vehicles.length : 0);
    $("legend").textContent = state.replay
      ? "Rotors blue (low thrust) to red (high" + (f.vehicles.some((v) => v.thrustRange) ? ", the rotor's limit" : ", the highest recorded") +
        "); a magenta ring marks a rotor at a limit. Blue line: flown trail; green: desired path; orange arrow: thrust (along -b3). Vehicles drawn " +
        state.replay.vehicleScale.toFixed(1) + "x their size. Drag to orbit, wheel to zoom, right-drag to pan."
      : "";
    state.plots = new QuadPlots($("plots"), f, seek);
    if (f.rows > 0) state.plots.showVehicle(f.vehicles[0]);
    seek(f.rows ? times[0] : 0);
  }

  // Summary charts (a study's metric against its factors, histograms).
  for (const c of data.charts) QuadPlots.chart($("charts"), c, (k) => { openFlight(k); $("flight").scrollIntoView(); });

  if (data.flights.length === 0) {
    $("flight").hidden = true;
  } else {
    fillSelect($("flight-select"), data.flights.map((f, i) => [String(i), f.name || "flight " + (i + 1)]), false);
    $("flight-picker").hidden = data.flights.length < 2;
    $("flight-select").addEventListener("change", (e) => openFlight(Number(e.target.value)));
    $("play").addEventListener("click", () => setPlaying(!state.playing));
    $("step-back").addEventListener("click", () => step(-1));
    $("step-forward").addEventListener("click", () => step(1));
    $("speed").addEventListener("change", (e) => { state.speed = Number(e.target.value); });
    $("follow").addEventListener("change", (e) => { if (state.replay) state.replay.follow(e.target.value === "" ? -1 : Number(e.target.value)); });
    $("vehicle").addEventListener("change", (e) => {
      state.vehicle = Number(e.target.value);
      state.plots.showVehicle(state.flight.vehicles[state.vehicle]);
      state.plots.setTime(state.t);
      showReadout();
    });
    slider.addEventListener("input", () => { setPlaying(false); seek(Number(slider.value)); });
    $("add-plot").addEventListener("click", () => {
      const name = $("variable-picker").value, f = state.flight;
      if (!name) return;
      state.plots.add(name, [{ label: name, values: f.values[f.index.get(name)] }], true);
      state.plots.setTime(state.t);
    });
    document.addEventListener("keydown", (e) => {
      if (e.target.tagName === "SELECT" || e.target.tagName === "INPUT") return;
      if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
      if (e.key === "ArrowLeft") step(-1);
      if (e.key === "ArrowRight") step(1);
    });
    window.addEventListener("resize", () => { if (state.replay) state.replay.resize(); if (state.plots) state.plots.resize(); });
    openFlight(0);
    requestAnimationFrame(tick);
  }
  if (!messages.childElementCount) messages.hidden = true;

  // For scripts and tests: the replay's clock and what it shows.
  window.quadfmiViewer = {
    seek, openFlight,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    time: () => state.t,
    bodies: () => (state.replay ? state.replay.vehicles.length : 0),
    bodiesInView: () => (state.replay ? state.replay.bodiesInView() : 0),
    ready: true,
  };
  document.body.dataset.ready = "true";
})();
