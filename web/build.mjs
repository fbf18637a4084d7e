// Builds the console into dist/: the login page, our bundle (esbuild: the ARTSS plugin for
// Open MCT and its views), and Open MCT's own prebuilt dist/ (script, theme, fonts, images,
// workers) under dist/openmct/, so the page needs nothing from any other server. Every text
// file also gets a gzip copy (NAME.gz) that artss sends to browsers that accept it.
import * as esbuild from "esbuild";
import { copyFileSync, cpSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { gzipSync } from "node:zlib";

const here = new URL(".", import.meta.url).pathname;
const dist = here + "dist/";
rmSync(dist, { recursive: true, force: true });
mkdirSync(dist + "openmct", { recursive: true });
await esbuild.build({
  entryPoints: [here + "src/main.js"],
  bundle: true,
  minify: true,
  sourcemap: true,
  format: "esm",
  splitting: true, // the login page loads app.js only; the console (console.js) after the login
  entryNames: "app",
  chunkNames: "[name]-[hash]",
  target: ["chrome110"],
  outdir: dist,
  loader: { ".json": "json" },
  logLevel: "warning",
});
copyFileSync(here + "index.html", dist + "index.html");

// Open MCT: what it loads at run time (no source maps: 17 MiB nobody on a console needs).
const omct = here + "node_modules/openmct/dist/";
for (const f of readdirSync(omct)) {
  if (f.endsWith(".map") || f === "types" || f === "imagery") continue;
  cpSync(omct + f, dist + "openmct/" + f, { recursive: true });
}
copyFileSync(here + "node_modules/openmct/LICENSE.md", dist + "openmct/LICENSE.md");

const TEXT = /\.(html|js|css|json|svg|map|txt|md|ttf|woff)$/;
const gzipTree = (dir) => {
  for (const f of readdirSync(dir)) {
    const p = dir + f;
    if (statSync(p).isDirectory()) gzipTree(p + "/");
    else if (TEXT.test(f)) writeFileSync(p + ".gz", gzipSync(readFileSync(p), { level: 9 }));
  }
};
gzipTree(dist);
