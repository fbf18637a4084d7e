// The two 3D flight-dynamics monitors (three.js). Attitude: the satellite (body, solar arrays,
// antennas) with its body axes, turned by the simulated GCRS->body quaternion inside fixed GCRS
// axes. Orbit: the Earth lit from the Sun's direction, the orbit traced so far, the satellite and
// the Sun line. Scene axes are GCRS, with three.js's "up" set to +Z.
//
// In a fleet the orbit view shows every spacecraft (the others from the fleet feed, conn.js, a
// point each, red when halted; named up to FLEET_LABEL_MAX), the selected one larger and in the
// selection's colour with its trail and osculating orbit. In an
// eccentric (transfer) orbit it marks perigee and apogee with their altitudes and every apogee
// pass (AKM.APOGEE_COUNT, else the true anomaly crossing 180 deg). The attitude view shows a
// spinning spacecraft's angular momentum (fixed in inertial space when no torque acts), its spin
// axis (the body rate) and the path of the body pitch axis around the momentum (the nutation
// cone), and turns the body between updates with its measured rate.
import * as THREE from "three";
import { apsides } from "./geom.js";
import { FLEET_LABEL_MAX } from "./fleet.js";

const RE = 6378.137;
const ATT = ["FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3", "FDM.ROLL", "FDM.PITCH", "FDM.YAW",
  "FDM.NADIR_B_X", "FDM.NADIR_B_Y", "FDM.NADIR_B_Z", "FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z"];
const ORB = ["FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z", "FDM.SUN_ECI_X", "FDM.SUN_ECI_Y", "FDM.SUN_ECI_Z",
  "FDM.V_ECI_X", "FDM.V_ECI_Y", "FDM.V_ECI_Z", "FDM.TA", "AKM.APOGEE_COUNT", "AKM.APOGEE_AUTH"];
const SPIN = ["EPS.SA.DEPLOYED", "FDM.W_B_X", "FDM.W_B_Y", "FDM.W_B_Z", "FDM.H_B_X", "FDM.H_B_Y", "FDM.H_B_Z", "FDM.SPIN_RATE", "FDM.NUTATION"];
const SEL_COLOUR = 0xe0a030;
const NUT_GAIN = 10;
const LABEL_NEAR_KM = 2000;

// A text label as a sprite of a constant size on screen (not shrinking with distance: a far
// spacecraft is still named), the anchor shifted by dy label heights.
function label(text, colour, big = false, dy = 0) {
  const height = big ? 0.036 : 0.03; // of the view's height, about 14 and 12 px in a 400 px view
  const c = document.createElement("canvas"), font = "bold 30px sans-serif";
  let x = c.getContext("2d");
  x.font = font;
  c.width = Math.ceil(x.measureText(text).width) + 8; c.height = 48;
  x = c.getContext("2d"); x.fillStyle = colour; x.font = font; x.fillText(text, 4, 36);
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false, sizeAttenuation: false }));
  s.scale.set(height * c.width / 48, height, 1);
  s.center.set(-0.05, -0.4 - dy);
  return s;
}
const MU = 398600.4418; // km^3/s^2, EGM96

// The osculating orbit through position r (km) and velocity v (km/s): N points of the
// Keplerian ellipse in the same frame (the eccentricity vector gives perigee, h = r x v the plane).
export function osculatingOrbit(r, v, N = 180) {
  const R = new THREE.Vector3(...r), V = new THREE.Vector3(...v), h = R.clone().cross(V);
  const rn = R.length(), en = V.lengthSq() / 2 - MU / rn;
  if (!(en < 0) || h.lengthSq() === 0) return null; // not a closed orbit
  const a = -MU / (2 * en);
  const e = V.clone().cross(h).multiplyScalar(1 / MU).sub(R.clone().multiplyScalar(1 / rn));
  const ecc = e.length();
  const p = e.lengthSq() > 1e-12 ? e.clone().normalize() : R.clone().normalize();
  const q = h.clone().normalize().cross(p);
  const out = [];
  for (let k = 0; k <= N; k++) {
    const nu = (2 * Math.PI * k) / N, rad = (a * (1 - ecc * ecc)) / (1 + ecc * Math.cos(nu));
    out.push(p.clone().multiplyScalar(rad * Math.cos(nu)).add(q.clone().multiplyScalar(rad * Math.sin(nu))));
  }
  return out;
}

