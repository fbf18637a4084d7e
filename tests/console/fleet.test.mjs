// Browser test of the console with a fleet (data/scenarios/fleet.yaml, eight spacecraft, its fixed
// TTC ports replaced by free ones): the spacecraft selection in the bar, every view and command
// following it (checked on the control port, spacecraft by spacecraft), the fleet overview
// selecting, per-spacecraft history, and the 3D orbit and ground track showing the whole fleet.
// Debian's chromium, headless, through playwright-core against the real artss.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { addUser, startArtss, launchBrowser, newPage, stopSim, tempDir, login, command, control, browse, scenarioCopy } from "./harness.mjs";

const ART = process.env.ARTSS_ARTEFACTS || join(tempDir(), "artefacts");
mkdirSync(ART, { recursive: true });
const FLEET = ["C1", "C2", "C3", "C4", "A1", "A2", "A3", "A4"];
let dir, sim, browser, page;

before(async () => {
  dir = tempDir();
  const users = join(dir, "users");
  addUser(users, "alice", "instructor", "instructor-pass-1");
  sim = await startArtss(dir, users, 0, ["--scenario", scenarioCopy(dir, "fleet")]);
  browser = await launchBrowser();
  page = await newPage(browser);
});

after(async () => {
  if (browser) await browser.close();
  if (sim) await stopSim(sim);
});

const shot = (name) => page.screenshot({ path: join(ART, name + ".png") });
const get = async (line) => (await control(sim.control, line))[0].split(" ");
const accCounts = async () => Object.fromEntries(await Promise.all(FLEET.map(async (sc) => [sc, Number((await get(`${sc}: get TC.ACC_COUNT`))[1])])));
// The value cell of NAME in the (first) LAD table on screen.
const ladValue = (name) => page.evaluate((n) => {
  for (const tr of document.querySelectorAll(".c-lad-table tr")) {
    const v = tr.querySelector("td[aria-label='lad value']");
    if (v && tr.textContent.includes(n)) return v.textContent.trim();
  }
  return null;
}, name);
const selected = () => page.evaluate(() => document.body.dataset.sc);
const waitSelected = (sc) => page.waitForFunction((x) => document.body.dataset.sc === x && document.querySelector("[data-testid=sc-current]").textContent === x, sc);

test("the bar offers every spacecraft of the fleet and shows the selected one", async () => {
  await login(page, sim.url, "alice", "instructor-pass-1");
  await page.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector(".l-shell"), null, { timeout: 180000 });
  await page.waitForSelector("[data-testid=sc-select]");
  const opts = await page.locator("[data-testid=sc-select] option").evaluateAll((os) => os.map((o) => o.value));
  assert.deepEqual(opts, FLEET);
  assert.equal(await selected(), "C1");
  await page.waitForSelector("[data-testid=view-commander] [data-testid=cmd-sc]");
  assert.equal(await page.locator("[data-testid=cmd-sc]").textContent(), "C1");
});

test("choose C2: a command from the commander reaches C2 only, and the table shows C2's values", async () => {
  // A value only C2 has: a telemetry modification of its roll (on the control port).
  await control(sim.control, "C2: set FDM.ROLL 0.3");
  await page.waitForFunction(() => [...document.querySelectorAll(".c-lad-table tr")].some((tr) => tr.textContent.includes("FDM.ROLL")));
  const c1roll = await ladValue("FDM.ROLL");
  assert.ok(Math.abs(Number(c1roll)) < 0.05, `C1's roll ${c1roll}`);
  await page.selectOption("[data-testid=sc-select]", "C2");
  await waitSelected("C2");
  await page.waitForFunction(() => [...document.querySelectorAll(".c-lad-table tr")].some((tr) => tr.textContent.includes("FDM.ROLL") && tr.querySelector("td[aria-label='lad value']")?.textContent.trim() === "0.3"), null, { timeout: 90000 });
  assert.equal(await page.locator("[data-testid=cmd-sc]").textContent(), "C2");
  // Its limit alarm is C2's (FDM_ROLL soft limits +-0.1 deg).
  await page.waitForFunction(() => Number(document.body.dataset.alarmsUnack) > 0);
  await shot("fleet-ops-c2");
  const before = await accCounts();
  const reply = await command(page, "tc TC_NOOP");
  assert.doesNotMatch(reply, /error/, reply);
  let after;
  for (let i = 0; i < 200; i++) {
    after = await accCounts();
    if (after.C2 > before.C2) break;
    await new Promise((r) => setTimeout(r, 100));
  }
  assert.equal(after.C2, before.C2 + 1, "C2 executed the command");
  for (const sc of FLEET.filter((x) => x !== "C2")) assert.equal(after[sc], before[sc], `${sc} did not`);
  const log = await control(sim.control, "log --last 60");
  assert.ok(log.some((l) => /\[alice\] command: C2: tc TC_NOOP/.test(l)), log.join("\n"));
  await control(sim.control, "C2: release FDM.ROLL");
});

test("sc NAME in the commander selects; a line for another spacecraft than the views show is not sent", async () => {
  const reply = await command(page, "sc C3");
  assert.match(reply, /every view shows C3/);
  await waitSelected("C3");
  const before = await accCounts();
  const refused = await command(page, "C2: tc TC_NOOP");
  assert.match(refused, /not sent: this line addresses C2, but the views show C3/);
  // The telecommand stack sends to the selected spacecraft too.
  await browse(page, ["views", "view~tcstack"]);
  const s = page.locator("[data-testid=view-tcstack]");
  await s.waitFor();
  assert.equal(await s.locator("[data-testid=tc-sc]").textContent(), "C3");
  await s.locator("[data-testid=tc-select]").selectOption("TC_NOOP");
  await s.locator("[data-testid=tc-add]").click();
  await s.locator("[data-testid=tc-send-all]").click();
  await page.waitForFunction(() => /^verified/.test(document.querySelector("[data-testid=tc-status-1]")?.textContent || ""), null, { timeout: 90000 });
  const after = await accCounts();
  assert.equal(after.C3, before.C3 + 1, "the stack's command went to C3");
  for (const sc of FLEET.filter((x) => x !== "C3")) assert.equal(after[sc], before[sc], `${sc} got nothing`);
});

