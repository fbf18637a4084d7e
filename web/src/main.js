// The console page's first part: our own small login page, so that the first load costs
// little. After the login, console.js (Open MCT and the ARTSS plugin) is loaded and started.
import "./style.css";

const $ = (id) => document.getElementById(id);
const REASON_KEY = "artss.session-ended";

async function api(path, opts) {
  const r = await fetch("api/" + path, { credentials: "same-origin", ...opts });
  return { status: r.status, body: await r.json().catch(() => ({})) };
}

function showLogin(reason) {
  $("console").hidden = true;
  $("login").hidden = false;
  $("login-reason").textContent = reason || sessionStorage.getItem(REASON_KEY) || "";
  sessionStorage.removeItem(REASON_KEY);
  $("login-user").focus();
}

async function start(who) {
  window.__artssStarted = true;
  const { start: startConsole } = await import("./console.js");
  await startConsole(who, { api, showLogin, REASON_KEY });
}

$("login-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const body = new URLSearchParams({ user: $("login-user").value, password: $("login-password").value });
  const r = await api("login", { method: "POST", body, headers: { "content-type": "application/x-www-form-urlencoded" } });
  $("login-password").value = "";
  if (r.status !== 200) { $("login-error").textContent = r.body.error || "login failed (" + r.status + ")"; return; }
  $("login-error").textContent = "";
  // Open MCT cannot be started twice in one page: a console that ran before this login (the
  // session ended under it) is replaced by a fresh page, never left running beneath a new one.
  if (window.__artssStarted) location.reload();
  else start(r.body);
});

api("whoami").then((r) => (r.status === 200 ? start(r.body) : showLogin()));
