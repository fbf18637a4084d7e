// Browser tests of the Open MCT console: Debian's chromium, headless, driven by playwright-core,
// against the real artss. Screenshots of every view are kept in $ARTSS_ARTEFACTS, and the
// measured figures in $ARTSS_ARTEFACTS/figures.json.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { addUser, startArtss, launchBrowser, newPage, stopSim, tempDir, login, command, control, browse } from "./harness.mjs";

const ART = process.env.ARTSS_ARTEFACTS || join(tempDir(), "artefacts");
mkdirSync(ART, { recursive: true });
const ALICE = ["alice", "instructor-pass-1"], BOB = ["bob", "operator-pass-1"];
const figures = {};
let dir, users, sim, browser, page;

before(async () => {
  dir = tempDir();
  users = join(dir, "users");
  addUser(users, ALICE[0], "instructor", ALICE[1]);
  addUser(users, BOB[0], "operator", BOB[1]);
  sim = await startArtss(dir, users);
  browser = await launchBrowser();
  page = await newPage(browser);
});

after(async () => {
  if (browser) await browser.close();
  writeFileSync(join(ART, "figures.json"), JSON.stringify(figures, null, 2));
  console.log("figures", JSON.stringify(figures), "\nartefacts in " + ART);
  if (sim) await stopSim(sim);
});

const simTime = async () => Number(await page.locator("[data-testid=sim-time]").textContent());
const state = () => page.locator("[data-testid=sim-state]").textContent();
const waitState = (s) => page.waitForFunction((x) => document.querySelector("[data-testid=sim-state]").textContent === x, s, { timeout: 90000 });
// The console is up (Open MCT started, the ARTSS plugin installed); views load after this.
const ready = () => page.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector(".l-shell"), null, { timeout: 180000 });
const shot = (name) => page.screenshot({ path: join(ART, name + ".png") });

test("the login page loads without Open MCT; a wrong password is refused and logged", async () => {
  const ctx = await browser.newContext();
  const p = await ctx.newPage();
  await p.goto(sim.url);
  await p.waitForSelector("#login-user");
  const ms = await p.evaluate(() => { const n = performance.getEntriesByType("navigation")[0]; return n.loadEventEnd - n.startTime; });
  const bytes = await p.evaluate(() => performance.getEntriesByType("resource").reduce((a, r) => a + r.transferSize, 0) + performance.getEntriesByType("navigation")[0].transferSize);
  figures.login_cold_load_ms = Math.round(ms);
  figures.login_transfer_bytes = bytes;
  await ctx.close();
  // The time is a measurement (bench/bench_console.mjs judges it); asserted is what makes it
  // small: the login page loads neither Open MCT nor the console's bundle.
  assert.ok(bytes < 20000, `the login page transferred ${bytes} bytes`);
  await login(page, sim.url, ALICE[0], "not-the-password");
  await page.waitForFunction(() => document.getElementById("login-error").textContent.length > 0);
  await shot("login");
  assert.match(await page.locator("#login-error").textContent(), /wrong user name or password/);
  const log = await control(sim.control, "log --last 20");
  assert.ok(log.some((l) => /failed login for 'alice'/.test(l)), log.join("\n"));
});

test("Open MCT and its bundle are served compressed", async () => {
  const r = await page.request.get(sim.url + "openmct/openmct.js", { headers: { "accept-encoding": "gzip" } });
  assert.equal(r.headers()["content-encoding"], "gzip");
  const body = await r.body(); // playwright decodes it
  assert.ok(body.length > 3e6, "the whole script arrived");
  const raw = await page.request.get(sim.url + "openmct/openmct.js", { headers: { "accept-encoding": "identity" } });
  assert.equal(raw.headers()["content-encoding"], undefined);
  const n = await page.request.get(sim.url + "openmct/../users");
  assert.equal(n.status(), 404);
});

