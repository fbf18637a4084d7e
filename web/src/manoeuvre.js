// Station keeping at a glance (the paper's window F): the longitude and latitude against the
// station box, the inclination and eccentricity against their limits, the longitude drift rate
// from the semi-major axis, and the burns: executed ones from the thrusters' telemetry and the
// event log, planned ones from the running event file's future thruster commands. The box is
// the spacecraft's own: its scenario's `station:` (a fleet member's own, sent in hello), else the
// default of ground.json (display data).
import ground from "./ground.json";
import { A_GEO, driftDegPerDay } from "./geom.js";

const NAMES = ["FDM.LON", "FDM.LAT", "FDM.INC", "FDM.ECC", "FDM.SMA", "CPS.FIRINGS", "CPS.IMPULSE", "FDM.PROPELLANT"];
const BURN = /\b(REA|EHT|AKM|FIRE|BURN|THR)/i;


// The station-keeping box of the spacecraft the views show, and where it comes from.
export function stationBox(ctx) {
  const list = ctx.helloFleet || [], f = list.find((x) => x.name === ctx.sc) || list[0];
  if (f && f.station) return { ...f.station, from: "scenario" };
  return { lon_deg: ground.station_lon_deg, half_width_deg: ground.box_half_width_deg, inc_max_deg: ground.inc_max_deg, ecc_max: ground.ecc_max, from: "ground.json" };
}

