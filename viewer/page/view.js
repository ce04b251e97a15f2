// The wbp view page's script (docs/view.md): reads the embedded view data (viewer/view_data.h),
// builds the three.js scene (robot, contact surfaces, forces, cones, CoM), plays it, and draws
// the plots with canvas 2D. URL hash options: #t=SECONDS or #knot=K (open paused there),
// &hide=robot (draw no robot), &cones=1, &play=1.
'use strict';
(function () {
  const D = JSON.parse(document.getElementById('wbp-data').textContent);
  const H = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    if (!kv) return;
    const i = kv.indexOf('=');
    H[i < 0 ? kv : kv.slice(0, i)] = i < 0 ? '1' : decodeURIComponent(kv.slice(i + 1));
  });

  function bytes(text) {
    const s = atob(text);
    const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
    return u.buffer;
  }

  // ---- Samples and knots -------------------------------------------------------------------
  const times = D.samples.t;
  const nb = D.samples.bodies;
  const poses = new Float32Array(bytes(D.samples.poses));
  const comSamples = new Float32Array(bytes(D.samples.com));
  const t0 = times[0];
  const t1 = times[times.length - 1];
  const knotT = D.knots.t;
  const isPlan = D.kind === 'plan';
  const contacts = D.contacts || [];

  // Index i and fraction f with times[i] <= t <= times[i + 1].
  function sampleAt(t) {
    if (t <= t0 || times.length === 1) return [0, 0];
    if (t >= t1) return [times.length - 2, 1];
    let lo = 0, hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return [lo, (t - times[lo]) / (times[lo + 1] - times[lo])];
  }
  // The knot whose variables act at t (backward Euler: knot k on (t[k-1], t[k]]).
  function knotAt(t) {
    let k = 0;
    while (k < knotT.length - 1 && knotT[k] < t - 1e-12) ++k;
    return k;
  }
  // The knot nearest to t.
  function nearestKnot(t) {
    let best = 0;
    for (let k = 1; k < knotT.length; ++k) {
      if (Math.abs(knotT[k] - t) < Math.abs(knotT[best] - t)) best = k;
    }
    return best;
  }

  // ---- three.js scene (z up) ---------------------------------------------------------------
  THREE.Object3D.DefaultUp.set(0, 0, 1);
  const container = document.getElementById('scene');
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f2);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.005, 500);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x707070, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  function material(rgba, extra) {
    const m = new THREE.MeshPhongMaterial(Object.assign({
      color: new THREE.Color(rgba[0], rgba[1], rgba[2]), shininess: 20,
      transparent: rgba[3] < 1, opacity: rgba[3]}, extra || {}));
    return m;
  }

  // A capsule along z: radius r, cylinder length l (caps excluded).
  function capsuleGeometry(r, l) {
    const points = [];
    const n = 10;
    for (let i = 0; i <= n; ++i) {
      const a = -Math.PI / 2 + (i / n) * Math.PI / 2;
      points.push(new THREE.Vector2(r * Math.cos(a), -l / 2 + r * Math.sin(a)));
    }
    for (let i = 0; i <= n; ++i) {
      const a = (i / n) * Math.PI / 2;
      points.push(new THREE.Vector2(r * Math.cos(a), l / 2 + r * Math.sin(a)));
    }
    const g = new THREE.LatheGeometry(points, 20);
    g.rotateX(Math.PI / 2);
    return g;
  }

  const meshGeometries = D.geometry.meshes.map(function (m) {
    const q = new Uint16Array(bytes(m.positions));
    const p = new Float32Array(q.length);
    for (let i = 0; i < q.length; ++i) {
      const a = i % 3;
      p[i] = m.lo[a] + (q[i] / 65535) * (m.hi[a] - m.lo[a]);
    }
    const index = m.index_bytes === 2 ? new Uint16Array(bytes(m.indices))
                                      : new Uint32Array(bytes(m.indices));
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setIndex(new THREE.BufferAttribute(index, 1));
    g.computeVertexNormals();
    return g;
  });

  const robot = new THREE.Group();
  const bodies = [];
  for (let b = 0; b < nb; ++b) {
    const g = new THREE.Group();
    bodies.push(g);
    robot.add(g);
  }
  D.geometry.shapes.forEach(function (s) {
    let g;
    if (s.type === 'box') g = new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
    else if (s.type === 'sphere') g = new THREE.SphereBufferGeometry(s.radius, 24, 16);
    else if (s.type === 'cylinder') {
      g = new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 24);
      g.rotateX(Math.PI / 2);
    } else if (s.type === 'capsule') g = capsuleGeometry(s.radius, s.length);
    else g = meshGeometries[s.mesh];
    const mesh = new THREE.Mesh(g, material(s.rgba, s.type === 'mesh' ? {flatShading: true} : {}));
    mesh.matrixAutoUpdate = false;
    mesh.matrix.fromArray(s.X_BG);
    mesh.name = s.name;
    bodies[s.body].add(mesh);
  });
  if (H.hide !== 'robot') scene.add(robot);

  // ---- Size of the robot and of the motion -------------------------------------------------
  function setRobotPose(t) {
    const [i, f] = sampleAt(t);
    const j = Math.min(i + 1, times.length - 1);
    const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
    for (let b = 0; b < nb; ++b) {
      const A = (i * nb + b) * 7, B = (j * nb + b) * 7;
      bodies[b].position.set(poses[A] + f * (poses[B] - poses[A]),
                             poses[A + 1] + f * (poses[B + 1] - poses[A + 1]),
                             poses[A + 2] + f * (poses[B + 2] - poses[A + 2]));
      qa.set(poses[A + 3], poses[A + 4], poses[A + 5], poses[A + 6]);
      qb.set(poses[B + 3], poses[B + 4], poses[B + 5], poses[B + 6]);
      THREE.Quaternion.slerp(qa, qb, bodies[b].quaternion, f);
    }
    const c = [0, 1, 2].map(function (a) {
      return comSamples[3 * i + a] + f * (comSamples[3 * j + a] - comSamples[3 * i + a]);
    });
    robot.updateMatrixWorld(true);
    return new THREE.Vector3(c[0], c[1], c[2]);
  }
  const motionBox = new THREE.Box3();
  for (let i = 0; i < times.length; i += Math.max(1, Math.floor(times.length / 40))) {
    setRobotPose(times[i]);
    motionBox.union(new THREE.Box3().setFromObject(robot));
  }
  setRobotPose(t1);
  motionBox.union(new THREE.Box3().setFromObject(robot));
  setRobotPose(t0);
  const robotBox = new THREE.Box3().setFromObject(robot);
  if (robotBox.isEmpty()) robotBox.set(new THREE.Vector3(-0.1, -0.1, -0.1), new THREE.Vector3(0.1, 0.1, 0.1));
  if (motionBox.isEmpty()) motionBox.copy(robotBox);
  const robotSize = Math.max(robotBox.getSize(new THREE.Vector3()).length(), 0.05);

  // ---- Scene surfaces ----------------------------------------------------------------------
  const surfaces = (D.scene && D.scene.surfaces) || [];
  const floorMaterial = material([0.82, 0.82, 0.78, 1], {side: THREE.DoubleSide});
  const stepMaterial = material([0.62, 0.66, 0.72, 1], {side: THREE.DoubleSide});
  const barMaterial = material([0.45, 0.35, 0.25, 1]);
  const span = motionBox.getSize(new THREE.Vector3()).length() + 2 * robotSize;
  const center = motionBox.getCenter(new THREE.Vector3());
  const unbounded = surfaces.filter(function (s) { return s.type === 'plane' && s.region.length === 0; });
  function vec(a) { return new THREE.Vector3(a[0], a[1], a[2]); }
  function addGround(point, normal) {
    const n = vec(normal).normalize();
    const rot = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
    // The ground's centre: the motion's centre projected onto the plane.
    const p = vec(point);
    const c = center.clone().sub(n.clone().multiplyScalar(center.clone().sub(p).dot(n)));
    const size = Math.max(1, Math.ceil(span * 1.5 / robotSize * 2) * robotSize / 2);
    const grid = new THREE.GridHelper(size, Math.max(4, Math.round(size / (robotSize / 2))),
                                      0x999990, 0xbbbbb4);
    grid.quaternion.copy(rot);
    grid.position.copy(c).add(n.clone().multiplyScalar(1e-4));
    scene.add(grid);
    const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size), floorMaterial);
    plane.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
    plane.position.copy(c);
    scene.add(plane);
  }
  surfaces.forEach(function (s) {
    if (s.type === 'plane' && s.region.length === 0) {
      addGround(s.point, s.normal);
    } else if (s.type === 'plane') {
      // A bounded face (a step's top): a prism down to the unbounded plane below it, if any.
      const n = vec(s.normal).normalize();
      let depth = 0.02;
      unbounded.forEach(function (u) {
        const d = vec(s.point).sub(vec(u.point)).dot(n);
        if (d > 1e-6 && Math.abs(vec(u.normal).normalize().dot(n) - 1) < 1e-6) depth = d;
      });
      const top = s.region.map(vec);
      const bottom = top.map(function (p) { return p.clone().sub(n.clone().multiplyScalar(depth)); });
      const g = new THREE.Geometry();
      top.forEach(function (p) { g.vertices.push(p); });
      bottom.forEach(function (p) { g.vertices.push(p); });
      const m = top.length;
      for (let i = 1; i + 1 < m; ++i) {
        g.faces.push(new THREE.Face3(0, i, i + 1));
        g.faces.push(new THREE.Face3(m, m + i + 1, m + i));
      }
      for (let i = 0; i < m; ++i) {
        const a = i, b = (i + 1) % m;
        g.faces.push(new THREE.Face3(a, m + a, m + b));
        g.faces.push(new THREE.Face3(a, m + b, b));
      }
      g.computeFaceNormals();
      scene.add(new THREE.Mesh(g, stepMaterial));
    } else if (s.type === 'bar') {
      const a = vec(s.end_a), b = vec(s.end_b);
      const g = new THREE.CylinderBufferGeometry(Math.max(s.radius, 0.01), Math.max(s.radius, 0.01),
                                                 a.distanceTo(b), 20);
      const bar = new THREE.Mesh(g, barMaterial);
      bar.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
      bar.position.copy(a).add(b).multiplyScalar(0.5);
      scene.add(bar);
    }
  });
  let groundZ = 0;
  if (unbounded.length > 0) groundZ = unbounded[0].point[2];
  if (surfaces.length === 0) addGround([0, 0, 0], [0, 0, 1]);

  // ---- Forces, cones, CoM ------------------------------------------------------------------
  const weight = D.weight || 1;
  const arrowPerWeight = 0.6 * robotSize;  // arrow length (m) of a force equal to m |g|
  const palette = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b',
                   '#e377c2', '#7f7f7f', '#bcbd22'];
  const forceArrows = [], cones = [], markers = [];
  contacts.forEach(function (c, j) {
    const color = new THREE.Color(palette[j % palette.length]);
    const arrowMaterial = new THREE.MeshPhongMaterial({color: color});
    const arrow = new THREE.Group();
    // A unit arrow along +y (shaft and head), scaled to the force's length in render().
    const shaft = new THREE.Mesh(new THREE.CylinderBufferGeometry(1, 1, 1, 10), arrowMaterial);
    const head = new THREE.Mesh(new THREE.ConeBufferGeometry(1, 1, 12), arrowMaterial);
    arrow.add(shaft, head);
    arrow.userData = {shaft: shaft, head: head};
    scene.add(arrow);
    forceArrows.push(arrow);
    const h = 0.25 * robotSize;
    const coneGeometry = new THREE.ConeBufferGeometry(Math.max(c.mu, 0.01) * h, h, 24, 1, true);
    coneGeometry.translate(0, -h / 2, 0);  // apex at the origin, opening towards -y
    const cone = new THREE.Mesh(coneGeometry, new THREE.MeshBasicMaterial(
        {color: color, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false}));
    scene.add(cone);
    cones.push(cone);
    const marker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.012 * robotSize, 12, 8),
                                  new THREE.MeshBasicMaterial({color: color}));
    scene.add(marker);
    markers.push(marker);
  });
  const comMarker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.025 * robotSize, 16, 12),
                                   new THREE.MeshBasicMaterial({color: 0x000000, depthTest: false}));
  comMarker.renderOrder = 10;
  const comShadow = new THREE.Mesh(new THREE.RingBufferGeometry(0.015 * robotSize, 0.03 * robotSize, 24),
                                   new THREE.MeshBasicMaterial({color: 0x000000, side: THREE.DoubleSide}));
  const comLineGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
  const comLine = new THREE.Line(comLineGeometry, new THREE.LineDashedMaterial(
      {color: 0x000000, dashSize: 0.02 * robotSize, gapSize: 0.015 * robotSize}));
  scene.add(comMarker, comShadow, comLine);

  // ---- Camera ------------------------------------------------------------------------------
  const target = motionBox.getCenter(new THREE.Vector3());
  const radius = 0.5 * motionBox.getSize(new THREE.Vector3()).length();
  const distance = 1.15 * radius / Math.sin(THREE.MathUtils ? THREE.MathUtils.degToRad(20) : 0.349);
  camera.position.copy(target).add(new THREE.Vector3(0.55, -1.0, 0.45).normalize().multiplyScalar(distance));
  camera.lookAt(target);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(target);
  controls.update();

  // ---- State and drawing -------------------------------------------------------------------
  const ui = {
    play: document.getElementById('play'), prev: document.getElementById('prev'),
    next: document.getElementById('next'), speed: document.getElementById('speed'),
    scrub: document.getElementById('scrub'), time: document.getElementById('time'),
    forces: document.getElementById('show_forces'), cones: document.getElementById('show_cones'),
    com: document.getElementById('show_com'), shot: document.getElementById('shot'),
    info: document.getElementById('info')};
  ui.cones.checked = !!(D.options && D.options.friction_cones) || H.cones === '1';
  let now = t0;
  let playing = false;

  function render() {
    const com = setRobotPose(now);
    const k = knotAt(now);
    contacts.forEach(function (c, j) {
      const active = c.active[k];
      const p = vec(c.point[k]);
      const F = vec(c.force[k]);
      const n = vec(c.normal[k]).normalize();
      const length = F.length() / weight * arrowPerWeight;
      const arrow = forceArrows[j];
      arrow.visible = ui.forces.checked && length > 1e-4;
      if (arrow.visible) {
        const headLength = Math.min(0.05 * robotSize, 0.4 * length);
        const radius = 0.008 * robotSize;
        arrow.position.copy(p);
        arrow.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), F.clone().normalize());
        arrow.userData.shaft.scale.set(radius, length - headLength, radius);
        arrow.userData.shaft.position.set(0, (length - headLength) / 2, 0);
        arrow.userData.head.scale.set(2.5 * radius, headLength, 2.5 * radius);
        arrow.userData.head.position.set(0, length - headLength / 2, 0);
      }
      cones[j].visible = ui.cones.checked && active && c.kind !== 'grasp';
      cones[j].position.copy(p);
      cones[j].quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), n);
      markers[j].visible = active;
      markers[j].position.copy(p);
    });
    comMarker.visible = comShadow.visible = comLine.visible = ui.com.checked;
    comMarker.position.copy(com);
    comShadow.position.set(com.x, com.y, groundZ + 2e-4);
    comLineGeometry.setFromPoints([com, new THREE.Vector3(com.x, com.y, groundZ)]);
    comLine.computeLineDistances();
    renderer.render(scene, camera);
    const span = t1 - t0;
    ui.scrub.value = span > 0 ? Math.round(1000 * (now - t0) / span) : 0;
    ui.time.textContent = 't = ' + now.toFixed(3) + ' s' +
        (isPlan ? '  knot ' + nearestKnot(now) + ' / ' + (knotT.length - 1) : '  posture ' + nearestKnot(now));
    plots.forEach(function (p) { p.cursor(now); });
  }

  function resize() {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    plots.forEach(function (p) { p.layout(); });
    render();
  }

  // ---- Plots (canvas 2D) -------------------------------------------------------------------
  const plots = [];
  const right = document.getElementById('right');
  // series: [{name, color, y: [per knot]}]; opts: {shade: [[ta, tb]], log, bars, line: y}
  function Plot(title, unit, series, opts) {
    opts = opts || {};
    const canvas = document.createElement('canvas');
    canvas.className = 'plot';
    canvas.title = title;
    right.appendChild(canvas);
    const height = opts.height || 118;
    let image = null, W = 0;
    const margin = {l: 54, r: 8, t: 16, b: 18};
    function x(t) { return margin.l + (t1 > t0 ? (t - t0) / (t1 - t0) : 0) * (W - margin.l - margin.r); }
    let lo = Infinity, hi = -Infinity;
    series.forEach(function (s) {
      s.y.forEach(function (v) {
        if (!isFinite(v) || (opts.log && v <= 0)) return;
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      });
    });
    if (opts.line !== undefined) { lo = Math.min(lo, opts.line); hi = Math.max(hi, opts.line); }
    if (opts.bars) lo = Math.min(lo, 0);
    const zeroBased = opts.bars && lo === 0;
    if (!isFinite(lo)) { lo = opts.log ? 1e-12 : 0; hi = opts.log ? 1 : 1; }
    if (opts.log) { lo = Math.pow(10, Math.floor(Math.log10(lo))); hi = Math.pow(10, Math.ceil(Math.log10(hi))); if (hi <= lo) hi = lo * 10; }
    else {
      const pad = 0.06 * (hi - lo || Math.abs(hi) || 1);
      if (!zeroBased) lo -= pad;
      hi += pad;
    }
    function y(v) {
      const u = opts.log ? (Math.log10(Math.max(v, lo)) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo))
                         : (v - lo) / (hi - lo);
      return height - margin.b - u * (height - margin.t - margin.b);
    }
    function draw() {
      const g = canvas.getContext('2d', {willReadFrequently: true});
      g.fillStyle = '#fff';
      g.fillRect(0, 0, W, height);
      g.fillStyle = 'rgba(60,120,200,0.13)';
      (opts.shade || []).forEach(function (r) { g.fillRect(x(r[0]), margin.t, Math.max(1, x(r[1]) - x(r[0])), height - margin.t - margin.b); });
      g.strokeStyle = '#999';
      g.strokeRect(margin.l, margin.t, W - margin.l - margin.r, height - margin.t - margin.b);
      g.fillStyle = '#222';
      g.font = '11px sans-serif';
      g.fillText(title + (unit ? ' (' + unit + ')' : ''), margin.l, 11);
      g.fillStyle = '#555';
      g.textAlign = 'right';
      const ticks = opts.log ? [lo, Math.sqrt(lo * hi), hi] : [lo, (lo + hi) / 2, hi];
      ticks.forEach(function (v) { g.fillText(opts.log ? v.toExponential(0) : (Math.abs(v) < 1e-9 ? '0' : v.toPrecision(3)), margin.l - 4, y(v) + 4); });
      g.textAlign = 'left';
      g.fillText(t0.toFixed(2) + ' s', margin.l, height - 5);
      g.textAlign = 'right';
      g.fillText(t1.toFixed(2) + ' s', W - margin.r, height - 5);
      if (opts.line !== undefined) {
        g.strokeStyle = '#c00';
        g.setLineDash([4, 3]);
        g.beginPath(); g.moveTo(margin.l, y(opts.line)); g.lineTo(W - margin.r, y(opts.line)); g.stroke();
        g.setLineDash([]);
      }
      let legendX = W - margin.r;
      series.slice().reverse().forEach(function (s) {
        g.strokeStyle = g.fillStyle = s.color;
        g.lineWidth = 1.5;
        if (opts.bars) {
          s.y.forEach(function (v, k) {
            if (k === 0) return;
            g.fillRect(x(knotT[k - 1]) + 1, y(v), Math.max(1, x(knotT[k]) - x(knotT[k - 1]) - 2), y(Math.max(lo, 0)) - y(v));
          });
        } else {
          g.beginPath();
          s.y.forEach(function (v, k) { if (k === 0) g.moveTo(x(knotT[k]), y(v)); else g.lineTo(x(knotT[k]), y(v)); });
          g.stroke();
          if (opts.dots) s.y.forEach(function (v, k) { g.fillRect(x(knotT[k]) - 1.5, y(v) - 1.5, 3, 3); });
        }
        g.lineWidth = 1;
        if (series.length > 1) {
          g.textAlign = 'right';
          g.fillText(s.name, legendX, 11);
          legendX -= g.measureText(s.name).width + 10;
        }
      });
      g.textAlign = 'left';
      image = g.getImageData(0, 0, canvas.width, canvas.height);
    }
    const plot = {
      layout: function () {
        W = Math.max(200, right.clientWidth - 2);
        canvas.width = W;
        canvas.height = height;
        draw();
      },
      cursor: function (t) {
        if (!image) return;
        const g = canvas.getContext('2d', {willReadFrequently: true});
        g.putImageData(image, 0, 0);
        g.strokeStyle = '#000';
        g.beginPath(); g.moveTo(x(t), margin.t); g.lineTo(x(t), height - margin.b); g.stroke();
      }};
    canvas.addEventListener('click', function (e) {
      const r = canvas.getBoundingClientRect();
      const u = (e.clientX - r.left - margin.l) / (W - margin.l - margin.r);
      setTime(t0 + Math.min(1, Math.max(0, u)) * (t1 - t0));
    });
    plots.push(plot);
    return plot;
  }

  function column(rows, i) { return rows.map(function (r) { return r[i]; }); }
  function shadeOf(active) {
    const out = [];
    for (let k = 1; k < active.length; ++k) {
      if (active[k]) out.push([knotT[k - 1], knotT[k]]);
    }
    if (active.length && active[0]) out.push([knotT[0], knotT[0] + 0.002 * (t1 - t0)]);
    return out;
  }
  if (isPlan) {
    const K = D.knots;
    // The contact schedule: one row per contact, filled where active.
    const schedule = document.createElement('canvas');
    schedule.className = 'plot';
    right.appendChild(schedule);
    (function () {
      let image = null, W = 0;
      const row = 13, top = 16, left = 120, height = top + row * contacts.length + 6;
      function x(t) { return left + (t1 > t0 ? (t - t0) / (t1 - t0) : 0) * (W - left - 8); }
      plots.push({
        layout: function () {
          W = Math.max(200, right.clientWidth - 2);
          schedule.width = W;
          schedule.height = height;
          const g = schedule.getContext('2d', {willReadFrequently: true});
          g.fillStyle = '#fff';
          g.fillRect(0, 0, W, height);
          g.fillStyle = '#222';
          g.font = '11px sans-serif';
          g.fillText('contact schedule (filled: active)', 4, 11);
          contacts.forEach(function (c, j) {
            g.fillStyle = palette[j % palette.length];
            g.fillText(c.name + (c.free_schedule ? ' (free)' : ''), 4, top + row * j + 10);
            shadeOf(c.active).forEach(function (r) { g.fillRect(x(r[0]), top + row * j + 1, Math.max(1, x(r[1]) - x(r[0])), row - 3); });
            g.strokeStyle = '#ccc';
            g.strokeRect(left, top + row * j + 1, W - left - 8, row - 3);
          });
          image = g.getImageData(0, 0, W, height);
        },
        cursor: function (t) {
          if (!image) return;
          const g = schedule.getContext('2d', {willReadFrequently: true});
          g.putImageData(image, 0, 0);
          g.strokeStyle = '#000';
          g.beginPath(); g.moveTo(x(t), top); g.lineTo(x(t), height - 4); g.stroke();
        }});
    })();
    Plot('CoM position', 'm', [{name: 'x', color: '#d62728', y: column(K.com, 0)},
                               {name: 'y', color: '#2ca02c', y: column(K.com, 1)},
                               {name: 'z', color: '#1f77b4', y: column(K.com, 2)}]);
    Plot('CoM velocity', 'm/s', [{name: 'x', color: '#d62728', y: column(K.com_velocity, 0)},
                                 {name: 'y', color: '#2ca02c', y: column(K.com_velocity, 1)},
                                 {name: 'z', color: '#1f77b4', y: column(K.com_velocity, 2)}]);
    Plot('centroidal angular momentum', 'kg m^2/s',
         [{name: 'x', color: '#d62728', y: column(K.angular_momentum, 0)},
          {name: 'y', color: '#2ca02c', y: column(K.angular_momentum, 1)},
          {name: 'z', color: '#1f77b4', y: column(K.angular_momentum, 2)}]);
    contacts.forEach(function (c, j) {
      Plot('normal force ' + c.name + ' (shaded: scheduled active)', 'N',
           [{name: c.name, color: palette[j % palette.length], y: c.normal_force}],
           {shade: shadeOf(c.active), height: 84});
    });
    Plot('time step h[k]', 's', [{name: 'h', color: '#555', y: K.h}], {bars: true, height: 90});
    if (K.residual) {
      Plot('worst wbp check residual per knot (scaled; dashed: tolerance)', '',
           [{name: 'residual', color: '#9467bd', y: K.residual}],
           {log: true, dots: true, line: D.check.tolerance, height: 100});
    }
  } else {
    const p = document.createElement('p');
    p.style.padding = '8px';
    p.textContent = 'Posture view: ' + times.length + ' posture(s), one per second; no plan data to plot.';
    right.appendChild(p);
  }

  // ---- Info, controls ----------------------------------------------------------------------
  const lines = [D.title + ': ' + D.model.name + ', ' + D.model.mass.toFixed(2) + ' kg, robot from its ' +
                 D.geometry.source + ' geometry'];
  if (isPlan) {
    lines.push(knotT.length + ' knots, ' + (t1 - t0).toFixed(3) + ' s; solver ' + (D.solver.backend || '-') +
               ' ' + (D.solver.solved ? 'solved' : 'NOT solved') + ' (' + D.solver.status + ')');
    if (D.check) {
      lines.push('wbp check: ' + (D.check.ok ? 'PASS' : 'FAIL') + ', worst ' + D.check.worst_category + ' ' +
                 D.check.worst.toExponential(2) + ' at knot ' + D.check.worst_knot);
    }
    lines.push('force arrows: m|g| = ' + weight.toFixed(1) + ' N drawn ' + arrowPerWeight.toFixed(2) + ' m long');
  }
  ui.info.textContent = lines.join('\n');

  function setTime(t) {
    now = Math.min(t1, Math.max(t0, t));
    render();
  }
  function setPlaying(on) {
    playing = on && t1 > t0;
    ui.play.textContent = playing ? 'pause' : 'play';
  }
  ui.play.addEventListener('click', function () {
    if (!playing && now >= t1) now = t0;
    setPlaying(!playing);
  });
  ui.scrub.addEventListener('input', function () {
    setPlaying(false);
    setTime(t0 + (ui.scrub.value / 1000) * (t1 - t0));
  });
  function step(d) {
    setPlaying(false);
    const k = nearestKnot(now);
    let next = k + d;
    if (d > 0 && knotT[k] > now + 1e-9) next = k;
    if (d < 0 && knotT[k] < now - 1e-9) next = k;
    setTime(knotT[Math.min(knotT.length - 1, Math.max(0, next))]);
  }
  ui.prev.addEventListener('click', function () { step(-1); });
  ui.next.addEventListener('click', function () { step(1); });
  [ui.forces, ui.cones, ui.com].forEach(function (box) { box.addEventListener('change', render); });
  ui.shot.addEventListener('click', function () {
    render();
    const a = document.createElement('a');
    a.href = renderer.domElement.toDataURL('image/png');
    a.download = (D.title || 'wbp_view').replace(/[^A-Za-z0-9_.-]/g, '_') + '_t' + now.toFixed(3) + '.png';
    document.body.appendChild(a);
    a.click();
    a.remove();
  });
  document.addEventListener('keydown', function (e) {
    if (e.target && e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); ui.play.click(); }
    if (e.key === 'ArrowLeft') step(-1);
    if (e.key === 'ArrowRight') step(1);
  });
  controls.addEventListener('change', function () { if (!playing) render(); });
  window.addEventListener('resize', resize);

  let last = null;
  function frame(ms) {
    if (playing) {
      if (last !== null) {
        now += ((ms - last) / 1000) * parseFloat(ui.speed.value);
        if (now > t1) now = t0 + (now - t1) % Math.max(t1 - t0, 1e-9);
      }
      render();
    }
    last = ms;
    requestAnimationFrame(frame);
  }

  // Start: #t= or #knot= opens paused there; otherwise playing from the start (#play=0: paused).
  if (H.knot !== undefined) now = knotT[Math.min(knotT.length - 1, Math.max(0, parseInt(H.knot, 10) || 0))];
  else if (H.t !== undefined) now = Math.min(t1, Math.max(t0, parseFloat(H.t) || 0));
  resize();
  setPlaying(H.t === undefined && H.knot === undefined && H.play !== '0');
  requestAnimationFrame(frame);

  // For tests: the robot's bounding box on screen (CSS pixels) at the time shown.
  const box = new THREE.Box3().setFromObject(robot);
  const rect = renderer.domElement.getBoundingClientRect();
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < 8; ++i) {
    const p = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                i & 4 ? box.max.z : box.min.z).project(camera);
    const sx = rect.left + (p.x + 1) / 2 * rect.width, sy = rect.top + (1 - p.y) / 2 * rect.height;
    x0 = Math.min(x0, sx); y0 = Math.min(y0, sy); x1 = Math.max(x1, sx); y1 = Math.max(y1, sy);
  }
  console.log('WBP_ROBOT_BOX ' + [x0, y0, x1, y1].map(function (v) { return Math.round(v); }).join(' ') +
              ' t=' + now.toFixed(4));
  console.log('WBP_READY');
})();