function axes(len, colors, labels) {
  const g = new THREE.Group();
  [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((d, i) => {
    g.add(new THREE.ArrowHelper(new THREE.Vector3(...d), new THREE.Vector3(), len, colors[i], len * 0.12, len * 0.06));
    if (labels) {
      const c = document.createElement("canvas"); c.width = 64; c.height = 32;
      const x = c.getContext("2d"); x.fillStyle = "#" + colors[i].toString(16).padStart(6, "0"); x.font = "bold 24px sans-serif"; x.fillText(labels[i], 4, 26);
      const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c) }));
      s.position.set(...d.map((v) => v * len * 1.1)); s.scale.set(len * 0.3, len * 0.15, 1);
      g.add(s);
    }
  });
  return g;
}

function setup(body, testid, camPos) {
  const host = document.createElement("div");
  host.style.cssText = "position:absolute;inset:0";
  body.append(host);
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: false });
  } catch (e) {
    host.textContent = "3D view unavailable: this browser has no WebGL (" + e.message + ")";
    return null;
  }
  renderer.domElement.setAttribute("data-testid", testid);
  host.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x05080c);
  const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 1e7);
  cam.up.set(0, 0, 1);
  cam.position.set(...camPos);
  cam.lookAt(0, 0, 0);
  const size = () => {
    const w = Math.max(100, host.clientWidth), h = Math.max(100, host.clientHeight);
    renderer.setSize(w, h, false); renderer.domElement.style.width = "100%"; renderer.domElement.style.height = "100%";
    cam.aspect = w / h; cam.updateProjectionMatrix();
  };
  new ResizeObserver(size).observe(host);
  size();
  // Drag to orbit the camera around the origin.
  let drag = null;
  renderer.domElement.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; e.stopPropagation(); });
  addEventListener("mouseup", () => { drag = null; });
  addEventListener("mousemove", (e) => {
    if (!drag) return;
    const dx = (e.clientX - drag[0]) * 0.01, dy = (e.clientY - drag[1]) * 0.01;
    drag = [e.clientX, e.clientY];
    const s = new THREE.Spherical().setFromVector3(cam.position.clone().applyAxisAngle(new THREE.Vector3(1, 0, 0), -Math.PI / 2));
    s.theta -= dx; s.phi = Math.min(3.1, Math.max(0.05, s.phi - dy));
    cam.position.setFromSpherical(s).applyAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
    cam.lookAt(0, 0, 0);
  });
  renderer.domElement.addEventListener("wheel", (e) => { cam.position.multiplyScalar(e.deltaY > 0 ? 1.1 : 0.9); e.preventDefault(); }, { passive: false });
  return { renderer, scene, cam, host };
}

