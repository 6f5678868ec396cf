// FIRE's node update, one texel per node (app/gpgpu/methods/relaxation.ts): with the force of this step (node.frag.glsl under
// FIRE_FORCES) and the mixing decided by fireState.frag.glsl, exactly the CPU's semi-implicit step:
//   v ← 0 if restarting;  v ← v + dt F/m;  v ← keep·v + (s/m) F;  x ← x + dt v.
// With COMPENSATED (the default state, three attachments) x ← x + dt v is Kahan-compensated as in the explicit
// node pass: float32 x drops updates below half an ulp, and FIRE's slow approach along the folding mechanism
// is made of such updates; the part x could not take is kept in the third output and carried to the next step.
// With CONTACT the step is bounded as in the explicit node pass (contactLimit.glsl; the room from uVel.w).
// Hard pins sit on their targets; a node whose force or result is not finite, or that would leave the blow-up
// bound, is held and marked (pos.w = 1) for the health check, as in the explicit node pass.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;
uniform sampler2D uVel;
uniform sampler2D uForce; // F, w: 1 when dropped as non-finite
uniform sampler2D uMass;  // .x
uniform sampler2D uMix;   // 1×1: zero v (0/1), keep, s, dt
uniform sampler2D uInfo;  // .w: pin slot
uniform sampler2D uPins;  // target xyz, stiffness (< 0: hard pin)
uniform int uCount;
uniform float uBound;
uniform float uMaxMove;   // largest node move this step (the settle method's per-frame cap / steps); 1e30: none
#ifdef COMPENSATED
uniform sampler2D uLo;    // xyz: the low part of the position that x could not hold
uniform float uOne;       // 1.0, opaque to the compiler: keeps (x1 − x) from being simplified to the update
#endif

#ifdef CONTACT
// @contact-limit
#endif

layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outVel;
#ifdef COMPENSATED
layout(location = 2) out vec4 outLo;
#define WRITE_LO(value) outLo = value
#else
#define WRITE_LO(value)
#endif

bool finite3(vec3 a) {
  return all(lessThan(abs(a), vec3(1e30)));
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int w = textureSize(uPos, 0).x;
  if (t.y * w + t.x >= uCount) {
    outPos = vec4(0.0); outVel = vec4(0.0); WRITE_LO(vec4(0.0));
    return;
  }
  vec4 p4 = texelFetch(uPos, t, 0);
  int slot = int(texelFetch(uInfo, t, 0).w);
  if (slot >= 0) {
    int pw = textureSize(uPins, 0).x;
    vec4 pin = texelFetch(uPins, ivec2(slot % pw, slot / pw), 0);
    if (pin.w < 0.0) {
      outPos = vec4(pin.xyz, p4.w);
      outVel = vec4(0.0);
      WRITE_LO(vec4(0.0));
      return;
    }
  }
  vec4 f4 = texelFetch(uForce, t, 0);
  vec4 mixing = texelFetch(uMix, ivec2(0), 0);
  float m = texelFetch(uMass, t, 0).x;
  vec3 v = mixing.x > 0.0 ? vec3(0.0) : texelFetch(uVel, t, 0).xyz;
  float dt = mixing.w;
  v += (dt / m) * f4.xyz;
  v = mixing.y * v + (mixing.z / m) * f4.xyz;
#ifdef CONTACT
  v *= contactShare(t, p4.xyz, dt * v, texelFetch(uVel, t, 0).w);
#endif
  float move = dt * length(v);
  if (move > uMaxMove) v *= uMaxMove / move; // a speed limit: the step and the velocity shortened together
#ifdef COMPENSATED
  vec3 y = dt * v + texelFetch(uLo, t, 0).xyz;
  vec3 x1 = (p4.xyz + y) * uOne;
  vec3 lo1 = y - (x1 - p4.xyz);
#else
  vec3 x1 = p4.xyz + dt * v;
  vec3 lo1 = vec3(0.0);
#endif
  if (f4.w == 0.0 && finite3(v) && finite3(lo1) && all(lessThanEqual(abs(x1), vec3(uBound)))) {
    outPos = vec4(x1, p4.w);
    outVel = vec4(v, 0.0);
    WRITE_LO(vec4(lo1, 0.0));
  } else {
    outPos = vec4(p4.xyz, 1.0);
    outVel = vec4(0.0);
    WRITE_LO(vec4(0.0));
  }
}
