// Two-float ("double-float") arithmetic, spliced into a pass where `// @two-float` stands (app/gpgpu/twoFloat.ts):
// a value is an unevaluated sum hi + lo of two float32 numbers, ~44 significant bits. GPU FIRE needs it where
// float32 rounding times a stiff constant would swamp the soft folding forces it minimises: a bar's stretch
// |d| − L0 (× EA 1e5) and a hinge's sin/cos parts (× kFacet 1e4). Emulated and measured first in bench/experiments/f32Fire.ts
// (twin: bench/experiments/twoFloat.ts). Knuth's TwoSum, Dekker's split and TwoProduct (every partial product exact, so FMA
// contraction cannot spoil it). Each sum whose rounding error is recovered is multiplied by uOne (1.0, opaque to
// the compiler) and the split constant is a uniform, so no compiler can simplify (a + b) − a to b.
uniform float uOne;   // 1.0
uniform float uSplit; // 4097.0 = 2^12 + 1

void tfSum(float a, float b, out float s, out float e) {
  s = (a + b) * uOne;
  float bb = (s - a) * uOne;
  e = (a - (s - bb)) + (b - bb);
}
void tfSum(vec3 a, vec3 b, out vec3 s, out vec3 e) {
  s = (a + b) * uOne;
  vec3 bb = (s - a) * uOne;
  e = (a - (s - bb)) + (b - bb);
}
// a + b when |a| ≥ |b|.
void tfQuick(float a, float b, out float s, out float e) {
  s = (a + b) * uOne;
  e = b - (s - a);
}
void tfQuick(vec3 a, vec3 b, out vec3 s, out vec3 e) {
  s = (a + b) * uOne;
  e = b - (s - a);
}
void tfSplit(vec3 a, out vec3 h, out vec3 l) {
  vec3 c = uSplit * a;
  h = c - (c - a) * uOne;
  l = a - h;
}
void tfProd(vec3 a, vec3 b, out vec3 p, out vec3 e) {
  p = (a * b) * uOne;
  vec3 ah, al, bh, bl;
  tfSplit(a, ah, al);
  tfSplit(b, bh, bl);
  e = (((ah * bh - p) + ah * bl) + al * bh) + al * bl;
}
void tfAdd(float ah, float al, float bh, float bl, out float h, out float l) {
  float s, e;
  tfSum(ah, bh, s, e);
  tfQuick(s, (al + bl) + e, h, l);
}
void tfAdd(vec3 ah, vec3 al, vec3 bh, vec3 bl, out vec3 h, out vec3 l) {
  vec3 s, e;
  tfSum(ah, bh, s, e);
  tfQuick(s, (al + bl) + e, h, l);
}
void tfMul(vec3 ah, vec3 al, vec3 bh, vec3 bl, out vec3 h, out vec3 l) {
  vec3 p, e;
  tfProd(ah, bh, p, e);
  tfQuick(p, e + (ah * bl + al * bh), h, l);
}
// a − b of two positions stored as hi + lo (the compensated state): the exact difference of the hi parts plus
// the difference of the lo parts.
void tfEdge(vec3 aHi, vec3 aLo, vec3 bHi, vec3 bLo, out vec3 h, out vec3 l) {
  vec3 s, e;
  tfSum(aHi, -bHi, s, e);
  tfQuick(s, e + (aLo - bLo), h, l);
}
void tfCross(vec3 ah, vec3 al, vec3 bh, vec3 bl, out vec3 h, out vec3 l) {
  vec3 ph, pl, qh, ql;
  tfMul(ah.yzx, al.yzx, bh.zxy, bl.zxy, ph, pl);
  tfMul(ah.zxy, al.zxy, bh.yzx, bl.yzx, qh, ql);
  tfAdd(ph, pl, -qh, -ql, h, l);
}
// x + y + z of the two-float vector (vh, vl), in two-float.
void tfSum3(vec3 vh, vec3 vl, out float h, out float l) {
  tfAdd(vh.x, vl.x, vh.y, vl.y, h, l);
  tfAdd(h, l, vh.z, vl.z, h, l);
}
// (ah + al)·(bh + bl) in two-float, rounded once to float32.
float tfDot(vec3 ah, vec3 al, vec3 bh, vec3 bl) {
  vec3 ph, pl;
  tfMul(ah, al, bh, bl, ph, pl);
  float h, l;
  tfSum3(ph, pl, h, l);
  return h + l;
}
// |d| − L0 of the two-float vector d (length `len` in float32): |d|² − L0² in two-float, over |d| + L0.
float tfStretch(vec3 dh, vec3 dl, float l0, float len) {
  vec3 sh, sl;
  tfMul(dh, dl, dh, dl, sh, sl);
  float h, l;
  tfSum3(sh, sl, h, l);
  vec3 rh, rl;
  tfProd(vec3(l0), vec3(l0), rh, rl);
  tfAdd(h, l, -rh.x, -rl.x, h, l);
  return (h + l) / (len + l0);
}
