// A clean, already-triangulated FOLD with 5 vertices at known coordinates: its vertex order and coordinates must
// survive import, simulation and positions() (the API and embedding tests load it).
export const SQUARE = {
  file_spec: 1.2,
  vertices_coords: [[10, 20], [14, 20], [14, 24], [10, 24], [12, 22]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 4], [1, 4], [2, 4], [3, 4]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V', 'F', 'V', 'F'],
  edges_foldAngle: [0, 0, 0, 0, 90, 0, 90, 0],
  faces_vertices: [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
};

/** A single crease: two triangles sharing the diagonal 0–2 of a unit square, valley 90° (FOLD text). */
export const DIAGONAL_CREASE = JSON.stringify({
  file_spec: 1.2,
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  edges_foldAngle: [0, 0, 0, 0, 90],
  faces_vertices: [[0, 1, 2], [0, 2, 3]],
});

/**
 * A 4 × 1 strip with three parallel creases across it, x = 1 (M), 2 (V, the middle one) and 3 (M); facet lines at
 * x = 0.5, 1.5, 2.5, 3.5 and a diagonal in every half-unit cell. Vertex i (0 … 8) is (i/2, 0), vertex 9 + i is (i/2, 1).
 */
export const CREASE_STRIP = (() => {
  const vertices_coords: number[][] = [];
  for (let i = 0; i <= 8; i++) vertices_coords.push([i / 2, 0]);
  for (let i = 0; i <= 8; i++) vertices_coords.push([i / 2, 1]);
  const edges_vertices: number[][] = [];
  const edges_assignment: string[] = [];
  const edges_foldAngle: number[] = [];
  const edge = (a: number, b: number, as: string, angle = 0) => {
    edges_vertices.push([a, b]);
    edges_assignment.push(as);
    edges_foldAngle.push(angle);
  };
  const faces_vertices: number[][] = [];
  for (let k = 0; k < 8; k++) {
    edge(k, k + 1, 'B');
    edge(9 + k, 10 + k, 'B');
    edge(k, 10 + k, 'F'); // the cell's diagonal
    faces_vertices.push([k, k + 1, 10 + k], [k, 10 + k, 9 + k]);
  }
  for (let i = 0; i <= 8; i++) {
    const as = i === 0 || i === 8 ? 'B' : i % 2 === 1 ? 'F' : i === 4 ? 'V' : 'M';
    edge(i, 9 + i, as, as === 'V' ? 90 : as === 'M' ? -90 : 0);
  }
  return { file_spec: 1.2, vertices_coords, edges_vertices, edges_assignment, edges_foldAngle, faces_vertices };
})();
/** FOLD edge indices of the strip's creases x = 1, 2, 3 (vertical edge i of CREASE_STRIP is edge 24 + i). */
export const STRIP_CREASE_EDGES = { left: 24 + 2, middle: 24 + 4, right: 24 + 6 } as const;
