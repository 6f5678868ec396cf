// What the app shows when the example library is empty (a build without patterns/library/*.fold).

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
