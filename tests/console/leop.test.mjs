// Browser test of the console's LEOP views (data/scenarios/leop.yaml with the nominal procedure,
// procedures/leop/nominal.evt, run from the event-file machinery): the phase in the bar from
// telemetry, with the transfer-orbit mode by its TM database name; the sensor view in its
// transfer-orbit mode from the ACE's transfer-orbit telemetry; the 3D attitude view showing the
// spin and nutation; the 3D orbit view framing the transfer ellipse and marking apogee passes.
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
  await control(sim.control, "speed 100");
  await control(sim.control, "event load leop/nominal.evt");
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
