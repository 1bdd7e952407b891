// Entry of the editor's three.js bundle (static/vendor/three.bundle.js): three.js core and the
// add-ons the 3-D preview uses. The page imports it as one ES module.
export * from "three";
export { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
export { OrbitControls } from "three/addons/controls/OrbitControls.js";
