// Sensor view. In transfer orbit: the whole sky in body axes (azimuth about +Z from +X,
// elevation from the X-Y plane) with the Sun, the Moon and the Earth's disk, and the sun and
// horizon sensors' fields of view. On station: the earth sensor's field of view around +Z with
// the Earth's disk where the attitude puts it, and roll, pitch and yaw.
import fov from "./sensor_fov.json";
import { qrot, qconj, moonDir, julianDate } from "./astro.js";
import { phaseNames, sensorTransfer } from "./leop.js";

const d2r = Math.PI / 180, RE = 6378.137;
const NAMES = ["FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3", "FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z",
  "FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z", "FDM.NADIR_B_X", "FDM.NADIR_B_Y", "FDM.NADIR_B_Z",
  "FDM.ROLL", "FDM.PITCH", "FDM.YAW", "FDM.SMA", "FDM.ECC"];
const norm = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };

export function sensorView(ctx, body, st) {
  st.mode ||= "auto";
  body.innerHTML = `<div class="tools">mode <select data-testid="sensor-mode"><option value="auto">automatic</option>
    <option value="transfer">transfer orbit</option><option value="station">on station</option></select>
    <span class="which" data-testid="sensor-which"></span></div><canvas data-testid="sensor-canvas"></canvas>`;
  const cv = body.querySelector("canvas"), sel = body.querySelector("select"), which = body.querySelector(".which");
  sel.value = st.mode;
  sel.onchange = () => { st.mode = sel.value; ctx.saveLayout?.(); };
  let utc = "";
  const resize = () => { cv.width = Math.max(300, body.clientWidth - 12); cv.height = Math.max(200, body.clientHeight - 40); };
  resize();
  new ResizeObserver(resize).observe(body);

  const sky = (g, s) => {
    const W = cv.width, H = cv.height;
    const P = (d) => { const az = Math.atan2(d[1], d[0]) / d2r, el = Math.asin(Math.max(-1, Math.min(1, d[2]))) / d2r;
      return [((az + 180) / 360) * W, ((90 - el) / 180) * H]; };
    g.strokeStyle = "#ffffff22";
    for (let a = -180; a <= 180; a += 30) { g.beginPath(); g.moveTo((a + 180) / 360 * W, 0); g.lineTo((a + 180) / 360 * W, H); g.stroke(); }
    for (let e = -60; e <= 60; e += 30) { g.beginPath(); g.moveTo(0, (90 - e) / 180 * H); g.lineTo(W, (90 - e) / 180 * H); g.stroke(); }
    // A cone of half-angle a around u, drawn as points (it may wrap around the map's edges).
    const cone = (u, a, color, fill) => {
      u = norm(u);
      const t = Math.abs(u[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
      let e1 = [u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]];
      e1 = norm(e1);
      const e2 = [u[1] * e1[2] - u[2] * e1[1], u[2] * e1[0] - u[0] * e1[2], u[0] * e1[1] - u[1] * e1[0]];
      g.fillStyle = color;
      for (let r = fill ? 0 : a; r <= a; r += Math.max(a / 12, 0.5)) for (let k = 0; k < 360; k += 2) {
        const ca = Math.cos(r * d2r), sa = Math.sin(r * d2r), ck = Math.cos(k * d2r), sk = Math.sin(k * d2r);
        const d = [0, 1, 2].map((i) => ca * u[i] + sa * (ck * e1[i] + sk * e2[i]));
        const [x, y] = P(d);
        g.fillRect(x - 1, y - 1, 2, 2);
      }
    };
    const rmag = Math.hypot(s.r[0], s.r[1], s.r[2]);
    if (rmag > RE) cone(s.nadir, Math.asin(RE / rmag) / d2r, "#2f6fa8", true);
    for (const f of fov.ssa) cone(f.boresight_b, f.half_angle_deg, "#f0d05088", false);
    for (const f of fov.hsa) cone(f.boresight_b, f.half_angle_deg, "#6fdc8c", false);
    const mark = (d, color, label, r) => { const [x, y] = P(norm(d)); g.fillStyle = color; g.beginPath(); g.arc(x, y, r, 0, 7); g.fill(); g.fillText(label, x + r + 2, y + 4); };
    g.font = "12px sans-serif";
    mark(s.sun, "#ffd700", "Sun", 7);
    if (s.moon) mark(s.moon, "#cccccc", "Moon", 5);
    mark(s.nadir, "#7fc8ff", "Earth", 3);
    for (const [v, n] of [[[1, 0, 0], "+X"], [[0, 1, 0], "+Y"], [[0, 0, 1], "+Z"], [[-1, 0, 0], "-X"], [[0, -1, 0], "-Y"]]) {
      const [x, y] = P(v); g.fillStyle = "#aab"; g.fillText(n, x + 3, y - 3);
    }
    g.fillStyle = "#dde"; g.fillText("body-axes sky map: yellow SSA, green HSA fields of view", 8, H - 8);
  };
  const station = (g, s) => {
    const W = cv.width, H = cv.height, cx = W / 2, cy = H / 2;
    const half = fov.esa.half_angle_deg, k = Math.min(W, H) / 2 / (half * 1.3); // px per degree
    // Gnomonic-like view along +Z: x right = +Y body... pitch moves the Earth along X, roll along Y.
    const ang = (d) => [Math.atan2(d[1], d[2]) / d2r, Math.atan2(d[0], d[2]) / d2r];
    g.strokeStyle = "#6fdc8c"; g.lineWidth = 2; g.beginPath(); g.arc(cx, cy, half * k, 0, 7); g.stroke();
    const rmag = Math.hypot(s.r[0], s.r[1], s.r[2]);
    const [ex, ey] = ang(norm(s.nadir)), er = rmag > RE ? Math.asin(RE / rmag) / d2r : 0;
    g.fillStyle = "#2f6fa8"; g.beginPath(); g.arc(cx + ex * k, cy - ey * k, er * k, 0, 7); g.fill();
    g.strokeStyle = "#ffffff55"; g.lineWidth = 1;
    g.beginPath(); g.moveTo(cx - 10, cy); g.lineTo(cx + 10, cy); g.moveTo(cx, cy - 10); g.lineTo(cx, cy + 10); g.stroke();
    g.fillStyle = "#dde"; g.font = "13px ui-monospace, monospace";
    g.fillText(`roll  ${s.roll.toFixed(3)} deg`, 8, 18);
    g.fillText(`pitch ${s.pitch.toFixed(3)} deg`, 8, 36);
    g.fillText(`yaw   ${s.yaw.toFixed(3)} deg`, 8, 54);
    g.fillText(`earth sensor field of view (${half} deg half-angle) along +Z`, 8, H - 8);
  };
  return {
    names: () => [...NAMES, ...phaseNames(ctx)],
    update(live) {
      utc = live.utc;
      const n = (x) => ctx.conn.num(x);
      const q = [n("FDM.Q0"), n("FDM.Q1"), n("FDM.Q2"), n("FDM.Q3")];
      const r = [n("FDM.R_ECI_X"), n("FDM.R_ECI_Y"), n("FDM.R_ECI_Z")];
      if (![...q, ...r].every(isFinite)) return;
      const s = { q, r, sun: [n("FDM.SUN_B_X"), n("FDM.SUN_B_Y"), n("FDM.SUN_B_Z")],
        nadir: [n("FDM.NADIR_B_X"), n("FDM.NADIR_B_Y"), n("FDM.NADIR_B_Z")],
        roll: n("FDM.ROLL"), pitch: n("FDM.PITCH"), yaw: n("FDM.YAW") };
      const jd = julianDate(utc);
      // The Moon's geocentric direction is close enough at the satellite for a display (parallax
      // of the Moon from GEO is under 6 deg; we correct it with the satellite position).
      if (isFinite(jd)) {
        const m = moonDir(jd).map((x) => x * 384400 - 0), rel = [m[0] - r[0], m[1] - r[1], m[2] - r[2]];
        s.moon = qrot(qconj(q), norm(rel));
      }
      // Automatic: from the ACE's transfer-orbit telemetry (the rules of leop.json: a transfer-
      // orbit control mode, the transfer or burn-out mass set, stowed arrays); a spacecraft
      // without it is judged by its orbit.
      const leop = sensorTransfer(ctx);
      const auto = leop ?? (n("FDM.ECC") > 0.05 || n("FDM.SMA") < 40000);
      const transfer = st.mode === "transfer" || (st.mode === "auto" && auto);
      which.textContent = (ctx.sc ? ctx.sc + ": " : "") + (transfer ? "transfer orbit: sun and horizon sensors" : "on station: earth sensor") +
        (st.mode === "auto" ? (leop === null ? " (automatic, from the orbit)" : " (automatic, from the ACE transfer-orbit telemetry)") : " (forced)");
      which.dataset.mode = transfer ? "transfer" : "station";
      const g = cv.getContext("2d");
      g.fillStyle = "#05080c"; g.fillRect(0, 0, cv.width, cv.height);
      (transfer ? sky : station)(g, s);
    },
    destroy() {},
  };
}
