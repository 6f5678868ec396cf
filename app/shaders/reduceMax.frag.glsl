// Health check, levels 1…: max over BLOCK×BLOCK tiles, down to one texel. A pyramid, because one pass that read
// every node into a single texel would run on one shader invocation. The flags are ≥ 0, so the max starts at 0.
precision highp float;
precision highp int;
precision highp sampler2D;

#define OP_MAX 1

uniform sampler2D uSrc;

out vec4 outMax;

// @reduce-tile

void main() {
  outMax = reduceTile(uSrc, ivec2(gl_FragCoord.xy), BLOCK, vec4(0.0));
}
