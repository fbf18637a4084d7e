// Telemetry for Open MCT: the simulation clock (ticks with the simulator's UTC, so the time
// conductor follows simulation time at any speed), the real-time provider over the shared
// subscription, the historical provider (the simulator's ring and recordings, "hist"), and the
// TM database's limits as Open MCT limit evaluators and limit lines.
import { NS, SEP } from "./objects.js";

// Every name some display needs, reference-counted; the union is the connection's subscription.
export class Watch {
  constructor(conn) { this.conn = conn; this.counts = new Map(); this.timer = null; }
  add(names) { for (const n of names) this.counts.set(n, (this.counts.get(n) || 0) + 1); this.changed(); }
  remove(names) {
    for (const n of names) { const c = (this.counts.get(n) || 0) - 1; if (c > 0) this.counts.set(n, c); else this.counts.delete(n); }
    this.changed();
  }
  changed() {
    // Many views open at once (a desk): one new subscription for all of them.
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.conn.subscribe([...this.counts.keys()]), 30);
  }
}

export class SimClock {
  constructor() {
    this.key = "artss.sim";
    this.name = "Simulation";
    this.cssClass = "icon-clock";
    this.description = "Simulation time as UTC, from the simulator (follows pause and speed)";
    this.listeners = new Set();
    this.last = Date.now();
  }
  tick(ms) { this.last = ms; for (const fn of this.listeners) fn(ms); }
  on(ev, fn) { if (ev === "tick") this.listeners.add(fn); return this; }
  off(ev, fn) { if (ev === "tick") this.listeners.delete(fn); return this; }
  currentValue() { return this.last; }
}

const LIMIT_CLASS = { 1: "is-limit--yellow", 2: "is-limit--red" };

export function telemetryProvider(ctx) {
  const { conn, watch, objs } = ctx;
  const isOurs = (o) => o.identifier.namespace === NS && (o.type === "artss.telemetry" || o.type === "artss.recorded");
  const realtime = new Map(); // pool name -> Set of callbacks
  let lastUtc = null;
  conn.on("live", (m) => {
    if (m.utc_ms === lastUtc) return; // paused: no new sample
    lastUtc = m.utc_ms;
    for (const [name, fns] of realtime) {
      const v = conn.value(name);
      if (!v || !v.valid || !m.names.includes(conn.q(name))) continue;
      const datum = { id: name, utc: m.utc_ms, value: v.eng, raw: v.raw, lim: v.lim, forced: v.forced };
      for (const fn of fns) fn(datum);
    }
  });
  // A parameter whose limits have a context (tm.yaml limits.when) is judged by the simulator,
  // which knows whether the context held: a live sample carries its verdict (lim), a historical
  // one does not and is not coloured.
  const evaluate = (p, value, lim) => {
    if (!p || value === undefined || value === null) return undefined;
    if (p.when && p.when.length && !lim) return undefined;
    const out = (l) => l && (value < l[0] || value > l[1]);
    const side = (l) => (value < l[0] ? " is-limit--lwr" : " is-limit--upr");
    if (out(p.hard)) return { cssClass: LIMIT_CLASS[2] + side(p.hard), name: `Red ${value < p.hard[0] ? "low" : "high"} (hard ${p.hard[0]} .. ${p.hard[1]})`, low: p.hard[0], high: p.hard[1] };
    if (out(p.soft)) return { cssClass: LIMIT_CLASS[1] + side(p.soft), name: `Yellow ${value < p.soft[0] ? "low" : "high"} (soft ${p.soft[0]} .. ${p.soft[1]})`, low: p.soft[0], high: p.soft[1] };
    return undefined;
  };
  return {
    supportsSubscribe: (o) => o.identifier.namespace === NS && o.type === "artss.telemetry",
    subscribe(o, callback) {
      const name = o.artss.name;
      if (!realtime.has(name)) realtime.set(name, new Set());
      realtime.get(name).add(callback);
      watch.add([name]);
      return () => { realtime.get(name).delete(callback); if (!realtime.get(name).size) realtime.delete(name); watch.remove([name]); };
    },
    supportsRequest: isOurs,
    async request(o, options = {}) {
      const { name, file } = o.artss;
      const start = Math.floor(options.start ?? 0), end = Math.ceil(options.end ?? Date.now());
      // "latest" (tables) asks for one point: the newest of the interval.
      const max = options.strategy === "latest" || options.size === 1 ? 1 : 4000;
      // A recording's own file holds one spacecraft's names as they are; the live ring is asked
      // for the selected spacecraft's.
      const r = await conn.request("hist", `${file ? name : conn.q(name)} ${start} ${end} ${max}${file ? " " + file : ""}`);
      return r.pts.map(([utc, value]) => ({ id: name, utc, value }));
    },
    supportsLimits: (o) => o.identifier.namespace === NS && o.type === "artss.telemetry" && !!objs.point(o.artss.name)?.tm,
    getLimitEvaluator(o) {
      const p = objs.point(o.artss.name);
      return { evaluate: (datum, meta) => (meta && meta.key !== "value" ? undefined : evaluate(p, datum.value, datum.lim)) };
    },
    getLimits(o) {
      const p = objs.point(o.artss.name), out = {};
      if (p.soft) out.WARNING = { low: { color: "yellow", value: p.soft[0] }, high: { color: "yellow", value: p.soft[1] } };
      if (p.hard) out.CRITICAL = { low: { color: "red", value: p.hard[0] }, high: { color: "red", value: p.hard[1] } };
      return { limits: () => Promise.resolve(out) };
    },
  };
}

export const nameOfKey = (key) => key.split(SEP).slice(2).join(SEP);
