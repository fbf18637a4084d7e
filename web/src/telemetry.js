// Telemetry display: the user's tables of parameters in engineering units, coloured by the TM
// database's limits (yellow: soft, red: hard), raw counts on demand. The layout is the user's
// and is saved on the server.
const fmt = (v) => (v === null || v === undefined || !isFinite(v) ? "-"
  : Math.abs(v) >= 1e6 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(5) : v.toPrecision(7));

export function telemetry(ctx, body) {
  body.innerHTML = `<div class="tools"><button data-testid="tm-new-table">New table</button>
    <label><input type="checkbox" data-testid="tm-raw"> raw</label></div><div class="tables"></div>`;
  const tablesEl = body.querySelector(".tables"), rawBox = body.querySelector("[data-testid=tm-raw]");
  const tables = ctx.layout.tables;
  const cells = new Map(); // "table/name" -> {tr, eng, raw}
  const render = () => {
    tablesEl.innerHTML = "";
    cells.clear();
    tables.forEach((t, ti) => {
      const div = document.createElement("div");
      div.className = "tmtable";
      div.dataset.table = String(ti);
      div.innerHTML = `<h3><span class="ttl"></span><input class="add" list="pool-names" placeholder="add parameter"
        data-testid="tm-add-${ti}"><button class="addb" data-testid="tm-add-btn-${ti}">Add</button>
        <button class="del" title="delete table">delete</button></h3>
        <table class="tm" data-testid="tm-table-${ti}"><thead><tr><th>parameter</th><th>TM</th><th>value</th>
        <th>unit</th><th class="rawc">raw</th><th></th></tr></thead><tbody></tbody></table>`;
      div.querySelector(".ttl").textContent = t.title;
      const tb = div.querySelector("tbody");
      for (const name of t.names) {
        const tr = document.createElement("tr");
        tr.dataset.name = name;
        tr.innerHTML = `<td class="n"></td><td class="m"></td><td class="num eng"></td><td class="u"></td>
          <td class="num raw rawc"></td><td><button class="rm" title="remove">-</button></td>`;
        tr.querySelector(".n").textContent = name;
        tr.querySelector(".rm").onclick = () => { t.names = t.names.filter((x) => x !== name); changed(); };
        tb.append(tr);
        cells.set(ti + "/" + name, { tr, eng: tr.querySelector(".eng"), raw: tr.querySelector(".raw"),
          m: tr.querySelector(".m"), u: tr.querySelector(".u") });
      }
      const add = () => {
        const n = div.querySelector(".add").value.trim().toUpperCase();
        if (n && !t.names.includes(n)) { t.names.push(n); changed(); }
      };
      div.querySelector(".addb").onclick = add;
      div.querySelector(".add").addEventListener("keydown", (e) => { if (e.key === "Enter") add(); });
      div.querySelector(".del").onclick = () => { tables.splice(ti, 1); changed(); };
      tablesEl.append(div);
    });
    showRaw();
  };
  const showRaw = () => body.querySelectorAll(".rawc").forEach((e) => { e.hidden = !rawBox.checked; });
  rawBox.onchange = showRaw;
  const changed = () => { ctx.saveLayout(); render(); };
  body.querySelector("[data-testid=tm-new-table]").onclick = () => {
    tables.push({ title: "Table " + (tables.length + 1), names: [] });
    changed();
  };
  render();
  return {
    names: () => tables.flatMap((t) => t.names),
    update() {
      for (const [key, c] of cells) {
        const name = key.slice(key.indexOf("/") + 1);
        const v = ctx.conn.value(name), meta = ctx.conn.meta.get(name);
        if (meta) { c.m.textContent = meta.tm || ""; c.u.textContent = meta.unit || ""; }
        c.tr.className = !meta || !meta.known ? "unknown" : !v ? "" : !v.valid ? "invalid" : v.lim ? "lim" + v.lim : "";
        c.eng.textContent = !meta || meta.known ? (v ? fmt(v.eng) + (v.forced ? " F" : "") : "-") : "no such entry";
        c.raw.textContent = v && v.raw !== null ? `${v.raw} (0x${v.raw.toString(16)})` : "-";
      }
    },
    rerender: render,
    destroy() {},
  };
}
