// One texel of a reduction pyramid: the sum of the block×block tile of `src` at t·block (clipped to its size), or
// with OP_MAX defined its max, starting from `init`. Spliced in at a `// @reduce-tile` line (app/gpgpu/shaderChunks.ts).
vec4 reduceTile(sampler2D src, ivec2 t, int block, vec4 init) {
  ivec2 lo = t * block;
  ivec2 hi = min(lo + block, textureSize(src, 0));
  vec4 acc = init;
  for (int y = lo.y; y < hi.y; y++) {
    for (int x = lo.x; x < hi.x; x++) {
      vec4 s = texelFetch(src, ivec2(x, y), 0);
#ifdef OP_MAX
      acc = max(acc, s);
#else
      acc += s;
#endif
    }
  }
  return acc;
}
