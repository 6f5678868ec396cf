// Health check, levels 1…: max over BLOCK×BLOCK tiles, down to one texel. A pyramid, because one pass that read
// every node into a single texel would run on one shader invocation.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSrc;

out vec4 outMax;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uSrc, 0);
  vec4 m = vec4(0.0);
  for (int dy = 0; dy < BLOCK; dy++) {
    for (int dx = 0; dx < BLOCK; dx++) {
      ivec2 s = t * BLOCK + ivec2(dx, dy);
      if (s.x < size.x && s.y < size.y) m = max(m, texelFetch(uSrc, s, 0));
    }
  }
  outMax = m;
}