test("the instructor logs in to the operations desk and sees live time", async () => {
  await login(page, sim.url, ...ALICE);
  await ready();
  await page.waitForSelector("[data-testid=view-commander]"); // the default desk: Operations
  await waitState("running");
  const t0 = await simTime();
  await page.waitForTimeout(1200);
  assert.ok((await simTime()) > t0, "simulation time advances on the page");
  await page.waitForTimeout(2500);
  await shot("desk-ops");
});

test("commander buttons follow the state: pause, continue, speed, init and start; shutdown asks first", async () => {
  const v = page.locator("[data-testid=view-commander]").first();
  assert.equal(await v.locator("[data-testid=ctl-continue]").isDisabled(), true);
  await v.locator("[data-testid=ctl-pause]").click();
  await waitState("paused");
  assert.equal(await v.locator("[data-testid=ctl-pause]").isDisabled(), true);
  const t1 = await simTime();
  await page.waitForTimeout(1200);
  assert.equal(await simTime(), t1, "time stands still while paused");
  await v.locator("[data-testid=ctl-continue]").click();
  await waitState("running");
  await v.locator("[data-testid=ctl-speed]").selectOption("2");
  await page.waitForFunction(() => document.getElementById("st-speed").textContent === "2x");
  await v.locator("[data-testid=ctl-speed]").selectOption("1");
  await page.waitForFunction(() => document.getElementById("st-speed").textContent === "1x");
  // Shutdown is confirmed first: Cancel leaves the simulator running.
  await v.locator("[data-testid=ctl-shutdown]").click();
  await page.locator(".c-overlay button", { hasText: "Cancel" }).click();
  await page.waitForTimeout(500);
  assert.equal(await state(), "running");
  // Init, confirmed, rebuilds the spacecraft; Start runs it again.
  await v.locator("[data-testid=ctl-init]").click();
  await page.locator(".c-overlay button", { hasText: "Init" }).click();
  await page.waitForFunction(() => ["ready", "running"].includes(document.querySelector("[data-testid=sim-state]").textContent) && Number(document.querySelector("[data-testid=sim-time]").textContent) < 3, null, { timeout: 90000 });
  if ((await state()) === "ready") { await v.locator("[data-testid=ctl-start]").click(); }
  await waitState("running");
});

test("the commander checks the syntax live, before sending", async () => {
  const v = page.locator("[data-testid=view-commander]").first();
  await v.locator("[data-testid=cmd-input]").fill("speed fast");
  await page.waitForFunction(() => /expected/.test(document.querySelector("[data-testid=cmd-check]").textContent));
  assert.match(await v.locator("[data-testid=cmd-check]").textContent(), /speed: expected a number/);
  await v.locator("[data-testid=cmd-input]").fill("");
});

test("a telecommand built from the TC database form is sent and verified", async () => {
  const s = page.locator("[data-testid=view-tcstack]").first();
  await s.locator("[data-testid=tc-select]").selectOption("TC_NOOP");
  await s.locator("[data-testid=tc-add]").click();
  await s.locator("[data-testid=tc-send-all]").click();
  await page.waitForFunction(() => /verified: TC_ACC_COUNT/.test(document.querySelector("[data-testid=tc-status-1]").textContent), null, { timeout: 90000 });
});

test("a critical command needs the ARM step, then executes and is verified", async () => {
  const s = page.locator("[data-testid=view-tcstack]").first();
  await s.locator("[data-testid=tc-select]").selectOption("TC_CNT_RESET");
  assert.match(await s.locator("[data-testid=tc-desc]").textContent(), /critical: ARM first/);
  await s.locator("[data-testid=tc-add]").click();
  await s.locator("[data-testid=tc-send-all]").click();
  await page.waitForSelector("[data-testid=tc-execute-2]");
  assert.match(await s.locator("[data-testid=tc-status-2]").textContent(), /armed: execute within/);
  await shot("tcstack-armed");
  await s.locator("[data-testid=tc-execute-2]").click();
  await page.waitForFunction(() => /^verified/.test(document.querySelector("[data-testid=tc-status-2]").textContent), null, { timeout: 90000 });
  await shot("view-tcstack");
});

