// The flyer report's 3D flight viewer (three.js r111 from Debian's libjs-three). Each
// <div class="viewer" data-flight="ID"> plays FLYER_FLIGHTS[ID] (media/ID.flight.js, written by
// flyer report: y up, metres): an orbit and zoom camera that follows the creature, play and
// pause, a time slider, the playback speed, the wingtip and centre-of-mass trails and the
// ground grid. window.flyerViewers lists the viewers (the tests drive them as a user would).
(function () {
  "use strict";
  const TRAIL_S = 1.5;
  window.flyerViewers = [];

  function decode(b64, Type) {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    return new Type(bytes.buffer);
  }

  function capsuleMesh(c, material) {
    const a = new THREE.Vector3(c[0], c[1], c[2]);
    const b = new THREE.Vector3(c[3], c[4], c[5]);
    const r = c[6];
    const group = new THREE.Group();
    const axis = b.clone().sub(a);
    const length = axis.length();
    if (length > 1e-9) {
      const cyl = new THREE.Mesh(new THREE.CylinderBufferGeometry(r, r, length, 12, 1, true), material);
      cyl.position.copy(a).add(b).multiplyScalar(0.5);
      cyl.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
      group.add(cyl);
    }
    for (const end of [a, b]) {
      const s = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 12, 8), material);
      s.position.copy(end);
      group.add(s);
    }
    return group;
  }

  function Viewer(element, flight) {
    const meta = flight.meta;
    const B = meta.bodies.length;
    const F = meta.frames;
    // Samples (docs/FORMATS.md): the centre of mass as float32, each body's offset from it and
    // rotation as six 12-bit values packed two in three bytes.
    const comData = decode(flight.com, Float32Array);
    const packed = decode(flight.poses, Uint8Array);
    const values = new Float32Array(F * B * 6);
    for (let i = 0, j = 0; i < values.length; i += 2, j += 3) {
      values[i] = (packed[j] | ((packed[j + 1] & 0xf) << 8)) - 2048;
      values[i + 1] = ((packed[j + 1] >> 4) | (packed[j + 2] << 4)) - 2048;
    }
    const unit = meta.offset_scale;
    const com = (f) => new THREE.Vector3(comData[3 * f], comData[3 * f + 1], comData[3 * f + 2]);
    const pos = (f, b) => { const i = (f * B + b) * 6; return com(f).add(new THREE.Vector3(values[i] * unit, values[i + 1] * unit, values[i + 2] * unit)); };
    const rot = (f, b) => {
      const i = (f * B + b) * 6;
      const x = values[i + 3] / 2047, y = values[i + 4] / 2047, z = values[i + 5] / 2047;
      return new THREE.Quaternion(x, y, z, Math.sqrt(Math.max(0, 1 - x * x - y * y - z * z))).normalize();
    };

    const canvas = document.createElement("canvas");
    canvas.width = 800;
    canvas.height = 450;
    element.appendChild(canvas);
    const controls = document.createElement("div");
    controls.className = "controls";
    controls.innerHTML = '<button type="button" class="play">Pause</button>' +
      '<input type="range" class="time" min="0" step="1">' +
      '<span class="clock"></span><label>speed <select class="speed">' +
      '<option>0.1</option><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option>' +
      "</select></label>";
    element.appendChild(controls);
    const play = controls.querySelector(".play");
    const slider = controls.querySelector(".time");
    const clock = controls.querySelector(".clock");
    const speed = controls.querySelector(".speed");
    slider.max = String(F - 1);

    const renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setSize(canvas.width, canvas.height, false);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xd7e3ee);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x667755, 0.7));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(0.4, 1, 0.3);
    scene.add(sun);
    const grid = new THREE.GridHelper(400, 400, 0x778877, 0xa9b8a9);
    scene.add(grid);
    const camera = new THREE.PerspectiveCamera(45, canvas.width / canvas.height, 0.05, 2000);
    const orbit = new THREE.OrbitControls(camera, canvas);

    const capsule = new THREE.MeshLambertMaterial({ color: 0x262c38 });
    const bodies = meta.bodies.map((b) => {
      const g = new THREE.Group();
      for (const c of b.capsules) g.add(capsuleMesh(c, capsule));
      scene.add(g);
      return g;
    });
    // Membranes and tail: each vertex carried by its body (its position in that body's frame).
    const carried = meta.membranes.flat().concat(meta.tail);
    const wingGeometry = new THREE.BufferGeometry();
    const wingPositions = new Float32Array(carried.length * 3);
    wingGeometry.setAttribute("position", new THREE.BufferAttribute(wingPositions, 3));
    const wing = new THREE.Mesh(wingGeometry, new THREE.MeshLambertMaterial({ color: 0xf29933, side: THREE.DoubleSide }));
    wing.frustumCulled = false;  // its vertices move every frame; no bounds to cull by
    scene.add(wing);

    // Trails: the wingtips (right red, left blue, as in the movies) and the centre of mass.
    const paths = [];
    for (const tip of meta.tips) {
      const p = new Float32Array(F * 3);
      const local = new THREE.Vector3(tip.point[0], tip.point[1], tip.point[2]);
      for (let f = 0; f < F; ++f) local.clone().applyQuaternion(rot(f, tip.body)).add(pos(f, tip.body)).toArray(p, 3 * f);
      paths.push(p);
    }
    const comPath = new Float32Array(F * 3);
    for (let f = 0; f < F; ++f) com(f).toArray(comPath, 3 * f);
    paths.push(comPath);
    const trails = paths.map((p, k) => {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(p, 3));
      const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color: [0xd02020, 0x2050d0, 0x111111][k] }));
      line.frustumCulled = false;
      scene.add(line);
      return line;
    });

    // Start behind and above, at a distance of a few wingspans.
    const start = com(0);
    const span = new THREE.Vector3().fromArray(paths[0], 0).distanceTo(new THREE.Vector3().fromArray(paths[1], 0));
    const d = Math.max(0.3, 2.5 * span);
    camera.position.set(start.x - 0.8 * d, start.y + 0.5 * d, start.z + d);
    orbit.target.copy(start);
    orbit.update();

    let frame = 0, playing = true, time = 0, last = null;
    const self = { canvas: canvas, frames: F, rendered: 0, element: element };

    // The flight at sample position `f` (fractional: positions lerped, rotations slerped).
    function show(f) {
      const t = Math.max(0, Math.min(F - 1, f));
      const k = Math.min(F - 2, Math.floor(t)), s = F > 1 ? t - k : 0;
      const k1 = F > 1 ? k + 1 : k;
      frame = Math.round(t);
      const at = (b) => ({ p: pos(k, b).lerp(pos(k1, b), s), q: rot(k, b).slerp(rot(k1, b), s) });
      const poses = [];
      for (let b = 0; b < B; ++b) {
        poses.push(at(b));
        bodies[b].position.copy(poses[b].p);
        bodies[b].quaternion.copy(poses[b].q);
      }
      carried.forEach((v, i) => {
        new THREE.Vector3(v[1], v[2], v[3]).applyQuaternion(poses[v[0]].q).add(poses[v[0]].p).toArray(wingPositions, 3 * i);
      });
      wingGeometry.attributes.position.needsUpdate = true;
      wingGeometry.computeVertexNormals();
      const n = Math.max(1, Math.round(TRAIL_S / meta.dt));
      const from = Math.max(0, frame - n);
      for (const tr of trails) tr.geometry.setDrawRange(from, frame - from + 1);
      // The camera keeps its offset from the creature as it flies.
      const c = com(k).lerp(com(k1), s);
      camera.position.add(c.clone().sub(orbit.target));
      orbit.target.copy(c);
      orbit.update();
      slider.value = String(frame);
      clock.textContent = "t = " + (t * meta.dt).toFixed(2) + " s";
      renderer.render(scene, camera);
      self.rendered++;
    }

    play.addEventListener("click", () => {
      playing = !playing;
      play.textContent = playing ? "Pause" : "Play";
      last = null;
    });
    slider.addEventListener("input", () => {
      playing = false;
      play.textContent = "Play";
      time = Number(slider.value) * meta.dt;
      show(Number(slider.value));
    });
    function tick(now) {
      if (playing) {
        if (last !== null) time += (now - last) / 1000 * Number(speed.value);
        last = now;
        if (time > (F - 1) * meta.dt) time = 0;
        show(time / meta.dt);
      } else {
        renderer.render(scene, camera);  // the orbit camera still moves
        self.rendered++;
      }
      requestAnimationFrame(tick);
    }
    self.show = show;
    self.frame = () => frame;
    self.pause = () => { if (playing) play.click(); };
    show(0);
    requestAnimationFrame(tick);
    return self;
  }

  for (const el of document.querySelectorAll(".viewer[data-flight]")) {
    const flight = (window.FLYER_FLIGHTS || {})[el.dataset.flight];
    if (!flight) {
      el.textContent = "No flight data for " + el.dataset.flight + ".";
      continue;
    }
    window.flyerViewers.push(Viewer(el, flight));
  }
})();
