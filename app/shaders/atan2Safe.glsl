// atan2 built from the one-argument atan. SwiftShader's atan(y, x) gave −π where float64 atan2 gave ~−1e-18
// (a nearly flat crease read as fully folded): this form keeps |ratio| ≤ 1 and takes quadrants from explicit signs.
// One atan, the quadrant picked by selects: SwiftShader runs both sides of a per-lane branch, so the branchy form
// paid for two atans and two divisions a call (same results: the selects pick what its branches returned).
// Spliced in at a `// @atan2-safe` line (app/gpgpu/shaderChunks.ts); the pass defines PI before it.
float atan2Safe(float y, float x) {
  bool xMajor = abs(x) >= abs(y);
  float a = atan((xMajor ? y : x) / (xMajor ? x : y)); // 0/0 when both are 0: not taken below
  float fromX = x > 0.0 ? a : (y >= 0.0 ? a + PI : a - PI);
  float fromY = (y > 0.0 ? 0.5 * PI : -0.5 * PI) - a;
  return xMajor ? (x == 0.0 ? 0.0 : fromX) : fromY;
}
