// Browser tests of the web console: Debian's chromium, headless, driven by playwright-core,
// against the real artss. Screenshots of every window are kept in $ARTSS_ARTEFACTS.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { addUser, startArtss, launchBrowser, tempDir, login, command, status, control } from "./harness.mjs";

const ART = process.env.ARTSS_ARTEFACTS || join(tempDir(), "artefacts");
mkdirSync(ART, { recursive: true });
const ALICE = ["alice", "instructor-pass-1"], BOB = ["bob", "operator-pass-1"];
let dir, sim, browser, page;

before(async () => {
  dir = tempDir();
  const users = join(dir, "users");
  addUser(users, ALICE[0], "instructor", ALICE[1]);
  addUser(users, BOB[0], "operator", BOB[1]);
  sim = await startArtss(dir, users);
  browser = await launchBrowser();
  page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 } })).newPage();
  page.on("pageerror", (e) => console.log("page error:", e.message));
});

after(async () => {
  if (browser) await browser.close();
  console.log("artefacts in " + ART);
  if (!sim) return;
  // artss must stop cleanly on SIGTERM; under the sanitizer build this also reports any leak
  // or memory error the console's server caused during the whole run.
  const exited = new Promise((r) => sim.proc.on("exit", (code, sig) => r([code, sig])));
  sim.proc.kill("SIGTERM");
  const [code, sig] = await exited;
  assert.doesNotMatch(sim.output(), /AddressSanitizer|LeakSanitizer|runtime error/);
  assert.equal(code, 0, `artss exit ${code} ${sig}:\n${sim.output().slice(-3000)}`);
});

const cell = (name) => page.locator(`[data-testid=tm-table-0] tr[data-name="${name}"] td.eng`);
const simTime = async () => Number(await page.locator("[data-testid=sim-time]").textContent());

test("a wrong password is refused, and the failure is logged", async () => {
  await login(page, sim.url, ALICE[0], "not-the-password");
  await page.waitForFunction(() => document.getElementById("login-error").textContent.length > 0);
  await page.screenshot({ path: join(ART, "login.png") });
  assert.match(await page.locator("#login-error").textContent(), /wrong user name or password/);
  assert.equal(await page.locator("#console").isHidden(), true);
  const log = await control(sim.control, "log --last 20");
  assert.ok(log.some((l) => /failed login for 'alice'/.test(l)), log.join("\n"));
});

test("the instructor logs in and sees live time", async () => {
  await login(page, sim.url, ...ALICE);
  await page.waitForSelector("[data-testid=win-commander]");
  await page.waitForFunction(() => document.querySelector("[data-testid=sim-state]").textContent === "running");
  const t0 = await simTime();
  await page.waitForTimeout(1200);
  assert.ok((await simTime()) > t0, "simulation time advances on the page");
});

test("pause stops simulation time; continue resumes it", async () => {
  const r = await command(page, "pause");
  assert.doesNotMatch(r, /error/);
  await page.waitForFunction(() => document.querySelector("[data-testid=sim-state]").textContent === "paused");
  const t1 = await simTime();
  await page.waitForTimeout(1500);
  assert.equal(await simTime(), t1, "time stands still while paused");
  await command(page, "continue");
  await page.waitForFunction(() => document.querySelector("[data-testid=sim-state]").textContent === "running");
  await page.waitForTimeout(800);
  assert.ok((await simTime()) > t1);
});

test("a syntax error is shown before sending", async () => {
  await page.fill("[data-testid=win-commander] [data-testid=cmd-input]", "speed fast");
  await page.waitForFunction(() => /expected/.test(document.querySelector("[data-testid=cmd-check]").textContent));
  assert.match(await page.locator("[data-testid=cmd-check]").textContent(), /speed: expected a number/);
  await page.fill("[data-testid=win-commander] [data-testid=cmd-input]", "");
});

test("a telecommand is verified in the telemetry table (TC.ACC_COUNT)", async () => {
  await page.waitForFunction(() => /^\d/.test(document.querySelector('[data-testid=tm-table-0] tr[data-name="TC.ACC_COUNT"] td.eng')?.textContent || ""));
  const n0 = Number(await cell("TC.ACC_COUNT").textContent());
  const r = await command(page, "tc TC_NOOP");
  assert.match(r, /accepted TC_NOOP/);
  await page.waitForFunction((n) => Number(document.querySelector('[data-testid=tm-table-0] tr[data-name="TC.ACC_COUNT"] td.eng').textContent) === n + 1, n0, { timeout: 10000 });
});

