// One level of a reduction pyramid (app/gpgpu/Reduction.ts): each output texel sums (or, with OP_MAX, takes the
// max of) a uBlock×uBlock tile of the level below, all four channels at once. A pyramid rather than one texel
// reading everything, so that big inputs spread over many invocations.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSrc;
uniform int uBlock;

out vec4 outValue;

// @reduce-tile

void main() {
#ifdef OP_MAX
  vec4 init = vec4(-3.4e38);
#else
  vec4 init = vec4(0.0);
#endif
  outValue = reduceTile(uSrc, ivec2(gl_FragCoord.xy), uBlock, init);
}
