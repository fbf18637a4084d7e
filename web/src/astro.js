// Small geometry for the displays: the subsolar point from the Sun's and the satellite's GCRS
// directions, quaternion rotation, and a low-precision Moon direction.
const d2r = Math.PI / 180;

// Sub-solar longitude and latitude [deg]. The Earth's rotation angle is taken from the satellite
// itself (its right ascension minus its longitude), which avoids a second time computation in
// the browser; precession since J2000 (~0.35 deg in 2025) is below what a map shows.
export function subsolar(sunEci, satXY, satLon) {
  if (!sunEci.every(isFinite) || !satXY.every(isFinite)) return null;
  const raSat = Math.atan2(satXY[1], satXY[0]) / d2r;
  const theta = raSat - satLon;
  const raSun = Math.atan2(sunEci[1], sunEci[0]) / d2r;
  const dec = Math.asin(sunEci[2] / Math.hypot(...sunEci)) / d2r;
  let lon = raSun - theta;
  lon = ((lon + 540) % 360) - 180;
  return [lon, dec];
}

// Rotates v by q = [q0, q1, q2, q3] (scalar first): v' = q v q*.
export function qrot(q, v) {
  const [w, x, y, z] = q;
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}
export const qconj = (q) => [q[0], -q[1], -q[2], -q[3]];

// Moon direction in GCRS (unit vector) from the low-precision series of the Astronomical
// Almanac (section D, accuracy about 0.3 deg), for the sensor view. jd is the Julian date (UT).
export function moonDir(jd) {
  const T = (jd - 2451545.0) / 36525;
  const s = (a) => Math.sin(a * d2r), c = (a) => Math.cos(a * d2r);
  const lam = 218.32 + 481267.881 * T + 6.29 * s(135.0 + 477198.87 * T) - 1.27 * s(259.3 - 413335.36 * T)
    + 0.66 * s(235.7 + 890534.22 * T) + 0.21 * s(269.9 + 954397.74 * T) - 0.19 * s(357.5 + 35999.05 * T)
    - 0.11 * s(186.5 + 966404.03 * T);
  const bet = 5.13 * s(93.3 + 483202.02 * T) + 0.28 * s(228.2 + 960400.89 * T)
    - 0.28 * s(318.3 + 6003.15 * T) - 0.17 * s(217.6 - 407332.21 * T);
  const l = [c(bet) * c(lam), c(bet) * s(lam), s(bet)];
  const eps = 23.439 * d2r;
  return [l[0], Math.cos(eps) * l[1] - Math.sin(eps) * l[2], Math.sin(eps) * l[1] + Math.cos(eps) * l[2]];
}
export function julianDate(utcText) {
  const t = Date.parse(utcText.replace(" UTC", "Z").replace(" ", "T"));
  return isFinite(t) ? t / 86400000 + 2440587.5 : NaN;
}
