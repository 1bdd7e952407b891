// What the 3-D preview draws for each kind of object (motioncurves.scene.SHAPES): plain three.js
// meshes, made once per object and parented to the object's node, so they move, turn and scale
// with it. Sizes are in the scene's length unit; `unit` is a length that reads well at the
// scene's size (0.5 m objects in a metre scene, a joint's bone as long as its offset).

import * as THREE from "../vendor/three.bundle.js";

export const COLORS = {
  body: 0xb9bec9, accent: 0x4d8dff, key: 0xffae3d, camera: 0x9aa3b5, bone: 0xc9ced8, ground: 0x1d1e22,
};

function standard(color, extra = {}) {
  return new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05, ...extra });
}

// A Blender-style octahedral bone of length 1 along +Y.
function boneGeometry() {
  const w = 0.1, h = 0.1;
  const v = [0, 0, 0, -w, h, -w, w, h, -w, w, h, w, -w, h, w, 0, 1, 0];
  const idx = [0, 2, 1, 0, 3, 2, 0, 4, 3, 0, 1, 4, 5, 1, 2, 5, 2, 3, 5, 3, 4, 5, 4, 1];
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(v, 3));
  g.setIndex(idx);
  const flat = g.toNonIndexed();
  flat.computeVertexNormals();
  return flat;
}
let BONE = null;

function propeller(r, mat) {
  const g = new THREE.Group();
  const hub = new THREE.Mesh(new THREE.CylinderGeometry(r * 0.14, r * 0.14, r * 0.22, 24), mat);
  hub.rotation.x = Math.PI / 2;
  g.add(hub);
  const nose = new THREE.Mesh(new THREE.SphereGeometry(r * 0.1, 20, 12), mat);
  nose.position.z = r * 0.11;
  g.add(nose);
  for (let k = 0; k < 3; k++) {
    const blade = new THREE.Mesh(new THREE.BoxGeometry(r, r * 0.16, r * 0.03), mat);
    blade.position.x = r * 0.55;
    blade.rotation.x = 0.35;
    const arm = new THREE.Group();
    arm.rotation.z = (k * 2 * Math.PI) / 3;
    arm.add(blade);
    g.add(arm);
  }
  return g;
}

function cameraGizmo(u) {
  const g = new THREE.Group();
  const mat = standard(COLORS.camera);
  const body = new THREE.Mesh(new THREE.BoxGeometry(u * 0.35, u * 0.4, u * 0.55), mat);
  body.position.z = u * 0.3;
  g.add(body);
  const lens = new THREE.Mesh(new THREE.CylinderGeometry(u * 0.12, u * 0.15, u * 0.2, 20), mat);
  lens.rotation.x = Math.PI / 2;
  lens.position.z = -u * 0.05;
  g.add(lens);
  // the frustum: a pyramid looking down -Z, redrawn from the focal length (see setFrustum)
  const frustum = new THREE.LineSegments(new THREE.BufferGeometry(),
    new THREE.LineBasicMaterial({ color: COLORS.camera, transparent: true, opacity: 0.8 }));
  frustum.userData.frustum = true;
  g.add(frustum);
  g.userData.frustumLines = frustum;
  g.userData.unit = u;
  return g;
}

// The frustum lines of a camera gizmo for a focal length (mm) and sensor width (mm), Y up.
export function setFrustum(gizmo, focal, sensor, aspect) {
  const f = gizmo.userData.frustumLines;
  if (!f) return;
  const u = gizmo.userData.unit, d = u * 1.6;
  const w = ((sensor / 2) / focal) * d * (aspect >= 1 ? 1 : aspect);
  const h = w / aspect;
  const c = [[-w, -h], [w, -h], [w, h], [-w, h]];
  const p = [];
  for (const [x, y] of c) p.push(0, 0, 0, x, y, -d);
  for (let i = 0; i < 4; i++) { const [a, b] = c[i], [e, g] = c[(i + 1) % 4]; p.push(a, b, -d, e, g, -d); }
  p.push(-w * 0.5, h * 1.1, -d, w * 0.5, h * 1.1, -d, w * 0.5, h * 1.1, -d, 0, h * 1.5, -d, 0, h * 1.5, -d, -w * 0.5, h * 1.1, -d);
  f.geometry.dispose();
  f.geometry = new THREE.BufferGeometry();
  f.geometry.setAttribute("position", new THREE.Float32BufferAttribute(p, 3));
}

