// Unit tests of the views' geometry (web/src/geom.js, the osculating orbit of web/src/view3d.js),
// against closed forms and published values.
import { test } from "node:test";
import assert from "node:assert/strict";
import { A_GEO, centralAngleDeg, driftDegPerDay, visibilityAngleDeg } from "../../web/src/geom.js";
import { osculatingOrbit } from "../../web/src/view3d.js";

const MU = 398600.4418;

test("the geostationary radius and drift rate", () => {
  // a = (mu / omega_E^2)^(1/3) = 42164.17 km (e.g. Soop, Handbook of Geostationary Orbits).
  assert.ok(Math.abs(A_GEO - 42164.17) < 0.01, String(A_GEO));
  assert.ok(Math.abs(driftDegPerDay(A_GEO)) < 1e-9);
  // d(lambda)/dt = -(3/2) n (da / a): 1 km higher drifts 0.01281 deg/day west (to 1e-5 deg/day:
  // the linearisation's error at 1 km is 4e-8 deg/day).
  const lin = -1.5 * (360.9856 / A_GEO);
  assert.ok(Math.abs(driftDegPerDay(A_GEO + 1) - lin) < 1e-5, `${driftDegPerDay(A_GEO + 1)} vs ${lin}`);
});

test("visibility circle of a station for a geostationary satellite", () => {
  // At 0 deg elevation the circle is the tangent cone: acos(R_E / r) = 81.30 deg at GEO.
  assert.ok(Math.abs(visibilityAngleDeg(A_GEO, 0) - Math.acos(6378.137 / A_GEO) * 180 / Math.PI) < 1e-12);
  assert.ok(Math.abs(visibilityAngleDeg(A_GEO, 0) - 81.30) < 0.01);
  // 5 deg: 76.33 deg (the same formula with el = 5 deg, checked by hand to 0.01 deg).
  assert.ok(Math.abs(visibilityAngleDeg(A_GEO, 5) - 76.33) < 0.01, String(visibilityAngleDeg(A_GEO, 5)));
  // Great-circle angles: a quarter of the equator, and pole to equator.
  assert.ok(Math.abs(centralAngleDeg(0, 0, 0, 90) - 90) < 1e-9);
  assert.ok(Math.abs(centralAngleDeg(90, 0, 0, 123) - 90) < 1e-9);
});

test("the osculating orbit through r and v is the Keplerian ellipse", () => {
  // Perigee 7200 km, e = 0.7: apogee a (1 + e) = 40800 km; the plane is tilted by 0.1 rad.
  const a = 24000, e = 0.7, rp = a * (1 - e), vp = Math.sqrt((MU * (1 + e)) / rp);
  const rs = osculatingOrbit([rp, 0, 0], [0, vp * Math.cos(0.1), vp * Math.sin(0.1)]).map((p) => p.length());
  assert.ok(Math.abs(Math.min(...rs) - rp) < 1e-6 && Math.abs(Math.max(...rs) - a * (1 + e)) < 1e-6);
  const geo = osculatingOrbit([A_GEO, 0, 0], [0, Math.sqrt(MU / A_GEO), 0]).map((p) => p.length());
  assert.ok(geo.every((r) => Math.abs(r - A_GEO) < 1e-6));
  assert.equal(osculatingOrbit([A_GEO, 0, 0], [0, 10, 0]), null, "an escape orbit has no ellipse");
});

test("the apsides of the osculating orbit: a (1 - e), a (1 + e), on opposite sides", async () => {
  const { apsides } = await import("../../web/src/geom.js");
  // The LEOP transfer orbit of data/scenarios/leop.yaml: 200 x 35786 km altitude, a = 24371.137 km.
  const a = 24371.137, e = 0.730085, rp = a * (1 - e), vp = Math.sqrt((MU * (1 + e)) / rp);
  const c = Math.cos(0.122), s = Math.sin(0.122); // 7 deg inclination
  const o = apsides([rp, 0, 0], [0, vp * c, vp * s]);
  // Closed forms; 1e-6 km allows the rounding of the energy and eccentricity vector in doubles.
  assert.ok(Math.abs(o.a - a) < 1e-6 && Math.abs(o.ecc - e) < 1e-9, JSON.stringify(o));
  assert.ok(Math.abs(o.rp - a * (1 - e)) < 1e-6 && Math.abs(o.ra - a * (1 + e)) < 1e-6);
  // The scenario's altitudes, 200 and 35786 km, to the 0.012 km that e rounded to six decimals
  // allows (a * 5e-7).
  assert.ok(Math.abs(o.rp - 6378.137 - 200) < 0.013 && Math.abs(o.ra - 6378.137 - 35786) < 0.013);
  assert.ok(Math.abs(o.peri[0] - rp) < 1e-6 && Math.abs(o.apo[0] + o.ra) < 1e-6 && Math.abs(o.apo[1]) < 1e-6);
  // The same orbit seen from apogee gives the same apsides.
  const va = Math.sqrt((MU * (1 - e)) / o.ra);
  const o2 = apsides([-o.ra, 0, 0], [0, -va * c, -va * s]);
  assert.ok(Math.abs(o2.rp - o.rp) < 1e-6 && Math.abs(o2.peri[0] - rp) < 1e-6);
  assert.equal(apsides([A_GEO, 0, 0], [0, 10, 0]), null);
});
