// The spacecraft selection of a fleet: which spacecraft every view of this page shows and every
// command of this page goes to. One choice per page, shown at all times in the ARTSS bar (a
// list and the name in its own colour). A new choice: the server is told (`sc NAME`, the
// connection's current spacecraft), names without a spacecraft read the new one (conn.prefix),
// the previous one's limit alarms stop being evaluated, and the displays are built again for
// it; a spacecraft of other spacecraft data needs another tree of objects, so the page is
// loaded again with the choice kept (sessionStorage). Commands carry the name themselves
// ("C2: tc TC_NOOP"), so a command and the views never disagree about the spacecraft.
const KEY = "artss.sc";

// Lines that change the selection ("sc NAME") rather than go to the simulator as they are.
export const scLine = (line) => { const m = line.match(/^\s*sc\s+([A-Za-z0-9_-]+)\s*$/); return m ? m[1] : null; };

// The name this page shows at start: the one kept from before a reload, else the first.
export function initialSc(fleet) {
  if (!fleet || fleet.length < 2) return null;
  const kept = sessionStorage.getItem(KEY);
  return fleet.some((f) => f.name === kept) ? kept : fleet[0].name;
}

export function installSelection(ctx, fleet, sc) {
  ctx.fleet = fleet && fleet.length > 1 ? fleet : [];
  ctx.sc = ctx.fleet.length ? sc : null;
  ctx.conn.setPrefix(ctx.sc ? ctx.sc + ":" : "");
  // The spacecraft a command line goes to: the selected one, written into the line.
  ctx.cmd = (line) => ctx.conn.cmd(ctx.sc ? `${ctx.sc}: ${line}` : line);
  const listeners = new Set();
  ctx.onSelect = (fn) => { listeners.add(fn); return () => listeners.delete(fn); };
  const bar = document.getElementById("st-sc");
  const show = () => {
    if (!ctx.fleet.length) { bar.textContent = "spacecraft " + ctx.objs.sc; return; }
    bar.innerHTML = `<label class="sc-pick">spacecraft <select data-testid="sc-select" title="the spacecraft every view shows and every command goes to"></select></label>
      <b class="sc-name" data-testid="sc-current"></b><span class="sc-data"></span>`;
    const sel = bar.querySelector("select");
    for (const f of ctx.fleet) {
      const o = document.createElement("option");
      o.value = f.name; o.textContent = `${f.name} (${f.spacecraft})`;
      sel.append(o);
    }
    sel.value = ctx.sc;
    bar.querySelector(".sc-name").textContent = ctx.sc;
    bar.querySelector(".sc-data").textContent = `${ctx.fleet.length} in the fleet`;
    sel.onchange = () => ctx.select(sel.value);
    document.body.dataset.sc = ctx.sc;
  };
  ctx.select = async (name) => {
    const f = ctx.fleet.find((x) => x.name === name);
    if (!f) throw new Error(`no spacecraft '${name}' in the fleet`);
    if (name === ctx.sc) return;
    const r = await ctx.conn.cmd("sc " + name);
    if (!r.ok) throw new Error(r.error);
    sessionStorage.setItem(KEY, name);
    if (f.spacecraft !== ctx.objs.sc) { location.reload(); return; }
    ctx.sc = name;
    if (ctx.faults) ctx.faults.unwatch(name + ":");
    ctx.conn.setPrefix(name + ":");
    show();
    for (const fn of listeners) fn(name);
    ctx.remount();
  };
  show();
  // The server's current spacecraft follows the page's (after a reconnection too).
  const tell = () => { if (ctx.sc) ctx.conn.cmd("sc " + ctx.sc).catch(() => {}); };
  ctx.conn.on("open", tell);
  tell();
}
