// Where to put the camera so a box of world points fills the view: pure maths (no three.js), unit-tested.

export type Vec3 = [number, number, number];

export interface Box3Like {
  min: Vec3;
  max: Vec3;
}

/** The camera looks at the model from the front, ~37° above the horizon (y up, z toward the viewer). */
export const VIEW_DIR: Vec3 = normalize([0, 0.75, 1]);

/** Camera presets: the direction from the target to the camera (world y up, the sheet at rest in the x–z plane). */
export const VIEW_PRESETS = {
  /** Straight down the sheet normal (world +y), world −z at the top of the screen. */
  top: [0, 1, 0],
  /** Straight up from below: the paper's back. */
  bottom: [0, -1, 0],
  /** Along the sheet plane from the front (+z): the flat sheet is seen edge-on. */
  front: [0, 0, 1],
  /** Isometric: equal angles to the three axes. */
  iso: normalize([1, 1, 1]),
  /** The app's starting view. */
  default: VIEW_DIR,
} as const satisfies Record<string, Vec3>;

export type ViewPreset = keyof typeof VIEW_PRESETS;

/**
 * Fraction of the limiting half-size of the view the box's projection may take: 0.85 leaves a margin so the
 * model is clearly on screen, and the box is looser than the shape inside it, so the shape fills a bit less.
 */
export const FILL = 0.85;

/** Axis-aligned bounds of xyz triples (flat array, stride 3) after the affine map `m` (16 numbers, column-major). */
export function worldBounds(p: ArrayLike<number>, m: ArrayLike<number>): Box3Like | null {
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i + 2 < p.length; i += 3) {
    const x = p[i];
    const y = p[i + 1];
    const z = p[i + 2];
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) return null;
    for (let k = 0; k < 3; k++) {
      const w = m[k] * x + m[4 + k] * y + m[8 + k] * z + m[12 + k];
      if (w < min[k]) min[k] = w;
      if (w > max[k]) max[k] = w;
    }
  }
  return min[0] <= max[0] ? { min, max } : null;
}

/**
 * Camera target (the box centre) and distance along `dir` such that every corner of the box projects inside
 * FILL of a view with vertical field `fovY` (radians) and width/height `aspect`. For a corner at offset c from the
 * target, with camera axes right r, up u and back d (= dir), a distance D shows it at |c·r|/(D − c·d) horizontally
 * and |c·u|/(D − c·d) vertically (in units of the focal length), so D ≥ c·d + |c·r|/tanH and D ≥ c·d + |c·u|/tanV.
 * A degenerate box (a point) still gets a positive distance.
 */
export function frameBox(box: Box3Like, fovY: number, aspect: number, dir: Vec3 = VIEW_DIR): { target: Vec3; distance: number } {
  const target: Vec3 = [(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2];
  const d = normalize(dir);
  // Right = forward × world up, with forward = −d; up = right × forward. Looking straight up or down, world up is
  // along the view: −z stands in (OrbitControls then shows the far edge, −z, at the top).
  const worldUp: Vec3 = Math.abs(d[1]) > 0.999 ? [0, 0, -1] : [0, 1, 0];
  const r = normalize(cross([-d[0], -d[1], -d[2]], worldUp));
  const u = cross(r, [-d[0], -d[1], -d[2]]);
  const tanV = Math.tan(fovY / 2) * FILL;
  const tanH = tanV * aspect;
  let distance = 0;
  let size = 0;
  for (let corner = 0; corner < 8; corner++) {
    const c: Vec3 = [
      (corner & 1 ? box.max[0] : box.min[0]) - target[0],
      (corner & 2 ? box.max[1] : box.min[1]) - target[1],
      (corner & 4 ? box.max[2] : box.min[2]) - target[2],
    ];
    const depth = dot(c, d);
    distance = Math.max(distance, depth + Math.abs(dot(c, r)) / tanH, depth + Math.abs(dot(c, u)) / tanV);
    size = Math.max(size, Math.hypot(c[0], c[1], c[2]));
  }
  // Never inside the box's bounding sphere (near plane) and never zero for a single point.
  distance = Math.max(distance, 1.1 * size, 1e-3);
  return { target, distance };
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function normalize(a: Vec3): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
}
