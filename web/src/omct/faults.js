// Alarms through Open MCT's fault management: a TM parameter outside its limits (from the TM
// database, evaluated by the simulator) and a spacecraft event of severity warning or error
// raise a fault; the operator acknowledges or shelves it in the Fault Management view. A limit
// alarm clears itself when the value is back inside (kept in the list until acknowledged, as
// a latched alarm). The count of unacknowledged alarms is always in the status bar.
const SEV = { 1: "WARNING", 2: "CRITICAL" };
// Log sources that are not the spacecraft's: the console, the control language, the kernel,
// recordings and event files; and the simulator's own limit checker, whose violations are
// already alarms of their parameters.
const NOT_SPACECRAFT = new Set(["console", "ctl", "kernel", "rec", "event", "limits"]);

export function faultSystem(openmct, ctx) {
  const { conn, objs, watch } = ctx;
  const faults = new Map(); // id -> fault
  const listeners = new Set();
  let seq = 0;
  const limited = [...objs.points.values()].filter((p) => p.tm && (p.soft || p.hard)).map((p) => p.name);
  watch.add(limited); // always watched: alarms do not depend on what is displayed

  const indicator = openmct.indicators.simpleIndicator();
  indicator.iconClass("icon-bell");
  indicator.description("ARTSS alarms: unacknowledged / active (open Fault Management to acknowledge or shelve)");
  openmct.indicators.add(indicator);
  const refreshCount = () => {
    const list = [...faults.values()].filter((f) => !f.shelved);
    const unack = list.filter((f) => !f.acknowledged).length, active = list.filter((f) => f.active).length;
    const crit = list.some((f) => !f.acknowledged && f.severity === "CRITICAL");
    indicator.text(`Alarms ${unack} unack / ${active} active`);
    indicator.statusClass(crit ? "s-status-error" : unack ? "s-status-warning" : "s-status-on");
    ctx.alarmCount = { unack, active };
    document.body.dataset.alarmsUnack = String(unack);
  };
  const notify = (fault, type = "global-alarm-status") => {
    refreshCount();
    for (const fn of listeners) fn({ fault, type });
  };
  const raise = (idKey, props, value) => {
    let f = faults.get(idKey);
    const now = new Date(ctx.clock.currentValue()).toISOString();
    if (f && (f.active || !f.acknowledged) && f.severity === props.severity) {
      f.currentValueInfo = { value, rangeCondition: props.range, monitoringResult: props.severity };
      if (!f.active) { f.active = true; notify(f, "alarms"); }
      return;
    }
    f = { id: idKey, namespace: `${ctx.objs.sc}`, seqNum: ++seq, acknowledged: false, shelved: false, active: true,
      triggerTime: now, triggerValueInfo: { value, rangeCondition: props.range, monitoringResult: props.severity },
      currentValueInfo: { value, rangeCondition: props.range, monitoringResult: props.severity }, ...props };
    faults.set(idKey, f);
    notify(f);
  };
  conn.on("live", (m) => {
    const now = Date.now();
    for (const f of faults.values()) if (f.shelved && f.shelvedUntil && f.shelvedUntil < now) { f.shelved = false; notify(f); }
    for (const name of limited) {
      const v = conn.value(name), p = objs.point(name), qn = conn.q(name);
      if (!v || !m.names.includes(qn)) continue;
      // Keyed and named by spacecraft in a fleet: an alarm says whose it is.
      const key = "lim:" + qn, who = ctx.sc ? ctx.sc + " " : "";
      if (v.valid && v.lim > 0) {
        const l = v.lim === 2 ? p.hard : p.soft;
        raise(key, { name: `${who}${p.tm} ${v.eng < l[0] ? "low" : "high"}`, severity: SEV[v.lim],
          shortDescription: `${qn} = ${v.eng.toPrecision(6)} ${p.unit} outside ${v.lim === 2 ? "hard" : "soft"} limits [${l[0]}, ${l[1]}]`,
          range: `[${l[0]}, ${l[1]}]` }, v.eng);
      } else {
        const f = faults.get(key);
        if (f && f.active) {
          f.active = false;
          f.currentValueInfo = { value: v.eng, rangeCondition: "in limits", monitoringResult: "OK" };
          if (f.acknowledged) faults.delete(key);
          notify(f);
        }
      }
    }
    for (const e of m.ev) {
      if ((e.sev !== "warning" && e.sev !== "error") || NOT_SPACECRAFT.has(e.src)) continue;
      // In a fleet a model's or TM/TC service's line starts with its spacecraft ("C3: anomaly
      // ..."): the alarm is named by it, as limit alarms are.
      const m2 = ctx.fleet && ctx.fleet.length ? e.text.match(/^([A-Za-z0-9_-]+): (.*)$/s) : null;
      const who = m2 && ctx.fleet.some((f) => f.name === m2[1]) ? m2[1] + " " : "", text = who ? m2[2] : e.text;
      raise(`ev:${e.seq}`, { name: `${who}${e.src}: ${text.slice(0, 60)}`, severity: e.sev === "error" ? "CRITICAL" : "WARNING",
        shortDescription: e.text, range: "event" }, e.sim_s);
      faults.get(`ev:${e.seq}`).active = false; // an event is a moment: it only waits to be acknowledged
    }
  });
  refreshCount();
  openmct.faults.addProvider({
    supportsRequest: () => true,
    supportsSubscribe: () => true,
    request: () => Promise.resolve([...faults.values()].map((fault) => ({ fault, type: "alarms" }))),
    // The Fault Management view fills its list when told of a change, so a new view is told
    // at once: it shows the alarms raised before it opened.
    subscribe: (o, cb) => {
      listeners.add(cb);
      setTimeout(() => cb({ fault: null, type: "global-alarm-status" }), 0);
      return () => listeners.delete(cb);
    },
    acknowledgeFault(fault, { comment = "" } = {}) {
      const f = faults.get(fault.id);
      if (!f) return Promise.resolve();
      f.acknowledged = true;
      ctx.note(`alarm acknowledged: ${f.name}${comment ? " (" + comment + ")" : ""}`);
      if (!f.active) faults.delete(f.id);
      notify(f);
      return Promise.resolve(true);
    },
    shelveFault(fault, { shelved = true, comment = "", shelveDuration } = {}) {
      const f = faults.get(fault.id);
      if (!f) return Promise.resolve();
      f.shelved = shelved;
      f.shelvedUntil = shelved && shelveDuration ? Date.now() + shelveDuration : null;
      ctx.note(`alarm ${shelved ? "shelved" : "unshelved"}: ${f.name}${comment ? " (" + comment + ")" : ""}`);
      notify(f);
      return Promise.resolve(true);
    },
  });
  // A new spacecraft selection: the other spacecraft's limit alarms are no longer evaluated here
  // (the fleet overview counts every spacecraft's); they stay listed until acknowledged.
  const unwatch = (prefix) => {
    for (const f of [...faults.values()]) {
      if (!f.id.startsWith("lim:") || f.id.startsWith("lim:" + prefix) || !f.active) continue;
      f.active = false;
      f.currentValueInfo = { value: f.currentValueInfo.value, rangeCondition: "not watched: another spacecraft is selected", monitoringResult: "UNKNOWN" };
      if (f.acknowledged) faults.delete(f.id);
      notify(f);
    }
  };
  return { faults, refreshCount, unwatch };
}
