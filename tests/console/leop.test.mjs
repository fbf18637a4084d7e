// Browser test of the console's LEOP views (data/scenarios/leop.yaml with the nominal procedure,
// procedures/leop/nominal.evt, run from the event-file machinery): the phase in the bar from
// telemetry, with the transfer-orbit mode by its TM database name; the sensor view in its
// transfer-orbit mode from the ACE's transfer-orbit telemetry; the 3D attitude view showing the
// spin and nutation; the 3D orbit view framing the transfer ellipse and marking apogee passes;
// the bar through the dual-spin turn, deployment and station acquisition to on station.
// Debian's chromium, headless, through playwright-core against the real artss.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { cpSync, mkdirSync } from "node:fs";
import { join, resolve } from "node:path";
import { addUser, startArtss, launchBrowser, newPage, stopSim, tempDir, login, control, browse, scenarioCopy } from "./harness.mjs";

const ART = process.env.ARTSS_ARTEFACTS || join(tempDir(), "artefacts");
mkdirSync(ART, { recursive: true });
let dir, sim, browser, page;

before(async () => {
  dir = tempDir();
  const users = join(dir, "users");
  addUser(users, "alice", "instructor", "instructor-pass-1");
  // The procedure and the checks it includes, in the file directory (event load names files there).
  cpSync(resolve(process.env.ARTSS_DATA_DIR || "data", "../procedures/leop"), join(dir, "leop"), { recursive: true });
  sim = await startArtss(dir, users, 0, ["--scenario", scenarioCopy(dir, "leop"), "--paused"]);
  browser = await launchBrowser();
  page = await newPage(browser);
});

after(async () => {
  if (browser) await browser.close();
  if (sim) await stopSim(sim);
});

const shot = (name) => page.screenshot({ path: join(ART, name + ".png") });
const phase = () => page.evaluate(() => ({ text: document.querySelector("[data-testid=leop-phase]")?.textContent || "",
  step: Number(document.getElementById("st-phase").dataset.step) }));
const waitPhase = (re, timeout = 120000) => page.waitForFunction((s) => new RegExp(s).test(document.querySelector("[data-testid=leop-phase]")?.textContent || ""), re.source, { timeout });

test("at injection: the phase, the transfer-orbit sensor view, the spinning attitude and the transfer ellipse", async () => {
  await login(page, sim.url, "alice", "instructor-pass-1");
  await page.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector(".l-shell"), null, { timeout: 180000 });
  await browse(page, ["desks", "desk~all"]);
  // The procedure's times (T+) count from its load, and its drift plan from injection: it is
  // loaded at injection, as the headless run starts it. Its precession begins at T+90 s.
  await control(sim.control, "event load leop/nominal.evt");
  await control(sim.control, "speed 10");
  await control(sim.control, "start");
  await waitPhase(/injection/);
  assert.equal((await phase()).step, 0);
  // The sensor view chose its transfer-orbit mode itself, from the ACE's telemetry.
  await page.waitForFunction(() => document.querySelector("[data-testid=sensor-which]")?.dataset.mode === "transfer");
  assert.match(await page.locator("[data-testid=sensor-which]").textContent(), /transfer orbit.*automatic, from the ACE transfer-orbit telemetry/);
  // 50 rpm about pitch: the momentum, the spin axis and the nutation cone are drawn.
  await page.waitForFunction(() => { const c = document.querySelector("[data-testid=att-canvas]"); return c && c.dataset.spinning === "1" && Number(c.dataset.cone) > 5; });
  // The transfer ellipse, with perigee and apogee marks (e = 0.73).
  await page.waitForFunction(() => document.querySelector("[data-testid=orbit-canvas]")?.dataset.transfer === "1");
  await shot("leop-injection");
});

test("the procedure's precession shows as the transfer-orbit control mode, by its TM database name", async () => {
  await waitPhase(/transfer-orbit control: PRECESSION/);
  assert.equal((await phase()).step, 1);
  const [toc] = await control(sim.control, "get TOC.MODE");
  assert.match(toc, /^TOC\.MODE 1 /, "the simulator is precessing");
  await browse(page, ["views", "view~attitude"]);
  await page.waitForFunction(() => document.querySelector("[data-testid=att-canvas]")?.dataset.spinning === "1");
  await page.waitForTimeout(800);
  await shot("leop-attitude");
});

