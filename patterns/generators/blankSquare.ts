// The fold-anywhere blank: a unit square in an n × n grid of cells, each cut by one diagonal (alternating, so no
// direction is favoured), every interior edge a crease with no drive (V at 0°). In plastic hand mode
// (setPlasticity or the headset's Mode: hand) every edge is a free plastic hinge with the same yield both ways:
// the sheet folds wherever the hands bend it past the yield, and keeps the crease.
import type { FoldFile } from '../../app/fold/types.ts';

/** Vertex (i, j) of the grid, i along x, j along y, both 0 … n: index j·(n + 1) + i, at (i/n, j/n). */
export const blankVertex = (n: number, i: number, j: number): number => j * (n + 1) + i;

export function blankSquare(n: number): FoldFile {
  if (!Number.isInteger(n) || n < 1 || n > 200) throw new Error(`blankSquare: n must be a whole number in 1 … 200, got ${String(n)}`);
  const vertices_coords: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) vertices_coords.push([i / n, j / n]);
  const v = (i: number, j: number) => blankVertex(n, i, j);
  const edges_vertices: number[][] = [];
  const edges_assignment: string[] = [];
  const edges_foldAngle: number[] = [];
  const edge = (a: number, b: number, boundary: boolean) => {
    edges_vertices.push([a, b]);
    edges_assignment.push(boundary ? 'B' : 'V');
    edges_foldAngle.push(0);
  };
  for (let j = 0; j <= n; j++) for (let i = 0; i < n; i++) edge(v(i, j), v(i + 1, j), j === 0 || j === n);
  for (let i = 0; i <= n; i++) for (let j = 0; j < n; j++) edge(v(i, j), v(i, j + 1), i === 0 || i === n);
  const faces_vertices: number[][] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const [a, b, c, d] = [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)];
      if ((i + j) % 2 === 0) {
        edge(a, c, false);
        faces_vertices.push([a, b, c], [a, c, d]);
      } else {
        edge(b, d, false);
        faces_vertices.push([a, b, d], [b, c, d]);
      }
    }
  }
  return {
    file_spec: 1.2,
    file_creator: 'Origami XR',
    file_title: `Blank square (${n} × ${n}, fold anywhere)`,
    file_description: 'Every interior edge a crease with no drive: fold it by hand in plastic hand mode.',
    vertices_coords,
    edges_vertices: edges_vertices as [number, number][],
    edges_assignment: edges_assignment as FoldFile['edges_assignment'],
    edges_foldAngle,
    faces_vertices,
  } as FoldFile;
}
