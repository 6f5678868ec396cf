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