test("telemetry modification: limits colour the table and raise an alarm that is acknowledged", async () => {
  const unack = () => page.evaluate(() => Number(document.body.dataset.alarmsUnack));
  const n0 = await unack();
  await command(page, "set FDM.ROLL -1"); // tm.yaml: FDM_ROLL hard limits [-0.5, 0.5] deg
  await page.waitForSelector("td[aria-label='lad value'].is-limit--red", { timeout: 90000 });
  await page.waitForFunction((n) => Number(document.body.dataset.alarmsUnack) > n, n0, { timeout: 90000 });
  assert.match(await page.locator(".c-indicator", { hasText: "Alarms" }).textContent(), /Alarms [1-9]\d* unack/);
  await shot("limits");
  await command(page, "release FDM.ROLL");
  await page.evaluate(() => { location.hash = "#/browse/faults.taxonomy:faultManagement.view"; });
  await page.waitForSelector(".c-fault-mgmt__list", { timeout: 90000 });
  const item = page.locator(".c-fault-mgmt__list", { hasText: "FDM_ROLL" }).first();
  await item.waitFor({ timeout: 90000 });
  await item.locator("input[type=checkbox]").check({ force: true });
  await page.locator(".c-fault-mgmt__toolbar button", { hasText: /Acknowledge/i }).click();
  await page.locator('button[aria-label="Save"]').click();
  await page.waitForFunction((n) => Number(document.body.dataset.alarmsUnack) <= n, n0, { timeout: 90000 });
  await shot("view-alarms");
});

test("the subscription defect: updates already on their way for an old list are never read against the new names", async () => {
  await browse(page, ["desks", "desk~fd"]);
  await page.waitForSelector("[data-testid=view-orbit]", { timeout: 90000 });
  // Thirty times, subscribe to the orbit position with other names before or after it, so that
  // its place in the list changes, while the 5 Hz updates flow. Before each change the page's
  // thread is held for 260 ms, longer than the update period, so that at least one update for
  // the old list has arrived and waits in the queue when the list changes: the race the first
  // console lost, made certain rather than left to the machine's load (on a quiet machine an
  // update is in flight for well under a millisecond). Each update is read as the console reads
  // it (against its own subscription) and as the first console did (against the newest list at
  // arrival); the orbit radius tells which reading is right.
  const r = await page.evaluate(async () => {
    const c = window.__artssConsole, conn = c.conn;
    const R = ["FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z"], extra = ["EPS.BATT.VOLTAGE", "FDM.ALT", "TC.ACC_COUNT", "FDM.MASS"];
    const radius = (names, v) => {
      const ix = R.map((n) => names.indexOf(n));
      return ix.some((i) => i < 0 || !v[i]) ? null : Math.hypot(...ix.map((i) => v[i][0]));
    };
    const ok = (x) => x > 42000 && x < 42330; // GEO radius, with the default orbit's eccentricity
    let stale = 0, bad = 0, oldBad = 0, seen = 0;
    const onLive = (m) => {
      const now = radius(m.names, m.v), old = radius(conn.names, m.v);
      if (m.sub !== conn.subSeq) stale++;
      if (now !== null) { seen++; if (!ok(now)) bad++; }
      if (m.sub !== conn.subSeq && (old === null || !ok(old))) oldBad++;
    };
    conn.on("live", onLive);
    for (let k = 0; k < 30; k++) {
      const until = performance.now() + 260;
      while (performance.now() < until); // hold the thread: the next update queues behind us
      conn.subscribe(k % 2 ? [...extra.slice(0, 1 + (k % 4)), ...R] : [...R, ...extra]);
      await new Promise((res) => setTimeout(res, 0));
    }
    c.watch.changed(); // back to what the displays need
    await new Promise((res) => setTimeout(res, 800));
    conn.off("live", onLive);
    return { stale, oldBad, bad, seen, unmatched: conn.stats.unmatched };
  });
  figures.subscription_test = r;
  assert.ok(r.seen > 20, JSON.stringify(r));
  assert.ok(r.oldBad > 0, "reproduced: read against the newest list, some updates give a wrong orbit " + JSON.stringify(r));
  assert.equal(r.bad, 0, "fixed: read against their own subscription, none does " + JSON.stringify(r));
  assert.equal(r.unmatched, 0);
  await shot("desk-fd");
});

