// Fleet overview: every spacecraft of the simulation, one row each from the fleet feed (conn.js,
// src/console/con_feed.c: a message a second with every spacecraft, whatever the size of the
// fleet): its fleet name and spacecraft data, whether it runs or was halted by a model error,
// its modes and longitude, and what needs an operator's eye: active anomalies, TM parameters out
// of their limits (alarms) and forced telemetry. The selected spacecraft (select.js: the one
// every view shows and every command goes to) is marked; a click on another row selects that one.
export const FLEET_LABEL_MAX = 64; // above this many, the 3D orbit and the ground track draw the rest of the fleet without names
const LIVE = [["ACE.MODE", "ACE mode"], ["TOC.MODE", "TOC mode"], ["EPS.MODE", "EPS mode"], ["FDM.LON", "lon deg"]];

export function fleetOverview(ctx, body) {
  const live = LIVE.filter(([n]) => ctx.objs.point(n));
  body.innerHTML = `<div class="tools"><span data-testid="fleet-summary">waiting for the fleet feed</span></div>
    <table class="tm" data-testid="fleet-table"><thead><tr><th>Spacecraft</th><th>Data</th>
    <th>State</th>${live.map(([, l]) => `<th>${l}</th>`).join("")}<th>Anomalies</th><th>Alarms</th><th>Forced</th></tr></thead><tbody></tbody></table>`;
  const rows = body.querySelector("tbody"), summary = body.querySelector("[data-testid=fleet-summary]");
  const data = new Map((ctx.fleet || []).map((f) => [f.name, f.spacecraft]));
  const fmt = (name, v) => {
    if (v === null || v === undefined) return "-";
    const p = ctx.objs.point(name), st = p && p.states && p.states.find(([raw]) => raw === Math.round(v));
    return st ? st[1] : name === "FDM.LON" ? v.toFixed(3) : String(Math.round(v));
  };
  let shownSeq = -1, order = "";
  const cells = new Map(); // spacecraft -> {tr, state, live cells, anomalies, alarms, forced}
  // The rows, built again only when the fleet itself changes (init of another scenario).
  const build = (feed) => {
    rows.innerHTML = "";
    cells.clear();
    feed.members.forEach((m, n) => {
      const tr = document.createElement("tr");
      tr.dataset.sc = m.name;
      const td = (v) => { const c = document.createElement("td"); c.textContent = v ?? ""; tr.append(c); return c; };
      td(m.name); td(data.get(m.name) || ctx.objs.sc);
      const state = td(""), lc = live.map(() => td("-"));
      cells.set(m.name, { tr, state, live: lc, anomalies: td(""), alarms: td(""), forced: td("") });
      if (ctx.sc === m.name || (!ctx.sc && n === 0)) { tr.classList.add("selected"); tr.title = "the spacecraft every view shows"; }
      else if (ctx.select) { tr.title = "click: show this spacecraft in every view"; tr.onclick = () => ctx.select(m.name); }
      rows.append(tr);
    });
    order = feed.members.map((m) => m.name).join(" ");
  };
  const fill = () => {
    const feed = ctx.conn.feed;
    if (!feed || feed.seq === shownSeq) return;
    shownSeq = feed.seq;
    if (feed.members.map((m) => m.name).join(" ") !== order) build(feed);
    let alarmed = 0, halted = 0;
    for (const m of feed.members) {
      const c = cells.get(m.name);
      c.state.textContent = m.halted ? `halted (${m.halted})` : "running";
      live.forEach(([name], i) => { c.live[i].textContent = fmt(name, m.v[name]); });
      c.anomalies.textContent = m.anomalies; c.alarms.textContent = m.alarms; c.forced.textContent = m.forced;
      const bad = m.anomalies > 0 || m.alarms > 0 || !!m.halted;
      c.tr.classList.toggle("alarm", bad);
      alarmed += bad; halted += !!m.halted;
    }
    summary.textContent = `${feed.members.length} spacecraft, ${feed.workers} worker threads — ${alarmed} of ${feed.members.length} with anomalies, alarms or halted` +
      (halted ? ` (${halted} halted)` : "") + (ctx.sc ? `; every view shows ${ctx.sc} (click a row for another)` : "");
    body.dataset.rows = String(feed.members.length);
  };
  fill();
  return {
    names: () => [],
    update() { fill(); },
    destroy() {},
  };
}
