// Commander: a command line in the control language. Every edit is checked by the server's own
// parser (a "check" request runs cl_parse), so the browser never carries a second grammar.
export function commander(ctx, body) {
  body.innerHTML = `<div class="cmd-out" data-testid="cmd-out"></div>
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
  body.querySelector("button").onclick = send;
  print("", `logged in as ${ctx.user} (${ctx.role}); 'help' lists the commands`);
  return { names: () => [], update() {}, destroy() {} };
}
