// Windows on the desk: each is a titled, draggable, resizable box; several can be open at once
// and each works on its own. Positions are part of the user's saved layout.
let z = 10;
export function makeWindow(desk, kind, title, geom, onClose, onMove) {
  const w = document.createElement("section");
  w.className = "win";
  w.dataset.testid = "win-" + kind;
  w.setAttribute("data-testid", "win-" + kind);
  Object.assign(w.style, { left: geom.x + "px", top: geom.y + "px", width: geom.w + "px",
    height: geom.h + "px", zIndex: String(++z) });
  const bar = document.createElement("div");
  bar.className = "title";
  bar.innerHTML = `<span class="name"></span><button class="close" title="close">x</button>`;
  bar.querySelector(".name").textContent = title;
  const body = document.createElement("div");
  body.className = "body";
  w.append(bar, body);
  desk.append(w);
  bar.querySelector(".close").onclick = () => { w.remove(); onClose(); };
  w.addEventListener("mousedown", () => { w.style.zIndex = String(++z); });
  bar.addEventListener("mousedown", (e) => {
    if (e.target.tagName === "BUTTON") return;
    const sx = e.clientX - w.offsetLeft, sy = e.clientY - w.offsetTop;
    const move = (ev) => { w.style.left = Math.max(0, ev.clientX - sx) + "px"; w.style.top = Math.max(0, ev.clientY - sy) + "px"; };
    const up = () => { removeEventListener("mousemove", move); removeEventListener("mouseup", up); onMove(geomOf(w)); };
    addEventListener("mousemove", move);
    addEventListener("mouseup", up);
  });
  new ResizeObserver(() => onMove(geomOf(w))).observe(w);
  return { el: w, body };
}
export function geomOf(w) {
  return { x: w.offsetLeft, y: w.offsetTop, w: w.offsetWidth, h: w.offsetHeight };
}
