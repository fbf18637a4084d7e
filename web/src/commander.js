// Commander: a command line in the control language. Every edit is checked by the server's own
// parser (a "check" request runs cl_parse), so the browser never carries a second grammar.
// Above it, the simulator controls as buttons that follow the simulator's state (an instructor's:
// hidden for operators), asking for confirmation before what cannot be undone.
const CONTROLS = [
  // [label, command line, enabled in these states, confirmation text or null]
  ["Init", "init", ["ready", "running", "paused"], "Initialise the simulation? The spacecraft state is rebuilt from the scenario and everything since the epoch is lost."],
  ["Start", "start", ["ready"], null],
  ["Pause", "pause", ["running"], null],
  ["Continue", "continue", ["paused"], null],
  ["Shut down", "shutdown", ["ready", "running", "paused"], "Shut the simulator down? Every console and client is disconnected."],
];
const SPEEDS = ["0.1", "0.5", "1", "2", "5", "10", "50", "100", "max"];

export function commander(ctx, body) {
  body.innerHTML = `<div class="cmd-controls" data-testid="cmd-controls"></div><div class="cmd-out" data-testid="cmd-out"></div>
    <div class="cmd-line"><input data-testid="cmd-input" list="cmd-words" spellcheck="false"
      placeholder="command, e.g. status, get FDM.ROLL, tc TC_NOOP (Enter sends, Up/Down history)">
    <button data-testid="cmd-send">Send</button></div>
    <div class="cmd-check" data-testid="cmd-check"></div>`;
  const out = body.querySelector(".cmd-out"), input = body.querySelector("input"),
    check = body.querySelector(".cmd-check");
  const history = JSON.parse(localStorage.getItem("artss.history") || "[]");
  let hpos = history.length, timer = null, seq = 0;
  const print = (cls, text) => {
    const d = document.createElement("div");
    d.className = cls;
    d.textContent = text;
    out.append(d);
    while (out.childElementCount > 500) out.firstChild.remove();
    out.scrollTop = out.scrollHeight;
  };
  const showCheck = async () => {
    const line = input.value, my = ++seq;
    if (!line.trim()) { check.textContent = ""; return; }
    try {
      const r = await ctx.conn.check(line);
      if (my !== seq) return;
      check.className = "cmd-check " + (r.ok ? "ok" : "bad");
      check.textContent = r.ok
        ? (r.verb ? `syntax ok: ${r.verb}` + (r.instructor ? " (instructor command)" : "") : "comment")
        : r.error;
    } catch (e) { check.textContent = e.message; }
  };
  const send = async () => {
    const line = input.value.trim();
    if (!line) return;
    if (history[history.length - 1] !== line) history.push(line);
    while (history.length > 200) history.shift();
    localStorage.setItem("artss.history", JSON.stringify(history));
    hpos = history.length;
    input.value = "";
    check.textContent = "";
    print("in", "> " + line);
    try {
      const c = await ctx.conn.check(line);
      if (!c.ok) { print("err", "not sent: " + c.error); return; }
      const r = await ctx.conn.cmd(line);
      if (r.ok) print("", r.lines.length ? r.lines.join("\n") : "ok");
      else print("err", "error: " + r.error);
    } catch (e) { print("err", e.message); }
  };
  input.addEventListener("input", () => { clearTimeout(timer); timer = setTimeout(showCheck, 120); });
  input.addEventListener("keydown", (e) => {
    if (e.key === "Enter") { e.preventDefault(); send(); }
    else if (e.key === "ArrowUp" && hpos > 0) { input.value = history[--hpos]; e.preventDefault(); }
    else if (e.key === "ArrowDown") { hpos = Math.min(history.length, hpos + 1); input.value = history[hpos] || ""; e.preventDefault(); }
  });
  body.querySelector("[data-testid=cmd-send]").onclick = send;
  const run = async (line) => {
    print("in", "> " + line);
    try {
      const r = await ctx.conn.cmd(line);
      print(r.ok ? "" : "err", r.ok ? (r.lines.length ? r.lines.join("\n") : "ok") : "error: " + r.error);
    } catch (e) { print("err", e.message); }
  };
  const bar = body.querySelector(".cmd-controls"), buttons = [];
  if (ctx.role === "instructor") {
    for (const [label, line, states, confirmText] of CONTROLS) {
      const b = document.createElement("button");
      b.textContent = label;
      b.setAttribute("data-testid", "ctl-" + line);
      b.onclick = async () => { if (!confirmText || (await ctx.confirm(confirmText, label))) run(line); };
      buttons.push([b, states]);
      bar.append(b);
    }
    const sp = document.createElement("select");
    sp.setAttribute("data-testid", "ctl-speed");
    sp.title = "simulation speed";
    sp.innerHTML = SPEEDS.map((x) => `<option value="${x}">${x === "max" ? "max" : x + "x"}</option>`).join("");
    sp.onchange = () => run("speed " + sp.value);
    bar.append(" speed ", sp);
    buttons.push([sp, ["ready", "running", "paused"]]);
    bar.speed = sp;
  } else bar.textContent = "operator: simulator controls are the instructor's";
  print("", `logged in as ${ctx.user} (${ctx.role}); 'help' lists the commands`);
  let lastState = null;
  return {
    names: () => [],
    update(live) {
      if (live.state !== lastState) {
        lastState = live.state;
        for (const [b, states] of buttons) b.disabled = !states.includes(live.state);
      }
      const sv = live.speed === 0 ? "max" : String(live.speed);
      if (bar.speed && document.activeElement !== bar.speed && SPEEDS.includes(sv)) bar.speed.value = sv;
    },
    destroy() {},
  };
}