export function stationKeeping(ctx, body) {
  const box = stationBox(ctx);
  body.innerHTML = `<div class="sk"><canvas data-testid="sk-box"></canvas><table class="tm sk-tab" data-testid="sk-table"><tbody></tbody></table></div>
    <h4>Burns</h4><table class="tm" data-testid="sk-burns"><thead><tr><th>when</th><th></th><th>what</th></tr></thead><tbody class="burns"></tbody></table>`;
  const cv = body.querySelector("canvas"), tab = body.querySelector(".sk-tab tbody"), burns = body.querySelector(".burns");
  const rows = {};
  cv.dataset.stationLon = String(box.lon_deg);
  cv.dataset.from = box.from;
  const half = box.half_width_deg;
  for (const [k, label] of [["lon", "longitude"], ["dlon", `from ${box.lon_deg}° E (box ±${half}°)`], ["lat", `latitude (box ±${half}°)`],
    ["inc", `inclination (max ${box.inc_max_deg}°)`], ["ecc", `eccentricity (max ${box.ecc_max})`],
    ["drift", "drift"], ["sma", "a - a(GEO)"], ["fir", "firings"], ["imp", "impulse"], ["prop", "propellant"]]) {
    const tr = document.createElement("tr");
    tr.innerHTML = `<td>${label}</td><td class="num" data-testid="sk-${k}"></td>`;
    tab.append(tr);
    rows[k] = tr;
  }
  const set = (k, text, bad) => { rows[k].children[1].textContent = text; rows[k].className = bad ? "lim2" : ""; };
  const executed = [], trail = [];
  let planned = [];
  const addBurn = (when, kind, what) => {
    const tr = document.createElement("tr");
    tr.innerHTML = "<td></td><td></td><td></td>";
    tr.children[0].textContent = when; tr.children[1].textContent = kind; tr.children[2].textContent = what;
    burns.append(tr);
  };
  const drawBurns = () => {
    burns.innerHTML = "";
    for (const b of executed.slice(-8)) addBurn(b.when, "executed", b.what);
    for (const p of planned) addBurn(p.when, "planned", p.what);
    if (!burns.children.length) addBurn("-", "", "no burn executed or planned");
  };
  const refreshPlan = async () => {
    const r = await ctx.conn.cmd("event list").catch(() => null);
    if (!r || !r.ok) return;
    planned = r.lines.filter((l) => / [>-] /.test(l) && BURN.test(l)).map((l) => ({ when: l.split(" ")[0].replace(/^.*\//, ""), what: l.replace(/^\S+ \S+ (- )?/, "") }));
    drawBurns();
  };
  refreshPlan();
  drawBurns();
  const draw = (lon, lat) => {
    const W = cv.width = Math.max(160, Math.min(260, body.clientWidth * 0.45)), H = cv.height = W;
    const g = cv.getContext("2d"), half = box.half_width_deg, span = half * 4;
    const X = (d) => W / 2 + (d / span) * W / 2, Y = (d) => H / 2 - (d / span) * H / 2;
    g.fillStyle = "#05080c"; g.fillRect(0, 0, W, H);
    g.strokeStyle = "#6fdc8c"; g.lineWidth = 2; g.strokeRect(X(-half), Y(half), X(half) - X(-half), Y(-half) - Y(half));
    g.strokeStyle = "#ffffff22"; g.beginPath(); g.moveTo(W / 2, 0); g.lineTo(W / 2, H); g.moveTo(0, H / 2); g.lineTo(W, H / 2); g.stroke();
    g.strokeStyle = "#ff8a65"; g.beginPath();
    trail.forEach(([a, b], i) => (i ? g.lineTo(X(a), Y(b)) : g.moveTo(X(a), Y(b))));
    g.stroke();
    const inside = Math.abs(lon) <= half && Math.abs(lat) <= half;
    g.fillStyle = inside ? "#fff" : "#ff5050";
    g.beginPath(); g.arc(X(Math.max(-span, Math.min(span, lon))), Y(Math.max(-span, Math.min(span, lat))), 4, 0, 7); g.fill();
    g.fillStyle = "#dde"; g.font = "11px sans-serif";
    g.fillText(`box ±${half}° about ${box.lon_deg}° E${ctx.sc ? " (" + ctx.sc + ")" : ""}`, 4, H - 6);
    g.fillText("E →", W - 26, H / 2 - 4); g.fillText("N ↑", W / 2 + 4, 12);
  };
  let lastFirings = null;
  return {
    names: () => NAMES,
    update(live) {
      const n = (k) => ctx.conn.num(k);
      const lon = n("FDM.LON"), lat = n("FDM.LAT"), inc = n("FDM.INC"), ecc = n("FDM.ECC"), sma = n("FDM.SMA");
      if (![lon, lat, inc, ecc, sma].every(isFinite)) return;
      const dlon = ((lon - box.lon_deg + 540) % 360) - 180;
      trail.push([dlon, lat]);
      if (trail.length > 3000) trail.shift();
      set("lon", `${lon.toFixed(4)}°`);
      set("dlon", `${dlon >= 0 ? "+" : ""}${dlon.toFixed(4)}°`, Math.abs(dlon) > box.half_width_deg);
      set("lat", `${lat.toFixed(4)}°`, Math.abs(lat) > box.half_width_deg);
      set("inc", `${inc.toFixed(4)}°`, inc > box.inc_max_deg);
      set("ecc", ecc.toExponential(2), ecc > box.ecc_max);
      const d = driftDegPerDay(sma);
      set("drift", `${d >= 0 ? "+" : ""}${d.toFixed(4)}°/d ${d > 0 ? "E" : "W"}`);
      set("sma", `${(sma - A_GEO).toFixed(2)} km`);
      const f = n("CPS.FIRINGS");
      set("fir", isFinite(f) ? String(Math.round(f)) : "-");
      set("imp", isFinite(n("CPS.IMPULSE")) ? `${n("CPS.IMPULSE").toFixed(2)} N s` : "-");
      set("prop", isFinite(n("FDM.PROPELLANT")) ? `${n("FDM.PROPELLANT").toFixed(3)} kg` : "-");
      if (lastFirings !== null && f > lastFirings) { executed.push({ when: live.utc.slice(0, 19), what: `${f - lastFirings} thruster firing(s), impulse ${n("CPS.IMPULSE").toFixed(2)} N s total` }); drawBurns(); }
      lastFirings = isFinite(f) ? f : lastFirings;
      draw(dlon, lat);
    },
    events(list) { if (list.some((e) => e.src === "event")) refreshPlan(); },
    destroy() {},
  };
}
