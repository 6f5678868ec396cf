// Pass 1 of a step, one texel per crease. It exists because the fold angle must be UNWRAPPED against the previous
// step (state per crease, written once) and because its gradient involves four nodes: computing θ, the torque and
// the flap gradients once per crease lets the node pass gather them instead of recomputing per node.
// Formulas: docs/NUMERICS.md §Fold angle and app/model/creaseForces.ts (atan2 form; the flap height floored, never
// switched off).
// With PRECISE (the relaxations and settle on a compensated state) the edge vectors come from positions hi + lo and the sin and
// cos parts of the angle are formed in two-float arithmetic (twoFloat.glsl), so θ has float32 RELATIVE precision:
// a flat facet's θ ≈ 0 no longer carries ~1e-7 rad of rounding, which × kFacet 1e4 was ~10× the folding forces
// at 1e-3 of equilibrium (bench/experiments/f32Fire.ts). The gradient needs only relative precision: float32 as before.
// Only the kinds whose stiffness is far above the softest crease stiffness need it (uTwoFloatFold/Facet, set by
// GpuSolver): their float32 angle noise × k would swamp the soft forces; on the stiff Miura that is the facets
// only, a third of the creases. The per-kind `if` does not skip the block for the others (SwiftShader runs both
// sides of a per-lane branch under a mask), so when no kind needs it GpuSolver runs the FLOAT32_HINGE variant,
// compiled without it (box pleat, precise pass 1.70 → 0.92 ms; the float32 pass 0.81).
// With CONTACT: the hinge barrier of app/model/hingeContact.ts on the same angle (its torque joins τ) and, in
// outAngle.w, the longest step any of the four nodes may take so that |ρ| grows by at most 0.9 of π − |ρ|.
precision highp float;
precision highp int;
precision highp sampler2D;

// Changing samplers first (texture units in this order; see node.frag.glsl).
uniform sampler2D uPos;         // node positions, xyz
uniform sampler2D uAnglePrev;   // .x: unwrapped fold angle of the previous step; .z: plastic rest angle θ_p
uniform sampler2D uCreaseNodes; // i, j, k, l as packed texels (x + 4096·y)
uniform sampler2D uCreaseInfo;  // kind, hinge rest length, target at 100 %, rest angle
uniform int uCount;
uniform float uKFold;
uniform float uKFacet;
uniform float uFoldFraction;    // fold percent / 100
// Plastic creases (app/model/plasticity.ts): 0 off, 1 pattern (drive + set), 2 hand (target θ_p); the yield in
// radians; uPlasticFresh: start from θ_p = the rest angle (plasticity just turned on).
uniform int uPlastic;
uniform float uYield;
uniform bool uPlasticFresh;
#ifdef PRECISE
uniform sampler2D uLo;          // position compensation: the node is at uPos + uLo
uniform bool uTwoFloatFold;     // two-float sin/cos for M/V creases
uniform bool uTwoFloatFacet;    // … for F/J creases
// @two-float
#endif

#ifdef CONTACT
uniform sampler2D uHinge;       // .x: barrier height h per crease (HingeBarrier, rest, at least 1.5 t)
uniform float uT;               // thickness
uniform float uKappa;           // barrier stiffness
#endif

layout(location = 0) out vec4 outAngle; // θ (unwrapped), target, θ_p, 0
layout(location = 1) out vec4 outFlapI; // τ ∇_i θ, a
layout(location = 2) out vec4 outFlapL; // τ ∇_l θ, b

const float PI = 3.141592653589793;
const float TWO_PI = 6.283185307179586;
const float MIN_FLAP_HEIGHT = 1e-4; // float32-sized: creaseForces.ts floors at 1e-8 in float64
const float EASY_YIELD = 0.5;       // as app/model/plasticity.ts

vec3 nodePos(float packedTexel) {
  int p = int(packedTexel);
  return texelFetch(uPos, ivec2(p & 4095, p >> 12), 0).xyz;
}
#ifdef PRECISE
vec3 nodeLo(float packedTexel) {
  int p = int(packedTexel);
  return texelFetch(uLo, ivec2(p & 4095, p >> 12), 0).xyz;
}
#endif

// @atan2-safe

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int c = t.y * textureSize(uCreaseNodes, 0).x + t.x;
  if (c >= uCount) {
    outAngle = vec4(0.0); outFlapI = vec4(0.0); outFlapL = vec4(0.0);
    return;
  }
  vec4 idx = texelFetch(uCreaseNodes, t, 0);
  vec4 info = texelFetch(uCreaseInfo, t, 0);
  vec3 xi = nodePos(idx.x);
  vec3 xj = nodePos(idx.y);
  vec3 xk = nodePos(idx.z);
  vec3 xl = nodePos(idx.w);
