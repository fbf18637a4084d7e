// Writes dist/LICENSES.txt: the licence of every npm package bundled into the console page (the
// "dependencies" of package.json, whatever they are), with its name, version and full licence
// text, so that the installed page carries the notices its libraries ask for.
import { readFileSync, readdirSync, writeFileSync } from "node:fs";

const here = new URL(".", import.meta.url).pathname;
const own = JSON.parse(readFileSync(here + "package.json", "utf8"));
let out =
  "Third-party software bundled into the ARTSS console page (app.js and the files beside it).\n" +
  "ARTSS itself: Apache-2.0 (see /usr/share/doc/artss/copyright or the sources' LICENSE).\n";
for (const name of Object.keys(own.dependencies || {}).sort()) {
  const dir = here + "node_modules/" + name + "/";
  const pkg = JSON.parse(readFileSync(dir + "package.json", "utf8"));
  const file = readdirSync(dir).find((f) => /^(licen[cs]e|copying)(\.(md|txt))?$/i.test(f));
  if (file === undefined)
    throw new Error(`${name}: no LICENSE file in ${dir}: cannot ship it without its notice`);
  out += `\n${"=".repeat(78)}\n${pkg.name} ${pkg.version} (${pkg.license})\n${"=".repeat(78)}\n\n`;
  out += readFileSync(dir + file, "utf8").trim() + "\n";
}
writeFileSync(here + "dist/LICENSES.txt", out);
