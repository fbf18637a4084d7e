// The WebSocket to artss: requests with ids, replies matched to them, reconnection after a drop
// (and saying so), and the one subscription of values that every window shares.
export class Conn {
  constructor(onStatus) {
    this.onStatus = onStatus;
    this.handlers = {};
    this.pending = new Map();
    this.nextId = 1;
    this.ws = null;
    this.names = [];       // the subscription, in the order the server sends values
    this.values = new Map(); // name -> {eng, raw, valid, lim, forced} (latest)
    this.meta = new Map();   // name -> {unit, tm, known, lim}
    this.closedByUs = false;
    this.everOpen = false;
  }
  on(type, fn) { (this.handlers[type] ||= []).push(fn); }
  emit(type, msg) { for (const fn of this.handlers[type] || []) fn(msg); }
  open() {
    const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws";
    const ws = new WebSocket(url, "artss");
    this.ws = ws;
    ws.onopen = () => {
      this.everOpen = true;
      this.onStatus("ok", "connected");
      if (this.names.length) ws.send("sub " + this.names.join(" "));
    };
    ws.onmessage = (ev) => this.receive(JSON.parse(ev.data));
    ws.onclose = () => {
      for (const [, p] of this.pending) p.reject(new Error("connection lost"));
      this.pending.clear();
      if (this.closedByUs) return;
      this.onStatus("bad", "connection lost - reconnecting");
      this.emit("lost", {});
      setTimeout(() => this.open(), 1000);
    };
  }
  close() { this.closedByUs = true; if (this.ws) this.ws.close(); }
  receive(m) {
    if ((m.t === "reply" || m.t === "check") && this.pending.has(m.id)) {
      this.pending.get(m.id).resolve(m);
      this.pending.delete(m.id);
      return;
    }
    if (m.t === "sub") for (const it of m.items) this.meta.set(it.name, it);
    if (m.t === "live") {
      m.v.forEach((v, i) => {
        const n = this.names[i];
        if (n === undefined) return;
        this.values.set(n, v === null ? null
          : { eng: v[0], raw: v[1], valid: !!v[2], lim: v[3], forced: !!v[4] });
      });
    }
    this.emit(m.t, m);
  }
  request(kind, line) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      if (!this.ws || this.ws.readyState !== WebSocket.OPEN) { reject(new Error("not connected")); return; }
      this.pending.set(id, { resolve, reject });
      this.ws.send(`${kind} ${id} ${line}`);
    });
  }
  check(line) { return this.request("check", line); }
  cmd(line) { return this.request("cmd", line); }
  send(text) { if (this.ws && this.ws.readyState === WebSocket.OPEN) this.ws.send(text); }
  subscribe(names) {
    const uniq = [...new Set(names)].filter((n) => /^[A-Z0-9_.]+$/.test(n)).slice(0, 256);
    if (uniq.join(" ") === this.names.join(" ")) return;
    this.names = uniq;
    this.send("sub " + uniq.join(" "));
  }
  value(name) { return this.values.get(name); }
  num(name) { const v = this.values.get(name); return v ? v.eng : NaN; }
}
