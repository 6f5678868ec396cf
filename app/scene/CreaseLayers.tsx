// Crease lines, one layer per assignment so the panel can show or hide each type (mountain, valley, boundary,
// cut, undriven, facet/join). Geometry per layer from CreaseLines' builder; F and J are drawn faint.
import { useEffect, useMemo } from 'react';
import type { BufferGeometry, ShaderMaterial } from 'three';
import type { Assignment, CreasePattern } from '../fold/types.ts';
import { useView } from '../ui/viewStore.ts';
import { buildLineGeometry } from './CreaseLines.tsx';
import { createLineMaterial } from '../display/paperMaterial.ts';
import { usePositionUniforms } from './engineContext.tsx';

const TYPES: readonly Assignment[] = ['F', 'J', 'U', 'C', 'V', 'M', 'B'];
const FAINT_OPACITY = 0.25;

export function CreaseLayers({ pattern }: { pattern: CreasePattern }) {
  const uniforms = usePositionUniforms();
  const visible = useView((s) => s.lineVisible);
  const layers = useMemo(() => {
    const out: { type: Assignment; geometry: BufferGeometry }[] = [];
    for (const t of TYPES) if (pattern.edges_assignment.includes(t)) out.push({ type: t, geometry: buildLineGeometry(pattern, (a) => a === t) });
    return out;
  }, [pattern]);
  const materials = useMemo(
    () => ({ strong: createLineMaterial(uniforms, 1), faint: createLineMaterial(uniforms, FAINT_OPACITY) }),
    [],
  );
  useEffect(() => () => layers.forEach((l) => l.geometry.dispose()), [layers]);
  useEffect(() => () => Object.values(materials).forEach((m: ShaderMaterial) => m.dispose()), [materials]);
  return (
    <>
      {layers.map(({ type, geometry }) => (
        <lineSegments
          key={type}
          name={`crease-lines-${type}`}
          geometry={geometry}
          material={type === 'F' || type === 'J' ? materials.faint : materials.strong}
          visible={visible[type]}
          frustumCulled={false}
          renderOrder={type === 'F' || type === 'J' ? 1 : 0}
        />
      ))}
    </>
  );
}