export function attitude3d(ctx, body) {
  const v = setup(body, "att-canvas", [6, -8, 4]);
  const names = () => [...ATT, ...SPIN.filter((n) => ctx.objs.point(n))];
  if (!v) return { names, update() {}, destroy() {} };
  const { renderer, scene, cam } = v;
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sunl = new THREE.DirectionalLight(0xffffff, 1.2); sunl.position.set(5, -3, 8); scene.add(sunl);
  scene.add(axes(4.5, [0x884444, 0x448844, 0x444488], ["Xi", "Yi", "Zi"])); // GCRS, dim
  const sat = new THREE.Group();
  const gold = new THREE.MeshLambertMaterial({ color: 0xc8a040 }), panel = new THREE.MeshLambertMaterial({ color: 0x1f3f8f, side: THREE.DoubleSide });
  sat.add(new THREE.Mesh(new THREE.BoxGeometry(1.6, 1.6, 1.6), gold));
  const wings = [];
  for (const s of [1, -1]) { // solar arrays along +-Y (north/south faces), yoke and wing
    const yoke = new THREE.Mesh(new THREE.CylinderGeometry(0.04, 0.04, 0.8), new THREE.MeshLambertMaterial({ color: 0x999999 }));
    yoke.position.set(0, s * 1.2, 0); sat.add(yoke);
    const wing = new THREE.Mesh(new THREE.BoxGeometry(1.2, 3.2, 0.04), panel); wing.position.set(0, s * 3.2, 0); sat.add(wing);
    // Stowed (EPS.SA.DEPLOYED, transfer orbit): the wing folded against its face.
    const folded = new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.12, 1.5), panel); folded.position.set(0, s * 0.86, 0); sat.add(folded);
    wings.push([yoke, wing, folded]);
  }
  for (const [x, r] of [[0.45, 0.55], [-0.45, 0.45]]) { // two reflectors on the Earth face (+Z)
    const dish = new THREE.Mesh(new THREE.SphereGeometry(r, 24, 8, 0, Math.PI * 2, 0, 0.9), new THREE.MeshLambertMaterial({ color: 0xeeeeee, side: THREE.DoubleSide }));
    dish.rotation.x = Math.PI; dish.position.set(x, 0, 0.8 + r); sat.add(dish);
  }
  sat.add(axes(3, [0xff4040, 0x40ff40, 0x4080ff], ["X", "Y", "Z"]));
  // Nadir (cyan) and Sun (yellow) directions in body axes: children of the satellite, so they
  // turn with it into GCRS; on station the nadir arrow lies along +Z.
  const nadir = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 4.2, 0x40e0e0, 0.4, 0.2);
  const sunDir = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 4.2, 0xffd700, 0.4, 0.2);
  sat.add(nadir, sunDir);
  scene.add(sat);
  // Spin: the angular momentum (magenta, inertial), the spin axis (orange, the body rate, turned
  // with the body) and the last positions of the body pitch axis' tip (the nutation cone).
  const hArrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 5.2, 0xff40ff, 0.45, 0.22);
  const wArrow = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), new THREE.Vector3(), 4.6, 0xff9a30, 0.4, 0.2);
  hArrow.visible = wArrow.visible = false;
  scene.add(hArrow, wArrow);
  const CONE = 400, conePos = new Float32Array(CONE * 3);
  const coneGeo = new THREE.BufferGeometry(); coneGeo.setAttribute("position", new THREE.BufferAttribute(conePos, 3)); coneGeo.setDrawRange(0, 0);
  scene.add(new THREE.Line(coneGeo, new THREE.LineBasicMaterial({ color: 0x40ff40, transparent: true, opacity: 0.6 })));
  let nCone = 0, spin = null, raf = 0;
  const canvasEl = renderer.domElement;
  const info = document.createElement("div");
  info.style.cssText = "position:absolute;left:8px;top:6px;font:12px ui-monospace,monospace;color:#dde;pointer-events:none";
  v.host.append(info);
  const draw = () => renderer.render(scene, cam);
  draw();
  // Between updates the body turns with its measured rate (q' = q (x) exp(w dt / 2), w in body
  // axes), in simulation time at the simulator's speed, so a 50 rpm spin is seen spinning.
  const animate = () => {
    raf = 0;
    if (!spin) return;
    const dt = Math.min(1, (performance.now() - spin.wall) / 1000) * spin.rate;
    sat.quaternion.copy(spin.q).multiply(new THREE.Quaternion().setFromAxisAngle(spin.axis, spin.w * dt));
    draw();
    raf = requestAnimationFrame(animate);
  };
  return {
    names,
    update(live) {
      const q = ["FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3"].map((n) => ctx.conn.num(n));
      if (q.every(isFinite)) sat.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
      const dep = ctx.conn.value("EPS.SA.DEPLOYED"), stowed = !!(dep && dep.valid && dep.eng === 0);
      for (const [yoke, wing, folded] of wings) { yoke.visible = wing.visible = !stowed; folded.visible = stowed; }
      const w = ["X", "Y", "Z"].map((a) => ctx.conn.num(`FDM.W_B_${a}`)), hb = ["X", "Y", "Z"].map((a) => ctx.conn.num(`FDM.H_B_${a}`));
      const wn = Math.hypot(...w), spinning = w.every(isFinite) && wn > 6; // above 1 rpm (6 deg/s)
      hArrow.visible = wArrow.visible = spinning;
      canvasEl.dataset.spinning = spinning ? "1" : "0";
      if (spinning && hb.every(isFinite) && q.every(isFinite)) {
        const H = new THREE.Vector3(...hb).normalize().applyQuaternion(sat.quaternion);
        hArrow.setDirection(H);
        wArrow.setDirection(new THREE.Vector3(...w).normalize().applyQuaternion(sat.quaternion));
        // The pitch axis' tip, its angle from the momentum drawn NUT_GAIN times larger so that a
        // nutation of a degree or two shows as a cone (the text gives the true angle).
        const pitch = new THREE.Vector3(0, 1, 0).applyQuaternion(sat.quaternion), along = H.clone().multiplyScalar(pitch.dot(H));
        const tip = along.add(pitch.sub(along).multiplyScalar(NUT_GAIN)).normalize().multiplyScalar(3.4);
        if (nCone === CONE) { conePos.copyWithin(0, 3); nCone--; }
        conePos.set([tip.x, tip.y, tip.z], nCone * 3); nCone++;
        coneGeo.setDrawRange(0, nCone); coneGeo.attributes.position.needsUpdate = true;
        // Simulation seconds per wall second: the speed asked (at "max" the rate is unknown,
        // and the body is drawn as sampled).
        const rate = live && live.state === "running" && live.speed > 0 ? live.speed : 0;
        spin = rate > 0 ? { q: sat.quaternion.clone(), axis: new THREE.Vector3(...w).normalize(), w: (wn * Math.PI) / 180, rate, wall: performance.now() } : null;
        if (spin && !raf) raf = requestAnimationFrame(animate);
      } else { spin = null; nCone = 0; coneGeo.setDrawRange(0, 0); }
      canvasEl.dataset.cone = String(nCone);
      const vec = (p) => ["X", "Y", "Z"].map((a) => ctx.conn.num(`FDM.${p}_B_${a}`));
      const nb = vec("NADIR"), sb = vec("SUN");
      if (nb.every(isFinite) && Math.hypot(...nb) > 0) nadir.setDirection(new THREE.Vector3(...nb).normalize());
      if (sb.every(isFinite) && Math.hypot(...sb) > 0) sunDir.setDirection(new THREE.Vector3(...sb).normalize());
      const f = (n) => ctx.conn.num(n).toFixed(3);
      const spinText = spinning ? `\nspin ${ctx.conn.num("FDM.SPIN_RATE").toFixed(2)} rpm, nutation ${ctx.conn.num("FDM.NUTATION").toFixed(3)} deg\nmomentum (magenta), spin axis (orange), pitch-axis path (green, angle x${NUT_GAIN})` : "";
      info.textContent = (ctx.sc ? ctx.sc + "  " : "") + `q ${q.map((x) => x.toFixed(4)).join(" ")}\nroll ${f("FDM.ROLL")} pitch ${f("FDM.PITCH")} yaw ${f("FDM.YAW")} deg\nnadir (cyan) and Sun (yellow) in body axes` + spinText;
      info.style.whiteSpace = "pre";
      draw();
    },
    destroy() { spin = null; if (raf) cancelAnimationFrame(raf); renderer.dispose(); },
  };
}