test("the fleet desk: overview selecting, every spacecraft in the 3D orbit and the ground track", async () => {
  await browse(page, ["desks", "desk~fleet"]);
  await page.waitForSelector("[data-testid=fleet-table] tr[data-sc=A2]");
  const rows = await page.locator("[data-testid=fleet-table] tbody tr").evaluateAll((rs) => rs.map((r) => r.dataset.sc));
  assert.deepEqual(rows, FLEET);
  assert.equal(await page.locator("[data-testid=fleet-table] tr.selected").getAttribute("data-sc"), "C3");
  await page.locator("[data-testid=fleet-table] tr[data-sc=A2]").click();
  await waitSelected("A2");
  await page.waitForFunction(() => document.querySelector("[data-testid=fleet-table] tr.selected")?.dataset.sc === "A2");
  // Every spacecraft drawn, each named, in both views.
  await page.waitForFunction(() => document.querySelector("[data-testid=orbit-canvas]")?.dataset.spacecraft === "8" &&
    document.querySelector("[data-testid=ground-canvas]")?.dataset.spacecraft === "8", null, { timeout: 90000 });
  const names = (await page.locator("[data-testid=orbit-canvas]").getAttribute("data-names")).split(" ");
  assert.equal(names[0], "A2", "the selected one first");
  assert.deepEqual([...names].sort(), [...FLEET].sort());
  // The live columns: A2 at 75 deg E, the co-located ones at 116 deg E.
  await page.waitForFunction(() => /^75\./.test(document.querySelector("[data-testid=fleet-table] tr[data-sc=A2]").children[6].textContent));
  assert.match(await page.locator("[data-testid=fleet-table] tr[data-sc=C1]").locator("td").nth(6).textContent(), /^11[56]\./);
  await page.waitForTimeout(1500);
  await shot("fleet-desk");
});

test("the station-keeping view judges each spacecraft against its own box (its scenario's station:)", async () => {
  // A2 (selected) has its own box at 75 deg E in fleet.yaml; C1 the scenario's, 116 deg E.
  await browse(page, ["views", "view~manoeuvre"]);
  const box = page.locator("[data-testid=sk-box]");
  await page.waitForFunction(() => document.querySelector("[data-testid=sk-box]")?.dataset.stationLon === "75" &&
    document.querySelector("[data-testid=sk-dlon]")?.textContent !== "");
  assert.equal(await box.getAttribute("data-from"), "scenario");
  // On station: inside its box (0.05 deg), so the offset is not marked out of the box.
  const dlon = Number((await page.locator("[data-testid=sk-dlon]").textContent()).replace("°", ""));
  assert.ok(Math.abs(dlon) < 0.05, `A2 ${dlon} deg from its station`);
  assert.notEqual(await page.locator("[data-testid=sk-dlon]").evaluate((td) => td.parentElement.className), "lim2");
  await page.selectOption("[data-testid=sc-select]", "C1");
  await waitSelected("C1");
  // The view again (a new selection builds the displays anew, by way of the tree's root).
  await page.waitForTimeout(500);
  await browse(page, ["views", "view~manoeuvre"]);
  await page.waitForFunction(() => document.querySelector("[data-testid=sk-box]")?.dataset.stationLon === "116", null, { timeout: 90000 });
  await page.waitForFunction(() => document.querySelector("[data-testid=sk-dlon]")?.textContent !== "");
  const c1 = Number((await page.locator("[data-testid=sk-dlon]").textContent()).replace("°", ""));
  assert.ok(Math.abs(c1) < 0.05, `C1 ${c1} deg from its station`);
  await page.selectOption("[data-testid=sc-select]", "A2");
  await waitSelected("A2");
});

test("history is kept per spacecraft: the ring answers for the one asked", async () => {
  const hist = (name) => page.evaluate((n) => window.__artssConn.request("hist", `${n} 0 9e15 50`).then((r) => r.pts.map((p) => p[1])), name);
  const a2 = await hist("A2:FDM.LON"), c1 = await hist("C1:FDM.LON"), a4 = await hist("A4:FDM.LON");
  assert.ok(a2.length > 3 && c1.length > 3 && a4.length > 3, `${a2.length} ${c1.length} ${a4.length} points`);
  // Slots of fleet.yaml: 75 deg E, 116 deg E (co-located: within 0.05 deg), 30 deg W.
  assert.ok(a2.every((v) => Math.abs(v - 75) < 0.05), a2.join(" "));
  assert.ok(c1.every((v) => Math.abs(v - 116) < 0.05), c1.join(" "));
  assert.ok(a4.every((v) => Math.abs(v + 30) < 0.05), a4.join(" "));
  const bad = await page.evaluate(() => window.__artssConn.request("hist", "XX:FDM.LON 0 9e15 50"));
  assert.equal(bad.pts.length, 0);
  assert.match(bad.warning, /no spacecraft/);
});

test("the choice survives a reload, and the server's current spacecraft follows the page", async () => {
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 180000 });
  await waitSelected("A2");
  const r = await page.evaluate(() => window.__artssConn.cmd("get FDM.LON"));
  assert.match(r.lines[0], /FDM\.LON 7[45](\.\d+)? deg/, "a line without a spacecraft goes to the page's: " + JSON.stringify(r));
});
