// Rest metric, per node (app/gpgpu/GpuSolver.ts, reduced to 1×1 by Reduction's max and read back asynchronously):
// .x = ½ m |v|², .y = |F|, for free nodes; 0 for hard-pinned nodes (their force is a reaction) and padding.
// The explicit solver keeps no force texture, so F is recovered from the step just taken, F = m (v − v_prev) / dt:
// the whole force the integrator applied (elastic, damping, pulls). With FORCE_TEXTURE (the relaxations) F is read
// directly, because FIRE's velocity mixing breaks that identity. A non-finite value reads as huge: never at rest.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uVel;
uniform sampler2D uInfo;  // .z: mass, .w: pin slot (−1 none)
uniform sampler2D uPins;  // .w < 0: hard pin
uniform int uCount;
#ifdef FORCE_TEXTURE
uniform sampler2D uForce;
#else
uniform sampler2D uVelPrev;
uniform float uDt;
#endif

out vec4 outValue;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int w = textureSize(uVel, 0).x;
  outValue = vec4(0.0);
  if (t.y * w + t.x >= uCount) return;
  vec4 info = texelFetch(uInfo, t, 0);
  int slot = int(info.w);
  if (slot >= 0) {
    int pw = textureSize(uPins, 0).x;
    if (texelFetch(uPins, ivec2(slot % pw, slot / pw), 0).w < 0.0) return;
  }
  vec3 v = texelFetch(uVel, t, 0).xyz;
#ifdef FORCE_TEXTURE
  vec3 f = texelFetch(uForce, t, 0).xyz;
#else
  vec3 f = (info.z / uDt) * (v - texelFetch(uVelPrev, t, 0).xyz);
#endif
  float ke = 0.5 * info.z * dot(v, v);
  float fn = length(f);
  // NaN fails every comparison: this keeps it (and overflow) out of the max, as "not at rest".
  outValue = vec4(ke < 1e30 ? ke : 3e38, fn < 1e30 ? fn : 3e38, 0.0, 0.0);
}