test("limit colours follow the TM database; raw counts on demand", async () => {
  const row = page.locator('[data-testid=tm-table-0] tr[data-name="FDM.ROLL"]');
  // tm.yaml: FDM_ROLL soft [-0.1, 0.1], hard [-0.5, 0.5] deg; `set` forces what displays report.
  await command(page, "set FDM.ROLL 0.3");
  await page.waitForFunction(() => document.querySelector('tr[data-name="FDM.ROLL"]').className === "lim1");
  await command(page, "set FDM.ROLL -1");
  await page.waitForFunction(() => document.querySelector('tr[data-name="FDM.ROLL"]').className === "lim2");
  assert.match(await row.locator("td.eng").textContent(), /^-1\.0+ F$/);
  await page.screenshot({ path: join(ART, "limits.png") });
  await command(page, "release FDM.ROLL");
  await page.waitForFunction(() => document.querySelector('tr[data-name="FDM.ROLL"]').className === "");
  await page.check("[data-testid=tm-raw]");
  // TC_ACC_COUNT is unsigned 16 bits with calibration eng = raw: its raw count is its value.
  const acc = page.locator('[data-testid=tm-table-0] tr[data-name="TC.ACC_COUNT"]');
  await page.waitForFunction(() => /^\d+ \(0x[0-9a-f]+\)$/.test(document.querySelector('tr[data-name="TC.ACC_COUNT"] td.raw').textContent));
  assert.equal(await acc.locator("td.raw").isVisible(), true);
  const [dec, hex] = (await acc.locator("td.raw").textContent()).match(/^(\d+) \(0x([0-9a-f]+)\)$/).slice(1);
  assert.equal(Number(dec), Number(await acc.locator("td.eng").textContent()));
  assert.equal(parseInt(hex, 16), Number(dec));
  assert.match(await row.locator("td.raw").textContent(), /^\d+ \(0x[0-9a-f]+\)$/);
  await page.uncheck("[data-testid=tm-raw]");
});

test("a parameter added to a table is still there after a reload", async () => {
  await page.fill("[data-testid=tm-add-0]", "FDM.ALT");
  await page.click("[data-testid=tm-add-btn-0]");
  await page.waitForSelector('[data-testid=tm-table-0] tr[data-name="FDM.ALT"]');
  await page.waitForTimeout(600); // the layout is saved 0.1 s after a change
  await page.reload();
  await page.waitForSelector('[data-testid=tm-table-0] tr[data-name="FDM.ALT"]', { timeout: 10000 });
  await page.waitForFunction(() => /^\d/.test(document.querySelector('[data-testid=tm-table-0] tr[data-name="FDM.ALT"] td.eng').textContent));
  const alt = Number(await cell("FDM.ALT").textContent());
  assert.ok(alt > 35000 && alt < 36500, "geostationary altitude in km, got " + alt);
});

test("a trend plots a variable and grows", async () => {
  await page.click("[data-testid=open-trends]");
  const w = page.locator("[data-testid=win-trends]").last();
  await w.locator("[data-testid=trend-add]").fill("SIM.TIME");
  await w.locator("[data-testid=trend-add-btn]").click();
  await w.locator("[data-testid=trend-add]").fill("FDM.ROLL");
  await w.locator("[data-testid=trend-add-btn]").click();
  await page.waitForTimeout(1000);
  const n1 = Number(await w.locator("[data-testid=trend-plot]").getAttribute("data-points"));
  await page.waitForTimeout(2000);
  const n2 = Number(await w.locator("[data-testid=trend-plot]").getAttribute("data-points"));
  assert.ok(n2 >= n1 + 8, `at 5 Hz, 2 s add about 10 points: ${n1} -> ${n2}`);
});

test("every window opens; screenshots are kept", async () => {
  for (const k of ["log", "sensor", "attitude", "orbit"]) await page.click(`[data-testid=open-${k}]`);
  await page.click("[data-testid=open-trends]");
  const gt = page.locator("[data-testid=win-trends]").last();
  await gt.locator("[data-testid=trend-mode]").selectOption("ground");
  await command(page, "get FDM.*");
  await command(page, "status");
  await page.waitForTimeout(2500);
  await page.screenshot({ path: join(ART, "console.png") });
  const kinds = ["commander", "telemetry", "log", "trends", "sensor", "attitude", "orbit"];
  for (const k of kinds) {
    const w = page.locator(`[data-testid=win-${k}]`).last();
    await w.evaluate((el) => { el.style.zIndex = "9999"; });
    await w.screenshot({ path: join(ART, k === "trends" ? "groundtrack.png" : k + ".png") });
  }
  const sv = page.locator("[data-testid=win-sensor]").last();
  await sv.locator("[data-testid=sensor-mode]").selectOption("transfer");
  await page.waitForTimeout(600);
  await sv.screenshot({ path: join(ART, "sensor-transfer.png") });
  const tr = page.locator("[data-testid=win-trends]").first();
  await tr.evaluate((el) => { el.style.zIndex = "9999"; });
  await tr.screenshot({ path: join(ART, "trends.png") });
  assert.ok(Number(await gt.locator("[data-testid=ground-canvas]").getAttribute("data-points")) >= 1);
  assert.match(await page.locator("[data-testid=win-log]").last().textContent(), /telecommand accepted: TC_NOOP/);
  assert.equal(await page.locator("[data-testid=att-canvas]").count(), 1, "the 3D attitude view has a WebGL canvas");
  assert.equal(await page.locator("[data-testid=orbit-canvas]").count(), 1, "the 3D orbit view has a WebGL canvas");
});