function lamp(u) {
  const g = new THREE.Group();
  const base = new THREE.Mesh(new THREE.CylinderGeometry(u * 0.22, u * 0.26, u * 0.06, 28), standard(0x3a3c44));
  base.position.y = u * 0.03;
  g.add(base);
  const post = new THREE.Mesh(new THREE.CylinderGeometry(u * 0.025, u * 0.025, u * 0.62, 10), standard(0x4a4d56));
  post.position.y = u * 0.37;
  g.add(post);
  const bulb = new THREE.Mesh(new THREE.SphereGeometry(u * 0.16, 32, 20), new THREE.MeshBasicMaterial({ color: 0x222222 }));
  bulb.position.y = u * 0.8;
  bulb.userData.bulb = true;
  g.add(bulb);
  bulb.userData.noOutline = true;
  const glow = new THREE.Sprite(new THREE.SpriteMaterial({ map: glowTexture(), color: 0xffffff, transparent: true,
    opacity: 0, depthWrite: false, blending: THREE.AdditiveBlending }));
  glow.scale.setScalar(u * 1.1);
  glow.position.y = u * 0.8;
  glow.userData.noOutline = true;
  glow.raycast = () => {};
  g.add(glow);
  g.userData.bulb = bulb;
  g.userData.glow = glow;
  return g;
}

// A static stand-in subject (a simple figure 1.8 units tall) for a camera to look at.
function figure(u) {
  const g = new THREE.Group();
  const mat = standard(0x7d8493);
  const body = new THREE.Mesh(new THREE.CapsuleGeometry(u * 0.22, u * 0.8, 6, 16), mat);
  body.position.y = u * 0.95;
  g.add(body);
  const head = new THREE.Mesh(new THREE.SphereGeometry(u * 0.14, 24, 16), mat);
  head.position.y = u * 1.62;
  g.add(head);
  return g;
}

// The meshes of one described object: {group, pickables, light, camera}.
export function makeShape(desc, unit) {
  const group = new THREE.Group();
  group.name = `shape:${desc.name}`;
  const color = desc.color ? new THREE.Color(desc.color) : new THREE.Color(COLORS.body);
  const size = desc.size;
  const out = { group, pickables: [], materials: [], light: null, camera: null };
  const mat = standard(color);
  out.materials.push(mat);
  switch (desc.shape) {
    case "sphere": {
      const d = size ? size[0] : unit * 0.5;
      const m = new THREE.Mesh(new THREE.SphereGeometry(d / 2, 48, 32), mat);
      m.position.y = d / 2; // a sphere sits on its origin (the contact point)
      group.add(m);
      break;
    }
    case "propeller": {
      const g = propeller(size ? size[0] / 2 : unit * 0.6, mat);
      group.add(g);
      break;
    }
    case "camera": {
      const g = cameraGizmo(unit);
      out.materials = [];
      g.traverse((o) => { if (o.material && o.isMesh) out.materials.push(o.material); });
      group.add(g);
      out.gizmo = g;
      const cam = new THREE.PerspectiveCamera(40, 1.5, unit * 0.05, unit * 2000);
      cam.name = `camera:${desc.name}`;
      group.add(cam); // looks down -Z of its object, Y up
      out.camera = cam;
      break;
    }
    case "light": {
      const g = lamp(unit);
      group.add(g);
      out.materials = [];
      g.traverse((o) => { if (o.isMesh && !o.userData.bulb && o !== g.userData.glow) out.materials.push(o.material); });
      const light = new THREE.PointLight(0xffffff, 0, 0, 1.4);
      light.position.y = unit * 0.8;
      group.add(light);
      out.light = light;
      out.bulb = g.userData.bulb;
      out.glow = g.userData.glow;
      break;
    }
    case "figure": group.add(figure(size ? size[1] / 1.8 : 1)); break;
    case "empty": {
      const axes = new THREE.AxesHelper(size ? size[0] : unit * 0.6);
      group.add(axes);
      break;
    }
    case "joint": case "node": {
      const m = new THREE.Mesh(new THREE.SphereGeometry(unit, 16, 10), boneMaterial());
      out.materials = [m.material];
      group.add(m);
      break;
    }
    default: {
      const d = size || [unit * 0.5, unit * 0.5, unit * 0.5];
      group.add(new THREE.Mesh(new THREE.BoxGeometry(d[0], d[1], d[2]), mat));
      const axes = new THREE.AxesHelper(Math.max(d[0], d[1], d[2]) * 0.75);
      axes.material.transparent = true;
      axes.material.opacity = 0.55;
      group.add(axes);
    }
  }
  if (desc.shape_offset) group.position.fromArray(desc.shape_offset);
  group.traverse((o) => { if (o.isMesh) out.pickables.push(o); });
  return out;
}

