// Development aid: starts artss, logs in and screenshots the default desk (not part of ctest).
import { addUser, startArtss, launchBrowser, tempDir, login } from "./harness.mjs";
import { join } from "node:path";
const dir = tempDir(), users = join(dir, "users");
addUser(users, "alice", "instructor", "instructor-pass-1");
const sim = await startArtss(dir, users);
const browser = await launchBrowser();
const page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 } })).newPage();
page.on("console", (m) => { console.log("console:", m.type(), m.text().slice(0, 300)); });
page.on("response", (r) => { if (r.status() >= 400) console.log("HTTP", r.status(), r.url()); });
page.on("pageerror", (e) => console.log("page error:", e.message));
const t0 = Date.now();
await login(page, sim.url, "alice", "instructor-pass-1");
await page.waitForSelector("[data-testid=view-commander]", { timeout: 30000 }).catch((e) => console.log("no commander", e.message));
console.log("desk after", Date.now() - t0, "ms");
await page.waitForTimeout(Number(process.env.WAIT || 4000));
await page.screenshot({ path: process.env.SHOT || "/tmp/i15run/shots/desk.png" });
for (const h of (process.env.HASHES || "").split(",").filter(Boolean)) {
  await page.evaluate((x) => { location.hash = x; }, h);
  await page.waitForTimeout(3000);
  await page.screenshot({ path: `/tmp/i15run/shots/${h.replace(/[^a-z0-9]/gi, "_").slice(-40)}.png` });
}
await browser.close();
sim.proc.kill("SIGTERM");
