// The ARTSS views as Open MCT view providers: each ARTSS view object (type artss.view.KIND) is
// shown by the view module of that kind. A view says which pool entries it needs (names()), is
// given every live update (update) and new log entries (events), and is destroyed when Open MCT
// navigates away. Their names join the shared subscription only while they are shown.
import { VIEW_KINDS } from "./objects.js";
import { commander } from "../commander.js";
import { logview } from "../log.js";
import { sensorView } from "../sensor.js";
import { attitude3d, orbit3d } from "../view3d.js";
import { groundTrack } from "../groundtrack.js";
import { tcStack } from "../tcstack.js";
import { eventPanel } from "../evpanel.js";
import { anomalyPanel } from "../anompanel.js";
import { stationKeeping } from "../manoeuvre.js";
import { fleetOverview } from "../fleet.js";

const MAKERS = {
  commander, log: logview, sensor: sensorView, attitude: attitude3d, orbit: orbit3d,
  groundtrack: (ctx, body) => groundTrack(ctx, body), tcstack: tcStack, events: eventPanel,
  anomalies: anomalyPanel, manoeuvre: stationKeeping, fleet: fleetOverview,
};
const ICONS = { commander: "icon-terminal", log: "icon-list-view", tcstack: "icon-list-view", events: "icon-timeline",
  anomalies: "icon-alert-triangle", groundtrack: "icon-image", orbit: "icon-object", attitude: "icon-object",
  sensor: "icon-image", manoeuvre: "icon-plot-resource", fleet: "icon-list-view" };

export function installViews(openmct, ctx) {
  for (const [kind, title] of Object.entries(VIEW_KINDS)) {
    openmct.types.addType("artss.view." + kind, { name: "ARTSS " + title, description: `The ARTSS ${title} view`, cssClass: ICONS[kind] || "icon-object", creatable: false });
    openmct.objectViews.addProvider({
      key: "artss.view." + kind,
      name: title,
      cssClass: ICONS[kind] || "icon-object",
      canView: (o) => o.type === "artss.view." + kind,
      view: () => {
        let impl = null, body = null, names = [], ro = null;
        return {
          show(element) {
            body = document.createElement("div");
            body.className = "artss-view artss-" + kind;
            body.setAttribute("data-testid", "view-" + kind);
            element.append(body);
            impl = MAKERS[kind](ctx, body, {});
            names = impl.names();
            ctx.watch.add(names);
            ctx.views.add(impl);
            if (impl.resize) { ro = new ResizeObserver(() => impl.resize()); ro.observe(body); }
            if (ctx.lastLive) impl.update(ctx.lastLive);
          },
          destroy() {
            if (ro) ro.disconnect();
            if (!impl) return;
            ctx.views.delete(impl);
            ctx.watch.remove(names);
            impl.destroy();
            body.remove();
          },
        };
      },
      priority: () => openmct.priority.HIGH,
    });
  }
}
