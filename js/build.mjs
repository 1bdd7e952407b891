// Builds the JavaScript shipped as package data: `npm ci && npm run build` (pinned esbuild and
// three.js from package-lock.json). Each entry is bundled into one ES module; the licenses of
// what a bundle contains are copied beside it. tests/test_js_bundle.py rebuilds into a scratch
// folder and checks that the committed files are byte-for-byte what this script makes.
//
// To add a bundle (e.g. the notebook widget's single module, issue 19), add an entry below.

import { build } from "esbuild";
import { copyFile, mkdir, readFile, writeFile } from "node:fs/promises";
import { dirname, join } from "node:path";

const STATIC = "src/motioncurves/editor/static";
const three = JSON.parse(await readFile("node_modules/three/package.json", "utf8"));

export const ENTRIES = [
  {
    entry: "js/three.js",
    out: `${STATIC}/vendor/three.bundle.js`,
    banner: `// three.js ${three.version} (MIT License, see three.LICENSE beside this file) with GLTFLoader and\n`
      + "// OrbitControls, bundled by js/build.mjs (npm run build): do not edit.",
    licenses: [["node_modules/three/LICENSE", `${STATIC}/vendor/three.LICENSE`]],
  },
];

const outRoot = process.argv.includes("--out") ? process.argv[process.argv.indexOf("--out") + 1] : ".";

for (const e of ENTRIES) {
  const out = join(outRoot, e.out);
  await mkdir(dirname(out), { recursive: true });
  const result = await build({
    entryPoints: [e.entry],
    bundle: true,
    format: "esm",
    target: "es2020",
    minify: true,
    legalComments: "none",
    banner: { js: e.banner },
    write: false,
    logLevel: "warning",
  });
  await writeFile(out, result.outputFiles[0].contents);
  for (const [src, dst] of e.licenses) {
    await mkdir(dirname(join(outRoot, dst)), { recursive: true });
    await copyFile(src, join(outRoot, dst));
  }
  console.log(`built ${out} (${(result.outputFiles[0].contents.length / 1024).toFixed(0)} KiB)`);
}
