// The paper: one vertex per solver node, triangles from the model's faces; the shader places each vertex
// from the position texture, so the geometry never changes while the sheet folds.
import { useEffect, useMemo } from 'react';
import { BufferAttribute, BufferGeometry } from 'three';
import type { OrigamiModel } from '../model/types.ts';
import { useView } from '../ui/viewStore.ts';
import { createPaperMaterial } from '../display/paperMaterial.ts';
import { useEngine, usePositionUniforms } from './engineContext.tsx';

export function buildPaperGeometry(model: OrigamiModel): BufferGeometry {
  const g = new BufferGeometry();
  const n = model.nodeCount;
  const index = new Float32Array(n);
  for (let i = 0; i < n; i++) index[i] = i;
  g.setAttribute('nodeIndex', new BufferAttribute(index, 1));
  // Rest positions only give three a bounding volume (and later, picking a start); the shader ignores them.
  g.setAttribute('position', new BufferAttribute(Float32Array.from(model.restPositions), 3));
  g.setIndex(new BufferAttribute(n > 65535 ? Uint32Array.from(model.faces) : Uint16Array.from(model.faces), 1));
  return g;
}

export function OrigamiMesh({ model }: { model: OrigamiModel }) {
  const simulation = useEngine();
  const uniforms = usePositionUniforms();
  const geometry = useMemo(() => buildPaperGeometry(model), [model]);
  const material = useMemo(() => createPaperMaterial(uniforms), []);
  useEffect(() => () => geometry.dispose(), [geometry]);
  useEffect(() => () => material.dispose(), [material]);
  // The two sides' colours from the view settings (the shader picks one per face with gl_FrontFacing).
  useEffect(() => {
    const apply = ({ paperFront, paperBack }: { paperFront: string; paperBack: string }) => {
      material.uniforms.uFront.value.set(paperFront);
      material.uniforms.uBack.value.set(paperBack);
      simulation.requestRender();
    };
    apply(useView.getState());
    return useView.subscribe((st, prev) => {
      if (st.paperFront !== prev.paperFront || st.paperBack !== prev.paperBack) apply(st);
    });
  }, [material]);
  // Folded shapes leave the rest bounds: never cull.
  return <mesh name="origami-paper" geometry={geometry} material={material} frustumCulled={false} />;
}