test("a window works on its own page (#only=KIND)", async () => {
  const p = await page.context().newPage(); // the same browser context: already logged in
  await p.goto(sim.url + "#only=telemetry");
  await p.waitForSelector('[data-testid=win-telemetry] [data-testid=tm-table-0] tr[data-name="FDM.ALT"]');
  assert.equal(await p.locator(".win").count(), 1, "just the one window");
  await p.waitForFunction(() => /^\d/.test(document.querySelector('tr[data-name="TC.ACC_COUNT"] td.eng').textContent));
  await p.close();
});

test("an operator is refused an instructor command but may send telecommands", async () => {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 900 } });
  const p = await ctx.newPage();
  await login(p, sim.url, ...BOB);
  await p.waitForSelector("[data-testid=win-commander]");
  assert.match(await command(p, "pause"), /refused: needs the instructor role/);
  assert.match(await command(p, "tc TC_NOOP"), /accepted TC_NOOP/);
  assert.equal((await status(sim.control)).state, "running");
  const log = await control(sim.control, "log --last 50");
  assert.ok(log.some((l) => /\[bob\].*refused instructor command: pause/.test(l)), log.join("\n"));
  await ctx.close();
});

test("a dropped connection is reported, and the page reconnects", async () => {
  // The page's socket is closed under it, as a network drop would; the page must say so and
  // connect again by itself, and the server must take the new connection.
  await page.waitForFunction(() => document.querySelector("[data-testid=conn]").textContent === "connected");
  await page.evaluate(() => window.__artssConn.ws.close());
  await page.waitForFunction(() => /lost/.test(document.querySelector("[data-testid=conn]").textContent), null, { timeout: 5000 });
  await page.waitForFunction(() => document.querySelector("[data-testid=conn]").textContent === "connected", null, { timeout: 10000 });
  const log = readFileSync(join(dir, "artss.log"), "utf8");
  assert.match(log, /console connected/);
});

// The real-time figures from `status`: ticks run late (the loop's own threshold) and slips.
const rt = async () => {
  const m = (await status(sim.control)).late_ticks.match(/(\d+) of (\d+) paced, slips (\d+)/);
  return m.slice(1).map(Number);
};

test("five browser clients do not change the simulator's real-time figures", async () => {
  const span = 4000;
  await page.close(); // the baseline is the simulator with no page open at all
  const [l0, p0, s0] = await rt();
  await new Promise((r) => setTimeout(r, span));
  const [l1, p1, s1] = await rt();
  const ctxs = [];
  for (let i = 0; i < 5; i++) {
    const c = await browser.newContext({ viewport: { width: 1400, height: 900 } });
    const p = await c.newPage();
    await login(p, sim.url, ...BOB); // the operator's layout: commander, telemetry, log
    await p.waitForSelector("[data-testid=win-telemetry]");
    ctxs.push(c);
  }
  const [l2, p2, s2] = await rt();
  await new Promise((r) => setTimeout(r, span));
  const [l3, p3, s3] = await rt();
  for (const c of ctxs) await c.close();
  const base = (l1 - l0) / (p1 - p0), loaded = (l3 - l2) / (p3 - p2);
  console.log(`late ticks: ${(100 * base).toFixed(2)} % without clients, ${(100 * loaded).toFixed(2)} % with five; slips ${s1 - s0} and ${s3 - s2}`);
  assert.equal(s3 - s2, 0, "no slips with five clients");
  // A tick counts as late past the loop's own threshold; chromium rendering on the same two
  // cores may add a few, so the bound is 1 % of ticks, not the baseline exactly. Under the
  // sanitizers every tick costs several times more, so there the figures are printed, and only
  // the slips are held to zero.
  if (process.env.ARTSS_SANITIZED !== "1") assert.ok(loaded <= base + 0.01, `late ticks ${loaded} vs ${base}`);
});