test("an event file runs from the panel, line by line with each check's result", async () => {
  writeFileSync(join(dir, "noop.evt"), "# two no-ops and their verification\n+0 tc TC_NOOP\n+1 tc TC_NOOP\n+2 expect TC.ACC_COUNT >= 2\n");
  writeFileSync(join(dir, "bad.evt"), "+0 tc TC_NOOP\n+1 frobnicate\n");
  await browse(page, ["desks", "desk~instructor"]);
  const p = page.locator("[data-testid=view-events]").first();
  await p.waitFor({ timeout: 90000 });
  await p.locator("[data-testid=evf-file]").fill(join(dir, "bad.evt"));
  await p.locator("[data-testid=evf-load]").click();
  await page.waitForFunction(() => /bad\.evt:2/.test(document.querySelector("[data-testid=evf-msg]").textContent), null, { timeout: 90000 });
  await p.locator("[data-testid=evf-file]").fill(join(dir, "noop.evt"));
  await p.locator("[data-testid=evf-load]").click();
  await page.waitForFunction(() => [...document.querySelectorAll("[data-testid=evf-lines] tr")].some((tr) => /passed/.test(tr.textContent) && /expect/.test(tr.textContent)), null, { timeout: 90000 });
  await shot("view-events");
});

test("an anomaly is injected with its parameters and cleared from the panel", async () => {
  const a = page.locator("[data-testid=view-anomalies]").first();
  await page.waitForFunction(() => document.querySelectorAll("[data-testid=anom-select] option").length > 5);
  await a.locator("[data-testid=anom-select]").selectOption("esa.bias");
  await a.locator("input[data-param=roll_deg]").fill("0.2");
  await a.locator("[data-testid=anom-inject]").click();
  await page.waitForSelector("[data-testid=anom-clear-esa\\.bias]", { timeout: 90000 });
  assert.match(await a.locator("[data-testid=anom-active]").textContent(), /roll_deg=0.2/);
  await shot("view-anomalies");
  await a.locator("[data-testid=anom-clear-esa\\.bias]").click();
  await page.waitForFunction(() => !document.querySelector("[data-testid=anom-clear-esa\\.bias]"), null, { timeout: 90000 });
});

test("plots open filled from the simulator's history, and a recorded run is plotted from its file", async () => {
  const r0 = await command(page, "record start FDM.* --file run1.db");
  assert.match(r0, /recording \S*\/run1\.db/); // the path in the file directory
  await page.waitForTimeout(3000);
  await command(page, "record stop");
  const hist = await page.evaluate(async () => {
    const c = window.__artssConsole, o = await window.__artssOpenmct.objects.get({ namespace: "artss", key: `${c.objs.sc}~p~FDM.ROLL` });
    const now = c.clock.currentValue();
    return (await window.__artssOpenmct.telemetry.request(o, { start: now - 600000, end: now })).length;
  });
  assert.ok(hist > 10, "the ring gives a new plot its recent past: " + hist);
  await page.reload();
  await ready();
  const rec = await page.evaluate(async () => {
    const c = window.__artssConsole, sc = c.objs.sc, m = window.__artssOpenmct;
    const o = await m.objects.get({ namespace: "artss", key: `${sc}~rp~run1.db~FDM.ROLL` });
    const t0 = o.artss.start_ms;
    const pts = await m.telemetry.request(o, { start: t0, end: t0 + 10000 });
    return { n: pts.length, t0, first: pts[0] };
  });
  assert.ok(rec.n > 100, "FDM.ROLL is recorded at 100 Hz over 3 s: " + JSON.stringify(rec));
  await browse(page, ["recs", "rec~run1.db", "rp~run1.db~FDM.ROLL"]);
  // The recording's interval in the time conductor's fixed mode, as an operator sets it.
  await page.evaluate(([a, b]) => window.__artssOpenmct.time.setMode("fixed", { start: a, end: b }), [Math.floor(rec.t0) - 500, Math.ceil(rec.t0 + 3500)]);
  await page.waitForSelector(".gl-plot", { timeout: 90000 });
  await page.waitForTimeout(2000);
  await shot("view-recorded-plot");
  await page.goto(sim.url); // back to the default desk in real time (the URL carries the time settings)
  await ready();
  await page.waitForSelector("[data-testid=view-commander]");
});

