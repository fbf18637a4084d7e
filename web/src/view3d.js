// The two 3D flight-dynamics monitors (three.js). Attitude: the satellite (body, solar arrays,
// antennas) with its body axes, turned by the simulated GCRS->body quaternion inside fixed GCRS
// axes. Orbit: the Earth lit from the Sun's direction, the orbit traced so far, the satellite and
// the Sun line. Scene axes are GCRS, with three.js's "up" set to +Z.
import * as THREE from "three";

const RE = 6378.137;
const ATT = ["FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3", "FDM.ROLL", "FDM.PITCH", "FDM.YAW",
  "FDM.NADIR_B_X", "FDM.NADIR_B_Y", "FDM.NADIR_B_Z", "FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z"];
const ORB = ["FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z", "FDM.SUN_ECI_X", "FDM.SUN_ECI_Y", "FDM.SUN_ECI_Z",
  "FDM.V_ECI_X", "FDM.V_ECI_Y", "FDM.V_ECI_Z"];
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
  if (!v) return { names: () => ATT, update() {}, destroy() {} };
  const { renderer, scene, cam } = v;
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sunl = new THREE.DirectionalLight(0xffffff, 1.2); sunl.position.set(5, -3, 8); scene.add(sunl);
  scene.add(axes(4.5, [0x884444, 0x448844, 0x444488], ["Xi", "Yi", "Zi"])); // GCRS, dim
  const sat = new THREE.Group();
  const gold = new THREE.MeshLambertMaterial({ color: 0xc8a040 }), panel = new THREE.MeshLambertMaterial({ color: 0x1f3f8f, side: THREE.DoubleSide });
  sat.add(new THREE.Mesh(new THREE.BoxGeometry(1.6, 1.6, 1.6), gold));
  for (const s of [1, -1]) { // solar arrays along +-Y (north/south faces), yoke and wing
    const yoke = new THREE.Mesh(new THREE.CylinderGeometry(0.04, 0.04, 0.8), new THREE.MeshLambertMaterial({ color: 0x999999 }));
    yoke.position.set(0, s * 1.2, 0); sat.add(yoke);
    const wing = new THREE.Mesh(new THREE.BoxGeometry(1.2, 3.2, 0.04), panel); wing.position.set(0, s * 3.2, 0); sat.add(wing);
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
  const info = document.createElement("div");
  info.style.cssText = "position:absolute;left:8px;top:6px;font:12px ui-monospace,monospace;color:#dde;pointer-events:none";
  v.host.append(info);
  const draw = () => renderer.render(scene, cam);
  draw();
  return {
    names: () => ATT,
    update() {
      const q = ["FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3"].map((n) => ctx.conn.num(n));
      if (q.every(isFinite)) sat.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
      const vec = (p) => ["X", "Y", "Z"].map((a) => ctx.conn.num(`FDM.${p}_B_${a}`));
      const nb = vec("NADIR"), sb = vec("SUN");
      if (nb.every(isFinite) && Math.hypot(...nb) > 0) nadir.setDirection(new THREE.Vector3(...nb).normalize());
      if (sb.every(isFinite) && Math.hypot(...sb) > 0) sunDir.setDirection(new THREE.Vector3(...sb).normalize());
      const f = (n) => ctx.conn.num(n).toFixed(3);
      info.textContent = `q ${q.map((x) => x.toFixed(4)).join(" ")}\nroll ${f("FDM.ROLL")} pitch ${f("FDM.PITCH")} yaw ${f("FDM.YAW")} deg\nnadir (cyan) and Sun (yellow) in body axes`;
      info.style.whiteSpace = "pre";
      draw();
    },
    destroy() { renderer.dispose(); },
  };
}

export function orbit3d(ctx, body) {
  const v = setup(body, "orbit-canvas", [45000, -70000, 35000]);
  if (!v) return { names: () => ORB, update() {}, destroy() {} };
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
  const sat = new THREE.Mesh(new THREE.SphereGeometry(900, 16, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  scene.add(sat);
  const sunArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), RE * 4, 0xffd700, RE * 0.5, RE * 0.25);
  scene.add(sunArrow);
  // The whole orbit at once (dim): the osculating ellipse, redrawn every 20 updates.
  const ellGeo = new THREE.BufferGeometry();
  scene.add(new THREE.Line(ellGeo, new THREE.LineBasicMaterial({ color: 0x7fc8ff, transparent: true, opacity: 0.45 })));
  let sinceEllipse = 1e9;
  let n = 0, lastR = null, framed = 0;
  const draw = () => renderer.render(scene, cam);
  draw();
  return {
    names: () => ORB,
    update() {
      const r = ORB.slice(0, 3).map((k) => ctx.conn.num(k)), s = ORB.slice(3, 6).map((k) => ctx.conn.num(k));
      if (r.every(isFinite)) {
        // Framed on the orbit: the camera keeps its direction at 2.4 orbit radii, set again when
        // the radius changes by a tenth (a transfer orbit), not on every update (user's zoom).
        const rad = Math.hypot(...r);
        if (!framed || Math.abs(rad - framed) > 0.1 * framed) { cam.position.setLength(2.4 * rad); framed = rad; }
        sat.position.set(...r);
        if (!lastR || Math.hypot(r[0] - lastR[0], r[1] - lastR[1], r[2] - lastR[2]) > 50) {
          if (n === N) { pos.copyWithin(0, 3); n--; }
          pos.set(r, n * 3); n++;
          trailGeo.setDrawRange(0, n); trailGeo.attributes.position.needsUpdate = true; lastR = r;
        }
      }
      const vel = ORB.slice(6).map((k) => ctx.conn.num(k));
      if (r.every(isFinite) && vel.every(isFinite) && ++sinceEllipse > 20) {
        const pts = osculatingOrbit(r, vel);
        if (pts) { ellGeo.setFromPoints(pts); sinceEllipse = 0; }
      }
      if (s.every(isFinite)) { const d = new THREE.Vector3(...s).normalize(); sunArrow.setDirection(d); sunl.position.copy(d.multiplyScalar(1e5)); }
      draw();
    },
    destroy() { renderer.dispose(); },
  };
}
