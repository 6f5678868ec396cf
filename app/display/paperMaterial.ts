// Materials that draw straight from the solver's position texture: the vertex shader fetches node
// `nodeIndex` at texel (n % width, n / width), so positions never pass through the CPU on the GPU path.
import { Color, DoubleSide, GLSL3, ShaderMaterial } from 'three';
import { PAPER_BACK_HEX, PAPER_FRONT_HEX } from '../model/paperColors.ts';
import type { PositionUniforms } from './engineDisplay.ts';

const FETCH = /* glsl */ `
uniform highp sampler2D uPositions;
uniform int uTexWidth;
in float nodeIndex;
vec3 fetchNode() {
  int n = int(nodeIndex + 0.5);
  return texelFetch(uPositions, ivec2(n % uTexWidth, n / uTexWidth), 0).xyz;
}
`;

const PAPER_VERT = /* glsl */ `
precision highp float;
precision highp int;
${FETCH}
uniform highp sampler2D uStrain;
uniform bool uStrainOn;
out vec3 vViewPos;
out float vStrain;
void main() {
  vec4 mv = modelViewMatrix * vec4(fetchNode(), 1.0);
  vViewPos = mv.xyz;
  vStrain = 0.0;
  if (uStrainOn) {
    int n = int(nodeIndex + 0.5);
    vStrain = texelFetch(uStrain, ivec2(n % uTexWidth, n / uTexWidth), 0).r;
  }
  gl_Position = projectionMatrix * mv;
}
`;

const PAPER_FRAG = /* glsl */ `
precision highp float;
uniform vec3 uFront;
uniform vec3 uBack;
uniform bool uStrainOn;
uniform float uStrainMax;
in vec3 vViewPos;
in float vStrain;
out vec4 fragColor;
void main() {
  // Flat facet normal from screen-space derivatives: paper creases read as crisp facets, and it always faces
  // the viewer, so lighting is two-sided for free; gl_FrontFacing picks the side's colour.
  vec3 n = normalize(cross(dFdx(vViewPos), dFdy(vViewPos)));
  vec3 base = gl_FrontFacing ? uFront : uBack;
  if (uStrainOn) {
    float t = clamp(vStrain / uStrainMax, 0.0, 1.0);
    base = mix(vec3(0.85, 0.88, 0.95), vec3(0.85, 0.1, 0.1), t);
  }
  vec3 key = normalize(vec3(0.35, 0.6, 0.72));
  vec3 fill = normalize(vec3(-0.5, -0.2, 0.6));
  // Light range 0.32 … 1.1: enough contrast that neighbouring facets of a fold read apart.
  float light = 0.32 + 0.65 * max(dot(n, key), 0.0) + 0.13 * max(dot(n, fill), 0.0);
  fragColor = vec4(base * light, 1.0);
}
`;

export function createPaperMaterial(shared: PositionUniforms): ShaderMaterial {
  return new ShaderMaterial({
    glslVersion: GLSL3,
    vertexShader: PAPER_VERT,
    fragmentShader: PAPER_FRAG,
    side: DoubleSide,
    // Push faces back a little so crease lines drawn at the same depth stay visible.
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
    uniforms: {
      ...shared,
      // The view's own colours replace these each frame (ViewSettings: useView's paperFront / paperBack).
      uFront: { value: new Color(PAPER_FRONT_HEX) },
      uBack: { value: new Color(PAPER_BACK_HEX) },
      // Full red at 1 % strain: the paper's strain display saturates at a few per cent.
      uStrainMax: { value: 0.01 },
    },
  });
}

const LINE_VERT = /* glsl */ `
precision highp float;
precision highp int;
${FETCH}
in vec3 lineColor;
out vec3 vColor;
void main() {
  vColor = lineColor;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(fetchNode(), 1.0);
}
`;

const LINE_FRAG = /* glsl */ `
precision highp float;
uniform float uOpacity;
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, uOpacity); }
`;

export function createLineMaterial(shared: PositionUniforms, opacity: number): ShaderMaterial {
  return new ShaderMaterial({
    glslVersion: GLSL3,
    vertexShader: LINE_VERT,
    fragmentShader: LINE_FRAG,
    transparent: opacity < 1,
    depthWrite: opacity >= 1,
    uniforms: { ...shared, uOpacity: { value: opacity } },
  });
}