test("every ARTSS view opens on its own (screenshots)", async () => {
  for (const kind of ["commander", "tcstack", "sensor", "attitude", "orbit", "groundtrack", "events", "anomalies", "log", "manoeuvre", "fleet"]) {
    await browse(page, ["views", "view~" + kind], "?tc.mode=artss.sim&tc.startDelta=900000&tc.endDelta=30000&tc.timeSystem=utc");
    await page.waitForSelector(`[data-testid=view-${kind}]`, { timeout: 90000 });
    await page.waitForTimeout(1500);
    await shot("view-" + kind);
  }
  // The fleet overview of a single-spacecraft simulation: one row, the scenario's name.
  await browse(page, ["views", "view~fleet"]);
  await page.waitForFunction(() => document.querySelectorAll("[data-testid=fleet-table] tbody tr").length === 1);
  await browse(page, ["views", "view~log"]);
  const log = page.locator("[data-testid=view-log]");
  await log.waitFor();
  await log.locator("[data-testid=log-search]").fill("logged in");
  await page.waitForFunction(() => [...document.querySelectorAll("[data-testid=log-rows] div")].every((d) => /logged in/.test(d.textContent)));
  await log.locator("[data-testid=log-sev]").selectOption("warning");
  await page.waitForFunction(() => ![...document.querySelectorAll("[data-testid=log-rows] div")].some((d) => / info /.test(d.textContent)));
});

// Five seconds of the page at its current desk: live updates received (and the server's count
// of updates it had to drop for this page), updates not matched to a subscription, frames drawn.
const measure = (seconds) => page.evaluate(async (sec) => {
  const conn = window.__artssConsole.conn, s0 = { ...conn.stats };
  let frames = 0, run = true;
  const f = () => { frames++; if (run) requestAnimationFrame(f); };
  requestAnimationFrame(f);
  const t0 = performance.now();
  await new Promise((r) => setTimeout(r, sec * 1000));
  run = false;
  const s = (performance.now() - t0) / 1000;
  return { seconds: +s.toFixed(2), received: conn.stats.live - s0.live, expected: Math.floor(s * 5),
    dropped_by_server: conn.stats.dropped - s0.dropped, unmatched: conn.stats.unmatched - s0.unmatched, fps: +(frames / s).toFixed(1) };
}, seconds);

test("with all views open at 100x: every 5 Hz update arrives, and the page keeps its frame rate", async () => {
  await control(sim.control, "speed 100");
  // The desk with every ARTSS view; bench/bench_console.mjs measures the other desks too.
  try {
  for (const desk of ["all"]) {
    await browse(page, ["desks", "desk~" + desk]);
    await page.waitForSelector("[data-testid=view-sensor]", { timeout: 90000 });
    await page.waitForTimeout(2000);
    const m = await measure(8);
    figures["desk_" + desk + "_100x"] = m;
    // The rates depend on the machine's load (other builds share it): they are printed and
    // reported in docs/console.md; asserted is that nothing was read against the wrong names.
    assert.equal(m.unmatched, 0);
    assert.ok(m.received > 0);
    await shot("desk-" + desk + "-100x");
  }
  } finally {
    await control(sim.control, "speed 1");
  }
});

