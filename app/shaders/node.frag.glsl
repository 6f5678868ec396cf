// Pass 2 of a step, one texel per node, two outputs (MRT): gathers every force on the node through its CSR lists
// (beams, creases from pass 1, faces), then integrates (semi-implicit Euler: v += F/m dt, x += v dt).
// Velocity and position come out of one pass because both need only this node's force: a separate position pass
// would only re-read what this one already has.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;           // xyz, w: sticky "went non-finite" marker
uniform sampler2D uVel;
uniform sampler2D uAdjacency;     // beam CSR start, end, crease CSR start, end
uniform sampler2D uInfo;          // face CSR start, end, mass, pin slot (−1 none)
uniform sampler2D uBeamEntries;   // other node, rest length, damping mass
uniform sampler2D uCreaseEntries; // crease, role
uniform sampler2D uCreaseFlapI;   // from pass 1: τ ∇_i θ, a
uniform sampler2D uCreaseFlapL;   // from pass 1: τ ∇_l θ, b
uniform sampler2D uFaceEntries;   // next corner, previous corner
uniform sampler2D uFaceAngles;    // rest angles at this, next, previous corner
uniform sampler2D uPins;          // target xyz, stiffness (< 0: hard pin)
uniform int uCount;
uniform float uDt;
uniform float uEA;
uniform float uZeta;
uniform float uKFace;

layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outVel;

vec4 fetch(sampler2D s, int i) {
  int w = textureSize(s, 0).x;
  return texelFetch(s, ivec2(i % w, i / w), 0);
}

bool finite3(vec3 a) {
  // NaN fails every comparison, so this is false for NaN and ±Inf alike.
  return all(lessThan(abs(a), vec3(1e30)));
}

// ∂α/∂p0 of the corner angle at p0 of triangle (p0, p1, p2), as cornerAngle() in app/model/faceForces.ts.
vec3 cornerGradient(vec3 u, vec3 v, vec3 nrm, float nl) {
  vec3 g1 = -cross(nrm, u) / (nl * dot(u, u));
  vec3 g2 = cross(nrm, v) / (nl * dot(v, v));
  return -(g1 + g2);
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int w = textureSize(uPos, 0).x;
  int node = t.y * w + t.x;
  if (node >= uCount) {
    outPos = vec4(0.0); outVel = vec4(0.0);
    return;
  }
  vec4 p4 = texelFetch(uPos, t, 0);
  vec3 x = p4.xyz;
  vec3 v = texelFetch(uVel, t, 0).xyz;
  vec4 adj = texelFetch(uAdjacency, t, 0);
  vec4 info = texelFetch(uInfo, t, 0);

  int slot = int(info.w);
  vec4 pin = slot >= 0 ? fetch(uPins, slot) : vec4(0.0);
  if (slot >= 0 && pin.w < 0.0) {
    // Hard pin: the node sits exactly at its target.
    outPos = vec4(pin.xyz, p4.w);
    outVel = vec4(0.0);
    return;
  }

  vec3 f = vec3(0.0);
  // Axial beams, E = ½ k (l − l0)², k = EA / l0, damped by c = 2ζ√(k m) on the neighbour's relative velocity.
  int bEnd = int(adj.y);
  for (int e = int(adj.x); e < bEnd; e++) {
    vec4 b = fetch(uBeamEntries, e);
    int o = int(b.x);
    ivec2 ot = ivec2(o % w, o / w);
    vec3 d = texelFetch(uPos, ot, 0).xyz - x;
    float l = length(d);
    float k = uEA / b.y;
    if (l > 0.0) f += (k * (l - b.y) / l) * d;
    f += (2.0 * uZeta * sqrt(k * b.z)) * (texelFetch(uVel, ot, 0).xyz - v);
  }
  // Creases: τ ∇θ with ∇_j = (a−1)∇_i − b∇_l, ∇_k = (b−1)∇_l − a∇_i.
  int cEnd = int(adj.w);
  for (int e = int(adj.z); e < cEnd; e++) {
    vec4 ce = fetch(uCreaseEntries, e);
    int c = int(ce.x);
    int role = int(ce.y);
    vec4 fi = fetch(uCreaseFlapI, c);
    vec4 fl = fetch(uCreaseFlapL, c);
    if (role == 0) f += fi.xyz;
    else if (role == 1) f += (fi.w - 1.0) * fi.xyz - fl.w * fl.xyz;
    else if (role == 2) f += (fl.w - 1.0) * fl.xyz - fi.w * fi.xyz;
    else f += fl.xyz;
  }
  // Face-angle springs, E = ½ kFace Σ (α − α0)² over the three corners of each face touching this node.
  if (uKFace != 0.0) {
    int fEnd = int(info.y);
    for (int e = int(info.x); e < fEnd; e++) {
      vec4 fe = fetch(uFaceEntries, e);
      vec3 a0 = fetch(uFaceAngles, e).xyz;
      int n1 = int(fe.x);
      int n2 = int(fe.y);
      vec3 p1 = texelFetch(uPos, ivec2(n1 % w, n1 / w), 0).xyz;
      vec3 p2 = texelFetch(uPos, ivec2(n2 % w, n2 / w), 0).xyz;
      vec3 u = p1 - x;
      vec3 vv = p2 - x;
      vec3 nrm = cross(u, vv);
      float nl = length(nrm);
      float lu = dot(u, u);
      float lv = dot(vv, vv);
      vec3 s = p2 - p1;
      // Degenerate corner: no direction to move in (the CPU guard, |u × v| > ε·l²).
      if (!(nl > 1e-14 * sqrt(lu * lv)) || lu == 0.0 || lv == 0.0) continue;
      float al0 = atan(nl, dot(u, vv));
      float al1 = atan(nl, dot(s, -u));
      float al2 = atan(nl, dot(-vv, -s));
      // Corner at me: full gradient. Corner at p1 = (p1, p2, me): me is its "p2". Corner at p2 = (p2, me, p1): me is its "p1".
      vec3 g0 = cornerGradient(u, vv, nrm, nl);
      vec3 w1 = -u;  // me − p1
      vec3 g1 = cross(nrm, w1) / (nl * dot(w1, w1));
      vec3 w2 = -vv; // me − p2
      vec3 g2 = -cross(nrm, w2) / (nl * dot(w2, w2));
      f -= uKFace * ((al0 - a0.x) * g0 + (al1 - a0.y) * g1 + (al2 - a0.z) * g2);
    }
  }
  if (slot >= 0) f += pin.w * (pin.xyz - x); // a pull: spring toward the target

  vec3 v1 = v + (uDt / info.z) * f;
  vec3 x1 = x + uDt * v1;
  if (finite3(x1) && finite3(v1)) {
    outPos = vec4(x1, p4.w);
    outVel = vec4(v1, 0.0);
  } else {
    // Never write NaN/Inf into the texture that is rendered: hold the last position, mark the node for the
    // health check (which restores the last good snapshot).
    outPos = vec4(x, 1.0);
    outVel = vec4(0.0);
  }
}
