// Geometry of the ARTSS views, kept apart from drawing so that it is tested on its own
// (tests/console/geom.test.mjs): visibility circles, drift rate and great-circle angles.
const D2R = Math.PI / 180, RE = 6378.137; // km, WGS84 equatorial radius
const MU = 398600.4418, WE = 7.2921150e-5; // km^3/s^2 (EGM96), rad/s (IERS sidereal rate)
export const A_GEO = Math.cbrt(MU / (WE * WE)); // 42164.17 km

// Earth central angle from a station to the edge of its visibility for a satellite at radius r:
// lambda = acos(RE cos(el) / r) - el (spherical Earth).
export function visibilityAngleDeg(rKm, minElDeg) {
  const el = minElDeg * D2R;
  return (Math.acos((RE * Math.cos(el)) / rKm) - el) / D2R;
}

// Great-circle angle between two points (degrees in and out).
export function centralAngleDeg(lat1, lon1, lat2, lon2) {
  const c = Math.sin(lat1 * D2R) * Math.sin(lat2 * D2R) + Math.cos(lat1 * D2R) * Math.cos(lat2 * D2R) * Math.cos((lon2 - lon1) * D2R);
  return Math.acos(Math.max(-1, Math.min(1, c))) / D2R;
}

// Longitude drift in degrees per day: the difference of the mean motion from the Earth's rate.
export function driftDegPerDay(smaKm) { return (Math.sqrt(MU / smaKm ** 3) - WE) * 86400 / D2R; }

// The apsides of the osculating orbit through r (km) and v (km/s): semi-major axis, eccentricity,
// perigee and apogee radii (a (1 - e), a (1 + e)) and their points (along the eccentricity
// vector e = (v x h) / mu - r / |r|). null for an orbit that does not close.
export function apsides(r, v) {
  const cross = (p, q) => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
  const norm = (p) => Math.hypot(p[0], p[1], p[2]);
  const rn = norm(r), en = (v[0] ** 2 + v[1] ** 2 + v[2] ** 2) / 2 - MU / rn;
  if (!(en < 0)) return null;
  const a = -MU / (2 * en), h = cross(r, v), vh = cross(v, h);
  const e = [0, 1, 2].map((i) => vh[i] / MU - r[i] / rn), ecc = norm(e);
  const u = ecc > 1e-9 ? e.map((x) => x / ecc) : r.map((x) => x / rn);
  const rp = a * (1 - ecc), ra = a * (1 + ecc);
  return { a, ecc, rp, ra, peri: u.map((x) => x * rp), apo: u.map((x) => -x * ra) };
}
