// Trend graphs: up to five curves of any pool variables against simulation time, live, over a
// chosen time window (uPlot). The same window switches to ground-track mode (groundtrack.js).
import uPlot from "uplot";
import { groundTrack } from "./groundtrack.js";

const COLORS = ["#7fc8ff", "#f0d050", "#6fdc8c", "#ff8a65", "#d39cff"];
const MAXPTS = 20000;

export function trends(ctx, body, st) {
  st.names ||= [];
  st.window_s ||= 300;
  st.mode ||= "trend";
  body.innerHTML = `<div class="tools">
    <select class="mode" data-testid="trend-mode"><option value="trend">trend</option><option value="ground">ground track</option></select>
    <span class="tonly"><input class="add" list="pool-names" placeholder="add variable (max 5)" data-testid="trend-add">
    <button class="addb" data-testid="trend-add-btn">Add</button>
    window <select class="tw"><option>60</option><option>300</option><option>1800</option><option>7200</option><option>86400</option></select> s
    <button class="clear">clear</button></span></div>
    <div class="legend"></div><div class="plot" data-testid="trend-plot" data-points="0"></div>`;
  const plotEl = body.querySelector(".plot"), legend = body.querySelector(".legend");
  const modeSel = body.querySelector(".mode"), winSel = body.querySelector(".tw");
  modeSel.value = st.mode;
  winSel.value = String(st.window_s);
  let t = [], ys = st.names.map(() => []), plot = null, gt = null, lastSim = null;

  const build = () => {
    if (plot) { plot.destroy(); plot = null; }
    if (gt) { gt.destroy(); gt = null; }
    plotEl.innerHTML = "";
    body.querySelector(".tonly").hidden = st.mode !== "trend";
    legend.innerHTML = "";
    if (st.mode === "ground") { gt = groundTrack(ctx, plotEl); return; }
    st.names.forEach((n, i) => {
      const s = document.createElement("span");
      s.style.color = COLORS[i];
      s.innerHTML = `<b></b> <button title="remove">-</button>`;
      s.querySelector("b").textContent = n;
      s.querySelector("button").onclick = () => { st.names.splice(i, 1); ys.splice(i, 1); ctx.saveLayout(); build(); };
      legend.append(s);
    });
    const r = body.getBoundingClientRect();
    plot = new uPlot({
      width: Math.max(200, r.width - 16), height: Math.max(120, r.height - 80),
      scales: { x: { time: false } },
      legend: { show: true },
      series: [{ label: "sim s" }, ...st.names.map((n, i) => ({ label: n, stroke: COLORS[i], width: 1.5 }))],
      axes: [{ stroke: "#aab", grid: { stroke: "#263340" } }, { stroke: "#aab", grid: { stroke: "#263340" } }],
    }, [t, ...ys], plotEl);
  };
  const add = () => {
    const n = body.querySelector(".add").value.trim().toUpperCase();
    if (!n || st.names.includes(n) || st.names.length >= 5) return;
    st.names.push(n);
    ys.push(t.map(() => null));
    ctx.saveLayout();
    build();
  };
  body.querySelector(".addb").onclick = add;
  body.querySelector(".add").addEventListener("keydown", (e) => { if (e.key === "Enter") add(); });
  body.querySelector(".clear").onclick = () => { t = []; ys = st.names.map(() => []); build(); };
  // Build first: the ground track's own variables join the subscription only once it exists.
  modeSel.onchange = () => { st.mode = modeSel.value; build(); ctx.saveLayout(); };
  winSel.onchange = () => { st.window_s = Number(winSel.value); ctx.saveLayout(); };
  new ResizeObserver(() => {
    const r = body.getBoundingClientRect();
    if (plot) plot.setSize({ width: Math.max(200, r.width - 16), height: Math.max(120, r.height - 80) });
    if (gt) gt.resize();
  }).observe(body);
  build();
  return {
    names: () => (st.mode === "ground" ? gt ? gt.names() : [] : st.names),
    update(live) {
      if (gt) { gt.update(live); return; }
      if (live.sim_s === lastSim) return; // paused: nothing new to plot
      lastSim = live.sim_s;
      t.push(live.sim_s);
      st.names.forEach((n, i) => { const v = ctx.conn.value(n); ys[i].push(v && v.valid ? v.eng : null); });
      // Keep the time window (and a hard cap) so the page never falls behind.
      let cut = 0;
      while (cut < t.length && (t[t.length - 1] - t[cut] > st.window_s || t.length - cut > MAXPTS)) cut++;
      if (cut) { t.splice(0, cut); ys.forEach((y) => y.splice(0, cut)); }
      plotEl.dataset.points = String(t.length);
      if (plot) plot.setData([t, ...ys]);
    },
    destroy() { if (plot) plot.destroy(); if (gt) gt.destroy(); },
  };
}
