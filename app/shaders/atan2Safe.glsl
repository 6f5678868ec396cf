// atan2 built from the one-argument atan. SwiftShader's atan(y, x) gave −π where float64 atan2 gave ~−1e-18
// (a nearly flat crease read as fully folded): this form keeps |ratio| ≤ 1 and takes quadrants from explicit signs.
// Spliced in at a `// @atan2-safe` line (app/gpgpu/shaderChunks.ts); the pass defines PI before it.
float atan2Safe(float y, float x) {
  if (abs(x) >= abs(y)) {
    if (x == 0.0) return 0.0;
    float a = atan(y / x);
    if (x > 0.0) return a;
    return y >= 0.0 ? a + PI : a - PI;
  }
  float a = atan(x / y);
  return (y > 0.0 ? 0.5 * PI : -0.5 * PI) - a;
}
