// Persistence of what users make in Open MCT (My Items: layouts, plots, tables, folders) on the
// simulator, per user ("objs", "obj-put"), never in the browser's storage; and the desk the
// instructor published, shown to everyone as a read-only root ("objs published").
export const PUB_NS = "artss-pub";

// Published objects name each other in the instructor's own namespace (""); here they live in
// PUB_NS, so every identifier inside them is moved there.
function rehome(value) {
  if (Array.isArray(value)) return value.map(rehome);
  if (value && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = rehome(v);
    if (typeof out.key === "string" && out.namespace === "") out.namespace = PUB_NS;
    return out;
  }
  return value;
}

export async function loadStores(conn) {
  const parse = (objs) => new Map(Object.entries(objs).map(([k, text]) => {
    try { return [k, JSON.parse(text)]; } catch { return [k, null]; }
  }).filter(([, o]) => o));
  const [mine, pub] = await Promise.all([conn.request("objs"), conn.request("objs", "published")]);
  return { mine: parse(mine.objs), published: new Map([...parse(pub.objs)].map(([k, o]) => [k, rehome(o)])) };
}

export function userProvider(conn, mine) {
  const put = async (o) => {
    const text = JSON.stringify(o);
    mine.set(o.identifier.key, JSON.parse(text));
    await conn.request("obj-put", `${o.identifier.key} ${text}`);
    return true;
  };
  return {
    get: (identifier) => Promise.resolve(mine.has(identifier.key) ? structuredClone(mine.get(identifier.key)) : undefined),
    create: put,
    update: put,
    isReadOnly: () => false,
  };
}

export function publishedProvider(published) {
  return {
    get: (identifier) => Promise.resolve(published.has(identifier.key) ? structuredClone(published.get(identifier.key)) : undefined),
    isReadOnly: () => true,
  };
}
