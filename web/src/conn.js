// The WebSocket to artss: requests with ids and their answers, the one subscription of pool
// values that every display shares, and reconnection with backoff that says why it was needed.
//
// Subscriptions carry an id ("sub ID NAME..."); every live update names the id it was made for,
// and is read against that subscription's names, kept until a newer one has been answered. An
// update already on its way when the list changes is therefore never read against the new
// names (the defect of the first console, where one update in fifty showed a wrong value).
//
// In a fleet every name goes to the server with its spacecraft ("C2:FDM.ROLL"): a name without
// one is the selected spacecraft's (prefix), so the views ask for FDM.ROLL and read the
// spacecraft the console shows; a new selection is a new subscription, and values are kept
// under their qualified names, so none is ever read as another spacecraft's.
//
// The views of the whole fleet (3D orbit, ground track, fleet overview) read the fleet feed
// instead (`feed ID`, src/console/con_feed.c): one message a second with every spacecraft's
// position, modes and state, whatever the size of the fleet; the newest is kept in `feed`.
const BACKOFF_MS = [500, 1000, 2000, 4000, 8000, 15000];

export class Conn {
  constructor(onStatus) {
    this.onStatus = onStatus;
    this.handlers = {};
    this.pending = new Map();
    this.nextId = 1;
    this.ws = null;
    this.names = [];          // the newest subscription, qualified
    this.asked = [];          // the names the displays asked for, as they gave them
    this.prefix = "";         // "C2:" in a fleet: the selected spacecraft of names without one
    this.subSeq = 0;
    // id -> names, for updates of subscriptions not yet superseded; 0 is the empty list a new
    // connection has until its first "sub" arrives.
    this.subs = new Map([[0, []]]);
    this.values = new Map();  // name -> {eng, raw, valid, lim, forced} (latest)
    this.feed = null;         // the newest fleet feed (feedMembers), null before the first
    this.wantFeed = false;
    this.closedByUs = false;
    this.attempt = 0;
    this.stats = { live: 0, unmatched: 0, dropped: 0, reconnects: 0, lastReason: "" };
  }
  on(type, fn) { (this.handlers[type] ||= []).push(fn); }
  off(type, fn) { this.handlers[type] = (this.handlers[type] || []).filter((f) => f !== fn); }
  emit(type, msg) { for (const fn of this.handlers[type] || []) fn(msg); }
  open() {
    const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws";
    const ws = new WebSocket(url, "artss");
    this.ws = ws;
    ws.onopen = () => {
      this.attempt = 0;
      this.onStatus("ok", "connected");
      this.emit("open", {});
      if (this.names.length) this.sendSub();
      if (this.wantFeed) this.request("feed").catch(() => {});
    };
    ws.onmessage = (ev) => this.receive(JSON.parse(ev.data));
    ws.onclose = (ev) => {
      for (const [, p] of this.pending) p.reject(new Error("connection lost"));
      this.pending.clear();
      if (this.closedByUs || this.ws !== ws) return;
      // The reason: what the server or the browser gave, else what a closed socket usually means.
      const reason = ev.reason || (ev.code === 1006 ? "the simulator stopped or the network dropped"
        : `closed (code ${ev.code})`);
      const wait = BACKOFF_MS[Math.min(this.attempt, BACKOFF_MS.length - 1)];
      this.attempt++;
      this.stats.reconnects++;
      this.stats.lastReason = reason;
      this.onStatus("bad", `connection lost: ${reason}; retrying in ${(wait / 1000).toFixed(1)} s`);
      this.emit("lost", { reason });
      this.timer = setTimeout(() => this.open(), wait);
    };
  }
  close() { this.closedByUs = true; clearTimeout(this.timer); if (this.ws) this.ws.close(); }
  receive(m) {
    if (m.t !== "live" && m.id && this.pending.has(m.id)) {
      const p = this.pending.get(m.id);
      this.pending.delete(m.id);
      if (m.ok === false && m.t !== "reply" && m.t !== "check") p.reject(new Error(m.error));
      else p.resolve(m);
      return;
    }
    if (m.t === "sub") {
      // The server has the new list: older ones can no longer arrive after this message.
      for (const k of this.subs.keys()) if (k > 0 && k < m.sub) this.subs.delete(k);
    }
    if (m.t === "fleet") this.feed = feedMembers(m);
    if (m.t === "live") {
      this.stats.live++;
      this.stats.dropped = m.dropped;
      const names = this.subs.get(m.sub);
      if (!names) this.stats.unmatched++;
      else m.v.forEach((v, i) => {
        this.values.set(names[i], v === null ? null
          : { eng: v[0], raw: v[1], valid: !!v[2], lim: v[3], forced: !!v[4] });
      });
      m.names = names || [];
    }
    this.emit(m.t, m);
  }
  request(kind, line = "") {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      if (!this.ws || this.ws.readyState !== WebSocket.OPEN) { reject(new Error("not connected")); return; }
      this.pending.set(id, { resolve, reject });
      this.ws.send(`${kind} ${id}${line === "" ? "" : " " + line}`);
    });
  }
  // From now on (and after every reconnection) the server sends the fleet feed.
  askFeed() { this.wantFeed = true; return this.request("feed"); }
  check(line) { return this.request("check", line); }
  cmd(line) { return this.request("cmd", line); }
  send(text) { if (this.ws && this.ws.readyState === WebSocket.OPEN) this.ws.send(text); }
  sendSub() {
    this.subSeq++;
    this.subs.set(this.subSeq, this.names);
    this.send(`sub ${this.subSeq} ${this.names.join(" ")}`);
  }
  // NAME as the server reads it: with the selected spacecraft unless it names one itself.
  q(name) { return this.prefix && !name.includes(":") ? this.prefix + name : name; }
  setPrefix(prefix) {
    if (prefix === this.prefix) return;
    this.prefix = prefix;
    this.subscribe(this.asked);
  }
  subscribe(names) {
    this.asked = names;
    const uniq = [...new Set(names.map((n) => this.q(n)))]
      .filter((n) => /^([A-Za-z0-9_-]+:)?[A-Z][A-Z0-9_.]*$/.test(n)).slice(0, 256);
    if (uniq.join(" ") === this.names.join(" ")) return;
    this.names = uniq;
    this.sendSub();
  }
  value(name) { return this.values.get(this.q(name)); }
  num(name) { const v = this.values.get(this.q(name)); return v ? v.eng : NaN; }
}

// A fleet feed message as the views read it: each spacecraft's name, halted model (null when
// running), alarms, anomalies, forced entries and its values by pool name (null: none or invalid).
export function feedMembers(m) {
  const members = m.sc.map(([name, halted, alarms, anomalies, forced, ...vals]) => {
    const v = {};
    m.entries.forEach((e, i) => { v[e] = vals[i]; });
    return { name, halted, alarms, anomalies, forced, v };
  });
  return { seq: m.seq, sim_s: m.sim_s, workers: m.workers, members, byName: new Map(members.map((x) => [x.name, x])) };
}
