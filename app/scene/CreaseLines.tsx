// Crease lines by assignment, drawn from the same position texture as the paper. Facet (F) and
// triangulation (J) edges are faint so the designed creases read first.
import { useEffect, useMemo } from 'react';
import { BufferAttribute, BufferGeometry, Color } from 'three';
import type { Assignment, CreasePattern } from '../fold/types.ts';
import { createLineMaterial } from '../display/paperMaterial.ts';
import { usePositionUniforms } from './engineContext.tsx';

export const CREASE_COLORS: Record<Assignment, Color> = {
  M: new Color('#d62828'),
  V: new Color('#1f5fd6'),
  B: new Color('#111111'),
  C: new Color('#1e9e3a'),
  U: new Color('#d020d0'),
  F: new Color('#7a7a7a'),
  J: new Color('#7a7a7a'),
};

const FAINT: ReadonlySet<Assignment> = new Set(['F', 'J']);

/** Line segments (two node indices per edge, a colour per end) for the edges whose assignment passes `keep`. */
export function buildLineGeometry(cp: CreasePattern, keep: (a: Assignment) => boolean): BufferGeometry {
  const edges: number[] = [];
  cp.edges_vertices.forEach((e, i) => {
    if (keep(cp.edges_assignment[i])) edges.push(i);
  });
  const nodes = new Float32Array(2 * edges.length);
  const colors = new Float32Array(6 * edges.length);
  const pos = new Float32Array(6 * edges.length);
  edges.forEach((ei, k) => {
    const c = CREASE_COLORS[cp.edges_assignment[ei]] ?? CREASE_COLORS.U;
    for (let end = 0; end < 2; end++) {
      nodes[2 * k + end] = cp.edges_vertices[ei][end];
      colors.set([c.r, c.g, c.b], 6 * k + 3 * end);
    }
  });
  const g = new BufferGeometry();
  g.setAttribute('nodeIndex', new BufferAttribute(nodes, 1));
  g.setAttribute('lineColor', new BufferAttribute(colors, 3));
  g.setAttribute('position', new BufferAttribute(pos, 3));
  return g;
}

export function CreaseLines({ pattern }: { pattern: CreasePattern }) {
  const uniforms = usePositionUniforms();
  const strong = useMemo(() => buildLineGeometry(pattern, (a) => !FAINT.has(a)), [pattern]);
  const faint = useMemo(() => buildLineGeometry(pattern, (a) => FAINT.has(a)), [pattern]);
  const strongMat = useMemo(() => createLineMaterial(uniforms, 1), []);
  const faintMat = useMemo(() => createLineMaterial(uniforms, 0.25), []);
  useEffect(() => () => { strong.dispose(); faint.dispose(); }, [strong, faint]);
  useEffect(() => () => { strongMat.dispose(); faintMat.dispose(); }, [strongMat, faintMat]);
  return (
    <>
      <lineSegments name="crease-lines" geometry={strong} material={strongMat} frustumCulled={false} />
      <lineSegments name="facet-lines" geometry={faint} material={faintMat} frustumCulled={false} renderOrder={1} />
    </>
  );
}
