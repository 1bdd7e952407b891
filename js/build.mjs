// Builds the JavaScript shipped as package data: `npm ci && npm run build` (pinned esbuild and
// three.js from package-lock.json). Each entry is bundled into one ES module; the licenses of
// what a bundle contains are copied beside it. tests/test_js_bundle.py rebuilds into a scratch
// folder and checks that the committed files are byte-for-byte what this script makes.
//
// To add a bundle, add an entry below.
//
// The notebook widget's module (js/widget.js, anywidget loads one ES module) carries the editor's
// page as text: "widget:frame" is the page's modules bundled from js/widget-frame.js (three.js
// from node_modules, as js/three.js bundles it for the server's page), "widget:page" the body of
// static/index.html and the style sheets it links.
//
// The server's page (static/index.html) loads static/js/early.js (a classic script: its first
// requests) and one module, vendor/page.bundle.js (static/js/main.js and what it imports): one file
// to fetch and compile instead of some fifteen.

import { build } from "esbuild";
import { copyFile, mkdir, readFile, writeFile } from "node:fs/promises";
import { dirname, join, resolve } from "node:path";

const STATIC = "src/motioncurves/editor/static";
const three = JSON.parse(await readFile("node_modules/three/package.json", "utf8"));

const COMMON = { bundle: true, format: "esm", target: "es2020", minify: true, legalComments: "none", write: false,
  logLevel: "warning" };

// the page's import of the vendored three.js bundle, bundled from its source entry instead
const threeFromSource = {
  name: "three-from-source",
  setup(b) { b.onResolve({ filter: /vendor\/three\.bundle\.js$/ }, () => ({ path: resolve("js/three.js") })); },
};

const widgetPage = {
  name: "widget-page",
  setup(b) {
    b.onResolve({ filter: /^widget:/ }, (a) => ({ path: a.path, namespace: "widget" }));
    b.onLoad({ filter: /.*/, namespace: "widget" }, async (a) => {
      if (a.path === "widget:frame") {
        const r = await build({ ...COMMON, entryPoints: ["js/widget-frame.js"], plugins: [threeFromSource] });
        return { contents: r.outputFiles[0].text, loader: "text" };
      }
      const html = await readFile(`${STATIC}/index.html`, "utf8");
      const body = html.slice(html.indexOf("<body>") + 6, html.indexOf("</body>")).trim();
      const sheets = [...html.matchAll(/<link rel="stylesheet" href="\/static\/([^"]+)">/g)].map((m) => m[1]);
      const css = (await Promise.all(sheets.map((f) => readFile(`${STATIC}/${f}`, "utf8")))).join("\n");
      return { contents: `export const BODY = ${JSON.stringify(body)};\nexport const CSS = ${JSON.stringify(css)};\n`,
        loader: "js" };
    });
  },
};

// The server's page in one module: its 3-D preview (preview.js and three.js) stays out of it, loaded
// from static/js once the page has drawn, as before (the import's path is the bundle's way there).
// The modules preview.js imports are then instances of their own, beside the bundle's copies
// (model.js, pvlayout.js): they must keep no state the page's modules would need to share.
const previewApart = {
  name: "preview-apart",
  setup(b) {
    b.onResolve({ filter: /^\.\/preview\.js$/ }, (a) => (a.kind === "dynamic-import"
      ? { path: "../js/preview.js", external: true } : undefined));
  },
};

export const ENTRIES = [
  {
    entry: `${STATIC}/js/main.js`,
    out: `${STATIC}/vendor/page.bundle.js`,
    banner: "// The motioncurves editor server's page: static/js/main.js and the modules it imports (the 3-D\n"
      + "// preview, static/js/preview.js, is loaded apart), bundled by js/build.mjs (npm run build): do not edit.",
    plugins: [previewApart],
    licenses: [],
  },
  {
    entry: "js/three.js",
    out: `${STATIC}/vendor/three.bundle.js`,
    banner: `// three.js ${three.version} (MIT License, see three.LICENSE beside this file) with GLTFLoader and\n`
      + "// OrbitControls, bundled by js/build.mjs (npm run build): do not edit.",
    licenses: [["node_modules/three/LICENSE", `${STATIC}/vendor/three.LICENSE`]],
  },
  {
    entry: "js/widget.js",
    out: `${STATIC}/vendor/widget.bundle.js`,
    banner: "// The motioncurves editor as a notebook widget (anywidget): the editor's page (static/js, index.html,\n"
      + `// the style sheets) with three.js ${three.version} (MIT License, see three.LICENSE beside this file), bundled\n`
      + "// by js/build.mjs (npm run build): do not edit.",
    plugins: [widgetPage],
    licenses: [["node_modules/three/LICENSE", `${STATIC}/vendor/three.LICENSE`]],
  },
];

const outRoot = process.argv.includes("--out") ? process.argv[process.argv.indexOf("--out") + 1] : ".";

for (const e of ENTRIES) {
  const out = join(outRoot, e.out);
  await mkdir(dirname(out), { recursive: true });
  const result = await build({ ...COMMON, entryPoints: [e.entry], banner: { js: e.banner }, plugins: e.plugins || [] });
  await writeFile(out, result.outputFiles[0].contents);
  for (const [src, dst] of e.licenses) {
    await mkdir(dirname(join(outRoot, dst)), { recursive: true });
    await copyFile(src, join(outRoot, dst));
  }
  console.log(`built ${out} (${(result.outputFiles[0].contents.length / 1024).toFixed(0)} KiB)`);
}
