// Ground track: an equirectangular Earth map (Natural Earth land polygons from the world-atlas
// package, public domain), graticule, the night side from the Sun's direction, the
// sub-satellite trajectory and the current position, and each ground station with its
// visibility circle: the sub-satellite points from which the station sees the satellite above
// its minimum elevation, for the satellite's current orbit radius. No map tiles are fetched.
// In a fleet: the selected spacecraft's track and circles as above, in the selection's colour,
// and every other spacecraft's sub-satellite point (from the fleet feed, conn.js: the whole fleet
// whatever its size), red when halted, with its name up to FLEET_LABEL_MAX of them.
import { feature } from "topojson-client";
import land110 from "world-atlas/land-110m.json";
import { subsolar } from "./astro.js";
import ground from "./ground.json";
import { centralAngleDeg, visibilityAngleDeg } from "./geom.js";
import { FLEET_LABEL_MAX } from "./fleet.js";

const land = feature(land110, land110.objects.land);
const NAMES = ["FDM.LON", "FDM.LAT", "FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z", "FDM.SUN_ECI_X", "FDM.SUN_ECI_Y", "FDM.SUN_ECI_Z"];
const D2R = Math.PI / 180, RE = 6378.137; // km

const STATION_COLOURS = ["#7fc8ff", "#ffb86b", "#c39bff", "#8fe3a0"];

// Points (lon, lat in degrees) of the small circle of angular radius lam around (lat0, lon0).
function smallCircle(lat0, lon0, lam) {
  const out = [], p = lat0 * D2R, l = lam * D2R;
  for (let a = 0; a <= 360; a += 4) {
    const az = a * D2R;
    const lat = Math.asin(Math.sin(p) * Math.cos(l) + Math.cos(p) * Math.sin(l) * Math.cos(az));
    const lon = lon0 * D2R + Math.atan2(Math.sin(az) * Math.sin(l) * Math.cos(p), Math.cos(l) - Math.sin(p) * Math.sin(lat));
    out.push([((lon / D2R + 540) % 360) - 180, lat / D2R]);
  }
  return out;
}

