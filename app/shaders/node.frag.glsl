// Pass 2 of a step, one texel per node, three outputs (MRT): gathers every force on the node through its CSR lists
// (beams, creases from pass 1, faces), then integrates (semi-implicit Euler: v += F/m dt, x += v dt), the position
// update compensated (Kahan): near rest the over-damped creep dt·v falls below half an ulp of x and a plain
// float32 x += dt·v drops it, so the solver stalls (bench/experiments/f32Creep.ts); the part x could not take is kept in a
// third output and added to the next update. Without COMPENSATED (GpuSolver.compensatedPositions = false, for
// comparisons) the update is the plain one and there are two outputs.
// With FIRE_FORCES defined (the relaxations' force pass) the same gather runs without damping and writes the force and this
// node's share of FIRE's global sums instead of integrating: FIRE's update needs those sums first.
// FIRE_FORCES with PRECISE (on a compensated state): edge vectors from positions hi + lo (the
// third state attachment) and each bar's stretch |d| − L0 in two-float arithmetic (twoFloat.glsl). In plain
// float32 the stretch carries ~ulp(|d|) of rounding, × EA/L0 ~1e-2 of force noise per bar at EA 1e5: far above
// the folding forces near equilibrium, so P = F·v turned to noise and FIRE stalled (bench/experiments/f32Fire.ts).
// With CONTACT (self-contact on, app/gpgpu/GpuContact.ts) the node also adds its contact force (gathered by
// contactGather.frag.glsl) and bounds its step (contactLimit.glsl): explicit, here; FIRE, in fireUpdate.frag.glsl,
// to which FIRE_FORCES hands the node's room in outVelF.w.
// Velocity and position come out of one pass because both need only this node's force: a separate position pass
// would only re-read what this one already has.
precision highp float;
precision highp int;
precision highp sampler2D;

// Sampler order = texture unit order (three numbers units by active uniform): the ones that change every step
// first, so the crease pass (crease.frag.glsl, same rule) and this one overwrite only units that change anyway.
uniform sampler2D uPos;           // xyz, w: sticky "went non-finite" marker
uniform sampler2D uVel;
uniform sampler2D uCreaseFlapI;   // from pass 1: τ ∇_i θ, a
uniform sampler2D uCreaseFlapL;   // from pass 1: τ ∇_l θ, b
uniform sampler2D uAdjacency;     // beam CSR start, end, crease CSR start, end
uniform sampler2D uInfo;          // face CSR start, end, mass, pin slot (−1 none)
uniform sampler2D uBeamEntries;   // other node's texel xy, rest length, damping mass
uniform sampler2D uCreaseEntries; // crease texel xy, role
uniform sampler2D uFaceEntries;   // packed texel of the next corner, of the previous corner; rest angle here, at next
uniform sampler2D uPins;          // target xyz, stiffness (< 0: hard pin)
uniform int uCount;
uniform float uDt;
uniform float uEA;
uniform float uZeta;
uniform float uKFace;
uniform float uBound;             // |x| beyond this is a blow-up (the health check's bound)
#ifdef FIRE_FORCES
uniform sampler2D uMass;          // .x: FIRE's per-node Gershgorin mass
layout(location = 0) out vec4 outForce; // F (pins, pulls included), w: 1 when F was not finite (then F = 0)
layout(location = 1) out vec4 outTerms; // F·v, m|v|², |F|²/m, |F|² (v filtered): summed by app/gpgpu/Reduction.ts
layout(location = 2) out vec4 outVelF;  // v after the axial filter (= v when uAxialDamping is 0)
uniform float uAxialDamping;      // ζ of a dashpot along each bar, on FIRE's velocity (see below)
#ifdef PRECISE
uniform sampler2D uLo;            // position compensation: the node is at uPos + uLo
// @two-float
#endif
#elif defined(COMPENSATED)
uniform sampler2D uLo;            // xyz: the low part of the position that x could not hold (Kahan compensation)
uniform float uOne;               // 1.0, opaque to the compiler: keeps (x1 − x) from being simplified to the update
layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outVel;
layout(location = 2) out vec4 outLo;
#else
layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outVel;
#endif
#ifdef CONTACT
uniform sampler2D uCreaseAngle;   // crease state 0: w the hinge barrier's room (crease.frag.glsl, CONTACT)
// @contact-limit
#endif
#if !defined(FIRE_FORCES) && defined(COMPENSATED)
#define WRITE_LO(value) outLo = value
#else
#define WRITE_LO(value)
#endif

