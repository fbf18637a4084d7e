// The ARTSS objects in Open MCT's tree, built from the simulator's dictionary ("dict"): one root
// per spacecraft holding its desks, its ARTSS views, its telemetry parameters (TM database,
// grouped by subsystem) and the other pool entries, and its recordings. Every key starts with
// the spacecraft's name, so that a fleet gives each spacecraft its own tree and views.
import { makeDesks } from "./desks.js";

export const NS = "artss";
export const SEP = "~";
export const VIEW_KINDS = {
  commander: "Commander",
  tcstack: "Telecommand stack",
  sensor: "Sensor view",
  attitude: "3D attitude",
  orbit: "3D orbit",
  groundtrack: "Ground track",
  events: "Event files",
  anomalies: "Anomalies",
  log: "Event log",
  manoeuvre: "Station keeping",
  fleet: "Fleet overview",
};

export const id = (key) => ({ namespace: NS, key });
export const pointKey = (sc, name) => [sc, "p", name].join(SEP);
export const recPointKey = (sc, file, name) => [sc, "rp", file, name].join(SEP);

// The subsystem a pool entry belongs to: its first name component (FDM, EPS, TC, ...).
const subsystem = (name) => name.split(".")[0];

export function telemetryMetadata(point) {
  const value = { key: "value", source: "value", name: "Value", unit: point.unit, hints: { range: 1 } };
  if (point.states && point.states.length) {
    value.format = "enum";
    value.enumerations = point.states.map(([v, s]) => ({ value: v, string: s }));
  } else if (point.int) value.formatString = "%d";
  else value.formatString = "%.7g";
  const values = [{ key: "utc", source: "utc", name: "Time", format: "utc", hints: { domain: 1 } }, value];
  if (point.tm) values.push({ key: "raw", source: "raw", name: "Raw", formatString: "%d", hints: { range: 2 } });
  return { values };
}

export class ArtssObjects {
  constructor(dict, recordings) {
    this.sc = dict.spacecraft;
    this.points = new Map(); // pool name -> {name, unit, tm, desc, soft, hard, states, int}
    for (const [name, unit] of dict.pool) this.points.set(name, { name, unit, tm: null });
    for (const p of dict.tm) {
      const e = this.points.get(p.source);
      if (e && !e.tm) Object.assign(e, { tm: p.name, desc: p.desc, soft: p.soft, hard: p.hard, when: p.when || [], states: p.states, int: p.int, unit: p.unit || e.unit });
    }
    this.tc = dict.tc;
    this.tmByName = new Map(dict.tm.map((p) => [p.name, p]));
    this.objects = new Map();
    this.build(recordings);
  }
  add(key, o) { this.objects.set(key, { identifier: id(key), ...o }); return id(key); }
  folder(key, name, children, location) { return this.add(key, { name, type: "folder", composition: children, location }); }
  build(recordings) {
    const sc = this.sc, k = (...a) => [sc, ...a].join(SEP);
    const root = k("root");
    const tmGroups = new Map(), poolGroups = new Map();
    for (const p of this.points.values()) {
      const g = p.tm ? tmGroups : poolGroups, s = subsystem(p.name);
      if (!g.has(s)) g.set(s, []);
      g.get(s).push(p);
    }
    const groupFolders = (tag, groups) => [...groups.keys()].sort().map((s) => this.folder(k(tag, s), s,
      groups.get(s).map((p) => this.add(pointKey(sc, p.name), {
        name: p.name, type: "artss.telemetry", location: `${NS}:${k(tag, s)}`,
        telemetry: telemetryMetadata(p), artss: { sc, name: p.name },
      })), `${NS}:${k(tag)}`));
    const tm = this.folder(k("tm"), "Telemetry (TM database)", groupFolders("tm", tmGroups), `${NS}:${root}`);
    const pool = this.folder(k("pool"), "Simulation variables (pool)", groupFolders("pool", poolGroups), `${NS}:${root}`);
    const views = this.folder(k("views"), "ARTSS views", Object.entries(VIEW_KINDS).map(([kind, name]) =>
      this.add(k("view", kind), { name, type: "artss.view." + kind, location: `${NS}:${k("views")}`, artss: { sc } })), `${NS}:${root}`);
    const recs = this.folder(k("recs"), "Recordings", (recordings || []).map((r) => this.folder(k("rec", r.file), r.file,
      r.params.map(([name, unit]) => this.add(recPointKey(sc, r.file, name), {
        name, type: "artss.recorded", location: `${NS}:${k("rec", r.file)}`,
        telemetry: telemetryMetadata({ ...(this.points.get(name) || {}), name, unit, tm: null }),
        artss: { sc, name, file: r.file, start_ms: r.epoch_ms + r.params.find((x) => x[0] === name)[2] / 1e6 },
      })), `${NS}:${k("recs")}`)), `${NS}:${root}`);
    const desks = makeDesks(this, k);
    this.add(root, { name: `ARTSS ${sc}`, type: "folder", composition: [...desks, views, tm, pool, recs], location: "ROOT" });
    this.root = id(root);
    this.deskPath = (d) => `${NS}:${root}/${NS}:${k("desks")}/${NS}:${k("desk", d)}`;
  }
  get(identifier) { return this.objects.get(identifier.key); }
  point(name) { return this.points.get(name); }
}
