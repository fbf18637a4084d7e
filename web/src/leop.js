// The LEOP phase at a glance: which step of the launch and early orbit phase the selected
// spacecraft is in (injection, precession, AKM burn, post-burn, dual-spin turn, deployment,
// station acquisition, on station), with the telemetry it is judged from, in the ARTSS bar. The rules are display data (leop.json) over
// telemetry the simulator publishes; modes show by their TM database state names, so a
// transfer-orbit mode added to the TM database shows by its name without a change here.
import rules from "./leop.json";
import { matches, phaseOf, ruleNames } from "./leop_rules.js";
import { stationBox } from "./manoeuvre.js";

// The state name of pool entry NAME's current value (its TM parameter's states), else null.
function stateName(ctx, name, eng) {
  const p = ctx.objs.point(name);
  const st = p && p.states && p.states.find(([raw]) => raw === Math.round(eng));
  return st ? st[1] : null;
}

// The value of NAME as a condition sees it: {eng, state} while valid, else null.
function reading(ctx, name) {
  const v = ctx.conn.value(name);
  if (!v || !v.valid || !isFinite(v.eng)) return null;
  return { eng: v.eng, state: stateName(ctx, name, v.eng) };
}

const reader = (ctx) => (name) => reading(ctx, name);

// The pool entries the rules read, of those the spacecraft has.
export function phaseNames(ctx) {
  return ruleNames(rules).filter((n) => ctx.objs.point(n));
}

// True: the sensor view shows the transfer-orbit sensors; null: no LEOP telemetry to judge by.
export function sensorTransfer(ctx) {
  const known = rules.sensor_transfer.filter((w) => Object.keys(w).every((n) => ctx.objs.point(n)));
  if (!known.length || !known.some((w) => Object.keys(w).some((n) => reading(ctx, n)))) return null;
  return known.some((w) => matches(reader(ctx), null, w));
}

// The phase now: {phase, step, hide} of the first rule that holds, or null.
export const currentPhase = (ctx) => phaseOf(rules, reader(ctx), stationBox(ctx));

export function facts(ctx) {
  const out = [];
  for (const f of rules.facts) {
    const r = reading(ctx, f.name);
    if (!r) continue;
    const text = f.states ? f.states[String(Math.round(r.eng))] ?? String(r.eng)
      : r.state ?? (f.digits !== undefined ? r.eng.toFixed(f.digits) : String(Math.round(r.eng)));
    out.push(`${f.label} ${text}${f.unit ? " " + f.unit : ""}`);
  }
  return out;
}

export function installPhase(ctx) {
  const names = phaseNames(ctx);
  const el = document.getElementById("st-phase");
  if (!names.length || !el) return;
  ctx.watch.add(names); // always watched, whatever is on screen
  ctx.conn.on("live", () => {
    const p = currentPhase(ctx);
    el.hidden = !p || p.hide;
    if (el.hidden) return;
    el.innerHTML = `<span class="leop-steps"></span> <b data-testid="leop-phase"></b>`;
    const steps = el.querySelector(".leop-steps");
    rules.steps.forEach((s, i) => {
      const b = document.createElement("span");
      b.className = "leop-step" + (i === p.step ? " now" : i < p.step ? " done" : "");
      b.textContent = s;
      steps.append(b);
    });
    el.querySelector("b").textContent = p.phase;
    el.title = facts(ctx).join("\n");
    el.dataset.step = String(p.step);
  });
}