const float PI = 3.141592653589793;

vec4 fetch(sampler2D s, int i) {
  int w = textureSize(s, 0).x;
  return texelFetch(s, ivec2(i % w, i / w), 0);
}

// A node's texel packed into one exact float: x + 4096·y (app/gpgpu/packModel.ts).
ivec2 unpackTexel(float f) {
  int p = int(f);
  return ivec2(p & 4095, p >> 12);
}

// CSR entries are walked with a 2D cursor, so the loops do no integer division.
ivec2 cursorAt(int i, int w) {
  return ivec2(i % w, i / w);
}
void advance(inout ivec2 c, int w) {
  c.x++;
  if (c.x == w) { c.x = 0; c.y++; }
}

bool finite3(vec3 a) {
  // NaN fails every comparison, so this is false for NaN and ±Inf alike (as is the bound test on x below).
  return all(lessThan(abs(a), vec3(1e30)));
}

// @atan2-safe

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int w = textureSize(uPos, 0).x;
  int node = t.y * w + t.x;
  if (node >= uCount) {
#ifdef FIRE_FORCES
    outForce = vec4(0.0); outTerms = vec4(0.0); outVelF = vec4(0.0);
#else
    outPos = vec4(0.0); outVel = vec4(0.0); WRITE_LO(vec4(0.0));
#endif
    return;
  }
  vec4 p4 = texelFetch(uPos, t, 0);
  vec3 x = p4.xyz;
#ifdef PRECISE
  vec3 xLo = texelFetch(uLo, t, 0).xyz;
#endif
  vec3 v = texelFetch(uVel, t, 0).xyz;
  vec4 adj = texelFetch(uAdjacency, t, 0);
  vec4 info = texelFetch(uInfo, t, 0);

  int slot = int(info.w);
  // The pin table is one row (PinTable.ts): the slot is the texel's x, no integer division.
  vec4 pin = slot >= 0 ? texelFetch(uPins, ivec2(max(slot, 0), 0), 0) : vec4(0.0);
  if (slot >= 0 && pin.w < 0.0) {
#ifdef FIRE_FORCES
    // Hard pin: no force, no velocity, nothing in the sums (the CPU FIRE zeroes pinned forces too).
    outForce = vec4(0.0); outTerms = vec4(0.0); outVelF = vec4(0.0);
#else
    // Hard pin: the node sits exactly at its target.
    outPos = vec4(pin.xyz, p4.w);
    outVel = vec4(0.0);
    WRITE_LO(vec4(0.0));
#endif
    return;
  }

  vec3 f = vec3(0.0);
#ifdef FIRE_FORCES
  float mSelf = texelFetch(uMass, t, 0).x;
  vec3 dv = vec3(0.0);
