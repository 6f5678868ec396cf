// One level of a reduction pyramid (app/gpgpu/Reduction.ts): each output texel sums (or, with OP_MAX, takes the
// max of) a uBlock×uBlock tile of the level below, all four channels at once. A pyramid rather than one texel
// reading everything, so that big inputs spread over many invocations.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSrc;
uniform int uBlock;

out vec4 outValue;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uSrc, 0);
  ivec2 lo = t * uBlock;
  ivec2 hi = min(lo + uBlock, size);
#ifdef OP_MAX
  vec4 acc = vec4(-3.4e38);
#else
  vec4 acc = vec4(0.0);
#endif
  for (int y = lo.y; y < hi.y; y++) {
    for (int x = lo.x; x < hi.x; x++) {
      vec4 s = texelFetch(uSrc, ivec2(x, y), 0);
#ifdef OP_MAX
      acc = max(acc, s);
#else
      acc += s;
#endif
    }
  }
  outValue = acc;
}
