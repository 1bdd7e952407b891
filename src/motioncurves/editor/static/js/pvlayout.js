// The 3-D preview's place in the page, known before three.js loads: boot.js lays it out from the
// first frame when the page will show it (the graph keeps its size when the preview arrives),
// and preview.js (three.js) keeps it the same.

export const PREF_KEY = "motioncurves-editor-preview";

// The preview's width (CSS px) in the wide layout: the user's width, else 46 % of what the side
// panels leave, within [240, the editor's width less the panels and 260 px for the graph]. The
// editor's width, not the window's: in a notebook it is the output's (narrow.css lays out the
// narrower editors without it).
export function previewWidth(w) {
  const width = document.body.clientWidth || window.innerWidth;
  const max = Math.max(280, width - 256 - 284 - 260);
  return Math.round(Math.min(Math.max(w || Math.round((width - 256 - 284) * 0.46), 240), max));
}

// Whether the page shows the preview: the URL's choice for this load, else the user's choice for
// this file, else whenever the clip drives something (scene: /scene.json's description).
export function previewShown(forced, path, scene) {
  if (forced !== null && forced !== undefined) return forced;
  try {
    const v = localStorage.getItem(`${PREF_KEY}:${path || ""}`);
    if (v !== null) return !!JSON.parse(v);
  } catch { /* private mode */ }
  return !!(scene && scene.objects && scene.objects.length > 0);
}

// The preview's space as the wide layout has it: the grid area, its width, the section shown.
export function layOutPreview(host, on, width) {
  host.hidden = !on;
  const app = document.getElementById("app");
  app.classList.toggle("with-preview", on);
  if (on) app.style.setProperty("--preview-w", `${width}px`);
}