export function groundTrack(ctx, el) {
  const cv = document.createElement("canvas");
  cv.setAttribute("data-testid", "ground-canvas");
  el.append(cv);
  const track = [];
  let last = null;
  const labelled = (ctx.fleet || []).length <= FLEET_LABEL_MAX + 1;
  const resize = () => {
    // The whole map in the view: 2:1, as large as the view's width and height allow.
    const w = Math.max(200, Math.min(el.clientWidth - 4, 2 * (el.clientHeight - 4)));
    cv.width = w; cv.height = Math.round(w / 2);
    draw();
  };
  const X = (lon) => ((lon + 180) / 360) * cv.width, Y = (lat) => ((90 - lat) / 180) * cv.height;
  // The land and the graticule change only with the size, the night side only when the Sun
  // has moved: both are drawn into their own canvases and copied, so an update costs little.
  const base = document.createElement("canvas"), night = document.createElement("canvas");
  let nightSun = null;
  const drawBase = () => {
    base.width = night.width = cv.width; base.height = night.height = cv.height;
    const g = base.getContext("2d");
    g.fillStyle = "#123047"; g.fillRect(0, 0, cv.width, cv.height);
    g.fillStyle = "#3f5f3a";
    for (const f of land.features) {
      const polys = f.geometry.type === "Polygon" ? [f.geometry.coordinates] : f.geometry.coordinates;
      for (const poly of polys) for (const ring of poly) {
        g.beginPath();
        ring.forEach(([lo, la], i) => (i ? g.lineTo(X(lo), Y(la)) : g.moveTo(X(lo), Y(la))));
        g.closePath(); g.fill();
      }
    }
    g.strokeStyle = "#ffffff22"; g.lineWidth = 1;
    for (let lo = -180; lo <= 180; lo += 30) { g.beginPath(); g.moveTo(X(lo), 0); g.lineTo(X(lo), cv.height); g.stroke(); }
    for (let la = -60; la <= 60; la += 30) { g.beginPath(); g.moveTo(0, Y(la)); g.lineTo(cv.width, Y(la)); g.stroke(); }
    nightSun = null;
  };
  const drawNight = ([slon, slat]) => {
    // Night where the Sun is below the horizon of the ground point: cos(angle) < 0.
    const g = night.getContext("2d"), d2r = Math.PI / 180, step = 2;
    g.clearRect(0, 0, night.width, night.height);
    g.fillStyle = "#00000077";
    for (let lo = -180; lo < 180; lo += step) for (let la = -90; la < 90; la += step) {
      const c = Math.sin(la * d2r) * Math.sin(slat * d2r) + Math.cos(la * d2r) * Math.cos(slat * d2r) * Math.cos((lo - slon) * d2r);
      if (c < 0) g.fillRect(X(lo), Y(la + step), night.width * step / 360 + 0.5, night.height * step / 180 + 0.5);
    }
    nightSun = [slon, slat];
  };
  const draw = () => {
    const g = cv.getContext("2d");
    if (base.width !== cv.width || base.height !== cv.height) drawBase();
    g.drawImage(base, 0, 0);
    if (last && last.sun) {
      const [slon, slat] = last.sun;
      if (!nightSun || Math.abs(slon - nightSun[0]) > 0.5 || Math.abs(slat - nightSun[1]) > 0.5) drawNight(last.sun);
      g.drawImage(night, 0, 0);
      g.fillStyle = "#ffd700"; g.beginPath(); g.arc(X(slon), Y(slat), 6, 0, 7); g.fill();
    }
    const sub = track[track.length - 1];
    if (last && last.r > RE) ground.stations.forEach((st, k) => {
      // The circle: where the sub-satellite point must be for this station to see the
      // satellite at or above its minimum elevation. Inside it: in view.
      const lam = visibilityAngleDeg(last.r, st.min_el_deg), pts = smallCircle(st.lat, st.lon, lam);
      const inView = sub && centralAngleDeg(st.lat, st.lon, sub[1], sub[0]) <= lam;
      const col = STATION_COLOURS[k % STATION_COLOURS.length];
      g.strokeStyle = col; g.lineWidth = 1.5; g.setLineDash([5, 4]); g.beginPath();
      pts.forEach(([lo, la], i) => (i && Math.abs(lo - pts[i - 1][0]) < 180 ? g.lineTo(X(lo), Y(la)) : g.moveTo(X(lo), Y(la))));
      g.stroke(); g.setLineDash([]);
      g.fillStyle = col; g.fillRect(X(st.lon) - 3, Y(st.lat) - 3, 6, 6);
      g.font = "11px sans-serif"; g.fillText(st.name, X(st.lon) + 5, Y(st.lat) - 4);
      g.fillText(`${st.name}: ${inView ? "in view" : "not in view"} (el >= ${st.min_el_deg}°)`, 8, 14 + 13 * k);
    });
    g.strokeStyle = "#ff5050"; g.lineWidth = 2; g.beginPath();
    track.forEach(([lo, la], i) => {
      if (i && Math.abs(lo - track[i - 1][0]) > 180) g.moveTo(X(lo), Y(la));
      else if (i) g.lineTo(X(lo), Y(la)); else g.moveTo(X(lo), Y(la));
    });
    g.stroke();
    // The rest of the fleet: a point and a name each (co-located ones stacked by their names).
    let shown = 0;
    const near = new Map();
    g.font = "11px sans-serif";
    const others = ctx.sc && ctx.conn.feed ? ctx.conn.feed.members.filter((m) => m.name !== ctx.sc) : [];
    for (const m of others) {
      const lo = m.v["FDM.LON"], la = m.v["FDM.LAT"];
      if (lo == null || la == null) continue;
      shown++;
      g.fillStyle = m.halted ? "#ff5050" : "#ddd"; g.beginPath(); g.arc(X(lo), Y(la), labelled ? 3.5 : 2.5, 0, 7); g.fill();
      if (!labelled) continue;
      const cell = `${Math.round(X(lo) / 40)},${Math.round(Y(la) / 12)}`, k = near.get(cell) || 0;
      near.set(cell, k + 1);
      g.fillText(m.name, X(lo) + 6, Y(la) + 14 + 12 * k);
    }
    if (track.length) {
      const [lo, la] = track[track.length - 1], col = ctx.sc ? "#e0a030" : "#fff";
      g.fillStyle = col; g.beginPath(); g.arc(X(lo), Y(la), ctx.sc ? 6 : 5, 0, 7); g.fill();
      g.font = "12px sans-serif";
      if (ctx.sc) { g.font = "bold 12px sans-serif"; g.fillText(ctx.sc, X(lo) + 7, Y(la) - 6); g.font = "12px sans-serif"; }
      g.fillStyle = "#fff";
      g.fillText(`${ctx.sc ? ctx.sc + ": " : ""}lon ${lo.toFixed(2)}  lat ${la.toFixed(2)}`, 8, cv.height - 8);
      shown++;
    }
    cv.dataset.points = String(track.length);
    cv.dataset.spacecraft = String(shown);
  };
  resize();
  return {
    names: () => NAMES,
    update() {
      const n = (k) => ctx.conn.num(k);
      const lon = n("FDM.LON"), lat = n("FDM.LAT");
      if (!isFinite(lon) || !isFinite(lat)) return;
      const p = track[track.length - 1];
      if (!p || p[0] !== lon || p[1] !== lat) track.push([lon, lat]);
      if (track.length > 20000) track.shift();
      const sun = subsolar([n("FDM.SUN_ECI_X"), n("FDM.SUN_ECI_Y"), n("FDM.SUN_ECI_Z")],
        [n("FDM.R_ECI_X"), n("FDM.R_ECI_Y")], lon);
      last = { sun, r: Math.hypot(n("FDM.R_ECI_X"), n("FDM.R_ECI_Y"), n("FDM.R_ECI_Z")) };
      draw();
    },
    resize,
    destroy() { cv.remove(); },
  };
}
