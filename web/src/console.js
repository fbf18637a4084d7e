// The console proper, loaded after the login: NASA Open MCT as the shell with the ARTSS plugin
// (the spacecraft's objects, real-time and historical telemetry, limits, alarms, per-user
// persistence on the simulator) and the ARTSS views.
import { Conn } from "./conn.js";
import { ArtssObjects, NS, VIEW_KINDS } from "./omct/objects.js";
import { SimClock, Watch, telemetryProvider } from "./omct/telemetry.js";
import { PUB_NS, loadStores, publishedProvider, userProvider } from "./omct/persist.js";
import { faultSystem } from "./omct/faults.js";
import { installViews } from "./omct/views.js";
import { initialSc, installSelection } from "./select.js";
import { installPhase } from "./leop.js";

const $ = (id) => document.getElementById(id);

const loadScript = (src) => new Promise((resolve, reject) => {
  const s = document.createElement("script");
  s.src = src;
  s.onload = resolve;
  s.onerror = () => reject(new Error("cannot load " + src));
  document.head.append(s);
});

export async function start(who, { api, showLogin, REASON_KEY }) {
  $("login").hidden = true;
  $("console").hidden = false;
  $("st-user").textContent = `${who.user} (${who.role})`;
  const conn = new Conn((cls, text) => { const c = $("st-conn"); c.className = "conn " + cls; c.textContent = text; });
  window.__artssConn = conn; // for the browser tests (statistics, reconnection)
  const ctx = { conn, user: who.user, role: who.role, events: [], views: new Set(), lastLive: null, clock: new SimClock(),
    transcript: [] }; // the commander's lines, kept for every commander of the page (a desk change, a new selection)
  ctx.watch = new Watch(conn);
  const opened = new Promise((r) => conn.on("open", r));
  const firstLive = new Promise((r) => conn.on("live", r));
  const hello = new Promise((r) => conn.on("hello", r));
  conn.on("hello", (m) => {
    let cw = $("cmd-words");
    if (!cw) { cw = document.createElement("datalist"); cw.id = "cmd-words"; document.body.append(cw); }
    cw.innerHTML = "";
    for (const g of m.grammar) { const o = document.createElement("option"); o.value = g.word; o.label = g.summary; cw.append(o); }
  });
  conn.on("live", (m) => {
    $("st-sim").textContent = m.sim_s.toFixed(2);
    $("st-utc").textContent = m.utc;
    $("st-state").textContent = m.state;
    $("st-speed").textContent = m.speed === 0 ? "max" : m.speed + "x";
    // Init or restore takes simulation time back: Open MCT's displays would wait for their
    // newest point to be passed again, so their real-time window is set anew (a reset).
    const back = ctx.lastLive && (m.gen !== ctx.lastLive.gen || m.utc_ms < ctx.lastLive.utc_ms);
    if (m.utc_ms !== ctx.clock.currentValue()) ctx.clock.tick(m.utc_ms);
    if (back && ctx.openmct && ctx.openmct.time.isRealTime()) ctx.openmct.time.setClockOffsets(ctx.openmct.time.getClockOffsets());
    ctx.lastLive = m;
    if (m.ev.length) {
      ctx.events.push(...m.ev);
      if (ctx.events.length > 2000) ctx.events.splice(0, ctx.events.length - 2000);
    }
    for (const v of ctx.views) {
      try { if (m.ev.length && v.events) v.events(m.ev); v.update(m); } catch (err) { console.error(err); }
    }
  });
  conn.on("lost", async ({ reason }) => {
    const r = await api("whoami").catch(() => ({ status: 0 }));
    if (r.status === 401) {
      conn.close();
      const why = `Your session ended (${reason}): the simulator restarted or you were logged out. Log in again.`;
      sessionStorage.setItem(REASON_KEY, why);
      showLogin(why);
    }
  });
  $("logout").onclick = async () => {
    conn.close();
    await api("logout", { method: "POST" });
    sessionStorage.setItem(REASON_KEY, "You logged out.");
    location.hash = "";
    location.reload();
  };
  conn.open();
  await opened;
  // In a fleet the page shows one spacecraft (select.js): its dictionary builds the tree.
  const { fleet } = await hello;
  const sc = initialSc(fleet);
  ctx.helloFleet = fleet; // every member with its spacecraft data and station-keeping box
  const [dict, recs, stores] = await Promise.all([conn.request("dict", sc || ""), conn.request("recs"), loadStores(conn), firstLive,
    loadScript("openmct/openmct.js")]);
  const objs = new ArtssObjects(dict, recs.recs);
  ctx.objs = objs;
  installSelection(ctx, fleet, sc);
  // Every spacecraft's position, modes and state, once a second (the fleet views).
  conn.askFeed().catch(() => {});
  window.__artssConsole = ctx; // for the browser tests
  const openmct = window.openmct;
  window.__artssOpenmct = openmct;
  ctx.openmct = openmct;
  openmct.setAssetPath("openmct/");
  openmct.install(openmct.plugins.Espresso());
  openmct.install(openmct.plugins.UTCTimeSystem());
  openmct.install(openmct.plugins.LADTable());
  openmct.install(openmct.plugins.DisplayLayout({ showAsView: ["summary-widget"] }));
  openmct.install(openmct.plugins.FaultManagement());
  openmct.install(openmct.plugins.MyItems());
  openmct.time.addClock(ctx.clock);
  const now = ctx.clock.currentValue();
  openmct.install(openmct.plugins.Conductor({ menuOptions: [
    { name: "Real-time", timeSystem: "utc", clock: "artss.sim", clockOffsets: { start: -15 * 60 * 1000, end: 30 * 1000 } },
    { name: "Fixed", timeSystem: "utc", bounds: { start: now - 30 * 60 * 1000, end: now } },
  ] }));
  openmct.user.setProvider({
    isLoggedIn: () => true,
    getCurrentUser: () => Promise.resolve({ getId: () => who.user, getName: () => who.user }),
    hasRole: (role) => Promise.resolve(role === who.role),
    getPossibleRoles: () => Promise.resolve([who.role]),
    canProvideStatusForRole: () => false,
    canSetPollQuestion: () => false,
    on() {}, off() {},
  });
  openmct.types.addType("artss.telemetry", { name: "ARTSS telemetry point", description: "A pool entry of the simulator (a TM parameter when it has a mnemonic)", cssClass: "icon-telemetry", creatable: false });
  openmct.types.addType("artss.recorded", { name: "ARTSS recorded point", description: "A pool entry in an SQLite recording", cssClass: "icon-telemetry", creatable: false });
  openmct.objects.addProvider(NS, { get: (identifier) => Promise.resolve(structuredClone(objs.get(identifier))) });
  openmct.objects.addRoot(objs.root, openmct.priority.HIGH);
  openmct.objects.addProvider("", userProvider(conn, stores.mine));
  if (stores.published.has("mine")) {
    const pub = stores.published.get("mine");
    pub.name = "Published desk";
    pub.location = "ROOT";
    openmct.objects.addProvider(PUB_NS, publishedProvider(stores.published));
    openmct.objects.addRoot({ namespace: PUB_NS, key: "mine" }, openmct.priority.HIGH);
  }
  openmct.telemetry.addProvider(telemetryProvider(ctx));
  ctx.confirm = (message, label) => new Promise((resolve) => {
    const d = openmct.overlays.dialog({ iconClass: "alert", message, buttons: [
      { label, emphasis: true, callback: () => { d.dismiss(); resolve(true); } },
      { label: "Cancel", callback: () => { d.dismiss(); resolve(false); } }] });
  });
  ctx.note = (text) => openmct.notifications.info(text);
  ctx.faults = faultSystem(openmct, ctx);
  installViews(openmct, ctx);
  installPhase(ctx);
  // Builds every display on screen again (a new spacecraft selection): Open MCT shows the tree's
  // root for a moment and then the same object, whose views subscribe and ask history anew.
  // Back only once Open MCT has shown the root (its navigation resolves objects asynchronously,
  // so a fixed delay lost the remount on a busy machine), and unless the user (or a test) went
  // elsewhere meanwhile.
  ctx.remount = () => {
    const h = location.hash, there = "#/browse/" + `${NS}:${objs.root.key}`;
    if (h === there) return;
    openmct.router.once("afterNavigation", () => setTimeout(() => { if (location.hash === there) location.hash = h; }, 0));
    location.hash = there;
  };
  if (who.role === "instructor") {
    $("publish").hidden = false;
    $("publish").onclick = async () => {
      if (!(await ctx.confirm("Publish your My Items as the desk every user sees? It replaces the desk published before.", "Publish"))) return;
      const r = await conn.request("publish").catch((e) => ({ error: e.message }));
      openmct.notifications.info(r.error ? "publish: " + r.error : `published ${r.objects} objects`);
    };
  }
  if (!/#\/browse\//.test(location.hash)) {
    location.hash = "#/browse/" + (stores.published.has("mine") ? `${PUB_NS}:mine` : objs.deskPath("ops"));
  }
  openmct.start($("omct"));
  // The desks are laid out for the whole width: the tree and the inspector start collapsed
  // (their buttons open them again).
  setTimeout(() => document.querySelectorAll(".l-shell__pane-tree .l-pane__collapse-button, .l-shell__pane-inspector .l-pane__collapse-button").forEach((b) => b.click()), 300);
  document.body.dataset.ready = "1";
  window.__artssViews = Object.keys(VIEW_KINDS);
}