#endif
  // Axial beams, E = ½ k (l − l0)², k = EA / l0, damped by c = 2ζ√(k m) on the neighbour's relative velocity.
  int bw = textureSize(uBeamEntries, 0).x;
  int bEnd = int(adj.y);
  ivec2 cur = cursorAt(int(adj.x), bw);
  for (int e = int(adj.x); e < bEnd; e++) {
    vec4 b = texelFetch(uBeamEntries, cur, 0);
    advance(cur, bw);
    ivec2 ot = ivec2(b.xy);
#ifdef PRECISE
    vec3 d, dLo;
    tfEdge(texelFetch(uPos, ot, 0).xyz, texelFetch(uLo, ot, 0).xyz, x, xLo, d, dLo);
    float l = length(d);
    float stretch = tfStretch(d, dLo, b.z, l);
#else
    vec3 d = texelFetch(uPos, ot, 0).xyz - x;
    float l = length(d);
    float stretch = l - b.z;
#endif
    float k = uEA / b.z;
    if (l > 0.0) f += (k * stretch / l) * d;
#ifdef FIRE_FORCES
    // Axial dashpot, c = 2ζ√(k·min m), on the bar's stretching rate only: a folding mechanism does not stretch
    // bars, so it is left undamped, while the axial ringing that float32 rounding feeds (and an undamped
    // integrator would keep) dies out. An impulse on v before FIRE's decisions, not a force.
    if (uAxialDamping > 0.0 && l > 0.0) {
      vec3 dh = d / l;
      float c = 2.0 * uAxialDamping * sqrt(k * min(mSelf, texelFetch(uMass, ot, 0).x));
      dv += (c * dot(texelFetch(uVel, ot, 0).xyz - v, dh)) * dh;
    }
#else
    f += (2.0 * uZeta * sqrt(k * b.w)) * (texelFetch(uVel, ot, 0).xyz - v);
#endif
  }
  // Creases: τ ∇θ with ∇_j = (a−1)∇_i − b∇_l, ∇_k = (b−1)∇_l − a∇_i.
#ifdef CONTACT
  float room = 1e30; // the longest step contact allows this node: its hinges' rooms, half its pairs' share
#endif
  int cw = textureSize(uCreaseEntries, 0).x;
  int cEnd = int(adj.w);
  cur = cursorAt(int(adj.z), cw);
  for (int e = int(adj.z); e < cEnd; e++) {
    vec4 ce = texelFetch(uCreaseEntries, cur, 0);
    advance(cur, cw);
    ivec2 ct = ivec2(ce.xy);
    int role = int(ce.z);
    vec4 fi = texelFetch(uCreaseFlapI, ct, 0);
    vec4 fl = texelFetch(uCreaseFlapL, ct, 0);
#ifdef CONTACT
    room = min(room, texelFetch(uCreaseAngle, ct, 0).w);
#endif
    // The role's coefficients of τ∇_iθ and τ∇_lθ by selects, one multiply-add: an if-chain on the role (per lane)
    // ran all four bodies under masks. Same sums: role 0 adds fi + 0·fl, role 3 0·fi + fl.
    float ci = role == 0 ? 1.0 : (role == 1 ? fi.w - 1.0 : (role == 2 ? -fi.w : 0.0));
    float cl = role == 0 ? 0.0 : (role == 1 ? -fl.w : (role == 2 ? fl.w - 1.0 : 1.0));
    f += ci * fi.xyz + cl * fl.xyz;
  }
  // Face-angle springs, E = ½ kFace Σ (α − α0)² over the three corners of each face touching this node.
  if (uKFace != 0.0) {
    int fw = textureSize(uFaceEntries, 0).x;
    int fEnd = int(info.y);
    cur = cursorAt(int(info.x), fw);
    for (int e = int(info.x); e < fEnd; e++) {
      vec4 fe = texelFetch(uFaceEntries, cur, 0);
      vec3 a0 = vec3(fe.z, fe.w, PI - fe.z - fe.w);
      advance(cur, fw);
      vec3 p1 = texelFetch(uPos, unpackTexel(fe.x), 0).xyz;
      vec3 p2 = texelFetch(uPos, unpackTexel(fe.y), 0).xyz;
#ifdef PRECISE
      vec3 u = (p1 - x) + (texelFetch(uLo, unpackTexel(fe.x), 0).xyz - xLo);
      vec3 vv = (p2 - x) + (texelFetch(uLo, unpackTexel(fe.y), 0).xyz - xLo);
#else
      vec3 u = p1 - x;
      vec3 vv = p2 - x;
#endif
      vec3 nrm = cross(u, vv);
      float nl = length(nrm);
      float lu = dot(u, u);
      float lv = dot(vv, vv);
#ifdef PRECISE
      vec3 s = vv - u;
#else
      vec3 s = p2 - p1;
#endif
      // Degenerate corner: no direction to move in (the CPU guard, |u × v| > ε·l²).
      if (!(nl > 1e-14 * sqrt(lu * lv)) || lu == 0.0 || lv == 0.0) continue;
      float al0 = atan2Safe(nl, dot(u, vv));
      float al1 = atan2Safe(nl, dot(s, -u));
      float al2 = atan2Safe(nl, dot(-vv, -s));
      // Corner at p1 = (p1, p2, me): me is its "p2", ∂α1/∂me = (N × (me − p1)) / (|N| |u|²) = −(N × u) / (|N| |u|²).
      // Corner at p2 = (p2, me, p1): me is its "p1", ∂α2/∂me = (N × v) / (|N| |v|²). The corner at me: −(both), as
      // cornerAngle() in app/model/faceForces.ts. Each cross product once (they were formed twice: same values).
      vec3 g1 = -cross(nrm, u) / (nl * lu);
      vec3 g2 = cross(nrm, vv) / (nl * lv);
      vec3 g0 = -(g1 + g2);
      f -= uKFace * ((al0 - a0.x) * g0 + (al1 - a0.y) * g1 + (al2 - a0.z) * g2);
    }
  }
  if (slot >= 0) f += pin.w * (pin.xyz - x); // a pull: spring toward the target
