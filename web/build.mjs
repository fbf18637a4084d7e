// Bundles the console page into dist/ with esbuild: one script, one stylesheet, the page.
import * as esbuild from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";

const here = new URL(".", import.meta.url).pathname;
mkdirSync(here + "dist", { recursive: true });
await esbuild.build({
  entryPoints: [here + "src/main.js"],
  bundle: true,
  minify: true,
  sourcemap: true,
  format: "esm",
  target: ["chrome110"],
  outfile: here + "dist/app.js",
  loader: { ".json": "json" },
  logLevel: "warning",
});
copyFileSync(here + "index.html", here + "dist/index.html");
copyFileSync(here + "node_modules/uplot/dist/uPlot.min.css", here + "dist/uplot.css");
