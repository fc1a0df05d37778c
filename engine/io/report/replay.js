// The 3D replay (docs/report.md): three.js, world frame with z up. The ground grid is fixed
// in the world; the camera follows the first body's base. Links are drawn from recorded
// link positions (parent to child), feet from the bodies' contact points (oriented by the
// foot link's recorded quaternion, else by the heading of the hips), the CoP and support
// polygon when recorded, couplings (cuffs) as springs. Left links ("l_", "left") and right
// links ("r_", "right") and each body have their own colour.
'use strict';
const BODY_COLORS = [  // [centre, left, right] per body (Okabe & Ito's colour-blind-safe hues)
  [0x404040, 0x0072b2, 0xd55e00], [0x009e73, 0x56b4e9, 0xe69f00], [0xcc79a7, 0x7a4f9e, 0x8c6d1f]];

function side(name) {
  if (/^(l_|left)/i.test(name)) return 1;
  if (/^(r_|right)/i.test(name)) return 2;
  return 0;
}
function hex(c) { return '#' + c.toString(16).padStart(6, '0'); }

// three.js as a module, loaded once: page.js starts this before it decodes its data and draws
// its charts, so that the inflating and compiling overlap them.
let THREE_PROMISE = null;
function threeModule() { return THREE_PROMISE || (THREE_PROMISE = loadThree()); }
async function loadThree() {   // deflated and base64-encoded in the page (engine/io/report.cc)
  const src = new TextDecoder().decode(await inflate(b85bytes(document.getElementById('three-src').textContent.trim())));
  const url = URL.createObjectURL(new Blob([src], {type: 'text/javascript'}));
  try { return await import(url); } finally { URL.revokeObjectURL(url); }
}

