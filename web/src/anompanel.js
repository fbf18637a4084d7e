// Anomaly panel: the failure modes the models declare (`anomaly list`), each with a form for its
// parameters (default and range from the model), inject and clear, and the active anomalies
// (from `status`), refreshed whenever the log reports an anomaly.
export function anomalyPanel(ctx, body) {
  body.innerHTML = `<div class="tools"><select data-testid="anom-select"></select><span class="anom-params"></span>
    <button data-testid="anom-inject">Inject</button></div><div class="anom-desc" data-testid="anom-desc"></div>
    <h4>Active</h4><table class="tm" data-testid="anom-active"><tbody></tbody></table>`;
  const sel = body.querySelector("select"), params = body.querySelector(".anom-params"), desc = body.querySelector(".anom-desc");
  const active = body.querySelector("tbody");
  let list = [];
  const parse = (line) => {
    const [head, ...d] = line.split(" : ");
    const [name, , model, ...ps] = head.split(" ");
    return { name, model, desc: d.join(" : "), params: ps.map((p) => {
      const m = p.match(/^(\w+)=([^[]+)\[([^\]]+)\.\.([^\]]+)\](.*)$/);
      return m ? { name: m[1], def: m[2], lo: Number(m[3]), hi: Number(m[4]), note: m[5] } : { name: p, def: "", note: "" };
    }) };
  };
  const form = () => {
    const a = list.find((x) => x.name === sel.value);
    params.innerHTML = "";
    if (!a) return;
    desc.textContent = `${a.desc} (model ${a.model})`;
    for (const p of a.params) {
      const l = document.createElement("label");
      l.textContent = ` ${p.name} `;
      const i = document.createElement("input");
      Object.assign(i, { type: "number", value: p.def, min: p.lo, max: p.hi, step: "any", size: 6 });
      i.dataset.param = p.name;
      i.title = `${p.lo} .. ${p.hi} ${p.note}`;
      l.append(i, ` ${p.note}`);
      params.append(l);
    }
  };
  const refreshActive = async () => {
    const r = await ctx.cmd("status").catch(() => null);
    if (!r || !r.ok) return;
    active.innerHTML = "";
    for (const l of r.lines.filter((x) => x.startsWith("anomaly "))) {
      const [, name, ...rest] = l.split(" ");
      const tr = document.createElement("tr");
      tr.innerHTML = `<td></td><td></td><td><button data-testid="anom-clear-${name}">Clear</button></td>`;
      tr.children[0].textContent = name;
      tr.children[1].textContent = rest.join(" ");
      tr.querySelector("button").onclick = () => run("anomaly clear " + name);
      active.append(tr);
    }
    if (!active.children.length) active.innerHTML = "<tr><td>none</td></tr>";
  };
  const run = async (line) => {
    const r = await ctx.cmd(line).catch((e) => ({ ok: false, error: e.message }));
    desc.textContent = r.ok ? r.lines.join(" ") : r.error;
    refreshActive();
  };
  body.querySelector("[data-testid=anom-inject]").onclick = () => {
    const ps = [...params.querySelectorAll("input")].map((i) => `${i.dataset.param}=${i.value}`);
    run(["anomaly inject", sel.value, ...ps].join(" "));
  };
  sel.onchange = form;
  ctx.cmd("anomaly list").then((r) => {
    if (!r.ok) { desc.textContent = r.error; return; }
    list = r.lines.map(parse);
    sel.innerHTML = list.map((a) => `<option>${a.name}</option>`).join("");
    form();
  }).catch(() => {});
  refreshActive();
  if (ctx.sc) body.insertAdjacentHTML("afterbegin", `<div class="tools">anomalies of <span class="sc-to">${ctx.sc}</span></div>`);
  let timer = null;
  return {
    names: () => [],
    events(evs) { if (evs.some((e) => /anomaly/.test(e.text))) { clearTimeout(timer); timer = setTimeout(refreshActive, 100); } },
    update() {},
    destroy() { clearTimeout(timer); },
  };
}
