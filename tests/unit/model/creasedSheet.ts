// A square sheet with one straight valley across its middle, and how far its two halves are apart: the fixture of
// the single-crease contact tests on the CPU (contact.test.ts) and on the GPU (tests/browser/gpuContact.test.ts).
import type { CreasePattern } from '../../../app/fold/types.ts';
import { pointTriangle } from '../../../app/model/contactGeometry.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { fromTriangles } from './patterns.ts';

/** An nx × ny grid on [0,1]², split along one diagonal per cell; the row line y = 0.5 is a valley of `angle`. */
export function creasedSheet(nx: number, ny: number, angle: number): CreasePattern {
  const coords: number[][] = [];
  for (let j = 0; j <= ny; j++) for (let i = 0; i <= nx; i++) coords.push([i / nx, j / ny]);
  const id = (i: number, j: number) => j * (nx + 1) + i;
  const faces: number[][] = [];
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)], [id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
    }
  }
  const creases: Record<string, { assignment: 'V' | 'F'; angle: number }> = {};
  const key = (a: number, b: number) => `${Math.min(a, b)}-${Math.max(a, b)}`;
  for (const f of faces) {
    for (let c = 0; c < 3; c++) {
      const a = f[c], b = f[(c + 1) % 3];
      const [ia, ja] = [a % (nx + 1), Math.floor(a / (nx + 1))], [ib, jb] = [b % (nx + 1), Math.floor(b / (nx + 1))];
      const onBorder = (ia === ib && (ia === 0 || ia === nx)) || (ja === jb && (ja === 0 || ja === ny));
      if (onBorder) continue;
      const onCrease = ja === jb && ja === ny / 2;
      creases[key(a, b)] = onCrease ? { assignment: 'V', angle } : { assignment: 'F', angle: 0 };
    }
  }
  return fromTriangles(coords, faces, creases);
}

/**
 * Smallest distance from a node at least 2 t from the crease (at rest; nearer ones touch the other half through the
 * hinge itself) to a triangle of the other half, at positions x of the compiled sheet.
 */
export function halvesGap(model: OrigamiModel, x: Float64Array, t: number): number {
  const restY = (i: number) => model.restPositions[3 * i + 1]; // compiled sheets are centred: the crease is y = 0
  const w = new Float64Array(3);
  let gap = Infinity;
  for (let p = 0; p < model.nodeCount; p++) {
    if (Math.abs(restY(p)) < 2 * t) continue;
    for (let tri = 0; tri < model.faceCount; tri++) {
      const c = [model.faces[3 * tri], model.faces[3 * tri + 1], model.faces[3 * tri + 2]];
      if (!c.every((v) => restY(v) * restY(p) <= 0)) continue;
      gap = Math.min(gap, Math.sqrt(pointTriangle(x, p, c[0], c[1], c[2], w)));
    }
  }
  return gap;
}

/** The unsigned fold angle of the sheet's valley (its one M/V crease), in degrees. */
export function valleyAngleDeg(model: OrigamiModel, x: Float64Array): number {
  const k = Array.from(model.creaseKind).indexOf(0);
  const c = model.creases;
  return (Math.abs(foldAngle(x, c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3])) * 180) / Math.PI;
}
