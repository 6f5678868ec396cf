// The hovered (or clicked) crease and the hovered vertex of the crease-pattern view, drawn over the sheet in 3D:
// round points along the edge and one larger point on the vertex, read from the solver's position texture like
// the crease lines (so they sit at the current positions with no readback), depth test off so folds never hide them.
import { useThree } from '@react-three/fiber';
import { useEffect, useLayoutEffect, useMemo, useRef } from 'react';
import { BufferAttribute, BufferGeometry, Color, GLSL3, ShaderMaterial } from 'three';
import type { CreasePattern } from '../fold/types.ts';
import { useHighlight } from '../ui/highlightStore.ts';
import { useView } from '../ui/viewStore.ts';
import { useEngine, usePositionUniforms } from './engineContext.tsx';
import type { PositionUniforms } from '../display/engineDisplay.ts';

/** The highlight colour of both views: far from the paper (cream, kami orange), the crease colours and the background. */
export const HIGHLIGHT_COLOR = '#00d5ff';
/** Points along a highlighted edge: at EDGE_POINT_PX apart they join up for edges up to a few hundred px long. */
const EDGE_POINTS = 160;
const EDGE_POINT_PX = 5;
const VERTEX_POINT_PX = 14;

const VERT = /* glsl */ `
precision highp float;
precision highp int;
uniform highp sampler2D uPositions;
uniform int uTexWidth;
uniform float uSize;
in float nodeA;
in float nodeB;
in float along;
vec3 fetchAt(float f) {
  int n = int(f + 0.5);
  return texelFetch(uPositions, ivec2(n % uTexWidth, n / uTexWidth), 0).xyz;
}
void main() {
  gl_Position = projectionMatrix * modelViewMatrix * vec4(mix(fetchAt(nodeA), fetchAt(nodeB), along), 1.0);
  gl_PointSize = uSize;
}
`;
const FRAG = /* glsl */ `
precision highp float;
uniform vec3 uColor;
out vec4 fragColor;
void main() {
  if (length(gl_PointCoord - 0.5) > 0.5) discard;
  fragColor = vec4(uColor, 1.0);
}
`;

function pointsGeometry(count: number): BufferGeometry {
  const g = new BufferGeometry();
  const along = new Float32Array(count);
  for (let i = 0; i < count; i++) along[i] = count > 1 ? i / (count - 1) : 0;
  g.setAttribute('nodeA', new BufferAttribute(new Float32Array(count), 1));
  g.setAttribute('nodeB', new BufferAttribute(new Float32Array(count), 1));
  g.setAttribute('along', new BufferAttribute(along, 1));
  g.setAttribute('position', new BufferAttribute(new Float32Array(3 * count), 3));
  return g;
}

function setEnds(g: BufferGeometry, a: number, b: number): void {
  for (const [name, v] of [['nodeA', a], ['nodeB', b]] as const) {
    const attr = g.getAttribute(name) as BufferAttribute;
    (attr.array as Float32Array).fill(v);
    attr.needsUpdate = true;
  }
}

function pointsMaterial(uniforms: PositionUniforms, sizePx: number): ShaderMaterial {
  return new ShaderMaterial({
    glslVersion: GLSL3,
    vertexShader: VERT,
    fragmentShader: FRAG,
    depthTest: false,
    depthWrite: false,
    uniforms: { ...uniforms, uSize: { value: sizePx }, uColor: { value: new Color(HIGHLIGHT_COLOR) } },
  });
}

export function CreaseHighlight({ pattern }: { pattern: CreasePattern }) {
  const simulation = useEngine();
  const uniforms = usePositionUniforms();
  const dpr = useThree((s) => s.viewport.dpr);
  const open = useHighlight((s) => s.viewOpen);
  const hover = useHighlight((s) => s.hover);
  const selected = useHighlight((s) => s.selected);
  // Opening or closing the 2D view resizes the canvas: frame the model again once the new size has arrived.
  const width = useThree((s) => s.size.width);
  const lastOpen = useRef(open);
  const widthAtToggle = useRef<number | null>(null);
  useEffect(() => {
    if (lastOpen.current !== open) {
      lastOpen.current = open;
      widthAtToggle.current = width;
    } else if (widthAtToggle.current !== null && widthAtToggle.current !== width) {
      widthAtToggle.current = null;
      useView.getState().recenter();
    }
  }, [open, width]);
  const parts = useMemo(
    () => ({ edge: pointsGeometry(EDGE_POINTS), vertex: pointsGeometry(1), edgeMat: pointsMaterial(uniforms, 1), vertexMat: pointsMaterial(uniforms, 1) }),
    [],
  );
  useEffect(() => () => Object.values(parts).forEach((p) => p.dispose()), [parts]);
  parts.edgeMat.uniforms.uSize.value = EDGE_POINT_PX * dpr;
  parts.vertexMat.uniforms.uSize.value = VERTEX_POINT_PX * dpr;

  const nodes = pattern.vertices_coords.length;
  const active = useHighlight((s) => s.active);
  // An XR crease grab's crease first (no 2D view in a headset), else the 2D view's hover or selection.
  const edge = active ?? (!open ? null : hover?.kind === 'edge' ? hover.index : selected);
  const ends = edge !== null ? pattern.edges_vertices[edge] : undefined;
  const vertex = open && hover?.kind === 'vertex' && hover.index < nodes ? hover.index : null;
  useLayoutEffect(() => {
    if (ends) setEnds(parts.edge, ends[0], ends[1]);
    if (vertex !== null) setEnds(parts.vertex, vertex, vertex);
    simulation.requestRender();
  }, [parts, ends, vertex, dpr]);
  return (
    <>
      <points name="highlight-edge" geometry={parts.edge} material={parts.edgeMat} visible={!!ends} frustumCulled={false} renderOrder={10} />
      <points name="highlight-vertex" geometry={parts.vertex} material={parts.vertexMat} visible={vertex !== null} frustumCulled={false} renderOrder={11} />
    </>
  );
}
