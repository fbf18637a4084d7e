// Log display: the simulator's event log, live, filtered by severity and source.
const SEV = ["debug", "info", "warning", "error"];
export function logview(ctx, body) {
  body.innerHTML = `<div class="tools">severity <select data-testid="log-sev">
    ${SEV.map((s) => `<option ${s === "info" ? "selected" : ""}>${s}</option>`).join("")}</select>
    source <select data-testid="log-src"><option value="">all</option></select>
    <label><input type="checkbox" checked class="follow"> follow</label></div>
    <div class="log-rows" data-testid="log-rows"></div>`;
  const rows = body.querySelector(".log-rows"), sev = body.querySelector("[data-testid=log-sev]"),
    src = body.querySelector("[data-testid=log-src]"), follow = body.querySelector(".follow");
  const sources = new Set();
  const shown = (e) => SEV.indexOf(e.sev) >= SEV.indexOf(sev.value) && (!src.value || src.value === e.src);
  const line = (e) => {
    const d = document.createElement("div");
    d.className = "sev-" + e.sev;
    const t = new Date(e.wall_ms).toISOString().slice(11, 23);
    d.textContent = `${t} ${e.sim_s.toFixed(3).padStart(11)} ${e.sev.padEnd(7)} ${e.src.padEnd(8)} ${e.user ? "[" + e.user + "] " : ""}${e.text}`;
    return d;
  };
  const redraw = () => {
    rows.innerHTML = "";
    for (const e of ctx.events) if (shown(e)) rows.append(line(e));
    if (follow.checked) body.scrollTop = body.scrollHeight;
  };
  sev.onchange = src.onchange = redraw;
  redraw();
  return {
    names: () => [],
    events(list) {
      for (const e of list) {
        if (!sources.has(e.src)) {
          sources.add(e.src);
          const o = document.createElement("option");
          o.textContent = e.src;
          src.append(o);
        }
        if (shown(e)) rows.append(line(e));
      }
      while (rows.childElementCount > 2000) rows.firstChild.remove();
      if (list.length && follow.checked) body.scrollTop = body.scrollHeight;
    },
    update() {},
    destroy() {},
  };
}
