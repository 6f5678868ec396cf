// Moves fixed-pinned nodes onto their targets (zero velocity) right when setPins is called, before the next step,
// as the CPU solver does: without it the neighbours would see the old position for one step. Run once per
// setPins that has fixed pins, not per step (the node pass keeps them there).
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;
uniform sampler2D uVel;
#ifdef COMPENSATED
uniform sampler2D uLo;   // position compensation (node.frag.glsl): carried, zeroed on a fixed pin
#endif
uniform sampler2D uInfo; // .w: pin slot
uniform sampler2D uPins; // target xyz, stiffness (< 0: fixed)
uniform int uCount;

layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outVel;
#ifdef COMPENSATED
layout(location = 2) out vec4 outLo;
#endif

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  vec4 p = texelFetch(uPos, t, 0);
  vec4 v = texelFetch(uVel, t, 0);
#ifdef COMPENSATED
  vec4 lo = texelFetch(uLo, t, 0);
#else
  vec4 lo = vec4(0.0);
#endif
  int slot = int(texelFetch(uInfo, t, 0).w);
  if (slot >= 0 && t.y * textureSize(uPos, 0).x + t.x < uCount) {
    int w = textureSize(uPins, 0).x;
    vec4 pin = texelFetch(uPins, ivec2(slot % w, slot / w), 0);
    if (pin.w < 0.0) {
      p.xyz = pin.xyz;
      v = vec4(0.0);
      lo = vec4(0.0);
    }
  }
  outPos = p;
  outVel = v;
#ifdef COMPENSATED
  outLo = lo;
#endif
}
