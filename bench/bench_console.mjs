// Console benchmark: the real artss and Debian's chromium (headless, software WebGL), as in the
// browser test. (a) Cold load of the login page, 5 times in a new browser profile: median and
// worst load time against the 2 s target. (b) Each default desk at 100x for 10 s: live updates
// received against the 5 Hz the server sends (and the server's count of updates it dropped for
// the page), and the frames per second the page drew against the 30 fps target. It prints the
// load average, since other work on the machine shares its cores.
import { loadavg } from "node:os";
import { join } from "node:path";
import { addUser, startArtss, launchBrowser, tempDir, login, command, browse } from "../tests/console/harness.mjs";

const dir = tempDir(), users = join(dir, "users");
addUser(users, "alice", "instructor", "instructor-pass-1");
const sim = await startArtss(dir, users);
const browser = await launchBrowser();
console.log(`load average ${loadavg().map((x) => x.toFixed(2)).join(" ")}`);
const loads = [];
for (let i = 0; i < 5; i++) {
  const ctx = await browser.newContext();
  const p = await ctx.newPage();
  await p.goto(sim.url);
  await p.waitForSelector("#login-user");
  loads.push(await p.evaluate(() => { const n = performance.getEntriesByType("navigation")[0]; return n.loadEventEnd - n.startTime; }));
  await ctx.close();
}
loads.sort((a, b) => a - b);
console.log(`(a) cold login page load: median ${loads[2].toFixed(0)} ms, worst ${loads[4].toFixed(0)} ms; target 2000 ms: ratio ${(loads[4] / 2000).toFixed(2)}`);
const page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 } })).newPage();
await login(page, sim.url, "alice", "instructor-pass-1");
await page.waitForFunction(() => document.body.dataset.ready === "1" && document.querySelector("[data-testid=view-commander]"), null, { timeout: 90000 });
await command(page, "speed 100");
for (const desk of ["all", "ops", "fd"]) {
  await browse(page, ["desks", "desk~" + desk]);
  await page.waitForSelector("[data-testid=view-sensor]", { timeout: 30000 });
  await page.waitForTimeout(3000);
  const m = await page.evaluate(async () => {
    const conn = window.__artssConsole.conn, s0 = { ...conn.stats };
    let frames = 0, run = true;
    const f = () => { frames++; if (run) requestAnimationFrame(f); };
    requestAnimationFrame(f);
    const t0 = performance.now();
    await new Promise((r) => setTimeout(r, 10000));
    run = false;
    const s = (performance.now() - t0) / 1000;
    return { s, live: conn.stats.live - s0.live, dropped: conn.stats.dropped - s0.dropped, fps: frames / s };
  });
  console.log(`(b) desk ${desk} at 100x: ${m.live} updates in ${m.s.toFixed(1)} s (${(m.live / (m.s * 5)).toFixed(3)} of 5 Hz), ` +
    `${m.dropped} dropped by the server; ${m.fps.toFixed(1)} fps (${(m.fps / 30).toFixed(2)} of 30)`);
}
console.log(`load average ${loadavg().map((x) => x.toFixed(2)).join(" ")}`);
await browser.close();
sim.proc.kill("SIGTERM");
