// State copies: load/reset (rest state in), snapshots (state out, kept only when the health flag is clean:
// SELECT) and restores (snapshot back in). One texel to one texel, OUTPUTS attachments at once.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSrc0;
uniform sampler2D uSrc1;
#ifdef SELECT
uniform sampler2D uOld0;
uniform sampler2D uOld1;
uniform sampler2D uFlag; // 1×1, .x > 0: the state is bad, keep the old copy
#endif

layout(location = 0) out vec4 out0;
#if OUTPUTS >= 2
layout(location = 1) out vec4 out1;
#endif
#if OUTPUTS >= 3
layout(location = 2) out vec4 out2;
#endif

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(uSrc0, t, 0);
  vec4 b = texelFetch(uSrc1, t, 0);
#ifdef SELECT
  if (texelFetch(uFlag, ivec2(0), 0).x > 0.0) {
    a = texelFetch(uOld0, t, 0);
    b = texelFetch(uOld1, t, 0);
  }
#endif
  out0 = a;
#if OUTPUTS >= 2
  out1 = b;
#endif
#if OUTPUTS >= 3
  out2 = vec4(0.0);
#endif
}