test("apogee passes are marked, and the AKM burn takes the phase to post-burn", async () => {
  await browse(page, ["views", "view~orbit"]);
  await page.waitForSelector("[data-testid=orbit-canvas]");
  await control(sim.control, "speed max");
  await page.waitForFunction(() => Number(document.querySelector("[data-testid=orbit-canvas]")?.dataset.apogeePasses) >= 1, null, { timeout: 180000 });
  await waitPhase(/post-burn/, 300000);
  assert.equal((await phase()).step, 3);
  const [akm] = await control(sim.control, "get AKM.STATE");
  assert.match(akm, /^AKM\.STATE 3 /, "the AKM is spent");
  await control(sim.control, "pause");
  await page.waitForTimeout(1500);
  await shot("leop-orbit");
  // Still spinning with the arrays stowed after the burn: the transfer-orbit sensors.
  await browse(page, ["views", "view~sensor"]);
  await page.waitForFunction(() => document.querySelector("[data-testid=sensor-which]")?.dataset.mode === "transfer");
});

test("the rest of the LEOP in the bar: dual-spin turn, deployment, station acquisition, on station", async () => {
  // Every phase the bar shows from here, in order, as the page drew it.
  await page.evaluate(() => {
    const el = document.getElementById("st-phase");
    window.leopSeen = [];
    const note = () => {
      const text = el.querySelector("[data-testid=leop-phase]")?.textContent || "";
      const last = window.leopSeen[window.leopSeen.length - 1];
      if (text && (!last || last.text !== text)) window.leopSeen.push({ step: Number(el.dataset.step), text });
    };
    new MutationObserver(note).observe(el, { childList: true, subtree: true, attributes: true });
    note();
  });
  // A phase not reached fails with what the bar showed, and the event file's state.
  const until = async (re, timeout) => {
    try { await waitPhase(re, timeout); } catch (e) {
      const ev = (await control(sim.control, "status")).filter((l) => /event_file|sim_time|state/.test(l)).join("; ");
      throw new Error(`${re} not shown: ${e.message}; seen ${JSON.stringify(await page.evaluate(() => window.leopSeen))}; ${ev}`);
    }
  };
  // At maximum speed (some 13,000x here) a live update spans thousands of simulated seconds, and
  // the dual-spin turn and the deployment's acquisition last about an hour each: they are flown
  // at 100x, from MWA1 switched on (polled on the control port, a few ms, some 100 s simulated)
  // to station acquisition.
  await control(sim.control, "speed max");
  await control(sim.control, "continue");
  for (let t0 = Date.now(); ; ) {
    const [on] = await control(sim.control, "get MWA.MWA1_ON");
    if (/^MWA\.MWA1_ON 1 /.test(on)) break;
    assert.ok(Date.now() - t0 < 300000, "MWA1 not switched on within 5 minutes");
  }
  await control(sim.control, "speed 100");
  await until(/^dual-spin turn/, 60000);
  await until(/^station acquisition/, 600000);
  await control(sim.control, "speed max");
  await until(/^on station/, 900000);
  const [lon] = await control(sim.control, "get FDM.LON");
  const lonDeg = Number(lon.split(" ")[1]);
  // On station means in the leop scenario's box (116 +- 0.1 deg E) with the drift stopped: only
  // after the procedure's last E/W burn (T+267,549 s), never while it still drifts.
  assert.ok(Math.abs(lonDeg - 116) <= 0.1, lon);
  const [sma] = await control(sim.control, "get FDM.SMA");
  assert.match(sma, /^FDM\.SMA 4216[4-8]\./, "the semi-major axis within the procedure's 2 km of synchronous");
  await control(sim.control, "pause");
  await page.waitForTimeout(500);
  await shot("leop-station");
  const seen = await page.evaluate(() => window.leopSeen);
  const steps = seen.map((s) => s.step);
  // The steps only go forward, and each of the four is seen.
  for (let i = 1; i < steps.length; i++) assert.ok(steps[i] >= steps[i - 1], JSON.stringify(seen));
  for (const want of [4, 5, 6, 7]) assert.ok(steps.includes(want), `step ${want} not seen: ${JSON.stringify(seen)}`);
  assert.ok(seen.some((s) => /^dual-spin turn/.test(s.text)), JSON.stringify(seen));
  assert.ok(seen.some((s) => /^arrays deployed: (acquisition|EARTH_ACQ|PITCH_CAPTURE)/.test(s.text)), JSON.stringify(seen));
  assert.ok(seen.some((s) => s.text === "station acquisition: drift to the slot (ACE NORMAL)"), JSON.stringify(seen));
  assert.equal(seen[seen.length - 1].text, "on station (ACE NORMAL)");
  const ev = (await control(sim.control, "event list")).filter((l) => / FAIL /.test(l));
  assert.deepEqual(ev, [], "every line of the nominal procedure passed");
});
