// Browser test of the console with a fleet larger than a page's subscription can follow: 100
// spacecraft spread along the geostationary arc (a scenario written here from
// data/scenarios/default.yaml). The fleet overview, the 3D orbit and the ground track must show
// every one of them, from the server's fleet feed (src/console/con_feed.c), each at its own slot,
// and one spacecraft's forced entry and alarm must show on its own row only.
// Debian's chromium, headless, through playwright-core against the real artss.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { addUser, startArtss, launchBrowser, newPage, stopSim, tempDir, login, control, browse } from "./harness.mjs";

const ART = process.env.ARTSS_ARTEFACTS || join(tempDir(), "artefacts");
mkdirSync(ART, { recursive: true });
const N = 100;
const NAMES = Array.from({ length: N }, (_, i) => "F" + String(i).padStart(3, "0"));
// Slot of member i: 3.6 deg apart, from 178.2 deg W.
const slot = (i) => -178.2 + 3.6 * i;
let dir, sim, browser, page;

// The default scenario with a fleet of N, each with its own seed and slot (its fdm section).
function writeScenario(path) {
  const data = process.env.ARTSS_DATA_DIR || resolve("data");
  let text = readFileSync(join(data, "scenarios", "default.yaml"), "utf8");
  text += "fleet:\n" + NAMES.map((name, i) => `  - name: ${name}\n    seed: ${i + 1}\n    initial:\n      fdm:\n` +
    `        orbit: geo\n        lon_deg: ${slot(i).toFixed(1)}\n        attitude: nadir\n        rpy_deg: [0.0, 0.0, 0.0]\n` +
    "        wheel_rpm: [5000.0, 0.0]\n").join("");
  writeFileSync(path, text);
}

before(async () => {
  dir = tempDir();
  const users = join(dir, "users");
  addUser(users, "alice", "instructor", "instructor-pass-1");
  const scen = join(dir, "fleet100.yaml");
  writeScenario(scen);
  sim = await startArtss(dir, users, 0, ["--scenario", scen]);
  browser = await launchBrowser();
  page = await newPage(browser);
});

after(async () => {
  if (browser) await browser.close();
  if (sim) await stopSim(sim);
});

// The signed difference of two longitudes, in (-180, 180].
const dlon = (a, b) => ((a - b + 540) % 360) - 180;

test("the fleet feed carries every spacecraft, each at its own slot", async () => {
  await login(page, sim.url, "alice", "instructor-pass-1");
  await page.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector(".l-shell"), null, { timeout: 180000 });
  await page.waitForFunction(() => window.__artssConn.feed !== null, null, { timeout: 90000 });
  const feed = await page.evaluate(() => window.__artssConn.feed.members);
  assert.deepEqual(feed.map((m) => m.name), NAMES);
  feed.forEach((m, i) => {
    // On station: the scenario's longitude within the 0.05 deg station box (a geo start drifts
    // far less in the seconds of this test), and the geostationary radius 42164.17 km within 1 km
    // (a circular start; the feed rounds to 0.1 km).
    assert.ok(Math.abs(dlon(m.v["FDM.LON"], slot(i))) < 0.05, `${m.name} at ${m.v["FDM.LON"]}, slot ${slot(i)}`);
    const r = Math.hypot(m.v["FDM.R_ECI_X"], m.v["FDM.R_ECI_Y"], m.v["FDM.R_ECI_Z"]);
    assert.ok(Math.abs(r - 42164.17) < 1, `${m.name} r ${r}`);
    assert.equal(m.halted, null);
  });
});

test("the fleet desk shows all 100: overview rows, 3D orbit and ground track", async () => {
  // One spacecraft far down the list with a forced roll out of its limits (FDM_ROLL soft +-0.1 deg).
  await control(sim.control, "F077: set FDM.ROLL 0.3");
  await browse(page, ["desks", "desk~fleet"]);
  await page.waitForFunction((n) => document.querySelectorAll("[data-testid=fleet-table] tbody tr").length === n, N);
  const rows = await page.locator("[data-testid=fleet-table] tbody tr").evaluateAll((rs) => rs.map((r) => r.dataset.sc));
  assert.deepEqual(rows, NAMES);
  // Every row's longitude column is its own spacecraft's slot.
  await page.waitForFunction(() => [...document.querySelectorAll("[data-testid=fleet-table] tbody tr")].every((tr) => tr.children[6].textContent !== "-"));
  const lons = await page.locator("[data-testid=fleet-table] tbody tr").evaluateAll((rs) => rs.map((r) => Number(r.children[6].textContent)));
  lons.forEach((l, i) => assert.ok(Math.abs(dlon(l, slot(i))) < 0.05, `${NAMES[i]} row lon ${l}`));
  // The forced entry and its alarm on F077's row, and on no other.
  await page.waitForFunction(() => {
    const tr = document.querySelector("[data-testid=fleet-table] tr[data-sc=F077]");
    return tr && tr.children.length && tr.children[tr.children.length - 1].textContent === "1" && Number(tr.children[tr.children.length - 2].textContent) > 0;
  }, null, { timeout: 60000 });
  const flagged = await page.locator("[data-testid=fleet-table] tbody tr.alarm").evaluateAll((rs) => rs.map((r) => r.dataset.sc));
  assert.deepEqual(flagged, ["F077"]);
  // The whole fleet drawn in both views, the selected (F000) first.
  await page.waitForFunction((n) => document.querySelector("[data-testid=orbit-canvas]")?.dataset.spacecraft === String(n) &&
    document.querySelector("[data-testid=ground-canvas]")?.dataset.spacecraft === String(n), N, { timeout: 90000 });
  const names = (await page.locator("[data-testid=orbit-canvas]").getAttribute("data-names")).split(" ");
  assert.equal(names[0], "F000");
  assert.deepEqual([...names].sort(), NAMES);
  await page.waitForTimeout(1500);
  await page.screenshot({ path: join(ART, "fleet-100.png") });
  await control(sim.control, "F077: release FDM.ROLL");
});

test("a spacecraft beyond the first 32 is selected from the overview; the views keep all 100", async () => {
  await page.locator("[data-testid=fleet-table] tr[data-sc=F063]").click();
  await page.waitForFunction(() => document.body.dataset.sc === "F063");
  await page.waitForFunction(() => document.querySelector("[data-testid=fleet-table] tr.selected")?.dataset.sc === "F063");
  await page.waitForFunction((n) => document.querySelector("[data-testid=orbit-canvas]")?.dataset.names.split(" ")[0] === "F063" &&
    document.querySelector("[data-testid=orbit-canvas]")?.dataset.spacecraft === String(n) &&
    document.querySelector("[data-testid=ground-canvas]")?.dataset.spacecraft === String(n), N, { timeout: 90000 });
  const r = await page.evaluate(() => window.__artssConn.cmd("get FDM.LON"));
  const lon = Number(r.lines[0].split(" ")[1]);
  assert.ok(Math.abs(dlon(lon, slot(63))) < 0.05, "a line without a spacecraft goes to F063: " + r.lines[0]);
});
