// Contact, pass 1 of 2 (app/gpgpu/GpuContact.ts): one texel per listed pair drawn (a prefix of the list, in order
// of build distance), node–triangle and edge–edge mixed (an edge–edge pair's first id is stored −1 − id). Closest points and barrier as app/model/contactGeometry.ts and contactBarrier.ts (float32): the force on
// each of the pair's four nodes (the exact negative gradient of b(d)), one attachment per node role, and the pair's
// distance d in out0.w (the step limit's gap). contactGather.frag.glsl adds them per node.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;    // node positions, xyz
uniform sampler2D uPairs;  // node indices: (p, a, b, c) for node–triangle, (−1 − p0, p1, q0, q1) for edge–edge
uniform int uCount;        // pairs drawn: those beyond write zero force, distance 1e30
uniform float uT;          // thickness
uniform float uKappa;      // barrier stiffness

layout(location = 0) out vec4 out0; // force on node 0 (p / p0), w: d
layout(location = 1) out vec4 out1; // on node 1 (a / p1), w: 1 when d < t (in contact)
layout(location = 2) out vec4 out2; // on node 2 (b / q0)
layout(location = 3) out vec4 out3; // on node 3 (c / q1)

vec3 node(float i) {
  int n = int(i);
  int w = textureSize(uPos, 0).x;
  return texelFetch(uPos, ivec2(n % w, n / w), 0).xyz;
}

// Weights of the point of triangle abc closest to p (contactGeometry.ts pointTriangle, the same Voronoi tests).
vec3 pointTriangle(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 ab = b - a, ac = c - a, ap = p - a;
  float d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return vec3(1.0, 0.0, 0.0);
  vec3 bp = p - b;
  float d3 = dot(ab, bp), d4 = dot(ac, bp);
  vec3 cp = p - c;
  float d5 = dot(ab, cp), d6 = dot(ac, cp);
  float vc = d1 * d4 - d3 * d2;
  float vb = d5 * d2 - d1 * d6;
  float va = d3 * d6 - d5 * d4;
  if (d3 >= 0.0 && d4 <= d3) return vec3(0.0, 1.0, 0.0);
  if (d6 >= 0.0 && d5 <= d6) return vec3(0.0, 0.0, 1.0);
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) { float s = d1 / (d1 - d3); return vec3(1.0 - s, s, 0.0); }
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) { float s = d2 / (d2 - d6); return vec3(1.0 - s, 0.0, s); }
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    float s = (d4 - d3) / (d4 - d3 + (d5 - d6));
    return vec3(0.0, 1.0 - s, s);
  }
  float inv = 1.0 / (va + vb + vc);
  float wb = vb * inv, wc = vc * inv;
  return vec3(1.0 - wb - wc, wb, wc);
}

// Parameters (s, t) of the closest points of segments p0p1, q0q1 (contactGeometry.ts segmentSegment).
vec2 segmentSegment(vec3 p0, vec3 p1, vec3 q0, vec3 q1) {
  vec3 u = p1 - p0, v = q1 - q0, r = p0 - q0;
  float a = dot(u, u), e = dot(v, v), f = dot(v, r), c = dot(u, r), b = dot(u, v);
  float denom = a * e - b * b;
  float s = denom > 1e-14 * a * e ? clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  float t = (b * s + f) / e;
  if (t < 0.0) { t = 0.0; s = clamp(-c / a, 0.0, 1.0); }
  else if (t > 1.0) { t = 1.0; s = clamp((b - c) / a, 0.0, 1.0); }
  return vec2(s, t);
}

// −b'(d) for b(d) = −κ (d − t)² ln(d / t), 0 at and beyond t (contactBarrier.ts barrier).
float repulsion(float d) {
  if (d >= uT || d <= 0.0) return 0.0;
  float g = d - uT;
  return uKappa * (2.0 * g * log(d / uT) + g * g / d);
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int k = t.y * textureSize(uPairs, 0).x + t.x;
  out0 = vec4(0.0, 0.0, 0.0, 1e30); out1 = vec4(0.0); out2 = vec4(0.0); out3 = vec4(0.0);
  if (k >= uCount) return;
  vec4 ids = texelFetch(uPairs, t, 0);
  bool edges = ids.x < 0.0;
  vec3 x0 = node(edges ? -1.0 - ids.x : ids.x), x1 = node(ids.y), x2 = node(ids.z), x3 = node(ids.w);
  if (!edges) {
    vec3 w = pointTriangle(x0, x1, x2, x3);
    vec3 n = x0 - (w.x * x1 + w.y * x2 + w.z * x3);
    float d = length(n);
    float s = d > 0.0 ? repulsion(d) / d : 0.0;
    vec3 fc = s * n; // F_p = −b'(d) n̂; corner i gets −w_i F_p
    out0 = vec4(fc, d);
    out1 = vec4(-w.x * fc, d < uT ? 1.0 : 0.0);
    out2 = vec4(-w.y * fc, 0.0);
    out3 = vec4(-w.z * fc, 0.0);
  } else {
    vec2 st = segmentSegment(x0, x1, x2, x3);
    vec3 n = (x0 + st.x * (x1 - x0)) - (x2 + st.y * (x3 - x2));
    float d = length(n);
    float s = d > 0.0 ? repulsion(d) / d : 0.0;
    vec3 fc = s * n;
    out0 = vec4((1.0 - st.x) * fc, d);
    out1 = vec4(st.x * fc, d < uT ? 1.0 : 0.0);
    out2 = vec4(-(1.0 - st.y) * fc, 0.0);
    out3 = vec4(-st.y * fc, 0.0);
  }
}
