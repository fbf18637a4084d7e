// Unit tests of the LEOP phase rules (web/src/leop_rules.js over web/src/leop.json): the station
// test against the drift theory, and the phases the rules give for telemetry of each step.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { A_GEO } from "../../web/src/geom.js";
import { onStation, phaseOf, ruleNames } from "../../web/src/leop_rules.js";

const rules = JSON.parse(readFileSync(new URL("../../web/src/leop.json", import.meta.url), "utf8"));
const BOX = { lon_deg: 116, half_width_deg: 0.1 };
// A reader over a table NAME -> number or [number, state name], as leop.js reads telemetry.
const reader = (tab) => (n) => (n in tab ? (Array.isArray(tab[n]) ? { eng: tab[n][0], state: tab[n][1] } : { eng: tab[n], state: null }) : null);

test("on station: in the longitude box with a drift that keeps it there a day", () => {
  // Drift -1.5 n da/a: 2 km above synchronous drifts 0.0256 deg/day west, inside 0.1 deg/day.
  assert.equal(onStation(reader({ "FDM.LON": 116.05, "FDM.SMA": A_GEO + 2 }), BOX, 1), true);
  // Between the procedure's last two burns: 37 km above, 0.47 deg/day, in the box but drifting.
  assert.equal(onStation(reader({ "FDM.LON": 116.05, "FDM.SMA": A_GEO + 37 }), BOX, 1), false);
  // 7.8 km above drifts 0.1000 deg/day: the edge, either side of it.
  assert.equal(onStation(reader({ "FDM.LON": 116, "FDM.SMA": A_GEO + 7.7 }), BOX, 1), true);
  assert.equal(onStation(reader({ "FDM.LON": 116, "FDM.SMA": A_GEO + 7.9 }), BOX, 1), false);
  assert.equal(onStation(reader({ "FDM.LON": 118.19, "FDM.SMA": A_GEO }), BOX, 1), false);
  // Longitudes wrap: 359.95 deg E is 0.05 deg from a box at 0 deg.
  assert.equal(onStation(reader({ "FDM.LON": 359.95, "FDM.SMA": A_GEO }), { lon_deg: 0, half_width_deg: 0.1 }, 1), true);
  assert.equal(onStation(reader({ "FDM.LON": 116 }), BOX, 1), null, "no semi-major axis: no verdict");
});

test("the phase of each step, from its telemetry", () => {
  const at = (tab) => phaseOf(rules, reader(tab), BOX);
  const base = { "FDM.MASS_SET": 0, "TOC.MODE": [0, "IDLE"], "AKM.STATE": [0, "SAFE"], "MWA.MWA1_ON": 0, "ACE.ON": 0, "FDM.LON": 201, "FDM.SMA": 24371 };
  assert.deepEqual(at({ ...base, "FDM.MASS_SET": -1 }), { phase: "not a LEOP spacecraft", step: -1, hide: true });
  assert.equal(at(base).step, 0);
  assert.deepEqual(at({ ...base, "TOC.MODE": [1, "PRECESSION"] }), { phase: "transfer-orbit control: PRECESSION", step: 1, hide: false });
  assert.equal(at({ ...base, "AKM.STATE": [2, "BURNING"] }).step, 2);
  assert.equal(at({ ...base, "FDM.MASS_SET": 1 }).step, 3);
  assert.equal(at({ ...base, "FDM.MASS_SET": 1, "MWA.MWA1_ON": 1 }).phase, "dual-spin turn: MWA1 on, arrays stowed");
  assert.equal(at({ ...base, "FDM.MASS_SET": 1, "MWA.MWA1_ON": 1, "TOC.MODE": [3, "DESPIN"] }).step, 3, "transfer-orbit control first");
  const deployed = { ...base, "FDM.MASS_SET": 2, "MWA.MWA1_ON": 1, "FDM.LON": 118.19, "FDM.SMA": 42111 };
  assert.equal(at(deployed).phase, "arrays deployed: acquisition");
  assert.equal(at({ ...deployed, "ACE.ON": 1, "ACE.MODE": [3, "EARTH_ACQ"] }).phase, "arrays deployed: EARTH_ACQ");
  const normal = { ...deployed, "ACE.ON": 1, "ACE.MODE": [0, "NORMAL"] };
  assert.deepEqual(at(normal), { phase: "station acquisition: drift to the slot (ACE NORMAL)", step: 6, hide: false });
  assert.equal(at({ ...normal, "ACE.MODE": [2, "SK_EW"], "FDM.LON": 116.02, "FDM.SMA": A_GEO + 37 }).step, 6);
  assert.deepEqual(at({ ...normal, "FDM.LON": 115.99, "FDM.SMA": A_GEO + 2 }), { phase: "on station (ACE NORMAL)", step: 7, hide: false });
  assert.equal(rules.steps.length, 8);
});

test("the rules read the station test's entries, and name only states the TM database has", () => {
  const names = ruleNames(rules);
  for (const n of ["FDM.LON", "FDM.SMA", "MWA.MWA1_ON", "ACE.MODE"]) assert.ok(names.includes(n), n);
  assert.ok(!names.includes("station"));
  const tm = readFileSync(new URL("../../data/spacecraft/artss-geo/tm.yaml", import.meta.url), "utf8");
  const states = new Set([...tm.matchAll(/state: ([A-Z0-9_]+)/g)].map((m) => m[1]));
  const named = JSON.stringify(rules.phases).match(/"[A-Z][A-Z0-9_]+"/g).map((s) => s.slice(1, -1)).filter((s) => !s.includes("."));
  for (const s of named) assert.ok(states.has(s), `state ${s} of leop.json is not in tm.yaml`);
});
