// FIRE's global decisions, one texel (app/gpgpu/methods/fire.ts): reads the summed F·v, m|v|², |F|²/m of this step and the
// scalar state of the last one, applies Bitzek et al.'s rule exactly as app/model/fireSolver.ts does, and writes
// the new state and the mixing coefficients every node's update reads. It exists so that the P > 0 decision is
// made on the GPU: no readback per step.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSums;  // 1×1: Σ F·v, Σ m|v|², Σ |F|²/m, Σ |F|²
uniform sampler2D uState; // 1×1: dt, α, steps with P > 0 in a row, restarts (P ≤ 0) so far
uniform int uRestart;     // 1 on the first step after a restart (changed params, pins or fold %); 2 after load/reset
uniform float uDtStart;   // these three already times the health monitor's dt scale
uniform float uDtMax;
uniform float uDtMin;
uniform float uFInc;
uniform float uFDec;
uniform float uAlphaStart;
uniform float uFAlpha;
uniform float uNMin;

layout(location = 0) out vec4 outState; // dt, α, steps with P > 0, restarts
layout(location = 1) out vec4 outMix;   // zero v first (0/1), keep (1 − α), s (α|v|_M / |F|_M⁻¹), dt

bool finite(float a) {
  return abs(a) < 3.0e38; // false for NaN and ±Inf
}

void main() {
  vec4 st = texelFetch(uState, ivec2(0), 0);
  vec4 sums = texelFetch(uSums, ivec2(0), 0);
  float dt = st.x, alpha = st.y, positive = st.z, restarts = st.w;
  float P = sums.x, A = sums.y, B = sums.z;
  float zeroV = 0.0;
  if (uRestart != 0) {
    // As FireSolver.restart(): v = 0, so P = 0 and |v| = 0 this step and neither branch below fires.
    dt = uDtStart; alpha = uAlphaStart; positive = 0.0;
    P = 0.0; A = 0.0; zeroV = 1.0;
    if (uRestart == 2) restarts = 0.0;
  }
  if (!(finite(P) && finite(A) && finite(B))) {
    // Overflowed sums: stop and shrink the step, as the CPU's recover(); mix nothing in.
    zeroV = 1.0; positive = 0.0; alpha = uAlphaStart;
    dt = max(dt * uFDec, uDtMin);
    A = 0.0; P = 0.0; B = 0.0;
  } else if (P > 0.0) {
    positive += 1.0;
    if (positive > uNMin) {
      dt = min(dt * uFInc, uDtMax);
      alpha *= uFAlpha;
    }
  } else if (A > 0.0) {
    // Uphill while moving: stop, restart cautiously. (At rest P = 0 is no sign of overshoot.)
    positive = 0.0;
    dt = max(dt * uFDec, uDtMin);
    alpha = uAlphaStart;
    zeroV = 1.0;
    restarts += 1.0;
  }
  // |v + dt M⁻¹F|²_M expanded into this step's sums (the CPU sums it after the update; same value).
  float vm2 = zeroV > 0.0 ? dt * dt * B : max(A + 2.0 * dt * P + dt * dt * B, 0.0);
  float s = B > 0.0 ? alpha * sqrt(vm2) / sqrt(B) : 0.0;
  float keep = B > 0.0 ? 1.0 - alpha : 1.0;
  outState = vec4(dt, alpha, positive, restarts);
  outMix = vec4(zeroV, keep, s, dt);
}
