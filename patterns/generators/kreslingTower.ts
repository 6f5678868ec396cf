// Kresling tower as a CLOSED tube in 3D (the seam vertices shared), given in its first stress-free state
// (Guest & Pellegrino 1994). Ring r (r = 0 … storeys) has vertex j at angle 2πj/n + r·φ1, height r·h1, radius R.
// Storey s between rings s and s+1: sides b (P_j → Q_j) and diagonals c (P_{j+1} → Q_j), triangles
// (P_j, P_{j+1}, Q_j) and (P_{j+1}, Q_{j+1}, Q_j) — normals point out of the tube, one orientation throughout.
// Fold angles are the dihedral angles of this geometry in the model's convention (compile.ts: face A running
// u → v, hinge order (third of A, v, u, third of B)), so at fold percent 100 the targets are state 1 and state 1
// is stress-free. Caps (default): each end polygon is a flat fan of 6 triangles around a centre vertex (spokes F),
// the ring edges free hinges (U: no spring, so neither state is favoured). Without them the end rings are bare
// bars, a mechanism: pulling one top vertex leaves the tower in a tilted, asymmetric third equilibrium.
// The same lengths fit state 2 (φ2 = π + 2π/n − φ1, h2² = h1² + 2R²(cos φ2 − cos φ1)).
import type { Assignment, FoldFile } from '../../app/fold/types.ts';
import { foldAngle } from '../../app/model/creaseForces.ts';
import { kreslingGeometry } from './kresling.ts';

export interface KreslingTowerOptions {
  n: number;
  R: number;
  h1: number;
  /** Twist of state 1, radians. */
  phi1: number;
  /** Storeys stacked with the same chirality (1 or more). */
  storeys: number;
  /** Close both ends with flat hexagon caps (a fan from the centre; spokes F, ring edges free hinges U). */
  caps: boolean;
}

export const KRESLING_TOWER_DEFAULTS: Readonly<KreslingTowerOptions> = Object.freeze({
  n: 6,
  R: 1,
  h1: 1.6,
  phi1: (80 * Math.PI) / 180,
  storeys: 1,
  caps: true,
});

/**
 * Material at which the model is bistable (tests/unit/patterns/kreslingTower.test.ts). The stress-free states
 * differ only in crease angles, and the bars' barrier between them is small: at the default kFold 0.7 (EA 20)
 * state 2's crease springs (energy 15 vs a bar barrier ~0.1) pull it straight back to state 1. With caps the
 * second minimum exists for kFold ≲ 0.01 at EA 20; 0.001 keeps state 2 within ~3 % of h2.
 */
export const KRESLING_TOWER_PARAMS = Object.freeze({ kFold: 0.001 });

/** Vertex j of ring r: index r·n + j. */
export const towerVertex = (n: number, r: number, j: number) => r * n + (((j % n) + n) % n);

/** Ring positions for given cumulative twists and heights per ring (xyz per vertex, flat array). */
export function towerPositions(n: number, R: number, twist: readonly number[], height: readonly number[]): Float64Array {
  const out = new Float64Array(3 * n * twist.length);
  for (let r = 0; r < twist.length; r++) {
    for (let j = 0; j < n; j++) {
      const a = (2 * Math.PI * j) / n + twist[r], o = 3 * towerVertex(n, r, j);
      out[o] = R * Math.cos(a); out[o + 1] = R * Math.sin(a); out[o + 2] = height[r];
    }
  }
  return out;
}

const round = (x: number) => Math.round(x * 1e12) / 1e12 + 0; // + 0: no −0 in the file

