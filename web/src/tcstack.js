// Telecommand stack: a form per command built from the TC database (a state list or a number
// with its range and unit), commands queued and sent in order, the ARM-then-execute step for
// critical commands, and each command's verification followed in telemetry as the TC database
// states it (a value, a state, the command's data, or a counter's increment).
const VERIFY_TIMEOUT_MS = 20000; // wall time; at 1x that is ten subsystem ticks and five frames

export function tcStack(ctx, body) {
  const tcs = ctx.objs.tc, byName = new Map(tcs.map((c) => [c.name, c]));
  body.innerHTML = `<div class="tools"><select data-testid="tc-select">${tcs.map((c) =>
    `<option value="${c.name}">${c.name}${c.critical ? " (critical)" : ""}</option>`).join("")}</select>
    <span class="tc-arg" data-testid="tc-arg"></span><button data-testid="tc-add">Add to stack</button>
    <button data-testid="tc-send-all">Send stack</button>${ctx.sc ? ` to <span class="sc-to" data-testid="tc-sc">${ctx.sc}</span>` : ""}</div>
    <div class="tc-desc" data-testid="tc-desc"></div>
    <table class="tm tc-stack" data-testid="tc-stack"><thead><tr><th>#</th><th>command</th><th>data</th>
    <th>status</th><th></th></tr></thead><tbody></tbody></table>`;
  const sel = body.querySelector("select"), argEl = body.querySelector(".tc-arg"), desc = body.querySelector(".tc-desc");
  const tbody = body.querySelector("tbody");
  const stack = [];
  let n = 0, input = null;
  const form = () => {
    const c = byName.get(sel.value);
    argEl.innerHTML = "";
    input = null;
    if (c.data === "states") {
      input = document.createElement("select");
      input.innerHTML = c.states.map(([, s]) => `<option>${s}</option>`).join("");
    } else if (c.data === "range") {
      input = document.createElement("input");
      Object.assign(input, { type: "number", min: c.range[0], max: c.range[1], step: "any", value: Math.max(c.range[0], Math.min(c.range[1], 0)) });
      input.title = `${c.range[0]} .. ${c.range[1]} ${c.unit}`;
    }
    if (input) { input.setAttribute("data-testid", "tc-value"); argEl.append(input, ` ${c.data === "range" ? `${c.range[0]}..${c.range[1]} ${c.unit}` : ""}`); }
    const v = c.verify.kind === "none" ? "no verification"
      : `verified by ${c.verify.param} ${c.verify.kind === "increment" ? "incrementing" : c.verify.kind === "data" ? "= the data" : "= " + (c.verify.kind === "state" ? c.verify.state : c.verify.value)}`;
    desc.textContent = `${c.desc} (opcode ${c.opcode}, ${c.target}; ${v}${c.critical ? `; critical: ARM first, within ${c.arm_window_s} s` : ""})`;
  };
  sel.onchange = form;
  form();
  const source = (tm) => ctx.objs.tmByName.get(tm)?.source;
  const row = (e) => {
    const tr = document.createElement("tr");
    tr.dataset.n = String(e.n);
    tr.setAttribute("data-testid", "tc-row-" + e.n);
    tr.innerHTML = `<td>${e.n}</td><td></td><td></td><td class="st" data-testid="tc-status-${e.n}"></td><td class="act"></td>`;
    tr.children[1].textContent = e.cmd.name;
    tr.children[2].textContent = e.value ?? "";
    e.tr = tr;
    tbody.append(tr);
    show(e);
  };
  const show = (e) => {
    const st = e.tr.querySelector(".st"), act = e.tr.querySelector(".act");
    st.textContent = e.status;
    e.tr.className = e.state === "failed" ? "lim2" : e.state === "verified" ? "ok" : "";
    act.innerHTML = "";
    if (e.state === "armed") {
      const b = document.createElement("button");
      b.textContent = "Execute";
      b.setAttribute("data-testid", "tc-execute-" + e.n);
      b.onclick = () => execute(e);
      act.append(b);
    }
    if (e.state === "queued" || e.state === "armed") {
      const b = document.createElement("button");
      b.textContent = "x";
      b.title = "remove from the stack";
      b.onclick = () => { stack.splice(stack.indexOf(e), 1); e.tr.remove(); };
      act.append(b);
    }
  };
  const set = (e, state, status) => { e.state = state; e.status = status; show(e); };
  const tc = async (line) => {
    const r = await ctx.cmd(line); // to the selected spacecraft (select.js)
    if (!r.ok) throw new Error(r.error);
    return r.lines.join(" ");
  };
  const execute = async (e) => {
    const c = e.cmd, src = c.verify.kind !== "none" ? source(c.verify.param) : null;
    if (src) { e.src = src; e.before = ctx.conn.num(src); }
    set(e, "sent", "sent");
    try {
      await tc(`tc ${c.name}${e.value !== null ? " " + e.value : ""}`);
    } catch (err) { set(e, "failed", "rejected: " + err.message); return; }
    e.sentAt = performance.now();
    // The command executes on the next subsystem tick (250 ms): the telemetry is judged from
    // half a second of simulation time after acceptance, not by a value it already had.
    e.judgeFrom = (ctx.lastLive ? ctx.lastLive.sim_s : 0) + 0.5;
    set(e, src ? "accepted" : "verified", src ? `accepted; waiting for ${c.verify.param}` : "accepted (no verification defined)");
  };
  const expected = (e) => {
    const c = e.cmd, v = c.verify;
    if (v.kind === "increment") return e.before + 1;
    if (v.kind === "value") return v.value;
    if (v.kind === "data") return Number(e.raw ?? e.value);
    const tm = ctx.objs.tmByName.get(v.param);
    const s = tm && tm.states.find(([, name]) => name === v.state);
    return s ? s[0] : NaN;
  };
  const send = async (e) => {
    if (e.state !== "queued") return;
    if (e.cmd.critical) {
      set(e, "arming", "sending TC_ARM");
      try { await tc(`tc TC_ARM ${e.cmd.name}`); } catch (err) { set(e, "failed", "ARM rejected: " + err.message); return; }
      set(e, "armed", `armed: execute within ${e.cmd.arm_window_s} s`);
      return; // the operator confirms with Execute
    }
    await execute(e);
  };
  body.querySelector("[data-testid=tc-add]").onclick = () => {
    const c = byName.get(sel.value);
    let value = null, raw = null;
    if (input && c.data === "states") { value = input.value; raw = c.states.find(([, s]) => s === value)[0]; }
    if (input && c.data === "range") {
      value = Number(input.value);
      if (!(value >= c.range[0] && value <= c.range[1])) { desc.textContent = `${c.name}: ${input.value} is outside ${c.range[0]} .. ${c.range[1]} ${c.unit}`; return; }
    }
    const e = { n: ++n, cmd: c, value, raw, state: "queued", status: "queued" };
    stack.push(e);
    row(e);
  };
  body.querySelector("[data-testid=tc-send-all]").onclick = async () => {
    for (const e of [...stack]) { if (e.state === "queued") await send(e); if (e.state === "armed") break; }
  };
  // Every verification parameter is watched while the stack is open, so that the value before a
  // command is known when it is sent (an increment is counted from it).
  const verifySources = [...new Set(tcs.map((c) => c.verify.kind !== "none" && source(c.verify.param)).filter(Boolean))];
  return {
    names: () => verifySources,
    update(live) {
      for (const e of stack) {
        if (e.state !== "accepted" || live.sim_s < e.judgeFrom) continue;
        const now = ctx.conn.num(e.src), want = expected(e);
        if (Math.abs(now - want) <= 1e-6 * Math.max(1, Math.abs(want))) {
          set(e, "verified", `verified: ${e.cmd.verify.param} = ${now} after ${((performance.now() - e.sentAt) / 1000).toFixed(1)} s`);
        } else if (performance.now() - e.sentAt > VERIFY_TIMEOUT_MS) {
          set(e, "failed", `not verified: ${e.cmd.verify.param} = ${now}, expected ${want}`);
        } else e.tr.querySelector(".st").textContent = `accepted; ${e.cmd.verify.param} = ${now}, expecting ${want}`;
      }
    },
    destroy() {},
  };
}