async function startReplay(box, DATA, decoded, EVENTS) {
  const M = DATA.manifest || {}, R = DATA.report || {};
  const {t: T, cols: C} = decoded;
  const bodies = (M.bodies || []).map((b, bi) => ({
    name: b.name, index: bi,
    links: b.links.filter(l => C[`${b.name}.${l.name}.pos[0]`]),
    all: b.links,
  })).filter(b => b.links.length);
  if (!bodies.length || T.length < 1) {
    box.innerHTML = '<p class="muted">No link positions were recorded, so there is nothing to replay ' +
      '(add e.g. <code>robot.pelvis.pos, robot.l_foot.pos, ...</code> to <code>record</code>).</p>';
    return {time: () => null, frames: () => 0, hover() {}, setTime() {}, play() {}, pause() {}, playing: () => false, stats: {bodies: 0}};
  }
  const THREE = await threeModule();
  const canvas = document.createElement('canvas');
  box.appendChild(canvas);
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    throw new Error('WebGL is not available in this browser (' + (e.message || e) + ')');
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f6f8);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(3, -4, 8);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.05, 200);
  camera.up.set(0, 0, 1);
  const gz = R.ground_z || 0;
  const V = (x, y, z) => new THREE.Vector3(x, y, z);
  const get = (name, k) => C[name] ? C[name][k] : NaN;
  const pos = (b, l, k) => V(get(`${b}.${l}.pos[0]`, k), get(`${b}.${l}.pos[1]`, k), get(`${b}.${l}.pos[2]`, k));
  const quat = (b, l, k) => C[`${b}.${l}.quat[0]`]
    ? new THREE.Quaternion(get(`${b}.${l}.quat[0]`, k), get(`${b}.${l}.quat[1]`, k), get(`${b}.${l}.quat[2]`, k), get(`${b}.${l}.quat[3]`, k))
    : null;

  // The ground: a grid fixed in the world (1 m and 0.25 m lines), the world axes at the origin.
  const ext = {x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity};
  for (const b of bodies) for (const l of b.links) for (let k = 0; k < T.length; k++) {
    const p = pos(b.name, l.name, k);
    if (!Number.isFinite(p.x)) continue;
    ext.x0 = Math.min(ext.x0, p.x); ext.x1 = Math.max(ext.x1, p.x); ext.y0 = Math.min(ext.y0, p.y); ext.y1 = Math.max(ext.y1, p.y);
  }
  const half = Math.ceil(Math.max(4, Math.abs(ext.x0), Math.abs(ext.x1), Math.abs(ext.y0), Math.abs(ext.y1)) + 2);
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(2 * half, 2 * half), new THREE.MeshLambertMaterial({color: 0xe8eae6}));
  plane.position.z = gz - 0.001;
  scene.add(plane);
  for (const [step, color] of [[0.25, 0xd4d7d2], [1, 0x9da39a]]) {
    const g = new THREE.GridHelper(2 * half, Math.round(2 * half / step), color, color);
    g.rotation.x = Math.PI / 2;
    g.position.z = gz + (step === 1 ? 0.0008 : 0.0004);
    scene.add(g);
  }
  const axes = new THREE.AxesHelper(0.5);
  axes.position.z = gz + 0.002;
  scene.add(axes);

  // The first body's path on the ground (where it walked and turned).
  const b0 = bodies[0];
  const baseName = C[`${b0.name}.base.pos[0]`] ? null : b0.links[0].name;
  const basePos = k => baseName === null ? V(get(`${b0.name}.base.pos[0]`, k), get(`${b0.name}.base.pos[1]`, k), get(`${b0.name}.base.pos[2]`, k))
                                         : pos(b0.name, baseName, k);
  {
    const pts = [];
    for (let k = 0; k < T.length; k++) { const p = basePos(k); if (Number.isFinite(p.x)) pts.push(V(p.x, p.y, gz + 0.003)); }
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({color: 0x999999})));
  }

  // Links: a cylinder from each recorded link to its recorded parent, a sphere at each link.
  const up = V(0, 1, 0);
  const sphereG = new THREE.SphereGeometry(1, 12, 8), cylG = new THREE.CylinderGeometry(1, 1, 1, 10);
  const drawn = [];
  const legend = [];
  const groups = {}, bodyMats = {};   // per body: its group (shown or hidden) and materials (opaque or see-through)
  for (const b of bodies) { groups[b.name] = new THREE.Group(); scene.add(groups[b.name]); bodyMats[b.name] = []; }
  const addTo = (b, obj) => { groups[b].add(obj); const ms = Array.isArray(obj.material) ? obj.material : [obj.material]; for (const m of ms) if (m && !bodyMats[b].includes(m)) bodyMats[b].push(m); };
  for (const b of bodies) {
    const pal = BODY_COLORS[b.index % BODY_COLORS.length];
    const mats = pal.map(c => new THREE.MeshLambertMaterial({color: c}));
    legend.push(`<span><i style="background:${hex(pal[0])}"></i>${b.name}</span><span><i style="background:${hex(pal[1])}"></i>${b.name} left</span>` +
                `<span><i style="background:${hex(pal[2])}"></i>${b.name} right</span>`);
    const byName = {};
    for (const l of b.all) byName[l.name] = l;
    for (const l of b.links) {
      const s = new THREE.Mesh(sphereG, mats[side(l.name)]);
      s.scale.setScalar(0.022);
      addTo(b.name, s);
      drawn.push({kind: 'joint', body: b.name, link: l.name, mesh: s});
      // the nearest recorded ancestor
      let p = l.parent;
      while (p && !C[`${b.name}.${p}.pos[0]`]) p = byName[p] ? byName[p].parent : null;
      if (!p) continue;
      const c = new THREE.Mesh(cylG, mats[side(l.name) || side(p)]);
      addTo(b.name, c);
      drawn.push({kind: 'bone', body: b.name, link: l.name, parent: p, mesh: c});
    }
  }

  // Feet: the contact points of each link that has them, a flat outline and a dot per point
  // (filled when within 5 mm of the ground).
  const feet = [];
  for (const b of bodies) {
    const pal = BODY_COLORS[b.index % BODY_COLORS.length];
    const per = {};
    for (const c of ((R.bodies || []).find(x => x.name === b.name) || {contacts: []}).contacts) {
      if (!C[`${b.name}.${c.link}.pos[0]`]) continue;
      (per[c.link] = per[c.link] || []).push(V(c.pos[0], c.pos[1], c.pos[2]));
    }
    for (const [link, pts] of Object.entries(per)) {
      const color = pal[side(link)];
      // outline in the order of the points' angle about their centre
      const cen = pts.reduce((a, p) => a.add(p.clone()), V(0, 0, 0)).multiplyScalar(1 / pts.length);
      const order = pts.slice().sort((a, q) => Math.atan2(a.y - cen.y, a.x - cen.x) - Math.atan2(q.y - cen.y, q.x - cen.x));
      const geo = new THREE.BufferGeometry().setFromPoints(order.concat([order[0]]));
      const line = new THREE.Line(geo, new THREE.LineBasicMaterial({color}));
      line.frustumCulled = false;   // its vertices move every frame (the bounding sphere would be stale)
      addTo(b.name, line);
      const dots = pts.map(() => { const m = new THREE.Mesh(sphereG, new THREE.MeshBasicMaterial({color})); m.scale.setScalar(0.012); addTo(b.name, m); return m; });
      feet.push({body: b.name, link, pts: order, local: pts, line, dots, color});
    }
  }
  // The heading (yaw) of a body from its hips when the foot's orientation is not recorded.
  function heading(b, k) {
    const names = bodies.find(x => x.name === b).links.map(l => l.name);
    const L = names.find(n => /^(l_|left).*hip/i.test(n)), Rr = names.find(n => /^(r_|right).*hip/i.test(n));
    if (!L || !Rr) return 0;
    const a = pos(b, L, k), c = pos(b, Rr, k);
    return Math.atan2(a.y - c.y, a.x - c.x) - Math.PI / 2;
  }

  // CoP and support polygon (world x, y on the ground) when recorded.
  const cops = [], polys = [];
  for (const b of bodies) {
    if (C[`${b.name}.cop[0]`]) {
      const m = new THREE.Mesh(new THREE.CylinderGeometry(0.025, 0.025, 0.004, 20), new THREE.MeshBasicMaterial({color: 0x6a3d9a}));
      m.rotation.x = Math.PI / 2;
      addTo(b.name, m);
      cops.push({body: b.name, mesh: m});
    }
    if (C[`${b.name}.support.polygon[0]`]) {
      const n = Object.keys(C).filter(k => k.startsWith(`${b.name}.support.polygon[`)).length / 2;
      const geo = new THREE.BufferGeometry();
      geo.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * (n + 1)), 3));
      const line = new THREE.Line(geo, new THREE.LineBasicMaterial({color: 0x6a3d9a}));
      line.frustumCulled = false;
      addTo(b.name, line);
      polys.push({body: b.name, n, line});
    }
  }
  const notes = [];
  for (const b of bodies) {
    const miss = [`${b.name}.cop`, `${b.name}.support.polygon`, `${b.name}.support.count`].filter(s => !C[s + '[0]'] && !C[s]);
    if (miss.length) notes.push(`not recorded, so not drawn: ${miss.join(', ')}`);
  }

  // Couplings (cuffs): a helical spring between the two attachment points.
  // A point on a link: rotated by the recorded orientation of the link (B.LINK.quat), else by
  // an estimate of it from recorded positions: the rotation that takes the zero pose's limb
  // segment (the link to its nearest recorded descendant) and the hips' left-right axis to
  // the recorded ones (the manifest's report.bodies[].rest); an end link (no recorded
  // descendant) turns with the body's heading.
  const springs = [];
  const restOf = {};
  for (const rb of R.bodies || []) if (rb.rest) restOf[rb.name] = rb.rest;
  const segments = {};
  function segmentOf(b, l) {
    const key = b + '.' + l;
    if (key in segments) return segments[key];
    const rest = restOf[b], body = bodies.find(x => x.name === b);
    let seg = null;
    if (rest && rest[l] && body) {
      const rec = n => !!C[`${b}.${n}.pos[0]`] && rest[n];
      const far = n => Math.hypot(...rest[n].map((v, i) => v - rest[l][i])) > 0.02;
      const kids = {};
      for (const x of body.all) if (x.parent) (kids[x.parent] = kids[x.parent] || []).push(x.name);
      const lat = lateral(b), latRest = lat ? V(...rest[lat[0]]).sub(V(...rest[lat[1]])).normalize() : null;
      // the descendants at the smallest depth that are recorded and apart; the one most across the hips' axis
      let level = [l], best = null;
      for (let depth = 0; depth < 12 && level.length && !best; depth++) {
        level = level.flatMap(n => kids[n] || []);
        const cands = level.filter(n => rec(n) && far(n));
        if (cands.length) best = cands.map(n => ({n, s: latRest ? V(...rest[n]).sub(V(...rest[l])).normalize().cross(latRest).length() : 1}))
                                     .sort((a, c) => c.s - a.s)[0].n;
      }
      // an end link (a foot, a forearm): turned with the body's heading, as the feet are drawn
      seg = best ? {from: l, to: best} : {heading: true};
    }
    return (segments[key] = seg);
  }
  function lateral(b) {
    const body = bodies.find(x => x.name === b);
    if (!body) return null;
    const names = body.links.map(l => l.name);
    const L = names.find(n => /^(l_|left).*hip/i.test(n)), Rr = names.find(n => /^(r_|right).*hip/i.test(n));
    return L && Rr ? [L, Rr] : null;
  }
  const basis = (v1, v2) => {
    const e1 = v1.clone().normalize(), e2 = v2.clone().sub(e1.clone().multiplyScalar(v2.dot(e1)));
    if (e2.length() < 1e-3) return null;
    e2.normalize();
    return new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().makeBasis(e1, e2, e1.clone().cross(e2)));
  };
  function estimatedRotation(b, l, k) {
    const seg = segmentOf(b, l);
    if (!seg) return null;
    if (seg.heading) return new THREE.Quaternion().setFromAxisAngle(V(0, 0, 1), heading(b, k));
    const rest = restOf[b], a = V(...rest[seg.to]).sub(V(...rest[seg.from])), now = pos(b, seg.to, k).sub(pos(b, seg.from, k));
    if (!Number.isFinite(now.x) || now.length() < 1e-6) return null;
    const lat = lateral(b);
    if (lat) {
      const qr = basis(a, V(...rest[lat[0]]).sub(V(...rest[lat[1]]))), qn = basis(now, pos(b, lat[0], k).sub(pos(b, lat[1], k)));
      if (qr && qn) return qn.multiply(qr.invert());
    }
    return new THREE.Quaternion().setFromUnitVectors(a.normalize(), now.normalize());
  }
  const linkPoint = (b, l, p, k, estimate = false) => {
    const o = pos(b, l, k), v = V(p[0], p[1], p[2]);
    let q = estimate ? null : quat(b, l, k);
    if (q) q.normalize();
    else q = estimatedRotation(b, l, k);
    if (q) v.applyQuaternion(q);
    return o.add(v);
  };
  for (const c of R.couplings || []) {
    if (!C[`${c.a.body}.${c.a.link}.pos[0]`] || !C[`${c.b.body}.${c.b.link}.pos[0]`]) {
      notes.push(`coupling ${c.name}: ${c.a.body}.${c.a.link}.pos or ${c.b.body}.${c.b.link}.pos not recorded`);
      continue;
    }
    const N = 120, geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * N), 3));
    const line = new THREE.Line(geo, new THREE.LineBasicMaterial({color: 0x1b7a2e}));
    line.frustumCulled = false;
    scene.add(line);
    springs.push({c, N, line, exact: !!(quat(c.a.body, c.a.link, 0) && quat(c.b.body, c.b.link, 0)),
                  estimated: !quat(c.a.body, c.a.link, 0) || !quat(c.b.body, c.b.link, 0)});
  }

  // Link volumes: each link's collision shape (report.bodies[].shapes), see-through, placed by
  // the link's recorded orientation or, without one, by the estimate that places the cuffs.
  const volumes = [];
  for (const b of bodies) {
    const pal = BODY_COLORS[b.index % BODY_COLORS.length];
    for (const sh of ((R.bodies || []).find(x => x.name === b.name) || {}).shapes || []) {
      if (!C[`${b.name}.${sh.link}.pos[0]`]) continue;
      let geo, base = new THREE.Quaternion();
      if (sh.kind === 'box') geo = new THREE.BoxGeometry(...sh.size);
      else if (sh.kind === 'sphere') geo = new THREE.SphereGeometry(sh.radius, 16, 12);
      else {   // three's capsules and cylinders are along y; the scene's along z
        geo = sh.kind === 'capsule' ? new THREE.CapsuleGeometry(sh.radius, sh.length, 4, 12) : new THREE.CylinderGeometry(sh.radius, sh.radius, sh.length, 16);
        base = new THREE.Quaternion().setFromAxisAngle(V(1, 0, 0), Math.PI / 2);
      }
      const m = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({color: pal[side(sh.link)], transparent: true, opacity: 0.35, depthWrite: false}));
      groups[b.name].add(m);
      volumes.push({body: b.name, link: sh.link, offset: V(...sh.offset), base, mesh: m});
    }
  }
  // Ground forces: an arrow per contact link whose force (B.LINK.force) and centre of
  // pressure (B.LINK.cop) are recorded, from the CoP on the ground, 1 mm per newton.
  const arrows = [];
  const FORCE_SCALE = 0.001;
  for (const b of bodies) for (const l of b.links) {
    const n = `${b.name}.${l.name}`;
    if (!C[`${n}.force[0]`] || !C[`${n}.cop[0]`]) continue;
    const a = new THREE.ArrowHelper(V(0, 0, 1), V(0, 0, 0), 0.1, 0x6a3d9a, 0.05, 0.03);
    groups[b.name].add(a);
    arrows.push({body: b.name, link: l.name, n, arrow: a});
  }
  const forceAt = (a, k) => V(get(`${a.n}.force[0]`, k), get(`${a.n}.force[1]`, k), get(`${a.n}.force[2]`, k));
  const linkRotation = (b, l, k) => { const q = quat(b, l, k); return q ? q.normalize() : (estimatedRotation(b, l, k) || new THREE.Quaternion()); };

  // ---- controls ----
  const ctl = document.createElement('div');
  ctl.className = 'controls';
  ctl.innerHTML = '<button id="rp-play">play</button><label>speed <select id="rp-speed">' +
    [0.1, 0.25, 0.5, 1, 2, 4].map(s => `<option value="${s}"${s === 1 ? ' selected' : ''}>${s}\u00d7</option>`).join('') +
    '</select></label><button id="rp-prev" title="one frame back (Left arrow)" aria-label="one frame back">&#x25C0;&#xFE0E;|</button>' +
    '<button id="rp-next" title="one frame on (Right arrow)" aria-label="one frame on">|&#x25B6;&#xFE0E;</button>' +
    '<input id="rp-scrub" type="range" min="0" max="1000" value="0" aria-label="replay time"><span id="rp-time" class="small"></span>' +
    '<label class="small"><input type="checkbox" id="rp-follow" checked> camera follows</label>' +
    (volumes.length ? '<label class="small"><input type="checkbox" id="rp-volumes" checked> link volumes</label>' : '') +
    (arrows.length ? '<label class="small"><input type="checkbox" id="rp-forces" checked> ground forces</label>' : '') +
    bodies.map(b => `<span class="small bodyctl">${esc(b.name)}: <label><input type="checkbox" data-show="${esc(b.name)}" checked> shown</label> ` +
                    `<label><input type="checkbox" data-clear="${esc(b.name)}"> see-through</label></span>`).join('');
  box.appendChild(ctl);
  const evs = document.createElement('div');
  evs.className = 'small muted';
  evs.id = 'rp-events';
  evs.innerHTML = 'Events: ' + (EVENTS.length ? EVENTS.map(e => `<a href="#" data-t="${e.t}">[${e.n}] ${esc(e.label)} (${fmt(+e.t, 6)} s)</a>`).join(', ') : 'none') +
    '. Drag to orbit, wheel to zoom, right-drag to pan; with the keyboard (Tab to the view): Space plays or pauses, ' +
    'Left and Right step one frame (Shift: one second), +/− zoom. ' +
    (springs.some(s => s.estimated) ? 'Couplings on links whose orientation is not recorded are placed by an estimate of it from the recorded positions. ' : '');
  box.appendChild(evs);
  const lg = document.createElement('div');
  lg.className = 'legend3d';
  lg.innerHTML = legend.join('') + '<span><i style="background:#6a3d9a"></i>CoP, support polygon' + (arrows.length ? ', ground forces (1 mm/N)' : '') + '</span><span><i style="background:#1b7a2e"></i>couplings</span>' +
    (notes.length ? `<div class="small muted">${notes.join('; ')}</div>` : '');
  box.appendChild(lg);
  const t0 = T[0], t1 = T[T.length - 1];
  const scrub = ctl.querySelector('#rp-scrub'), label = ctl.querySelector('#rp-time'), playBtn = ctl.querySelector('#rp-play');
  const speedSel = ctl.querySelector('#rp-speed'), follow = ctl.querySelector('#rp-follow'), volCheck = ctl.querySelector('#rp-volumes'), forceCheck = ctl.querySelector('#rp-forces');

  // Orbit camera about a target that follows the base.
  const orbit = {az: -Math.PI / 2 + 0.5, el: 0.35, dist: 3.2, pan: V(0, 0, 0)};
  let drag = null;
  canvas.addEventListener('contextmenu', e => e.preventDefault());
  canvas.addEventListener('pointerdown', e => { drag = {x: e.clientX, y: e.clientY, b: e.button}; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('pointermove', e => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.b === 2) {
      const r = V(Math.sin(orbit.az), -Math.cos(orbit.az), 0);
      orbit.pan.add(r.multiplyScalar(-dx * orbit.dist / 800)).add(V(0, 0, dy * orbit.dist / 800));
    } else {
      orbit.az -= dx * 0.006;
      orbit.el = Math.min(1.5, Math.max(-0.1, orbit.el + dy * 0.006));
    }
    dirty = true;
  });
  canvas.addEventListener('wheel', e => { e.preventDefault(); orbit.dist = Math.min(60, Math.max(0.4, orbit.dist * (e.deltaY < 0 ? 0.9 : 1.1))); dirty = true; }, {passive: false});

  let time = t0, playing = false, frames = 0, dirty = true, last = null, target = V(0, 0, gz + 0.5);

  function frameAt(t) {   // index k and weight w: the state at t is (1-w) * row k + w * row k+1
    let lo = 0, hi = T.length - 1;
    if (t <= T[0]) return [0, 0];
    if (t >= T[hi]) return [hi, 0];
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (T[m] <= t) lo = m; else hi = m; }
    return [lo, (t - T[lo]) / (T[hi] - T[lo])];
  }
  const lerpV = (f, k, w) => { const a = f(k); if (w === 0 || k + 1 >= T.length) return a; return a.lerp(f(k + 1), w); };

  function update() {
    const [k, w] = frameAt(time);
    for (const d of drawn) {
      if (d.kind === 'joint') {
        const p = lerpV(j => pos(d.body, d.link, j), k, w);
        d.mesh.visible = Number.isFinite(p.x);
        d.mesh.position.copy(p);
      } else {
        const a = lerpV(j => pos(d.body, d.link, j), k, w), b = lerpV(j => pos(d.body, d.parent, j), k, w);
        const dir = b.clone().sub(a), len = dir.length();
        d.mesh.visible = Number.isFinite(len) && len > 1e-6;
        if (!d.mesh.visible) continue;
        d.mesh.position.copy(a).add(b).multiplyScalar(0.5);
        d.mesh.quaternion.setFromUnitVectors(up, dir.multiplyScalar(1 / len));
        d.mesh.scale.set(0.014, len, 0.014);
      }
    }
    for (const f of feet) {
      const o = lerpV(j => pos(f.body, f.link, j), k, w);
      let q = quat(f.body, f.link, k);
      if (!q) q = new THREE.Quaternion().setFromAxisAngle(V(0, 0, 1), heading(f.body, k));
      const world = p => p.clone().applyQuaternion(q).add(o);
      // A point pressed into the (spring-damper) ground is drawn on its surface.
      const shown = v => V(v.x, v.y, Math.max(v.z, gz + 0.002));
      const arr = f.line.geometry.attributes.position;
      f.pts.concat([f.pts[0]]).forEach((p, i) => { const v = shown(world(p)); arr.setXYZ(i, v.x, v.y, v.z); });
      arr.needsUpdate = true;
      f.local.forEach((p, i) => {
        const v = world(p);
        f.dots[i].position.copy(shown(v));
        f.dots[i].material.color.set(v.z - gz < 0.005 ? f.color : 0xffffff);
      });
    }
    for (const c of cops) {
      const x = get(`${c.body}.cop[0]`, k), y = get(`${c.body}.cop[1]`, k);
      const n = C[`${c.body}.support.count[0]`] || C[`${c.body}.support.count`];
      c.mesh.visible = Number.isFinite(x) && (!n || n[k] > 0);
      c.mesh.position.set(x, y, gz + 0.003);
    }
    for (const p of polys) {
      const cnt = C[`${p.body}.support.count[0]`] || C[`${p.body}.support.count`];
      const n = cnt ? Math.round(cnt[k]) : p.n;
      const arr = p.line.geometry.attributes.position;
      for (let i = 0; i <= p.n; i++) {
        const j = i < n ? i : 0;
        arr.setXYZ(i, get(`${p.body}.support.polygon[${2 * j}]`, k), get(`${p.body}.support.polygon[${2 * j + 1}]`, k), gz + 0.004);
      }
      arr.needsUpdate = true;
      p.line.geometry.setDrawRange(0, n > 0 ? n + 1 : 0);
    }
    for (const s of springs) {
      const a = lerpV(j => linkPoint(s.c.a.body, s.c.a.link, s.c.a.point, j), k, w);
      const b = lerpV(j => linkPoint(s.c.b.body, s.c.b.link, s.c.b.point, j), k, w);
      const ax = b.clone().sub(a), len = ax.length() || 1e-6;
      ax.multiplyScalar(1 / len);
      const u1 = Math.abs(ax.z) < 0.9 ? V(0, 0, 1).cross(ax).normalize() : V(1, 0, 0).cross(ax).normalize(), u2 = ax.clone().cross(u1);
      const arr = s.line.geometry.attributes.position, turns = 8, r = 0.03;
      for (let i = 0; i < s.N; i++) {
        const f = i / (s.N - 1), ph = f * turns * 2 * Math.PI, rr = i < 4 || i > s.N - 5 ? 0 : r;
        const v = a.clone().add(ax.clone().multiplyScalar(f * len)).add(u1.clone().multiplyScalar(rr * Math.cos(ph))).add(u2.clone().multiplyScalar(rr * Math.sin(ph)));
        arr.setXYZ(i, v.x, v.y, v.z);
      }
      arr.needsUpdate = true;
    }
    for (const a of arrows) {
      const f = forceAt(a, k), len = f.length() * FORCE_SCALE;
      a.arrow.visible = (!forceCheck || forceCheck.checked) && Number.isFinite(len) && len > 0.005;
      if (!a.arrow.visible) continue;
      a.arrow.position.set(get(`${a.n}.cop[0]`, k), get(`${a.n}.cop[1]`, k), gz + 0.003);
      a.arrow.setDirection(f.clone().normalize());
      a.arrow.setLength(len, Math.min(0.05, 0.3 * len), Math.min(0.03, 0.2 * len));
    }
    const showVolumes = !volCheck || volCheck.checked;
    for (const v of volumes) {
      v.mesh.visible = showVolumes;
      if (!showVolumes) continue;
      const o = lerpV(j => pos(v.body, v.link, j), k, w);
      let q = linkRotation(v.body, v.link, k);
      if (w > 0 && k + 1 < T.length) q = q.slerp(linkRotation(v.body, v.link, k + 1), w);
      if (!Number.isFinite(o.x) || !Number.isFinite(q.w)) { v.mesh.visible = false; continue; }
      v.mesh.position.copy(o.add(v.offset.clone().applyQuaternion(q)));
      v.mesh.quaternion.copy(q).multiply(v.base);
    }
    if (follow.checked) { const b = lerpV(basePos, k, w); if (Number.isFinite(b.x)) target = V(b.x, b.y, gz + 0.6 * (b.z - gz)); }
    const tgt = target.clone().add(orbit.pan);
    camera.position.set(tgt.x + orbit.dist * Math.cos(orbit.el) * Math.cos(orbit.az),
                        tgt.y + orbit.dist * Math.cos(orbit.el) * Math.sin(orbit.az),
                        tgt.z + orbit.dist * Math.sin(orbit.el));
    camera.lookAt(tgt);
    label.textContent = `t = ${time.toFixed(3)} s of ${t1.toFixed(2)} s`;
    scrub.value = String(Math.round((time - t0) / ((t1 - t0) || 1) * 1000));
    if (window.SP && SP.showTime) SP.showTime(time);
  }
  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      dirty = true;
    }
  }
  function loop(now) {
    if (playing) {
      if (last !== null) time += (now - last) / 1000 * parseFloat(speedSel.value);
      if (time >= t1) { time = t1; setPlaying(false); }
      dirty = true;
    }
    last = now;
    resize();
    if (dirty) { update(); renderer.render(scene, camera); frames++; dirty = false; if (frames === 1) SP.timing.first_frame = performance.now(); }
    requestAnimationFrame(loop);
  }
  function setPlaying(p) {
    playing = p;
    if (p && time >= t1) time = t0;
    playBtn.textContent = p ? 'pause' : 'play';
    last = null;
  }
  playBtn.onclick = () => setPlaying(!playing);
  scrub.oninput = () => { time = t0 + (t1 - t0) * (+scrub.value) / 1000; dirty = true; };
  speedSel.onchange = () => { last = null; };
  follow.onchange = () => { dirty = true; };
  if (volCheck) volCheck.onchange = () => { dirty = true; };
  if (forceCheck) forceCheck.onchange = () => { dirty = true; };
  evs.querySelectorAll('a[data-t]').forEach(a => a.onclick = e => { e.preventDefault(); time = +a.dataset.t; dirty = true; });
  // frame stepping: to the previous or next recorded replay frame
  const step = n => { const [k, w] = frameAt(time); const j = Math.min(T.length - 1, Math.max(0, n < 0 ? (w > 0 ? k : k - 1) : k + 1)); setPlaying(false); time = T[j]; dirty = true; };
  ctl.querySelector('#rp-prev').onclick = () => step(-1);
  ctl.querySelector('#rp-next').onclick = () => step(1);
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', `3D replay of ${bodies.map(b => b.name).join(', ')}: Space plays or pauses, Left and Right step one frame`);
  canvas.addEventListener('keydown', e => {
    if (e.key === ' ' || e.key === 'k') setPlaying(!playing);
    else if (e.key === 'ArrowLeft' || e.key === ',') { if (e.shiftKey) { setPlaying(false); time = Math.max(t0, time - 1); dirty = true; } else step(-1); }
    else if (e.key === 'ArrowRight' || e.key === '.') { if (e.shiftKey) { setPlaying(false); time = Math.min(t1, time + 1); dirty = true; } else step(1); }
    else if (e.key === '+' || e.key === '=') { orbit.dist = Math.max(0.4, orbit.dist * 0.9); dirty = true; }
    else if (e.key === '-') { orbit.dist = Math.min(60, orbit.dist * 1.1); dirty = true; }
    else if (e.key === 'Home') { setPlaying(false); time = t0; dirty = true; }
    else if (e.key === 'End') { setPlaying(false); time = t1; dirty = true; }
    else return;
    e.preventDefault();
  });
  // per body: shown or hidden, opaque or see-through
  ctl.querySelectorAll('input[data-show]').forEach(i => i.onchange = () => { groups[i.dataset.show].visible = i.checked; dirty = true; });
  ctl.querySelectorAll('input[data-clear]').forEach(i => i.onchange = () => {
    for (const m of bodyMats[i.dataset.clear]) { m.transparent = i.checked; m.opacity = i.checked ? 0.3 : 1; m.depthWrite = !i.checked; m.needsUpdate = true; }
    for (const v of volumes) if (v.body === i.dataset.clear) { v.mesh.material.opacity = i.checked ? 0.12 : 0.35; v.mesh.material.needsUpdate = true; }
    dirty = true;
  });
  requestAnimationFrame(loop);
  return {
    // Where the coupling points are drawn at replay frame k, and (for links with a recorded
    // orientation) how far the estimate from positions alone is from them [m].
    cuffCheck(k) {
      let worst = 0, unrotated = 0, n = 0;
      const each = [];
      for (const sp of springs) for (const end of [sp.c.a, sp.c.b]) {
        if (!quat(end.body, end.link, k) || V(...end.point).length() < 1e-6) continue;
        const exact = linkPoint(end.body, end.link, end.point, k);
        const d = exact.distanceTo(linkPoint(end.body, end.link, end.point, k, true));
        const u = exact.distanceTo(pos(end.body, end.link, k).add(V(...end.point)));
        worst = Math.max(worst, d); unrotated = Math.max(unrotated, u); n++;
        each.push({link: end.body + '.' + end.link, d, u, seg: segmentOf(end.body, end.link)});
      }
      return {worst, unrotated, n, frames: T.length, each};
    },
    // the force arrows as drawn at the current time: [{link, visible, length [m], force [N]}]
    forceArrows() {
      const [k] = frameAt(time);
      return arrows.map(a => ({link: a.n, visible: a.arrow.visible, length: a.arrow.visible ? a.arrow.line.scale.y + a.arrow.cone.scale.y : 0,
                               force: forceAt(a, k).length(), at: [a.arrow.position.x, a.arrow.position.y], cop: [get(`${a.n}.cop[0]`, k), get(`${a.n}.cop[1]`, k)]}));
    },
    visible: b => groups[b] && groups[b].visible,
    opacity: b => bodyMats[b] && bodyMats[b].length ? bodyMats[b][0].opacity : null,
    time: () => time, frames: () => frames, playing: () => playing,
    play() { setPlaying(true); }, pause() { setPlaying(false); },
    setTime(t) { time = Math.min(t1, Math.max(t0, t)); dirty = true; },
    hover(t) { if (!playing) { time = Math.min(t1, Math.max(t0, t)); dirty = true; } },
    canvas,
    stats: {bodies: bodies.length, links: drawn.filter(d => d.kind === 'joint').length, feet: feet.length,
            cops: cops.length, polygons: polys.length, springs: springs.length, volumes: volumes.length, arrows: arrows.length},
  };
}
