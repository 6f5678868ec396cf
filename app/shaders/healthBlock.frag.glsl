// Health check, level 0: each output texel scans a BLOCK×BLOCK tile of node state and of crease angles, and reports
// whether any node went non-finite (or was marked so by the node pass) or left the blow-up bound, or any crease angle
// went non-finite (a NaN angle in the snapshot would be restored forever). Exists because NaN must be found on the
// GPU: the CPU only ever reads back the final 1×1 flag, asynchronously.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;
uniform sampler2D uVel;
uniform sampler2D uAngle; // crease state: unwrapped angle in .x
uniform int uCount;
uniform int uCreaseCount;
uniform float uBound; // |x| beyond this is a blow-up

out vec4 outFlag; // bad (0/1), max |x|, max |v|, 0

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uPos, 0);
  ivec2 csize = textureSize(uAngle, 0);
  float bad = 0.0;
  float maxX = 0.0;
  float maxV = 0.0;
  for (int dy = 0; dy < BLOCK; dy++) {
    for (int dx = 0; dx < BLOCK; dx++) {
      ivec2 s = t * BLOCK + ivec2(dx, dy);
      if (s.x < csize.x && s.y < csize.y && s.y * csize.x + s.x < uCreaseCount) {
        if (!(abs(texelFetch(uAngle, s, 0).x) < 1e30)) bad = 1.0;
      }
      if (s.x >= size.x || s.y >= size.y || s.y * size.x + s.x >= uCount) continue;
      vec4 p = texelFetch(uPos, s, 0);
      vec3 v = texelFetch(uVel, s, 0).xyz;
      float ax = max(abs(p.x), max(abs(p.y), abs(p.z)));
      float av = max(abs(v.x), max(abs(v.y), abs(v.z)));
      // Written so that NaN (which fails every comparison) counts as bad.
      if (!(ax <= uBound) || !(av < 1e30) || p.w != 0.0) bad = 1.0;
      else { maxX = max(maxX, ax); maxV = max(maxV, av); }
    }
  }
  outFlag = vec4(bad, maxX, maxV, 0.0);
}
