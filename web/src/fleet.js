// Fleet overview: every spacecraft of the simulation (`sc`): its fleet name and spacecraft data,
// the ticks it has run, and what needs an operator's eye: active anomalies, TM parameters out of
// their limits (alarms) and forced telemetry. Refreshed every two seconds and when the log
// reports an anomaly or a limit. The other views show the first spacecraft; a command for another
// one is written with its name as prefix ("C2: tc ...") in the commander.
export function fleetOverview(ctx, body) {
  body.innerHTML = `<div class="tools"><span data-testid="fleet-summary"></span></div>
    <table class="tm" data-testid="fleet-table"><thead><tr><th>Spacecraft</th><th>Data</th>
    <th>Ticks</th><th>Anomalies</th><th>Alarms</th><th>Forced</th></tr></thead><tbody></tbody></table>`;
  const rows = body.querySelector("tbody"), summary = body.querySelector("[data-testid=fleet-summary]");
  const refresh = async () => {
    const r = await ctx.conn.cmd("sc").catch(() => null);
    if (!r || !r.ok) { summary.textContent = r ? r.error : "no reply"; return; }
    rows.innerHTML = "";
    let alarmed = 0, n = 0;
    for (const l of r.lines) {
      const w = l.split(" ");
      if (w[0] === "fleet") { summary.textContent = `${w[1]} spacecraft, ${w[3]} worker threads`; continue; }
      if (w[0] !== "sc") continue;
      const f = {};
      for (let i = 2; i + 1 < w.length; i += 2) f[w[i]] = w[i + 1];
      const tr = document.createElement("tr");
      tr.dataset.sc = w[1];
      for (const v of [w[1], f.spacecraft, f.ticks, f.anomalies, f.alarms, f.forced]) {
        const td = document.createElement("td");
        td.textContent = v ?? "";
        tr.append(td);
      }
      const bad = Number(f.anomalies) > 0 || Number(f.alarms) > 0;
      if (bad) { tr.className = "alarm"; alarmed++; }
      rows.append(tr);
      n++;
    }
    summary.textContent += ` — ${alarmed} of ${n} with anomalies or alarms`;
  };
  refresh();
  const every = setInterval(refresh, 2000);
  let timer = null;
  return {
    names: () => [],
    events(evs) {
      if (evs.some((e) => /anomaly|limits/.test(e.text + " " + (e.source || "")))) {
        clearTimeout(timer);
        timer = setTimeout(refresh, 100);
      }
    },
    update() {},
    destroy() { clearInterval(every); clearTimeout(timer); },
  };
}
