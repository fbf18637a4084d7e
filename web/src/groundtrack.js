// Ground track: an equirectangular Earth map (Natural Earth land polygons from the world-atlas
// package, public domain), graticule, the night side from the Sun's direction, the
// sub-satellite trajectory and the current position. No map tiles are fetched.
import { feature } from "topojson-client";
import land110 from "world-atlas/land-110m.json";
import { subsolar } from "./astro.js";

const land = feature(land110, land110.objects.land);
const NAMES = ["FDM.LON", "FDM.LAT", "FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.SUN_ECI_X", "FDM.SUN_ECI_Y", "FDM.SUN_ECI_Z"];

export function groundTrack(ctx, el) {
  const cv = document.createElement("canvas");
  cv.setAttribute("data-testid", "ground-canvas");
  el.append(cv);
  const track = [];
  let last = null;
  const resize = () => {
    const w = Math.max(300, el.parentElement.clientWidth - 16);
    cv.width = w; cv.height = Math.round(w / 2);
    draw();
  };
  const X = (lon) => ((lon + 180) / 360) * cv.width, Y = (lat) => ((90 - lat) / 180) * cv.height;
  const draw = () => {
    const g = cv.getContext("2d");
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
    if (last && last.sun) {
      // Night where the Sun is below the horizon of the ground point: cos(angle) < 0.
      const [slon, slat] = last.sun, d2r = Math.PI / 180, step = 2;
      g.fillStyle = "#00000077";
      for (let lo = -180; lo < 180; lo += step) for (let la = -90; la < 90; la += step) {
        const c = Math.sin(la * d2r) * Math.sin(slat * d2r) + Math.cos(la * d2r) * Math.cos(slat * d2r) * Math.cos((lo - slon) * d2r);
        if (c < 0) g.fillRect(X(lo), Y(la + step), cv.width * step / 360 + 0.5, cv.height * step / 180 + 0.5);
      }
      g.fillStyle = "#ffd700"; g.beginPath(); g.arc(X(slon), Y(slat), 6, 0, 7); g.fill();
    }
    g.strokeStyle = "#ff5050"; g.lineWidth = 2; g.beginPath();
    track.forEach(([lo, la], i) => {
      if (i && Math.abs(lo - track[i - 1][0]) > 180) g.moveTo(X(lo), Y(la));
      else if (i) g.lineTo(X(lo), Y(la)); else g.moveTo(X(lo), Y(la));
    });
    g.stroke();
    if (track.length) {
      const [lo, la] = track[track.length - 1];
      g.fillStyle = "#fff"; g.beginPath(); g.arc(X(lo), Y(la), 5, 0, 7); g.fill();
      g.fillStyle = "#fff"; g.font = "12px sans-serif";
      g.fillText(`lon ${lo.toFixed(2)}  lat ${la.toFixed(2)}`, 8, cv.height - 8);
    }
    cv.dataset.points = String(track.length);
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
      last = { sun };
      draw();
    },
    resize,
    destroy() { cv.remove(); },
  };
}