// A bone from a joint's origin to a child's rest offset (in the joint's space).
export function makeBone(offset, material) {
  const len = offset.length();
  if (!(len > 0)) return null;
  if (!BONE) BONE = boneGeometry();
  const m = new THREE.Mesh(BONE, material);
  m.scale.set(len, len, len);
  m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), offset.clone().normalize());
  return m;
}

export function boneMaterial() { return standard(COLORS.bone, { flatShading: true }); }

// The selection outline of a shape: each mesh's back faces, a little larger, in the accent colour.
const OUTLINE = new THREE.MeshBasicMaterial({ color: COLORS.accent, side: THREE.BackSide });
export function outline(group, pad) {
  const out = [];
  group.traverse((o) => {
    if (!o.isMesh || o.userData.noOutline || o.userData.outline) return;
    const g = o.geometry;
    if (!g.boundingSphere) g.computeBoundingSphere();
    const r = g.boundingSphere.radius || 1;
    const m = new THREE.Mesh(g, OUTLINE);
    m.userData.outline = true;
    const k = 1 + pad / r;
    m.scale.setScalar(k);
    m.position.copy(g.boundingSphere.center).multiplyScalar(1 - k);
    m.raycast = () => {};
    o.add(m);
    out.push(m);
  });
  return out;
}

// A soft radial glow (a light's halo).
let GLOW = null;
function glowTexture() {
  if (GLOW) return GLOW;
  const c = document.createElement("canvas");
  c.width = c.height = 128;
  const g = c.getContext("2d");
  const grad = g.createRadialGradient(64, 64, 0, 64, 64, 64);
  grad.addColorStop(0, "rgba(255,255,255,1)");
  grad.addColorStop(0.25, "rgba(255,255,255,0.55)");
  grad.addColorStop(1, "rgba(255,255,255,0)");
  g.fillStyle = grad;
  g.fillRect(0, 0, 128, 128);
  GLOW = new THREE.CanvasTexture(c);
  GLOW.colorSpace = THREE.SRGBColorSpace;
  return GLOW;
}

// A round sprite for points (frame ticks, keys) drawn at a fixed size in pixels.
let DOT = null;
export function dotTexture() {
  if (DOT) return DOT;
  const c = document.createElement("canvas");
  c.width = c.height = 64;
  const g = c.getContext("2d");
  g.fillStyle = "#fff";
  g.beginPath(); g.arc(32, 32, 28, 0, Math.PI * 2); g.fill();
  DOT = new THREE.CanvasTexture(c);
  DOT.colorSpace = THREE.SRGBColorSpace;
  return DOT;
}
