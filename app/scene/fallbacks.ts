// TEMPORARY stand-ins so the shell builds and renders before the real importer (app/fold/import.ts),
// compiler and CPU solver (app/model/) land. deps.ts picks the real ones as soon as they exist; nothing
// here is physics: the "solver" holds the sheet at rest (pins aside). Delete once deps.ts imports statically.
import { FoldError, type CreasePattern, type ImportResult } from '../fold/types';
import type { OrigamiModel, Pin, Solver, SolverParams } from '../model/types';

/** A unit square folded along its diagonal: the smallest pattern with a driven crease. */
export const FIXTURE_FOLD = JSON.stringify({
  file_spec: 1.2,
  file_title: 'diagonal valley (built-in fixture)',
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  edges_foldAngle: [0, 0, 0, 0, 180],
  faces_vertices: [[0, 1, 2], [0, 2, 3]],
});

export function fallbackImport(text: string, opts: { filename?: string } = {}): ImportResult<CreasePattern> {
  const src = opts.filename ?? 'input.fold';
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new FoldError(src, `not valid JSON (${(e as Error).message})`);
  }
  const f = raw as Partial<CreasePattern>;
  if (typeof raw !== 'object' || raw === null) throw new FoldError(src, 'a FOLD file must be a JSON object');
  for (const key of ['vertices_coords', 'edges_vertices', 'faces_vertices'] as const) {
    if (!Array.isArray(f[key])) throw new FoldError(`${src}: ${key}`, 'missing or not an array');
  }
  const nv = f.vertices_coords!.length;
  const faces: number[][] = [];
  f.faces_vertices!.forEach((face, i) => {
    face.forEach((v, k) => {
      if (!Number.isInteger(v) || v < 0 || v >= nv) {
        throw new FoldError(`${src}: faces_vertices[${i}][${k}]`, `refers to vertex ${v} of ${nv}`);
      }
    });
    for (let k = 1; k + 1 < face.length; k++) faces.push([face[0], face[k], face[k + 1]]);
  });
  const ne = f.edges_vertices!.length;
  return {
    fold: {
      ...f,
      vertices_coords: f.vertices_coords!,
      edges_vertices: f.edges_vertices!,
      edges_assignment: f.edges_assignment ?? new Array(ne).fill('U'),
      edges_foldAngle: f.edges_foldAngle ?? new Array(ne).fill(null),
      faces_vertices: faces,
    },
    warnings: ['using the built-in fallback importer (app/fold/import.ts not present yet)'],
  };
}

export function fallbackCompile(cp: CreasePattern): OrigamiModel {
  const n = cp.vertices_coords.length;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const c of cp.vertices_coords) {
    for (let k = 0; k < 3; k++) {
      const x = c[k] ?? 0;
      lo[k] = Math.min(lo[k], x);
      hi[k] = Math.max(hi[k], x);
    }
  }
  const center: [number, number, number] = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  const scale = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  const rest = new Float64Array(3 * n);
  cp.vertices_coords.forEach((c, i) => {
    for (let k = 0; k < 3; k++) rest[3 * i + k] = ((c[k] ?? 0) - center[k]) / scale;
  });
  const empty32 = new Uint32Array(0);
  const zeros = new Uint32Array(n + 1);
  return {
    nodeCount: n,
    restPositions: rest,
    nodeMass: new Float64Array(n).fill(1),
    beamCount: 0,
    beams: empty32,
    beamRestLength: new Float64Array(0),
    creaseCount: 0,
    creases: empty32,
    creaseKind: new Uint8Array(0),
    creaseRestLength: new Float64Array(0),
    creaseRestAngle: new Float64Array(0),
    creaseTargetAngle: new Float64Array(0),
    faceCount: cp.faces_vertices.length,
    faces: Uint32Array.from(cp.faces_vertices.flat()),
    faceRestAngles: new Float64Array(3 * cp.faces_vertices.length),
    beamEdge: empty32,
    creaseEdge: empty32,
    nodeBeamStart: zeros,
    nodeBeams: empty32,
    nodeCreaseStart: zeros,
    nodeCreases: empty32,
    nodeFaceStart: zeros,
    nodeFaces: empty32,
    scale,
    center,
  };
}

/** Holds the sheet at rest; pins move their node. Not physics. */
export class StillSolver implements Solver {
  readonly name = 'still (fallback: no solver present)';
  private rest: Float64Array = new Float64Array(0);
  positions: Float64Array = new Float64Array(0);
  private pins: readonly Pin[] = [];
  load(model: OrigamiModel): void {
    this.rest = model.restPositions;
    this.positions = new Float64Array(model.restPositions);
  }
  setParams(_p: Partial<SolverParams>): void {}
  setFoldPercent(_p: number): void {}
  setPins(pins: readonly Pin[]): void {
    this.pins = pins.slice();
  }
  step(_n: number): void {
    for (const p of this.pins) {
      this.positions[3 * p.node] = p.x;
      this.positions[3 * p.node + 1] = p.y;
      this.positions[3 * p.node + 2] = p.z;
    }
  }
  async readPositions(): Promise<Float64Array> {
    return new Float64Array(this.positions);
  }
  reset(): void {
    this.positions.set(this.rest);
  }
  dispose(): void {}
}
