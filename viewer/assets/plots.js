// Plots with uPlot: the standard groups of a vehicle (position and desired position, errors,
// attitude, rates, rotor speeds and thrusts, wind), any recorded variable on request, and the
// summary charts. Every plot holds all recorded rows (uPlot thins them per pixel when it draws),
// so the values shown on hover are the recorded ones. Drag to zoom, double-click to reset, the
// wheel zooms, shift and the wheel pans.
"use strict";
window.QuadPlots = (function () {
  const COLORS = ["#c0392b", "#2471a3", "#229954", "#8e44ad", "#d68910", "#17a589", "#566573", "#cb4335"];
  const sync = uPlot.sync("quadfmi");

  // The recorded value, as recorded: no rounding on hover.
  const exact = (u, v) => (v == null ? "-" : String(v));

  function wheel(u) {
    u.over.addEventListener("wheel", (e) => {
      e.preventDefault();
      const { min, max } = u.scales.x;
      const span = max - min;
      if (!(span > 0)) return;
      if (e.shiftKey) {
        const shift = span * 0.1 * Math.sign(e.deltaY || e.deltaX);
        u.setScale("x", { min: min + shift, max: max + shift });
      } else {
        const at = u.posToVal(e.offsetX, "x");
        const f = e.deltaY < 0 ? 0.8 : 1.25;
        u.setScale("x", { min: at - (at - min) * f, max: at + (max - at) * f });
      }
    }, { passive: false });
  }

  // A vertical line at the replay's time, moved without redrawing the plot.
  function marker(u) {
    const line = document.createElement("div");
    line.className = "time-marker";
    u.over.appendChild(line);
    return line;
  }

  function Plots(container, flight, onSeek) {
    this.container = container;
    this.flight = flight;
    this.onSeek = onSeek;
    this.plots = [];
    this.time = flight.values[0][0] || 0;
  }

  Plots.prototype.width = function () {
    return Math.max(300, this.container.clientWidth - 8);
  };

  // Adds a plot of `series` ([{label, values}]) under `title`; `removable` adds a close button.
  Plots.prototype.add = function (title, series, removable) {
    const box = document.createElement("div");
    box.className = "plot";
    const head = document.createElement("div");
    head.className = "plot-title";
    head.textContent = title;
    if (removable) {
      const close = document.createElement("button");
      close.type = "button";
      close.textContent = "x";
      close.title = "Remove this plot";
      close.addEventListener("click", () => {
        const i = this.plots.findIndex((p) => p.box === box);
        if (i >= 0) { this.plots[i].u.destroy(); this.plots.splice(i, 1); }
        box.remove();
      });
      head.appendChild(close);
    }
    box.appendChild(head);
    this.container.appendChild(box);
    const times = this.flight.values[0];
    const opts = {
      width: this.width(),
      height: 170,
      cursor: { sync: { key: sync.key }, drag: { x: true, y: false } },
      scales: { x: { time: false } },
      axes: [{ label: "t (s)", size: 36 }, { size: 60 }],
      series: [{ label: "t (s)", value: exact }].concat(series.map((s, i) => ({
        label: s.label, stroke: COLORS[i % COLORS.length], width: 1.25, value: exact,
        points: { show: times.length < 2 },
      }))),
      hooks: { ready: [wheel] },
    };
    const u = new uPlot(opts, [times].concat(series.map((s) => s.values)), box);
    // A click without a drag puts the replay at the clicked time.
    let down = null;
    u.over.addEventListener("mousedown", (e) => { down = e.offsetX; });
    u.over.addEventListener("mouseup", (e) => {
      if (down !== null && Math.abs(e.offsetX - down) < 3) this.onSeek(u.posToVal(e.offsetX, "x"));
      down = null;
    });
    const plot = { box, u, marker: marker(u), title };
    this.plots.push(plot);
    this.place(plot);
    return plot;
  };

  Plots.prototype.place = function (plot) {
    const x = plot.u.valToPos(this.time, "x");
    plot.marker.style.display = Number.isFinite(x) && x >= 0 && x <= plot.u.over.clientWidth ? "block" : "none";
    plot.marker.style.left = x + "px";
  };

  Plots.prototype.setTime = function (t) {
    this.time = t;
    for (const p of this.plots) this.place(p);
  };

  Plots.prototype.resize = function () {
    for (const p of this.plots) { p.u.setSize({ width: this.width(), height: 170 }); this.place(p); }
  };

  Plots.prototype.clear = function () {
    for (const p of this.plots) p.u.destroy();
    this.plots = [];
    this.container.textContent = "";
  };

  // The columns `instance.variable[1..k]` that exist.
  function elements(flight, instance, variable, k) {
    const out = [];
    for (let i = 1; i <= k; i++) {
      const name = instance + "." + variable + "[" + i + "]";
      if (flight.index.has(name)) out.push({ label: name, values: flight.values[flight.index.get(name)] });
    }
    return out;
  }

  // The standard plots of vehicle v (or, with none, of the first recorded columns).
  Plots.prototype.showVehicle = function (v) {
    this.clear();
    const f = this.flight;
    if (!v) {
      const first = f.names.slice(1, 7).map((n) => ({ label: n, values: f.values[f.index.get(n)] }));
      if (first.length) this.add("Recorded variables", first, false);
      return;
    }
    const p = v.instance;
    const position = elements(f, p, "x", 3);
    const desired = v.desired ? v.desired.map((c) => ({ label: f.names[c], values: f.values[c] })) : [];
    this.add("Position and desired position (m, z down)", position.concat(desired), false);
    if (desired.length === 3) {
      const errors = position.map((s, k) => {
        const d = desired[k].values, e = new Float64Array(s.values.length);
        for (let i = 0; i < e.length; i++) e[i] = s.values[i] - d[i];
        return { label: "x[" + (k + 1) + "] - xd[" + (k + 1) + "]", values: e };
      });
      this.add("Position error (m)", errors, false);
    }
    const groups = [
      ["rpy", 3, "Attitude: roll, pitch, yaw (rad)"],
      ["q", 4, "Attitude quaternion (w, x, y, z)"],
      ["Omega", 3, "Body rates (rad/s)"],
      ["rotor_speed", 4, "Rotor speeds (rad/s)"],
      ["rotor_thrust", 4, "Rotor thrusts (N)"],
      ["wind", 3, "Wind (m/s, inertial)"],
      ["v", 3, "Velocity (m/s)"],
    ];
    for (const [variable, k, title] of groups) {
      const s = elements(f, p, variable, k);
      if (s.length) this.add(title, s, false);
    }
    const psi = f.names.filter((n) => /\.(Psi|ex|ev|eR|eOmega)(\[\d+\])?$/.test(n));
    if (psi.length) this.add("Controller errors", psi.slice(0, 8).map((n) => ({ label: n, values: f.values[f.index.get(n)] })), false);
  };

  // A summary chart: points (scatter) or bars (histogram), a click on a point opens its flight.
  function chart(container, c, onPick) {
    const box = document.createElement("div");
    box.className = "plot chart";
    const head = document.createElement("div");
    head.className = "plot-title";
    head.textContent = c.title;
    box.appendChild(head);
    container.appendChild(box);
    const order = Array.from(c.x.keys()).sort((a, b) => c.x[a] - c.x[b]);
    const xs = Float64Array.from(order, (i) => c.x[i]);
    const ys = Float64Array.from(order, (i) => c.y[i]);
    const scatter = c.kind === "scatter";
    // A histogram's last bar starts at the last edge: the axis goes one bin further.
    const bin = xs.length > 1 ? xs[1] - xs[0] : 1;
    const u = new uPlot({
      width: 420, height: 220,
      scales: { x: scatter ? { time: false } : { time: false, range: (u, min, max) => [min, max + bin] } },
      axes: [{ label: c.xLabel }, { label: c.yLabel, size: 60 }],
      series: [{ label: c.xLabel, value: exact }, {
        label: c.yLabel, stroke: COLORS[1], fill: scatter ? undefined : "rgba(36,113,163,0.35)", value: exact,
        paths: scatter ? () => null : uPlot.paths.bars({ size: [0.9], align: 1 }),
        points: scatter ? { show: true, size: 7, fill: COLORS[1] } : { show: false },
      }],
    }, [xs, ys], box);
    u.over.addEventListener("click", () => {
      const i = u.cursor.idx;
      if (i != null && c.flightOfPoint.length) {
        const f = c.flightOfPoint[order[i]];
        if (f != null) onPick(f);
      }
    });
    return u;
  }

  Plots.chart = chart;
  return Plots;
})();
