// Starts the real artss for the browser tests (free ports, its own users file, log and layouts
// in a temporary directory), speaks its control port, and launches Debian's chromium headless
// through playwright-core. Nothing here is downloaded: the browser is /usr/bin/chromium.
import assert from "node:assert/strict";
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { createConnection } from "node:net";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { chromium } from "../../web/node_modules/playwright-core/index.mjs";

export const ARTSS = resolve(process.env.ARTSS_BIN || "build/artss");

export function addUser(file, name, role, password) {
  execFileSync(ARTSS, ["user", "add", name, "--role", role, "--file", file, "--password-stdin"],
    { input: password + "\n" });
}

// A large fleet takes longer to build: BANNER_MS is how long to wait for the banner.
export async function startArtss(dir, users, consolePort = 0, extra = [], BANNER_MS = 15000) {
  const p = spawn(ARTSS, ["--control", "127.0.0.1:0", "--tm", "127.0.0.1:0", "--tc", "127.0.0.1:0",
    "--console", "127.0.0.1:" + consolePort, "--users", users, "--log", join(dir, "artss.log"),
    "--control-key", join(dir, "control.key"), ...extra],
  { cwd: dir, stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  const ports = await new Promise((resolve, reject) => {
    const t = setTimeout(() => reject(new Error("artss did not print its banner:\n" + out)), BANNER_MS);
    p.stdout.on("data", (d) => {
      out += d;
      const con = out.match(/console\s+http:\/\/127\.0\.0\.1:(\d+)\//), ctl = out.match(/control port\s+127\.0\.0\.1:(\d+)/);
      if (con && ctl) { clearTimeout(t); resolve({ console: Number(con[1]), control: Number(ctl[1]) }); }
    });
    p.stderr.on("data", (d) => { out += d; });
    p.on("exit", (c) => reject(new Error("artss exited with " + c + ":\n" + out)));
  });
  return { proc: p, ...ports, url: `http://127.0.0.1:${ports.console}/`, output: () => out };
}

// One command on the control port; resolves with the reply's data lines. The greeting names the
// instance's key file ("* hello ... auth FILE"): the key is sent first, as docs/security.md says,
// and the reply to it ("ok 0") is skipped.
export function control(port, line) {
  return new Promise((resolve, reject) => {
    const s = createConnection(port, "127.0.0.1");
    let buf = "", sent = false;
    s.on("data", (d) => {
      buf += d;
      if (!sent) {
        const hello = buf.split("\n").find((l) => l.startsWith("* hello "));
        if (hello === undefined) return;
        const m = hello.match(/ auth (\S+)$/);
        s.write((m ? "auth " + readFileSync(m[1], "utf8").trim() + "\n" : "") + line + "\n");
        buf = buf.slice(buf.indexOf(hello) + hello.length + 1);
        sent = { skip: m ? 1 : 0 }; // the auth's reply comes first

      }
      const lines = buf.split("\n").filter((l) => !l.startsWith("* "));
      let i = -1, skip = sent.skip;
      for (let k = 0; k < lines.length; k++) {
        if (!/^ok \d+$/.test(lines[k]) && !lines[k].startsWith("error:")) continue;
        if (skip > 0) { skip--; if (lines[k].startsWith("error:")) { s.end(); reject(new Error(lines[k])); return; } k += Number(lines[k].slice(3)); continue; }
        i = k; break;
      }
      if (i < 0) return;
      if (lines[i].startsWith("error:")) { s.end(); reject(new Error(lines[i])); return; }
      const n = Number(lines[i].slice(3));
      if (lines.length - i - 1 >= n) { s.end(); resolve(lines.slice(i + 1, i + 1 + n)); }
    });
    s.on("error", reject);
  });
}

export async function status(port) {
  const kv = {};
  for (const l of await control(port, "status")) { const k = l.indexOf(" "); kv[l.slice(0, k)] = l.slice(k + 1); }
  return kv;
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    // playwright gives every launch a new empty profile directory of its own.
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--enable-unsafe-swiftshader"],
  });
}

// A page of a fresh context at the console's design size, printing the page's own errors, with
// timeouts generous enough for a machine that other builds load (load average 20 seen).
export async function newPage(browser) {
  const page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 } })).newPage();
  page.on("pageerror", (e) => console.log("page error:", e.message));
  page.setDefaultTimeout(90000);
  return page;
}

// Stops artss as systemd would (SIGTERM) and checks it exits 0; under the sanitizer build this
// also reports any leak or memory error of the whole run.
export async function stopSim(s) {
  const exited = new Promise((r) => s.proc.on("exit", (code, sig) => r([code, sig])));
  s.proc.kill("SIGTERM");
  const [code, sig] = await exited;
  assert.doesNotMatch(s.output(), /AddressSanitizer|LeakSanitizer|runtime error/);
  assert.equal(code, 0, `artss exit ${code} ${sig}:\n${s.output().slice(-3000)}`);
}

export function tempDir() { return mkdtempSync(join(tmpdir(), "artss-console-")); }

export async function login(page, url, user, password) {
  await page.goto(url);
  await page.fill("#login-user", user);
  await page.fill("#login-password", password);
  await page.click("#login-submit");
}

// Types a command into the (first) commander view and waits for its reply's text (the view may
// be built again meanwhile, a new spacecraft selection: it shows the page's whole transcript).
export async function command(page, line) {
  const view = page.locator("[data-testid=view-commander]").first();
  const out = view.locator("[data-testid=cmd-out]");
  const before = await out.locator("div").count();
  await view.locator("[data-testid=cmd-input]").fill(line);
  await view.locator("[data-testid=cmd-input]").press("Enter");
  await page.waitForFunction(([n]) => document.querySelector("[data-testid=view-commander] [data-testid=cmd-out]")?.children.length >= n + 2, [before], { timeout: 90000 });
  return page.locator("[data-testid=view-commander] [data-testid=cmd-out] div").last().textContent();
}

// Goes to an object of the ARTSS tree by its path of keys below the spacecraft's root.
export async function browse(page, keys, query = "") {
  await page.evaluate(([k, q]) => {
    const sc = window.__artssConsole.objs.sc;
    location.hash = "#/browse/" + ["root", ...k].map((x) => `artss:${sc}~${x}`).join("/") + q;
  }, [keys, query]);
}

// A copy of a scenario of data/scenarios in DIR with every fixed TTC port of its fleet members
// replaced by port 0 (a free one), so the test never collides with another artss on this machine.
export function scenarioCopy(dir, name) {
  const data = process.env.ARTSS_DATA_DIR || resolve("data");
  const text = readFileSync(join(data, "scenarios", name + ".yaml"), "utf8").replace(/127\.0\.0\.1:5\d{3}/g, "127.0.0.1:0");
  const path = join(dir, name + ".yaml");
  writeFileSync(path, text);
  return path;
}
