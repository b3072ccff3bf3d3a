// The page's data: one JSON element, each recorded column as base64 of little-endian doubles,
// decoded once into Float64Arrays (the recorded values, bit for bit).
"use strict";
window.QuadData = (function () {
  function doubles(text) {
    const bytes = atob(text);
    const buffer = new ArrayBuffer(bytes.length);
    const view = new Uint8Array(buffer);
    for (let i = 0; i < bytes.length; i++) view[i] = bytes.charCodeAt(i);
    return new Float64Array(buffer);
  }

  function load() {
    const data = JSON.parse(document.getElementById("quadfmi-data").textContent);
    for (const flight of data.flights) {
      flight.values = flight.columns.map(doubles);
      flight.index = new Map(flight.names.map((n, i) => [n, i]));
    }
    for (const chart of data.charts) {
      chart.x = doubles(chart.x);
      chart.y = doubles(chart.y);
    }
    return data;
  }

  // The last row whose time is at or before t (the first row before the start). A time within
  // a billionth of a row's is that row's: a slider keeps about 15 digits of its value.
  function rowAt(times, t) {
    let lo = 0, hi = times.length - 1;
    if (hi < 0) return -1;
    t += 1e-9 * (Math.abs(t) + 1);
    if (t >= times[hi]) return hi;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  return { load, rowAt };
})();
