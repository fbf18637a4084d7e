// Log display: the simulator's event log, live, filtered by severity and source, and searched
// (every word of the search must appear in the line, in any case).
const SEV = ["debug", "info", "warning", "error"];
export function logview(ctx, body) {
  body.innerHTML = `<div class="tools">severity <select data-testid="log-sev">
    ${SEV.map((s) => `<option ${s === "info" ? "selected" : ""}>${s}</option>`).join("")}</select>
    source <select data-testid="log-src"><option value="">all</option></select>
    search <input data-testid="log-search" class="search" placeholder="words to find" size="16">
    <label><input type="checkbox" checked class="follow"> follow</label><span class="count" data-testid="log-count"></span></div>
    <div class="log-rows" data-testid="log-rows"></div>`;
  const rows = body.querySelector(".log-rows"), sev = body.querySelector("[data-testid=log-sev]"),
    src = body.querySelector("[data-testid=log-src]"), follow = body.querySelector(".follow");
  const search = body.querySelector(".search"), count = body.querySelector(".count");
  const sources = new Set();
  const words = () => search.value.toLowerCase().split(/\s+/).filter(Boolean);
  let want = [];
  const shown = (e) => SEV.indexOf(e.sev) >= SEV.indexOf(sev.value) && (!src.value || src.value === e.src) &&
    want.every((w) => `${e.src} ${e.user} ${e.text}`.toLowerCase().includes(w));
  const line = (e) => {
    const d = document.createElement("div");
    d.className = "sev-" + e.sev;
    const t = new Date(e.wall_ms).toISOString().slice(11, 23);
    d.textContent = `${t} ${e.sim_s.toFixed(3).padStart(11)} ${e.sev.padEnd(7)} ${e.src.padEnd(8)} ${e.user ? "[" + e.user + "] " : ""}${e.text}`;
    return d;
  };
  const redraw = () => {
    rows.innerHTML = "";
    want = words();
    for (const e of ctx.events) if (shown(e)) rows.append(line(e));
    count.textContent = ` ${rows.childElementCount} shown`;
    if (follow.checked) rows.scrollTop = rows.scrollHeight;
  };
  sev.onchange = src.onchange = redraw;
  search.oninput = redraw;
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
      count.textContent = ` ${rows.childElementCount} shown`;
      if (list.length && follow.checked) rows.scrollTop = rows.scrollHeight;
    },
    update() {},
    destroy() {},
  };
}
