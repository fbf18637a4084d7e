// Commander: a command line in the control language. Every edit is checked by the server's own
// parser (a "check" request runs cl_parse), so the browser never carries a second grammar.
// Above it, the simulator controls as buttons that follow the simulator's state (an instructor's:
// hidden for operators), asking for confirmation before what cannot be undone.
//
// In a fleet every line goes to the spacecraft the views show (select.js), written into the line
// ("C2: tc TC_NOOP") and named beside the input; "sc NAME" chooses another spacecraft for the
// whole page, and a line that names a spacecraft other than the selected one is not sent.
import { scLine } from "./select.js";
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
    <div class="cmd-to" data-testid="cmd-to"></div>
    <div class="cmd-check" data-testid="cmd-check"></div>`;
  const out = body.querySelector(".cmd-out"), input = body.querySelector("input"),
    check = body.querySelector(".cmd-check"), to = body.querySelector(".cmd-to");
  const showTo = () => {
    to.innerHTML = ctx.sc ? `commands go to <span class="sc-to" data-testid="cmd-sc">${ctx.sc}</span> (the spacecraft every view shows; <code>sc NAME</code> or the bar chooses another)` : "";
  };
  showTo();
  const offSelect = ctx.onSelect ? ctx.onSelect(showTo) : () => {};
  // Why LINE (checked as C) may not go to the selected spacecraft, or null.
  const otherSc = (c) => (ctx.sc && c.sc && c.sc !== ctx.sc
    ? `this line addresses ${c.sc}, but the views show ${ctx.sc}: choose ${c.sc} first (sc ${c.sc})` : null);
  const history = JSON.parse(localStorage.getItem("artss.history") || "[]");
  let hpos = history.length, timer = null, seq = 0;
  const addLine = (cls, text) => {
    const d = document.createElement("div");
    d.className = cls;
    d.textContent = text;
    out.append(d);
    while (out.childElementCount > 500) out.firstChild.remove();
    out.scrollTop = out.scrollHeight;
  };
  // Every commander of the page prints into one transcript, so a reply that arrives after the
  // view was built again (a new spacecraft selection, a desk change) is still seen.
  const tr = ctx.transcript || [];
  const print = (cls, text) => {
    tr.push([cls, text]);
    if (tr.length > 500) tr.shift();
    for (const v of ctx.views) if (v.printed) v.printed(cls, text);
  };
  const printed = (cls, text) => addLine(cls, text);
  for (const [cls, text] of tr) addLine(cls, text);
  const showCheck = async () => {
    const line = input.value, my = ++seq;
    if (!line.trim()) { check.textContent = ""; return; }
    try {
      const r = await ctx.conn.check(line);
      if (my !== seq) return;
      const other = r.ok ? otherSc(r) : null;
      check.className = "cmd-check " + (r.ok && !other ? "ok" : "bad");
      check.textContent = other || (r.ok
        ? (r.verb ? `syntax ok: ${r.verb}` + (r.instructor ? " (instructor command)" : "") + (ctx.sc ? ` to ${ctx.sc}` : "") : "comment")
        : r.error);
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
      const pick = ctx.sc ? scLine(line) : null;
      if (pick) { // the page's selection: every view follows
        await ctx.select(pick);
        print("", `sc ${pick}: every view shows ${pick}, and commands go to it`);
        return;
      }
      if (otherSc(c)) { print("err", "not sent: " + otherSc(c)); return; }
      // A line that already names the selected spacecraft goes as it is, and so does a comment.
      const r = await (c.sc || !c.verb ? ctx.conn.cmd(line) : ctx.cmd(line));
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
  if (!tr.length) { // the page's first commander (not yet among ctx.views)
    tr.push(["", `logged in as ${ctx.user} (${ctx.role}); 'help' lists the commands`]);
    addLine(...tr[0]);
  }
  let lastState = null;
  const self = {
    names: () => [],
    printed,
    update(live) {
      if (live.state !== lastState) {
        lastState = live.state;
        for (const [b, states] of buttons) b.disabled = !states.includes(live.state);
      }
      const sv = live.speed === 0 ? "max" : String(live.speed);
      if (bar.speed && document.activeElement !== bar.speed && SPEEDS.includes(sv)) bar.speed.value = sv;
    },
    destroy() { offSelect(); },
  };
  return self;
}