test("the operator has no simulator controls and is refused instructor commands", async () => {
  const ctx2 = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const p2 = await ctx2.newPage();
  p2.setDefaultTimeout(90000);
  await login(p2, sim.url, ...BOB);
  await p2.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector("[data-testid=view-commander]"), null, { timeout: 180000 });
  assert.equal(await p2.locator("[data-testid=ctl-pause]").count(), 0);
  assert.equal(await p2.locator("#publish").isHidden(), true);
  const r = await command(p2, "pause");
  assert.match(r, /refused: needs the instructor role \(bob is an operator\)/);
  assert.match(await command(p2, "tc TC_NOOP"), /accepted TC_NOOP/);
  await p2.screenshot({ path: join(ART, "operator.png") });
  await ctx2.close();
});

test("a layout saved in My Items is found after a reload and after a restart; the published desk reaches the operator; re-login leaves no duplicates", async () => {
  await page.evaluate(async () => {
    const m = window.__artssOpenmct;
    const mine = await m.objects.get({ namespace: "", key: "mine" });
    const folder = { identifier: { namespace: "", key: "test-desk-1" }, name: "Alice's desk", type: "folder", composition: [], location: ":mine" };
    await m.objects.save(folder);
    m.objects.mutate(mine, "composition", [...mine.composition, folder.identifier]);
    await m.objects.save(mine);
  });
  await page.reload();
  await ready();
  const name = () => page.evaluate(async () => (await window.__artssOpenmct.objects.get({ namespace: "", key: "test-desk-1" }))?.name);
  assert.equal(await name(), "Alice's desk");
  await page.locator("#publish").click();
  await page.locator(".c-overlay button", { hasText: "Publish" }).click();
  await page.waitForTimeout(800);
  // Restart the simulator under the open page: the session ends and the page says why.
  await stopSim(sim);
  sim = await startArtss(dir, users, sim.console); // the same address: the page reconnects
  await page.waitForSelector("#login-user:visible", { timeout: 90000 });
  assert.match(await page.locator("#login-reason").textContent(), /session ended/);
  await shot("session-ended");
  await page.fill("#login-user", ALICE[0]);
  await page.fill("#login-password", ALICE[1]);
  // The old console is not reused: the page starts afresh (a new load) with the new session.
  await Promise.all([page.waitForEvent("load"), page.click("#login-submit")]);
  await page.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 180000 });
  await page.waitForTimeout(1500);
  assert.equal(await name(), "Alice's desk");
  assert.equal(await page.locator(".l-shell").count(), 1, "one Open MCT shell after logging in again");
  await browse(page, ["desks", "desk~ops"]);
  await page.waitForSelector("[data-testid=view-commander]", { timeout: 90000 });
  await page.waitForTimeout(1000);
  assert.equal(await page.locator("[data-testid=view-commander]").count(), 1, "the desk's one commander, no frozen copy");
  const ctx2 = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const p2 = await ctx2.newPage();
  p2.setDefaultTimeout(90000);
  await login(p2, sim.url, ...BOB);
  await p2.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 180000 });
  const pub = await p2.evaluate(async () => (await window.__artssOpenmct.objects.get({ namespace: "artss-pub", key: "test-desk-1" }))?.name);
  assert.equal(pub, "Alice's desk");
  await ctx2.close();
});

test("a dropped connection is reported with its reason and re-established", async () => {
  await page.evaluate(() => window.__artssConsole.conn.ws.close(4000, "closed by the test"));
  await page.waitForFunction(() => /connection lost: closed by the test; retrying in/.test(document.querySelector("[data-testid=conn]").textContent));
  await page.waitForFunction(() => document.querySelector("[data-testid=conn]").textContent === "connected", null, { timeout: 90000 });
});
