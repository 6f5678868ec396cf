// Miura-ori crease pattern, triangulated, with the closed-form rigid folded state of Schenk & Guest (PNAS 2013).
import type { Assignment, CreasePattern } from '../../app/fold/types.ts';

export interface MiuraOptions {
  /** Cells along x (each cell is 2 × 2 parallelogram panels). */
  cellsX: number;
  cellsY: number;
  /** Panel edge along the straight creases (y). */
  a: number;
  /** Panel edge along the zigzag creases (x). */
  b: number;
  /** Sector angle γ, radians, in (0, π/2). */
  gamma: number;
  /** Fold parameter θ ∈ [0, π/2] (facet to base plane). Absent: file angles ±180° and the fully folded state. */
  theta?: number;
}

export interface MiuraResult {
  pattern: CreasePattern;
  /** Rigid folded state at θ (θ = π/2 when absent), xyz per vertex in the pattern frame. */
  folded: Float64Array;
}

/** Schenk & Guest's H, S, L, V and the two fold angles (radians) at fold parameter θ. */
export function miuraGeometry(a: number, b: number, gamma: number, theta: number) {
  const ct = Math.cos(theta), st = Math.sin(theta), tg = Math.tan(gamma), sg = Math.sin(gamma);
  const root = Math.sqrt(1 + ct * ct * tg * tg);
  return {
    H: a * st * sg,
    S: (b * ct * tg) / root,
    L: a * Math.sqrt(1 - st * st * sg * sg),
    V: b / root,
    zigzagAngle: 2 * theta,
    straightAngle: 2 * Math.atan(Math.cos(gamma) * Math.tan(theta)),
  };
}

/**
 * Vertex (i, j), i = 0…2·cellsX, j = 0…2·cellsY, has index j·(2·cellsX + 1) + i and sits flat at
 * (i·b·sinγ, j·a + b·cosγ·[i odd]). Zigzag creases run along x (fixed j), straight creases along y (fixed i).
 */
export function miuraOri(opts: MiuraOptions): MiuraResult {
  const { cellsX, cellsY, a, b, gamma, theta } = opts;
  if (!(Number.isInteger(cellsX) && cellsX >= 1 && Number.isInteger(cellsY) && cellsY >= 1)) {
    throw new Error(`miuraOri: cellsX and cellsY must be positive integers (got ${cellsX}, ${cellsY})`);
  }
  if (!(a > 0 && b > 0)) throw new Error(`miuraOri: a and b must be positive (got ${a}, ${b})`);
  if (!(gamma > 0 && gamma < Math.PI / 2)) throw new Error(`miuraOri: gamma must be in (0, π/2) (got ${gamma})`);
  if (theta !== undefined && !(theta >= 0 && theta <= Math.PI / 2)) {
    throw new Error(`miuraOri: theta must be in [0, π/2] (got ${theta})`);
  }
  const nx = 2 * cellsX + 1, ny = 2 * cellsY + 1;
  const id = (i: number, j: number) => j * nx + i;
  const odd = (i: number) => i & 1;

  const vertices_coords: number[][] = [];
  const folded = new Float64Array(3 * nx * ny);
  const g = miuraGeometry(a, b, gamma, theta ?? Math.PI / 2);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      vertices_coords.push([i * b * Math.sin(gamma), j * a + b * Math.cos(gamma) * odd(i)]);
      const v = id(i, j);
      folded[3 * v] = i * g.S;
      folded[3 * v + 1] = j * g.L + g.V * odd(i);
      folded[3 * v + 2] = g.H * odd(j);
    }
  }

  const zig = theta === undefined ? 180 : (g.zigzagAngle * 180) / Math.PI;
  const straight = theta === undefined ? 180 : (g.straightAngle * 180) / Math.PI;
  const edges_vertices: [number, number][] = [];
  const edges_assignment: Assignment[] = [];
  const edges_foldAngle: number[] = [];
  const addEdge = (u: number, v: number, asg: Assignment, angle: number) => {
    edges_vertices.push([u, v]);
    edges_assignment.push(asg);
    edges_foldAngle.push(asg === 'M' ? -angle : asg === 'V' ? angle : 0);
  };
  // Zigzag lines alternate valley / mountain with j; along a straight line the type alternates at every
  // vertex, and between neighbouring straight lines too (Maekawa: three of one kind, one of the other).
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const border = j === 0 || j === ny - 1;
      addEdge(id(i, j), id(i + 1, j), border ? 'B' : odd(j) ? 'M' : 'V', zig);
    }
  }
  for (let i = 0; i < nx; i++) {
    for (let j = 0; j + 1 < ny; j++) {
      const border = i === 0 || i === nx - 1;
      addEdge(id(i, j), id(i, j + 1), border ? 'B' : odd(i + j) ? 'V' : 'M', straight);
    }
  }
  // Each parallelogram split along its shorter diagonal, a J edge; faces CCW.
  const faces_vertices: number[][] = [];
  const len2 = (u: number, v: number) => {
    const [x0, y0] = vertices_coords[u], [x1, y1] = vertices_coords[v];
    return (x1 - x0) ** 2 + (y1 - y0) ** 2;
  };
  for (let j = 0; j + 1 < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      if (len2(p00, p11) <= len2(p10, p01)) {
        addEdge(p00, p11, 'J', 0);
        faces_vertices.push([p00, p10, p11], [p00, p11, p01]);
      } else {
        addEdge(p10, p01, 'J', 0);
        faces_vertices.push([p00, p10, p01], [p10, p11, p01]);
      }
    }
  }
  const pattern: CreasePattern = {
    file_spec: 1.2,
    file_creator: 'origami-xr patterns/generators/miura.ts',
    file_title: `Miura-ori ${cellsX}×${cellsY}, γ ${((gamma * 180) / Math.PI).toFixed(3)}°`,
    file_classes: ['creasePattern'],
    frame_classes: ['creasePattern'],
    vertices_coords,
    edges_vertices,
    edges_assignment,
    edges_foldAngle,
    faces_vertices,
  };
  return { pattern, folded };
}
