// Fleet feed benchmark (issue 17): what the console's fleet feed (src/console/con_feed.c) costs
// the simulator. The real artss runs a fleet of N spacecraft spread along the geostationary arc
// at 1x; the CPU time of the artss process (user + system, /proc) is measured over SECONDS with
// no console open, then with a page (Debian's chromium, headless) on the fleet desk (overview,
// 3D orbit, ground track: every spacecraft from the feed), then closed again, A/B/A in one run
// so that the machine's other load falls on all three. Also the late ticks and lateness p99 of
// each phase (status), the feed messages the page received and their size, and the load average.
// usage: node bench/bench_feed.mjs [N] [SECONDS]   (default 1000 spacecraft, 60 s a phase)
import { loadavg } from "node:os";
import { readFileSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { addUser, startArtss, launchBrowser, stopSim, tempDir, login, browse, status } from "../tests/console/harness.mjs";

const N = Number(process.argv[2] || 1000), SECONDS = Number(process.argv[3] || 60);
const TCK = 100; // clock ticks per second of /proc/PID/stat on Linux

const dir = tempDir(), users = join(dir, "users"), scen = join(dir, "feed.yaml");
addUser(users, "alice", "instructor", "instructor-pass-1");
let text = readFileSync(join(process.env.ARTSS_DATA_DIR || resolve("data"), "scenarios", "default.yaml"), "utf8") + "fleet:\n";
for (let i = 0; i < N; i++) {
  text += `  - name: F${String(i).padStart(4, "0")}\n    seed: ${i + 1}\n    initial:\n      fdm:\n        orbit: geo\n` +
    `        lon_deg: ${(-179.5 + (359 * i) / N).toFixed(3)}\n        attitude: nadir\n        rpy_deg: [0.0, 0.0, 0.0]\n        wheel_rpm: [5000.0, 0.0]\n`;
}
writeFileSync(scen, text);
const sim = await startArtss(dir, users, 0, ["--scenario", scen], 300000);
const cpu = () => { const f = readFileSync(`/proc/${sim.proc.pid}/stat`, "utf8").split(") ")[1].split(" "); return (Number(f[11]) + Number(f[12])) / TCK; };
const late = async () => {
  const st = await status(sim.control);
  const m = st.late_ticks.match(/^(\d+) of (\d+)/), p = st.lateness_us.match(/p99 ([\d.]+)/);
  return { late: Number(m[1]), paced: Number(m[2]), p99: Number(p[1]) };
};
const phase = async (name) => {
  const c0 = cpu(), l0 = await late(), t0 = performance.now();
  await new Promise((r) => setTimeout(r, SECONDS * 1000));
  const c1 = cpu(), l1 = await late(), wall = (performance.now() - t0) / 1000;
  const r = { name, cpu: (100 * (c1 - c0)) / wall, late: l1.late - l0.late, paced: l1.paced - l0.paced, p99: l1.p99, load: loadavg()[0] };
  console.log(`${name.padEnd(14)} artss CPU ${r.cpu.toFixed(1)} % of a core, late ticks ${r.late} of ${r.paced}, lateness p99 ${r.p99} us (since start), load average ${r.load.toFixed(2)}`);
  return r;
};
console.log(`bench_feed: ${N} spacecraft at 1x, ${SECONDS} s a phase; load average ${loadavg().map((x) => x.toFixed(2)).join(" ")}`);
await new Promise((r) => setTimeout(r, 10000)); // past the start-up
const a = await phase("closed");
const browser = await launchBrowser();
const page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 } })).newPage();
let feeds = 0, bytes = 0;
page.on("websocket", (ws) => ws.on("framereceived", (f) => {
  if (typeof f.payload === "string" && f.payload.startsWith('{"t":"fleet"')) { feeds++; bytes += f.payload.length; }
}));
await login(page, sim.url, "alice", "instructor-pass-1");
await page.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 180000 });
await browse(page, ["desks", "desk~fleet"]);
await page.waitForFunction((n) => document.querySelector("[data-testid=orbit-canvas]")?.dataset.spacecraft === String(n), N, { timeout: 180000 });
const f0 = feeds, b0 = bytes;
const b = await phase("console open");
const nf = feeds - f0, nb = bytes - b0;
await browser.close();
const c = await phase("closed again");
console.log(`feed: ${nf} messages in ${SECONDS} s, ${(nb / Math.max(1, nf) / 1024).toFixed(1)} KiB each (${(nb / Math.max(1, nf) / N).toFixed(0)} bytes a spacecraft)`);
console.log(`console open costs ${(b.cpu - (a.cpu + c.cpu) / 2).toFixed(1)} % of a core more than closed (mean of the two closed phases)`);
await stopSim(sim);
