// The LEOP phase rules as pure functions (no DOM, no bundled data), so that the console and the
// rule tests (tests/console/leoprules.test.mjs) judge the same way: given the rules of leop.json,
// a reader of the spacecraft's telemetry and its station-keeping box, which phase holds.
import { driftDegPerDay } from "./geom.js";

// A reader: NAME -> {eng, state} while valid, else null. A condition names a pool entry and the
// values it may have (TM state names or numbers, or {"not": [...]}).
const holds = (r, want) => {
  if (!r) return false;
  const is = (x) => (typeof x === "number" ? Math.round(r.eng) === x : r.state === x);
  return Array.isArray(want) ? want.some(is) : !want.not.some(is);
};

// On station: inside the box in longitude, and drifting slowly enough to stay inside it for
// `days` (the two-body drift from the osculating semi-major axis, as the station-keeping view
// shows it). A longitude in the box while still drifting is station acquisition, not its end.
export function onStation(read, box, days) {
  const lon = read("FDM.LON"), sma = read("FDM.SMA");
  if (!lon || !sma || !box) return null;
  const dlon = ((lon.eng - box.lon_deg + 540) % 360) - 180;
  return Math.abs(dlon) <= box.half_width_deg && Math.abs(driftDegPerDay(sma.eng)) * days <= box.half_width_deg;
}

// Every condition of WHEN holds (an entry the spacecraft does not have never holds). The key
// "station" (lower case, so never a pool name) is {"on": true|false, "days": D}: onStation.
export function matches(read, box, when) {
  return Object.entries(when).every(([name, want]) => {
    if (name !== "station") return holds(read(name), want);
    const on = onStation(read, box, want.days);
    return on !== null && on === want.on;
  });
}

// The pool entries a rule set reads.
export function ruleNames(rules) {
  const names = new Set([...rules.facts.map((f) => f.name), ...rules.sensor_transfer.flatMap((w) => Object.keys(w))]);
  for (const p of rules.phases) for (const n of Object.keys(p.when)) {
    if (n === "station") ["FDM.LON", "FDM.SMA"].forEach((x) => names.add(x));
    else names.add(n);
  }
  return [...names];
}

const fill = (read, text) => text.replace(/\{([A-Z0-9_.]+)\}/g, (_, n) => {
  const r = read(n);
  return r ? r.state ?? String(Math.round(r.eng)) : "?";
});

// The phase now: {phase, step, hide} of the first rule that holds, or null.
export function phaseOf(rules, read, box) {
  const rule = rules.phases.find((p) => matches(read, box, p.when));
  return rule ? { phase: fill(read, rule.phase), step: rule.step ?? -1, hide: !!rule.hide } : null;
}