export function kreslingTower(opts: Partial<KreslingTowerOptions> = {}): FoldFile {
  const o: KreslingTowerOptions = { ...KRESLING_TOWER_DEFAULTS, ...opts };
  const { n, R, h1, phi1, storeys } = o;
  const { a, b, c, phi2, h2 } = kreslingGeometry(o);
  if (!(Number.isInteger(n) && n >= 3) || !(Number.isInteger(storeys) && storeys >= 1) || !Number.isFinite(h2)) {
    throw new Error(`kreslingTower: no second stable state for n ${n}, h1 ${h1}, φ1 ${phi1}, storeys ${storeys}`);
  }
  const rings = storeys + 1;
  const pos = towerPositions(
    n, R,
    Array.from({ length: rings }, (_, r) => r * phi1),
    Array.from({ length: rings }, (_, r) => r * h1),
  );
  const V = (r: number, j: number) => towerVertex(n, r, j);
  const faces: number[][] = [];
  const centre = [rings * n, rings * n + 1];
  const allPos = o.caps ? new Float64Array(3 * (rings * n + 2)) : pos;
  if (o.caps) { allPos.set(pos); allPos[3 * centre[1] + 2] = storeys * h1; }
  for (let s = 0; s < storeys; s++) {
    for (let j = 0; j < n; j++) {
      faces.push([V(s, j), V(s, j + 1), V(s + 1, j)], [V(s, j + 1), V(s + 1, j + 1), V(s + 1, j)]);
    }
  }
  if (o.caps) {
    for (let j = 0; j < n; j++) faces.push([V(0, j + 1), V(0, j), centre[0]], [V(storeys, j), V(storeys, j + 1), centre[1]]);
  }
  // Edges: per ring its polygon sides, per storey its sides b and diagonals c; directed as the first face lists them.
  const edges: [number, number][] = [];
  const edgeIndex = new Map<string, number>();
  const key = (p: number, q: number) => `${Math.min(p, q)},${Math.max(p, q)}`;
  const addEdge = (p: number, q: number) => {
    if (!edgeIndex.has(key(p, q))) { edgeIndex.set(key(p, q), edges.length); edges.push([p, q]); }
  };
  for (let r = 0; r < rings; r++) for (let j = 0; j < n; j++) addEdge(V(r, j), V(r, j + 1));
  for (let s = 0; s < storeys; s++) {
    for (let j = 0; j < n; j++) { addEdge(V(s, j), V(s + 1, j)); addEdge(V(s, j + 1), V(s + 1, j)); }
  }
  const spoke = new Set<number>();
  if (o.caps) {
    for (let j = 0; j < n; j++) {
      spoke.add(edges.length); addEdge(centre[0], V(0, j));
      spoke.add(edges.length); addEdge(centre[1], V(storeys, j));
    }
  }
  const ringEnd = (p: number, q: number) => (p < n && q < n) || (p >= storeys * n && q >= storeys * n && p < rings * n && q < rings * n);
  // Faces on each directed edge: the one running p → q and the third vertex of each side.
  const ahead = new Map<string, number>(); // "p,q" directed → third vertex
  for (const [p, q, r] of faces) { ahead.set(`${p},${q}`, r); ahead.set(`${q},${r}`, p); ahead.set(`${r},${p}`, q); }
  const assignment: Assignment[] = [];
  const foldAngles: (number | null)[] = [];
  for (const [e, [u, v]] of edges.entries()) {
    const left = ahead.get(`${u},${v}`), right = ahead.get(`${v},${u}`);
    if (left === undefined || right === undefined) { assignment.push('B'); foldAngles.push(0); continue; }
    if (spoke.has(e)) { assignment.push('F'); foldAngles.push(0); continue; }
    if (o.caps && ringEnd(u, v)) { assignment.push('U'); foldAngles.push(null); continue; }
    const deg = (foldAngle(allPos, left, v, u, right) * 180) / Math.PI;
    assignment.push(deg >= 0 ? 'V' : 'M');
    foldAngles.push(Math.round(deg * 1e9) / 1e9);
  }
  const coords: number[][] = [];
  for (let v = 0; v < allPos.length / 3; v++) coords.push([round(allPos[3 * v]), round(allPos[3 * v + 1]), round(allPos[3 * v + 2])]);
  const deg = (x: number) => ((x * 180) / Math.PI).toFixed(3);
  return {
    file_spec: 1.2,
    file_creator: 'Origami XR (patterns/build.ts)',
    file_author: 'Kresling pattern: Biruta Kresling; geometry after Guest & Pellegrino (1994); crease pattern generated by Origami XR',
    file_title: `Kresling tower, closed tube (n = ${n}, ${storeys} storey${storeys > 1 ? 's' : ''}), bistable`,
    file_description:
      `Closed tube of ${storeys}×${n} parallelograms (polygon side a ${a.toFixed(6)}, side b ${b.toFixed(6)}, ` +
      `diagonal c ${c.toFixed(6)}), R ${R}, given folded in 3D in stress-free state 1 (h ${h1}, φ ${deg(phi1)}° per storey); ` +
      `the same lengths fit state 2 (h ${h2.toFixed(9)}, φ ${deg(phi2)}°). Fold angles: state 1's dihedral angles. ` +
      (o.caps ? 'Both ends closed by flat hexagon caps (spokes F, ring edges U free hinges). ' : 'End polygon sides are boundary. ') +
      `Bistable in the simulator at soft creases (kFold ${KRESLING_TOWER_PARAMS.kFold} with EA 20), not at the default material.`,
    file_classes: ['singleModel'],
    frame_classes: ['foldedForm'],
    frame_attributes: ['3D', 'manifold', 'orientable'],
    vertices_coords: coords,
    edges_vertices: edges,
    edges_assignment: assignment,
    edges_foldAngle: foldAngles,
    faces_vertices: faces,
  };
}
