// Fleet overview: every spacecraft of the simulation (`sc`): its fleet name and spacecraft data,
// the ticks it has run, and what needs an operator's eye: active anomalies, TM parameters out of
// their limits (alarms) and forced telemetry, with its modes and position from live telemetry.
// Refreshed every two seconds and when the log reports an anomaly or a limit. The selected
// spacecraft (select.js: the one every view shows and every command goes to) is marked; a click
// on another row selects that one.
export const FLEET_LIVE_MAX = 32; // spacecraft with live columns (the subscription holds 256 names)
const LIVE = [["ACE.MODE", "ACE mode"], ["TOC.MODE", "TOC mode"], ["EPS.MODE", "EPS mode"], ["FDM.LON", "lon deg"]];

export function fleetOverview(ctx, body) {
  const live = LIVE.filter(([n]) => ctx.objs.point(n));
  body.innerHTML = `<div class="tools"><span data-testid="fleet-summary"></span></div>
    <table class="tm" data-testid="fleet-table"><thead><tr><th>Spacecraft</th><th>Data</th>
    <th>Ticks</th>${live.map(([, l]) => `<th>${l}</th>`).join("")}<th>Anomalies</th><th>Alarms</th><th>Forced</th></tr></thead><tbody></tbody></table>`;
  const rows = body.querySelector("tbody"), summary = body.querySelector("[data-testid=fleet-summary]");
  const members = (ctx.fleet || []).slice(0, FLEET_LIVE_MAX).map((f) => f.name);
  const cells = new Map(); // spacecraft -> live cells
  const fmt = (name, v) => {
    if (!v || !v.valid) return "-";
    const p = ctx.objs.point(name), st = p && p.states && p.states.find(([raw]) => raw === Math.round(v.eng));
    return st ? st[1] : name === "FDM.LON" ? v.eng.toFixed(3) : String(Math.round(v.eng));
  };
  const refresh = async () => {
    const r = await ctx.conn.cmd("sc").catch(() => null);
    if (!r || !r.ok) { summary.textContent = r ? r.error : "no reply"; return; }
    rows.innerHTML = "";
    cells.clear();
    let alarmed = 0, n = 0;
    for (const l of r.lines) {
      const w = l.split(" ");
      if (w[0] === "fleet") { summary.textContent = `${w[1]} spacecraft, ${w[3]} worker threads`; continue; }
      if (w[0] !== "sc") continue;
      const f = {};
      for (let i = 2; i + 1 < w.length; i += 2) f[w[i]] = w[i + 1];
      const tr = document.createElement("tr");
      tr.dataset.sc = w[1];
      const td = (v) => { const c = document.createElement("td"); c.textContent = v ?? ""; tr.append(c); return c; };
      td(w[1]); td(f.spacecraft); td(f.ticks);
      cells.set(w[1], live.map(() => td("-")));
      td(f.anomalies); td(f.alarms); td(f.forced);
      const bad = Number(f.anomalies) > 0 || Number(f.alarms) > 0;
      if (bad) { tr.classList.add("alarm"); alarmed++; }
      if (ctx.sc === w[1] || (!ctx.sc && n === 0)) { tr.classList.add("selected"); tr.title = "the spacecraft every view shows"; }
      else if (ctx.select) { tr.title = "click: show this spacecraft in every view"; tr.onclick = () => ctx.select(w[1]); }
      rows.append(tr);
      n++;
    }
    summary.textContent += ` — ${alarmed} of ${n} with anomalies or alarms` + (ctx.sc ? `; every view shows ${ctx.sc} (click a row for another)` : "");
    fillLive();
  };
  const fillLive = () => {
    for (const [sc, tds] of cells) live.forEach(([name], i) => {
      const q = ctx.sc ? `${sc}:${name}` : name;
      tds[i].textContent = fmt(name, ctx.conn.value(q));
    });
  };
  refresh();
  const every = setInterval(refresh, 2000);
  let timer = null;
  return {
    names: () => (ctx.sc ? members.flatMap((m) => live.map(([n]) => `${m}:${n}`)) : live.map(([n]) => n)),
    events(evs) {
      if (evs.some((e) => /anomaly|limits/.test(e.text + " " + (e.source || "")))) {
        clearTimeout(timer);
        timer = setTimeout(refresh, 100);
      }
    },
    update() { fillLive(); },
    destroy() { clearInterval(every); clearTimeout(timer); },
  };
}
