// The default desks: Open MCT display layouts of ARTSS views, tables and plots, arranged for a
// 1600x1000 screen (the layout grid is 10 px; the desk area under the bars is 1580 x 800 px
// with Open MCT's tree and inspector panes collapsed). They are read-only; a user copies one
// (Duplicate) into My Items to change it, and the instructor can publish their own.
import { NS, SEP, pointKey } from "./objects.js";

const FAULTS = { namespace: "faults.taxonomy", key: "faultManagement.view" };

function layout(objs, key, name, location, items) {
  const composition = [], cfgItems = [];
  items.forEach(([ident, x, y, width, height], i) => {
    composition.push(ident);
    cfgItems.push({ id: `${key}-${i}`, type: "subobject-view", identifier: ident, x, y, width, height,
      hasFrame: true, fontSize: "default", font: "default" });
  });
  return objs.add(key, { name, type: "layout", location, composition,
    configuration: { items: cfgItems, layoutGrid: [10, 10], objectStyles: {} } });
}

export function makeDesks(objs, k) {
  const sc = objs.sc, root = `${NS}:${k("root")}`, dl = `${NS}:${k("desks")}`;
  const have = (n) => objs.point(n) !== undefined;
  const pts = (names) => names.filter(have).map((n) => ({ namespace: NS, key: pointKey(sc, n) }));
  const view = (kind) => ({ namespace: NS, key: [sc, "view", kind].join(SEP) });
  const lad = (key, name, names) => objs.add(k(key), { name, type: "LadTable", location: dl, composition: pts(names),
    configuration: { hiddenColumns: { timestamp: true, type: true } } });
  const plot = (key, name, names) => objs.add(k(key), { name, type: "telemetry.plot.stacked", location: dl,
    composition: pts(names), configuration: { series: [], yAxes: [] } });

  const main = lad("lad-main", "Key parameters", ["SIM.TIME", "TC.ACC_COUNT", "TC.REJ_COUNT", "TC.ARMED",
    "FDM.ROLL", "FDM.PITCH", "FDM.YAW", "FDM.MWA1_SPEED", "FDM.MWA2_SPEED", "ACE.MODE", "EPS.BATT.VOLTAGE",
    "EPS.BATT.SOC", "EPS.BUS.VOLTAGE", "FDM.ECLIPSE", "FDM.LON", "FDM.LAT", "FDM.ALT"]);
  const att = plot("plot-att", "Attitude (roll, pitch, yaw)", ["FDM.ROLL", "FDM.PITCH", "FDM.YAW"]);
  const orb = plot("plot-orbit", "Orbit elements", ["FDM.LON", "FDM.INC", "FDM.ECC", "FDM.SMA"]);
  const pwr = plot("plot-eps", "Power", ["EPS.BATT.VOLTAGE", "EPS.BATT.SOC", "EPS.BUS.VOLTAGE"]);
  const ops = layout(objs, k("desk", "ops"), "Operations desk", dl, [
    [view("commander"), 0, 0, 50, 27], [main, 50, 0, 46, 41], [view("attitude"), 96, 0, 62, 27],
    [view("tcstack"), 0, 27, 50, 27], [FAULTS, 96, 27, 62, 26],
    [att, 50, 41, 46, 39], [view("log"), 0, 54, 50, 26],
    [view("sensor"), 96, 53, 31, 27], [view("groundtrack"), 127, 53, 31, 27]]);
  const fd = layout(objs, k("desk", "fd"), "Flight dynamics desk", dl, [
    [view("orbit"), 0, 0, 52, 40], [view("groundtrack"), 52, 0, 58, 40], [view("manoeuvre"), 110, 0, 48, 40],
    [orb, 0, 40, 78, 40], [view("sensor"), 78, 40, 40, 40], [pwr, 118, 40, 40, 40]]);
  const ins = layout(objs, k("desk", "instructor"), "Instructor desk", dl, [
    [view("commander"), 0, 0, 55, 40], [view("events"), 55, 0, 55, 40], [view("anomalies"), 110, 0, 48, 40],
    [view("log"), 0, 40, 78, 40], [FAULTS, 78, 40, 80, 40]]);
  // A fleet (docs/fleet.md): the overview to choose a spacecraft from, the whole fleet in orbit
  // and on the map, and the commander for the selected one.
  const fleet = layout(objs, k("desk", "fleet"), "Fleet desk", dl, [
    [view("fleet"), 0, 0, 80, 40], [view("orbit"), 80, 0, 78, 40],
    [view("groundtrack"), 0, 40, 80, 40], [view("commander"), 80, 40, 78, 40]]);
  // Every ARTSS view at once: an overview for a wall screen, and the console's load test.
  const kinds = ["commander", "tcstack", "log", "events", "anomalies", "sensor", "attitude", "orbit", "groundtrack", "manoeuvre"];
  const all = layout(objs, k("desk", "all"), "All views", dl, kinds.map((kind, i) => [view(kind), (i % 5) * 31.6 | 0, i < 5 ? 0 : 40, 31, 40]));
  return [objs.folder(k("desks"), "Desks", [ops, fd, ins, fleet, all], root)];
}