#ifdef PRECISE
  vec3 li = nodeLo(idx.x), lj = nodeLo(idx.y), lk = nodeLo(idx.z), ll = nodeLo(idx.w);
  vec3 rij, rijLo, e, eLo, rkl, rklLo; // hi parts: the float32 vectors (rounded sums) used by the gradient
  tfEdge(xi, li, xj, lj, rij, rijLo);
  tfEdge(xk, lk, xj, lj, e, eLo);
  tfEdge(xk, lk, xl, ll, rkl, rklLo);
#else
  vec3 rij = xi - xj;
  vec3 e = xk - xj;
  vec3 rkl = xk - xl;
#endif
  vec3 m = cross(rij, e);
  vec3 n = cross(rkl, e); // same direction as m when the hinge is flat
  float e2 = dot(e, e);
  float el = sqrt(e2);
  int kind = int(info.x);
  float sinPart = el > 0.0 ? dot(cross(m, n), e) / el : 0.0;
  float cosPart = dot(m, n);
#if defined(PRECISE) && !defined(FLOAT32_HINGE)
  if (kind == 0 ? uTwoFloatFold : (kind == 1 && uTwoFloatFacet)) {
    vec3 mh, ml, nh, nl, ch, cl;
    tfCross(rij, rijLo, e, eLo, mh, ml);
    tfCross(rkl, rklLo, e, eLo, nh, nl);
    tfCross(mh, ml, nh, nl, ch, cl);
    sinPart = el > 0.0 ? tfDot(ch, cl, e, eLo) / el : 0.0;
    cosPart = tfDot(mh, ml, nh, nl);
  }
#endif
  float rho = atan2Safe(sinPart, cosPart);

  vec4 prevState = texelFetch(uAnglePrev, t, 0);
  float prev = prevState.x;
  float d = rho - prev;
  d -= TWO_PI * floor((d + PI) / TWO_PI); // nearest branch to the previous angle
  float theta = prev + d;

  float k = kind == 0 ? info.y * uKFold : (kind == 1 ? info.y * uKFacet : 0.0);
  float target = kind == 0 ? uFoldFraction * info.z : info.z;
  // θ_p: held at the rest angle while off, so that turning plasticity on starts from it (as the CPU solvers do).
  float plasticRest = uPlastic == 0 || uPlasticFresh ? info.w : prevState.z;
  // The uniform test outside, the per-lane one inside: a branch on a uniform is skipped, one on the crease kind
  // runs its body for every lane (docs/decisions/gpu-shader-selects.md).
  if (uPlastic != 0) {
    if (kind == 0) target = uPlastic == 2 ? plasticRest : target + (plasticRest - info.w);
  }
  float tau = -k * (theta - target);
  // The return map after the forces (plasticity.ts plasticReturn): θ_p for the next step.
  if (uPlastic != 0) {
    if (kind == 0) {
      float excess = theta - target;
      float up = uPlastic == 2 && info.z > 0.0 ? EASY_YIELD * uYield : uYield;
      float down = uPlastic == 2 && info.z < 0.0 ? EASY_YIELD * uYield : uYield;
      if (excess > up) plasticRest += excess - up;
      else if (excess < -down) plasticRest += excess + down;
    }
  }

  float floorH = MIN_FLAP_HEIGHT * e2;
  float m2 = max(dot(m, m), floorH * floorH);
  float n2 = max(dot(n, n), floorH * floorH);
  vec3 gi = e2 > 0.0 ? (el / m2) * m : vec3(0.0);
  vec3 gl = e2 > 0.0 ? (el / n2) * n : vec3(0.0);
  float a = e2 > 0.0 ? dot(rij, e) / e2 : 0.0;
  float b = e2 > 0.0 ? dot(rkl, e) / e2 : 0.0;

#ifdef CONTACT
  // Gap g = h (π − |ρ|); the barrier's force −b'(g) ∂g/∂x = −b'(g)·(−h sign ρ) ∇ρ adds to τ (τ multiplies ∇θ = ∇ρ).
  float hh = texelFetch(uHinge, t, 0).x;
  float psi = PI - abs(rho);
  float gap = hh * psi;
  if (gap > 0.0 && gap < uT) {
    float gg = gap - uT;
    tau -= uKappa * (2.0 * gg * log(gap / uT) + gg * gg / gap) * hh * sign(rho);
  }
  vec3 gj = (a - 1.0) * gi - b * gl;
  vec3 gk = (b - 1.0) * gl - a * gi;
  float reach = length(gi) + length(gj) + length(gk) + length(gl);
  float hingeRoom = reach > 0.0 ? 0.9 * max(psi, 0.0) / reach : 1e30;
  outAngle = vec4(theta, target, plasticRest, hingeRoom);
#else
  outAngle = vec4(theta, target, plasticRest, 0.0);
#endif
  outFlapI = vec4(tau * gi, a);
  outFlapL = vec4(tau * gl, b);
}
