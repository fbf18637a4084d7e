// The console page: login, then the desk of windows fed by one WebSocket. The layout (open
// windows, their places, telemetry tables, trend variables) is the user's and lives on the server.
import "./style.css";
import { Conn } from "./conn.js";
import { makeWindow } from "./wm.js";
import { commander } from "./commander.js";
import { telemetry } from "./telemetry.js";
import { logview } from "./log.js";
import { trends } from "./trends.js";
import { sensorView } from "./sensor.js";
import { attitude3d, orbit3d } from "./view3d.js";

const KINDS = {
  commander: { title: "Commander", make: commander, geom: { x: 10, y: 10, w: 560, h: 300 } },
  telemetry: { title: "Telemetry", make: telemetry, geom: { x: 580, y: 10, w: 560, h: 420 } },
  log: { title: "Event log", make: logview, geom: { x: 10, y: 320, w: 560, h: 300 } },
  trends: { title: "Trends", make: trends, geom: { x: 580, y: 440, w: 560, h: 340 } },
  sensor: { title: "Sensor view", make: sensorView, geom: { x: 1150, y: 10, w: 460, h: 360 } },
  attitude: { title: "3D attitude", make: attitude3d, geom: { x: 1150, y: 380, w: 460, h: 360 } },
  orbit: { title: "3D orbit", make: orbit3d, geom: { x: 10, y: 630, w: 560, h: 360 } },
};
const $ = (id) => document.getElementById(id);

async function api(path, opts) {
  const r = await fetch("api/" + path, { credentials: "same-origin", ...opts });
  return { status: r.status, body: await r.json().catch(() => ({})) };
}

function showLogin() {
  $("console").hidden = true;
  $("login").hidden = false;
  $("login-user").focus();
}

$("login-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const body = new URLSearchParams({ user: $("login-user").value, password: $("login-password").value });
  const r = await api("login", { method: "POST", body, headers: { "content-type": "application/x-www-form-urlencoded" } });
  $("login-password").value = "";
  if (r.status === 200) { $("login-error").textContent = ""; start(r.body); }
  else $("login-error").textContent = r.body.error || "login failed (" + r.status + ")";
});

function start(who) {
  $("login").hidden = true;
  $("console").hidden = false;
  $("st-user").textContent = `${who.user} (${who.role})`;
  const ctx = { user: who.user, role: who.role, layout: null, events: [], windows: [] };
  const conn = new Conn((cls, text) => { const c = $("st-conn"); c.className = "conn " + cls; c.textContent = text; });
  ctx.conn = conn;
  window.__artssConn = conn; // for the browser tests (reconnection)
  const desk = $("desk");
  let saveTimer = null;
  ctx.saveLayout = () => {
    ctx.resubscribe();
    clearTimeout(saveTimer);
    saveTimer = setTimeout(() => conn.send("layout-set " + JSON.stringify(ctx.layout)), 100);
  };
  ctx.resubscribe = () => conn.subscribe(ctx.windows.flatMap((w) => w.impl.names()));
  const open = (entry) => {
    const k = KINDS[entry.kind];
    if (!k) return;
    const rec = { entry };
    const win = makeWindow(desk, entry.kind, k.title, entry.geom || k.geom,
      () => { ctx.windows = ctx.windows.filter((w) => w !== rec); ctx.layout.open = ctx.layout.open.filter((e) => e !== entry); ctx.saveLayout(); },
      (g) => { entry.geom = g; clearTimeout(saveTimer); saveTimer = setTimeout(() => conn.send("layout-set " + JSON.stringify(ctx.layout)), 500); });
    entry.state ||= {};
    rec.impl = k.make(ctx, win.body, entry.state);
    ctx.windows.push(rec);
  };
  const buttons = $("win-buttons");
  buttons.innerHTML = "";
  for (const [kind, k] of Object.entries(KINDS)) {
    const b = document.createElement("button");
    b.textContent = k.title;
    b.setAttribute("data-testid", "open-" + kind);
    b.onclick = () => {
      // A second window of a kind opens a little below and right of the first.
      const same = ctx.layout.open.filter((e) => e.kind === kind).length;
      const entry = { kind, geom: { ...k.geom, x: k.geom.x + 30 * same, y: k.geom.y + 30 * same }, state: {} };
      ctx.layout.open.push(entry);
      open(entry);
      ctx.saveLayout();
    };
    buttons.append(b);
  }
  $("logout").onclick = async () => { conn.close(); await api("logout", { method: "POST" }); location.reload(); };

  conn.on("hello", (m) => {
    $("st-sc").textContent = "spacecraft " + m.spacecraft;
    let dl = $("pool-names");
    if (!dl) { dl = document.createElement("datalist"); dl.id = "pool-names"; document.body.append(dl); }
    dl.innerHTML = "";
    for (const [n, u] of m.names) { const o = document.createElement("option"); o.value = n; o.label = u; dl.append(o); }
    let cw = $("cmd-words");
    if (!cw) { cw = document.createElement("datalist"); cw.id = "cmd-words"; document.body.append(cw); }
    cw.innerHTML = "";
    for (const g of m.grammar) { const o = document.createElement("option"); o.value = g.word; o.label = g.summary; cw.append(o); }
    if (ctx.layout === null) conn.send("layout-get");
  });
  conn.on("layout", (m) => {
    if (ctx.layout !== null) return;
    let l = null;
    try { l = m.layout ? JSON.parse(m.layout) : null; } catch { l = null; }
    ctx.layout = l && Array.isArray(l.open) ? l : { open: [], tables: [] };
    ctx.layout.tables ||= [];
    if (!ctx.layout.tables.length) ctx.layout.tables.push({ title: "Main", names: ["SIM.TIME", "TC.ACC_COUNT", "TC.REJ_COUNT", "FDM.ROLL", "FDM.PITCH", "FDM.YAW"] });
    if (!l) ctx.layout.open.push({ kind: "commander" }, { kind: "telemetry" }, { kind: "log" });
    // #only=KIND: that one window filling the page (e.g. a 3D monitor on its own screen). It
    // shares the saved tables and window settings; the saved desk's open windows stay as they are.
    const only = (location.hash.match(/^#only=(\w+)$/) || [])[1];
    if (only && KINDS[only]) {
      const saved = ctx.layout.open.find((e) => e.kind === only);
      const entry = { kind: only, state: saved ? saved.state : {}, geom: { x: 0, y: 0, w: innerWidth - 2, h: innerHeight - 40 } };
      buttons.hidden = true;
      open(entry);
      ctx.resubscribe();
      return;
    }
    for (const e of ctx.layout.open) open(e);
    ctx.resubscribe();
  });
  conn.on("live", (m) => {
    $("st-sim").textContent = m.sim_s.toFixed(2);
    $("st-utc").textContent = m.utc;
    $("st-state").textContent = m.state;
    $("st-speed").textContent = m.speed === 0 ? "max" : m.speed + "x";
    if (m.ev.length) {
      ctx.events.push(...m.ev);
      if (ctx.events.length > 2000) ctx.events.splice(0, ctx.events.length - 2000);
    }
    for (const w of ctx.windows) {
      if (m.ev.length && w.impl.events) w.impl.events(m.ev);
      try { w.impl.update(m); } catch (err) { console.error(err); }
    }
  });
  conn.on("lost", async () => {
    const r = await api("whoami").catch(() => ({ status: 0 }));
    if (r.status === 401) { conn.close(); showLogin(); }
  });
  conn.open();
}

api("whoami").then((r) => (r.status === 200 ? start(r.body) : showLogin()));
