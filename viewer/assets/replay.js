// The 3D replay of a flight's vehicles with three.js. Everything recorded is placed in a group
// whose frame is the project's inertial frame (x forward, y right, z down); that group is turned
// into three.js' y-up frame (x, -z, y), so altitude (-z) is up on the screen.
"use strict";
window.QuadReplay = (function () {
  const TRAIL_POINTS = 4000; // trails and desired paths are drawn through at most this many rows

  // Where rotor 1 sits, from +x towards +y (clockwise seen from above), per layout.
  const FIRST_ROTOR = { plus: 0, x: Math.PI / 4, "x-front-left": -Math.PI / 4 };

  // Rotor i (0-based) of a layout, body frame, at arm length d.
  function rotorPosition(layout, i, d) {
    const angle = (FIRST_ROTOR[layout] || 0) + (i * Math.PI) / 2; // each next rotor a quarter turn clockwise
    return [d * Math.cos(angle), d * Math.sin(angle), 0];
  }

  // A column's values with each non-finite value replaced by the last finite one before it
  // (the first finite one at the start), so a vehicle stays where it was last seen.
  function held(values) {
    const out = new Float64Array(values.length);
    let last = NaN;
    for (let i = 0; i < values.length; i++) if (Number.isFinite(values[i])) { last = values[i]; break; }
    for (let i = 0; i < values.length; i++) {
      if (Number.isFinite(values[i])) last = values[i];
      out[i] = Number.isFinite(last) ? last : 0;
    }
    return out;
  }

  function label(text, color) {
    const canvas = document.createElement("canvas");
    canvas.width = 512; canvas.height = 64;
    const ctx = canvas.getContext("2d");
    ctx.font = "36px sans-serif";
    ctx.fillStyle = color;
    ctx.textBaseline = "middle";
    ctx.fillText(text, 4, 32);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
    return sprite;
  }

  function thrustColor(color, fraction) {
    const f = Math.min(1, Math.max(0, fraction));
    color.setHSL(0.66 * (1 - f), 0.9, 0.5);
  }

  function buildVehicle(v, scale) {
    const d = v.arm > 0 ? v.arm : 0.2;
    const group = new THREE.Group();
    const grey = new THREE.MeshLambertMaterial({ color: 0x606870 });
    group.add(new THREE.Mesh(new THREE.SphereGeometry(0.22 * d, 10, 8), grey));
    const rotors = [], rings = [];
    for (let i = 0; i < 4; i++) {
      const [x, y] = rotorPosition(v.layout, i, d);
      const arm = new THREE.Mesh(new THREE.BoxGeometry(d, 0.06 * d, 0.06 * d), i === 0 ? new THREE.MeshLambertMaterial({ color: 0xd03030 }) : grey);
      arm.position.set(x / 2, y / 2, 0);
      arm.rotation.z = Math.atan2(y, x);
      group.add(arm);
      const disc = new THREE.Mesh(new THREE.CylinderGeometry(0.38 * d, 0.38 * d, 0.04 * d, 14), new THREE.MeshLambertMaterial({ color: 0x3050d0 }));
      disc.rotation.x = Math.PI / 2; // cylinder axis (its y) along the body z
      disc.position.set(x, y, -0.06 * d);
      group.add(disc);
      rotors.push(disc);
      const ring = new THREE.Mesh(new THREE.TorusGeometry(0.46 * d, 0.05 * d, 6, 20), new THREE.MeshBasicMaterial({ color: 0xff00ff }));
      ring.position.set(x, y, -0.06 * d);
      ring.visible = false;
      group.add(ring);
      rings.push(ring);
    }
    const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, -1), new THREE.Vector3(0, 0, 0), 2 * d, 0xe0a000, 0.4 * d, 0.25 * d);
    arrow.visible = false;
    group.add(arrow);
    group.scale.setScalar(scale);
    return { group, rotors, rings, arrow, arm: d };
  }

  function line(points, color, opacity) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(points, 3));
    const material = new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity });
    return new THREE.Line(geometry, material);
  }

  function Replay(container, flight) {
    const times = flight.values[0];
    const n = times.length;
    this.flight = flight;
    let renderer;
    try {
      // Antialiasing costs most where it helps least, on a fleet of small bodies.
      renderer = new THREE.WebGLRenderer({ antialias: flight.vehicles.length <= 8, preserveDrawingBuffer: true });
    } catch (e) {
      throw new Error("this browser cannot draw WebGL, so the 3D replay is not shown (" + e.message + "); the plots still are");
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xf4f6f8);
    container.appendChild(renderer.domElement);
    this.renderer = renderer;
    const scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(3, 10, 5);
    scene.add(sun);
    const world = new THREE.Group();
    world.matrixAutoUpdate = false;
    world.matrix.set(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1); // inertial (x, y, z) -> three (x, -z, y)
    scene.add(world);
    this.scene = scene;
    this.world = world;

    // Positions held over non-finite values, and the extent of the flight.
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    const tracks = flight.vehicles.map((v) => {
      const p = v.position.map((c) => held(flight.values[c]));
      const desired = v.desired ? v.desired.map((c) => held(flight.values[c])) : null;
      for (const q of desired ? [p, desired] : [p]) for (let k = 0; k < 3; k++) for (let i = 0; i < n; i++) {
        lo[k] = Math.min(lo[k], q[k][i]); hi[k] = Math.max(hi[k], q[k][i]);
      }
      return { p, desired };
    });
    if (!(lo[0] <= hi[0])) { lo.fill(-1); hi.fill(1); }
    const center = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
    const extent = Math.max(1, hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const arm = Math.max(...flight.vehicles.map((v) => v.arm || 0.2), 0.05);
    // Vehicles are drawn larger on flights much larger than themselves, so they can be seen.
    let scale = Math.min(50, Math.max(1, extent / (12 * arm)));
    // ...but no larger than keeps neighbours of a fleet apart at the start.
    let nearest = Infinity;
    for (let a = 0; a < tracks.length; a++) for (let b = a + 1; b < tracks.length; b++) {
      const d = Math.hypot(...[0, 1, 2].map((k) => tracks[a].p[k][0] - tracks[b].p[k][0]));
      if (d > 0) nearest = Math.min(nearest, d);
    }
    if (Number.isFinite(nearest)) scale = Math.max(1, Math.min(scale, nearest / (3 * arm)));
    this.vehicleScale = scale;

    // Ground grid at altitude 0 under the flight, and the axes with their labels.
    const size = Math.ceil(extent * 1.5);
    const grid = new THREE.GridHelper(size, Math.min(60, Math.max(6, size)), 0x9aa4ae, 0xd0d6dc);
    grid.position.set(center[0], 0, center[1]);
    scene.add(grid);
    const axisLength = extent * 0.3;
    const origin = [center[0] - size / 2, center[1] - size / 2, 0];
    const axes = [
      [[axisLength, 0, 0], 0xc02020, "x (forward)"],
      [[0, axisLength, 0], 0x20a020, "y (right)"],
      [[0, 0, -axisLength], 0x2040d0, "altitude = -z (up)"],
    ];
    for (const [dir, color, text] of axes) {
      const a = new Float32Array([origin[0], origin[1], origin[2], origin[0] + dir[0], origin[1] + dir[1], origin[2] + dir[2]]);
      world.add(line(a, color, 1));
      const s = label(text, "#" + color.toString(16).padStart(6, "0"));
      s.position.set(origin[0] + dir[0] * 1.1, origin[1] + dir[1] * 1.1, origin[2] + dir[2] * 1.1);
      s.scale.set(axisLength * 0.8, axisLength * 0.1, 1);
      world.add(s);
    }

    // Trails (filled up to the replay's time) and desired paths (whole).
    const stride = Math.max(1, Math.ceil(n / TRAIL_POINTS));
    const picked = [];
    for (let i = 0; i < n; i += stride) picked.push(i);
    this.vehicles = flight.vehicles.map((v, k) => {
      const track = tracks[k];
      const points = new Float32Array((picked.length + 1) * 3);
      picked.forEach((i, j) => { for (let c = 0; c < 3; c++) points[3 * j + c] = track.p[c][i]; });
      const trail = line(points, 0x1f6fb4, 0.9);
      trail.frustumCulled = false;
      world.add(trail);
      if (track.desired) {
        const d = new Float32Array(picked.length * 3);
        picked.forEach((i, j) => { for (let c = 0; c < 3; c++) d[3 * j + c] = track.desired[c][i]; });
        const path = line(d, 0x30a030, 0.6);
        path.frustumCulled = false;
        world.add(path);
      }
      const body = buildVehicle(v, this.vehicleScale);
      world.add(body.group);
      let thrustLo = 0, thrustHi = 0, totalMean = 0, count = 0;
      if (v.thrust) {
        for (let i = 0; i < n; i++) {
          let total = 0;
          for (const c of v.thrust) { const t = flight.values[c][i]; if (Number.isFinite(t)) { total += t; thrustHi = Math.max(thrustHi, t); } }
          if (Number.isFinite(total)) { totalMean += total; count++; }
        }
        totalMean = count ? totalMean / count : 1;
        if (v.thrustRange) [thrustLo, thrustHi] = v.thrustRange;
      }
      return { v, track, trail, points, body, thrustLo, thrustHi, totalMean: totalMean || 1, stride };
    });

    // Camera and orbit control, looking at the flight from behind and above.
    const c3 = new THREE.Vector3(center[0], -center[2], center[1]);
    const camera = new THREE.PerspectiveCamera(45, 1, extent / 1000, extent * 100);
    camera.position.set(c3.x - extent * 1.1, c3.y + extent * 0.9, c3.z + extent * 1.3);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(c3);
    controls.update();
    controls.addEventListener("change", () => this.render());
    this.camera = camera;
    this.controls = controls;
    this.followed = -1;
    this.row = 0;
    this.resize();
    this.setRow(0);
  }

  Replay.prototype.resize = function () {
    const el = this.renderer.domElement.parentElement;
    const w = Math.max(200, el.clientWidth), h = Math.max(200, el.clientHeight);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  };

  Replay.prototype.render = function () {
    this.renderer.render(this.scene, this.camera);
  };

  // Three.js coordinates of inertial position p.
  function toThree(p) { return new THREE.Vector3(p[0], -p[2], p[1]); }

  Replay.prototype.position = function (k, row) {
    const p = this.vehicles[k].track.p;
    return [p[0][row], p[1][row], p[2][row]];
  };

  Replay.prototype.setRow = function (row) {
    const values = this.flight.values;
    this.row = row;
    const r = new THREE.Matrix4();
    this.vehicles.forEach((item, k) => {
      const { v, body } = item;
      const p = this.position(k, row);
      body.group.position.set(p[0], p[1], p[2]);
      const a = v.attitude, at = (j) => values[a.columns[j]][row];
      if (a.kind === "q" && [0, 1, 2, 3].every((j) => Number.isFinite(at(j)))) {
        body.group.quaternion.set(at(1), at(2), at(3), at(0)).normalize();
      } else if (a.kind === "R" && a.columns.every((_, j) => Number.isFinite(at(j)))) {
        r.set(at(0), at(1), at(2), 0, at(3), at(4), at(5), 0, at(6), at(7), at(8), 0, 0, 0, 0, 1);
        body.group.quaternion.setFromRotationMatrix(r);
      } else if (a.kind === "rpy" && [0, 1, 2].every((j) => Number.isFinite(at(j)))) {
        body.group.rotation.set(at(0), at(1), at(2), "ZYX"); // R = Rz(yaw) Ry(pitch) Rx(roll)
      }
      if (v.thrust) {
        let total = 0;
        v.thrust.forEach((c, i) => {
          const t = values[c][row];
          total += t;
          const span = item.thrustHi - item.thrustLo;
          thrustColor(body.rotors[i].material.color, span > 0 ? (t - item.thrustLo) / span : 0);
          const tol = 1e-6 * Math.abs(item.thrustHi);
          body.rings[i].visible = !!v.thrustRange && Number.isFinite(t) && (t >= item.thrustHi - tol || t <= item.thrustLo + tol);
        });
        body.arrow.visible = Number.isFinite(total) && total > 0;
        if (body.arrow.visible) body.arrow.setLength(2.5 * body.arm * total / item.totalMean, 0.4 * body.arm, 0.25 * body.arm);
      }
      // The trail through the rows up to this one, ending at the vehicle.
      const j = Math.floor(row / item.stride) + 1;
      const pts = item.points;
      if (item.overwritten !== undefined && item.overwritten < pts.length / 3 - 1) {
        const src = item.overwritten * item.stride;
        for (let c = 0; c < 3; c++) pts[3 * item.overwritten + c] = item.track.p[c][src];
      }
      for (let c = 0; c < 3; c++) pts[3 * j + c] = p[c];
      item.overwritten = j;
      item.trail.geometry.attributes.position.needsUpdate = true;
      item.trail.geometry.setDrawRange(0, j + 1);
    });
    if (this.followed >= 0) {
      const target = toThree(this.position(this.followed, row));
      const delta = target.clone().sub(this.controls.target);
      this.camera.position.add(delta);
      this.controls.target.copy(target);
      this.controls.update();
    }
    this.render();
  };

  Replay.prototype.follow = function (k) {
    this.followed = k;
    if (k >= 0) this.setRow(this.row);
  };

  // How many vehicles are drawn inside the camera's view.
  Replay.prototype.bodiesInView = function () {
    this.camera.updateMatrixWorld();
    let count = 0;
    this.vehicles.forEach((item, k) => {
      const p = toThree(this.position(k, this.row)).project(this.camera);
      if (item.body.group.visible && Math.abs(p.x) <= 1 && Math.abs(p.y) <= 1 && Math.abs(p.z) <= 1) count++;
    });
    return count;
  };

  // Where the replay draws each rotor, for anyone reading the page.
  Replay.rotorPosition = rotorPosition;

  return Replay;
})();