export function orbit3d(ctx, body) {
  const v = setup(body, "orbit-canvas", [45000, -70000, 35000]);
  const names = () => ORB;
  if (!v) return { names, update() {}, destroy() {} };
  const { renderer, scene, cam } = v;
  scene.add(new THREE.AmbientLight(0xffffff, 0.08));
  const sunl = new THREE.DirectionalLight(0xffffff, 1.6); scene.add(sunl);
  const earth = new THREE.Mesh(new THREE.SphereGeometry(RE, 48, 24), new THREE.MeshLambertMaterial({ color: 0x2f6fa8 }));
  scene.add(earth);
  const grat = new THREE.LineSegments(new THREE.WireframeGeometry(new THREE.SphereGeometry(RE * 1.002, 12, 6)), new THREE.LineBasicMaterial({ color: 0x5f8fbf, transparent: true, opacity: 0.35 }));
  scene.add(grat);
  scene.add(axes(RE * 2, [0xff4040, 0x40ff40, 0x4080ff], ["X", "Y", "Z"]));
  const N = 5000, pos = new Float32Array(N * 3);
  const trailGeo = new THREE.BufferGeometry(); trailGeo.setAttribute("position", new THREE.BufferAttribute(pos, 3)); trailGeo.setDrawRange(0, 0);
  scene.add(new THREE.Line(trailGeo, new THREE.LineBasicMaterial({ color: 0xff5050 })));
  const fleet = ctx.sc != null;
  const sat = new THREE.Mesh(new THREE.SphereGeometry(fleet ? 1300 : 900, 16, 8), new THREE.MeshBasicMaterial({ color: fleet ? SEL_COLOUR : 0xffffff }));
  scene.add(sat);
  // The other spacecraft of the fleet (from the feed): one point each, white, red when halted,
  // and up to FLEET_LABEL_MAX of them a label each. The labels of spacecraft within
  // LABEL_NEAR_KM of each other (co-located: a few km apart, one point at this scale) are stacked.
  const satLabel = fleet ? label(ctx.sc + " (selected)", "#e0a030", true) : null;
  if (satLabel) sat.add(satLabel);
  const nFleet = (ctx.fleet || []).length, labelled = nFleet <= FLEET_LABEL_MAX + 1;
  let matePos = null, mateCol = null;
  const mateGeo = new THREE.BufferGeometry();
  const room = (n) => { // the point buffers, for n spacecraft
    if (matePos && matePos.length >= n * 3) return;
    matePos = new Float32Array(Math.max(1, n) * 3); mateCol = new Float32Array(Math.max(1, n) * 3);
    mateGeo.setAttribute("position", new THREE.BufferAttribute(matePos, 3));
    mateGeo.setAttribute("color", new THREE.BufferAttribute(mateCol, 3));
  };
  room(nFleet);
  mateGeo.setDrawRange(0, 0);
  const matePoints = new THREE.Points(mateGeo, new THREE.PointsMaterial({ size: 6, sizeAttenuation: false, vertexColors: true }));
  matePoints.frustumCulled = false;
  scene.add(matePoints);
  const tags = new Map(); // name -> label sprite (fleets up to FLEET_LABEL_MAX + 1)
  let feedSeq = -1, mates = [];
  // Transfer orbit: perigee and apogee marks with their altitudes, and each apogee pass.
  const apoMark = new THREE.Mesh(new THREE.SphereGeometry(500, 10, 6), new THREE.MeshBasicMaterial({ color: 0xff9a30 }));
  const periMark = new THREE.Mesh(new THREE.SphereGeometry(400, 10, 6), new THREE.MeshBasicMaterial({ color: 0x7fc8ff }));
  apoMark.visible = periMark.visible = false;
  scene.add(apoMark, periMark);
  let apoLabel = null, periLabel = null, lastApsides = null, lastCount = null, lastTa = null;
  const passes = [];
  const info = document.createElement("div");
  info.style.cssText = "position:absolute;left:8px;top:6px;font:12px ui-monospace,monospace;color:#dde;pointer-events:none;white-space:pre";
  v.host.append(info);
  const canvasEl = renderer.domElement;
  const markPass = (n) => {
    if (!lastApsides) return;
    const m = new THREE.Mesh(new THREE.SphereGeometry(650, 10, 6), new THREE.MeshBasicMaterial({ color: 0xff5030 }));
    m.position.set(...lastApsides.apo);
    scene.add(m);
    passes.push(n);
    canvasEl.dataset.apogeePasses = String(passes.length);
  };
  const sunArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), RE * 4, 0xffd700, RE * 0.5, RE * 0.25);
  scene.add(sunArrow);
  // The whole orbit at once (dim): the osculating ellipse, redrawn every 20 updates.
  const ellGeo = new THREE.BufferGeometry(), ellMat = new THREE.LineBasicMaterial({ color: 0x7fc8ff, transparent: true, opacity: 0.45 });
  scene.add(new THREE.Line(ellGeo, ellMat));
  let sinceEllipse = 1e9;
  let n = 0, lastR = null, framed = 0;
  const draw = () => renderer.render(scene, cam);
  draw();
  return {
    names,
    update() {
      const r = ORB.slice(0, 3).map((k) => ctx.conn.num(k)), s = ORB.slice(3, 6).map((k) => ctx.conn.num(k));
      const feed = ctx.conn.feed;
      if (feed && feed.seq !== feedSeq) {
        feedSeq = feed.seq;
        mates = !fleet ? [] : feed.members.filter((m) => m.name !== ctx.sc && ["X", "Y", "Z"].every((a) => m.v[`FDM.R_ECI_${a}`] != null));
        room(mates.length);
        mates.forEach((m, i) => {
          matePos.set(["X", "Y", "Z"].map((a) => m.v[`FDM.R_ECI_${a}`]), i * 3);
          mateCol.set(m.halted ? [1, 0.25, 0.25] : [0.87, 0.87, 0.87], i * 3);
        });
        mateGeo.setDrawRange(0, mates.length);
        mateGeo.attributes.position.needsUpdate = mateGeo.attributes.color.needsUpdate = true;
        if (labelled) {
          const placed = r.every(isFinite) ? [new THREE.Vector3(...r)] : [];
          for (const m of mates) {
            let tag = tags.get(m.name);
            if (!tag) { tag = label(m.name, "#dddddd", false); tags.set(m.name, tag); scene.add(tag); }
            tag.position.set(...["X", "Y", "Z"].map((a) => m.v[`FDM.R_ECI_${a}`]));
            const k = placed.filter((p) => p.distanceTo(tag.position) < LABEL_NEAR_KM).length;
            tag.center.y = -0.4 - 1.2 * k;
            placed.push(tag.position);
          }
          const drawn = new Set(mates.map((m) => m.name));
          for (const [name, tag] of tags) tag.visible = drawn.has(name);
        }
      }
      canvasEl.dataset.spacecraft = String((r.every(isFinite) ? 1 : 0) + mates.length);
      canvasEl.dataset.names = [ctx.sc || "", ...mates.map((x) => x.name)].join(" ").trim();
      if (r.every(isFinite)) {
        // Framed on the orbit: the camera keeps its direction at 2.4 orbit radii, set again when
        // the radius changes by a tenth (a transfer orbit), not on every update (user's zoom).
        // A transfer orbit is framed on its apogee, not on where the spacecraft is now.
        const vNow = ORB.slice(6, 9).map((k) => ctx.conn.num(k)), apNow = vNow.every(isFinite) ? apsides(r, vNow) : null;
        const rad = apNow && apNow.ecc > 0.05 ? apNow.ra : Math.hypot(...r);
        if (!framed || Math.abs(rad - framed) > 0.1 * framed) { cam.position.setLength(2.4 * rad); framed = rad; }
        sat.position.set(...r);
        const step = lastR ? Math.hypot(r[0] - lastR[0], r[1] - lastR[1], r[2] - lastR[2]) : 0;
        // A jump of more than 3000 km between two updates (high speed) would draw a chord across
        // the orbit: the trail starts again there (the osculating orbit shows the whole path).
        if (step > 3000) { n = 0; trailGeo.setDrawRange(0, 0); }
        if (!lastR || step > 50) {
          if (n === N) { pos.copyWithin(0, 3); n--; }
          pos.set(r, n * 3); n++;
          trailGeo.setDrawRange(0, n); trailGeo.attributes.position.needsUpdate = true; lastR = r;
        }
      }
      const vel = ORB.slice(6, 9).map((k) => ctx.conn.num(k));
      if (r.every(isFinite) && vel.every(isFinite) && ++sinceEllipse > 20) {
        const pts = osculatingOrbit(r, vel);
        if (pts) { ellGeo.setFromPoints(pts); sinceEllipse = 0; }
        const ap = apsides(r, vel);
        lastApsides = ap;
        const transfer = ap && ap.ecc > 0.05;
        apoMark.visible = periMark.visible = !!transfer;
        ellMat.opacity = transfer ? 0.9 : 0.45;
        canvasEl.dataset.transfer = transfer ? "1" : "0";
        if (transfer) {
          apoMark.position.set(...ap.apo); periMark.position.set(...ap.peri);
          if (apoLabel) apoMark.remove(apoLabel);
          if (periLabel) periMark.remove(periLabel);
          apoLabel = label(`apogee ${Math.round(ap.ra - RE)} km` + (passes.length ? `, passes ${passes[0]}-${passes[passes.length - 1]} (red)` : ""), "#ff9a30", true);
          periLabel = label(`perigee ${Math.round(ap.rp - RE)} km`, "#7fc8ff", true);
          apoMark.add(apoLabel); periMark.add(periLabel);
        }
      }
      // Apogee passes: the AKM's counter where the spacecraft has one, else the true anomaly
      // crossing 180 deg between two updates.
      const count = ctx.conn.num("AKM.APOGEE_COUNT"), ta = ctx.conn.num("FDM.TA");
      if (isFinite(count)) {
        if (lastCount !== null && count > lastCount) markPass(count);
        lastCount = count;
      } else if (isFinite(ta)) {
        if (lastTa !== null && lastTa < 180 && ta >= 180 && ta - lastTa < 180) markPass(passes.length + 1);
        lastTa = ta;
      }
      if (lastApsides && lastApsides.ecc > 0.05) {
        const auth = ctx.conn.num("AKM.APOGEE_AUTH");
        info.textContent = `${ctx.sc ? ctx.sc + ": " : ""}transfer orbit ${Math.round(lastApsides.rp - RE)} x ${Math.round(lastApsides.ra - RE)} km, e ${lastApsides.ecc.toFixed(4)}` +
          `\napogee passes ${isFinite(count) ? count : passes.length}` + (isFinite(auth) && auth > 0 ? `, AKM allowed from pass ${auth}` : "");
      } else info.textContent = ctx.sc ? `${ctx.sc} (orange) and ${mates.length} more of the fleet` + (labelled ? "" : " (points; named up to " + FLEET_LABEL_MAX + ")") : "";
      if (s.every(isFinite)) { const d = new THREE.Vector3(...s).normalize(); sunArrow.setDirection(d); sunl.position.copy(d.multiplyScalar(1e5)); }
      draw();
    },
    destroy() { renderer.dispose(); },
  };
}
