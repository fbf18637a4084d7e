// Event-file panel: loads an event file on the simulator (`event load`: the whole file is checked
// first, a malformed one refused with file, line and reason, and nothing runs), then shows every
// line with its progress and each check's pass or fail (`event list`), refreshed as the event
// log reports the file's progress. Abort stops it.
const STATUS = { pass: "passed", fail: "FAILED", ">": "running", "-": "waiting", error: "ERROR" };

export function eventPanel(ctx, body) {
  body.innerHTML = `<div class="tools">file <input data-testid="evf-file" size="40" placeholder="path of the event file on the simulator">
    <button data-testid="evf-load">Load and run</button><button data-testid="evf-abort">Abort</button></div>
    <div class="evf-msg" data-testid="evf-msg"></div>
    <table class="tm" data-testid="evf-lines"><thead><tr><th>line</th><th>status</th><th>text</th></tr></thead><tbody></tbody></table>`;
  const file = body.querySelector("[data-testid=evf-file]"), msg = body.querySelector(".evf-msg"), tbody = body.querySelector("tbody");
  let pending = false, timer = null;
  const refresh = async () => {
    let r;
    try { r = await ctx.conn.cmd("event list"); } catch { return; }
    if (!r.ok) { msg.textContent = r.error; return; }
    tbody.innerHTML = "";
    pending = false;
    for (const l of r.lines) {
      const m = l.match(/^(.*):(\d+) (\S+)(?: -)? (.*)$/);
      if (!m) { msg.textContent = l; continue; }
      const tr = document.createElement("tr");
      const st = m[3];
      if (st === ">" || st === "-") pending = true;
      tr.className = st === "fail" || st === "error" ? "lim2" : st === "pass" ? "ok" : st === ">" ? "lim1" : "";
      tr.innerHTML = "<td></td><td></td><td></td>";
      tr.children[0].textContent = m[2];
      tr.children[1].textContent = STATUS[st] || st;
      tr.children[2].textContent = m[4].replace(/^- /, "");
      tbody.append(tr);
    }
    clearTimeout(timer);
    if (pending) timer = setTimeout(refresh, 2000);
  };
  body.querySelector("[data-testid=evf-load]").onclick = async () => {
    const f = file.value.trim();
    if (!f) return;
    const r = await ctx.conn.cmd("event load " + JSON.stringify(f)).catch((e) => ({ ok: false, error: e.message }));
    msg.className = "evf-msg " + (r.ok ? "ok" : "bad");
    msg.textContent = r.ok ? r.lines.join(" ") || "loaded" : r.error;
    refresh();
  };
  body.querySelector("[data-testid=evf-abort]").onclick = async () => {
    const r = await ctx.conn.cmd("event abort").catch((e) => ({ ok: false, error: e.message }));
    msg.textContent = r.ok ? r.lines.join(" ") || "aborted" : r.error;
    refresh();
  };
  if (ctx.role !== "instructor") msg.textContent = "event files are an instructor's command; you can follow a running file here";
  refresh();
  return {
    names: () => [],
    events(list) { if (list.some((e) => e.src === "event")) { clearTimeout(timer); timer = setTimeout(refresh, 100); } },
    update() {},
    destroy() { clearTimeout(timer); },
  };
}