#ifdef CONTACT
  vec4 contact = texelFetch(uContact, t, 0);
  f += contact.xyz;
  room = min(room, 0.45 * contact.w); // CLOSE_SHARE / 2: a pair's two sides together close at most 0.9 of its gap
#endif

#ifdef FIRE_FORCES
  // A non-finite force is dropped (and flagged, so the update holds the node and the health check recovers):
  // one bad node must not turn the global sums, and with them every node, into NaN.
  float bad = finite3(f) ? 0.0 : 1.0;
  if (bad > 0.0) f = vec3(0.0);
  v += dv / mSelf;
  float f2 = dot(f, f);
  outForce = vec4(f, bad);
  outTerms = vec4(dot(f, v), mSelf * dot(v, v), f2 / mSelf, f2);
#ifdef CONTACT
  outVelF = vec4(v, room);
#else
  outVelF = vec4(v, 0.0);
#endif
#else
  vec3 v1 = v + (uDt / info.z) * f;
#ifdef CONTACT
  // The step dt·v1 as far as contact allows; the velocity of a node held back scaled alike (as ContactTerm.limit).
  float share = contactShare(t, x, uDt * v1, room);
  v1 *= share;
#endif
  // Compensated x += dt·v: y is the update plus what earlier updates left over; x1 − x is what x actually took.
#ifdef COMPENSATED
  vec3 y = uDt * v1 + texelFetch(uLo, t, 0).xyz;
  vec3 x1 = (x + y) * uOne;
  vec3 lo1 = y - (x1 - x);
#else
  vec3 x1 = x + uDt * v1;
  vec3 lo1 = vec3(0.0);
#endif
  if (finite3(v1) && finite3(lo1) && all(lessThanEqual(abs(x1), vec3(uBound)))) {
    outPos = vec4(x1, p4.w);
    outVel = vec4(v1, 0.0);
    WRITE_LO(vec4(lo1, 0.0));
  } else {
    // Never write NaN/Inf (or a blown-up position) into the texture that is rendered: hold the last position and
    // mark the node for the health check, which restores the last good snapshot.
    outPos = vec4(x, 1.0);
    outVel = vec4(0.0);
    WRITE_LO(vec4(0.0));
  }
#endif
}
