// Best rigid alignment of two point sets (least squares), Horn's quaternion form of the Kabsch problem:
// the rotation is the top eigenvector of a symmetric 4×4 matrix, found by Jacobi sweeps (always a proper rotation).

export interface AlignmentError {
  /** Largest node distance after alignment. */
  max: number;
  /** Root mean square node distance after alignment. */
  rms: number;
  /** `moving` rotated and translated onto `fixed`, xyz per node. */
  aligned: Float64Array;
}

/** Aligns `moving` onto `fixed` (xyz per node, same order) and measures what is left. */
export function alignedError(moving: ArrayLike<number>, fixed: ArrayLike<number>): AlignmentError {
  const n = fixed.length / 3;
  if (moving.length !== fixed.length) throw new Error('alignedError: point sets differ in size');
  const ca = [0, 0, 0], cb = [0, 0, 0];
  for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) { ca[d] += moving[3 * v + d] / n; cb[d] += fixed[3 * v + d] / n; }
  // Cross-covariance S = Σ (a − ca)(b − cb)ᵀ.
  const S = new Float64Array(9);
  for (let v = 0; v < n; v++) {
    for (let r = 0; r < 3; r++) {
      const ar = moving[3 * v + r] - ca[r];
      for (let c = 0; c < 3; c++) S[3 * r + c] += ar * (fixed[3 * v + c] - cb[c]);
    }
  }
  const [xx, xy, xz, yx, yy, yz, zx, zy, zz] = S;
  const N = [
    [xx + yy + zz, yz - zy, zx - xz, xy - yx],
    [yz - zy, xx - yy - zz, xy + yx, zx + xz],
    [zx - xz, xy + yx, -xx + yy - zz, yz + zy],
    [xy - yx, zx + xz, yz + zy, -xx - yy + zz],
  ];
  const [q0, q1, q2, q3] = topEigenvector4(N);
  const R = [
    q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2),
    2 * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 - q0 * q1),
    2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
  ];
  const aligned = new Float64Array(3 * n);
  let max = 0, sum = 0;
  for (let v = 0; v < n; v++) {
    const x = moving[3 * v] - ca[0], y = moving[3 * v + 1] - ca[1], z = moving[3 * v + 2] - ca[2];
    let d2 = 0;
    for (let r = 0; r < 3; r++) {
      const p = R[3 * r] * x + R[3 * r + 1] * y + R[3 * r + 2] * z + cb[r];
      aligned[3 * v + r] = p;
      d2 += (p - fixed[3 * v + r]) ** 2;
    }
    max = Math.max(max, Math.sqrt(d2));
    sum += d2;
  }
  return { max, rms: Math.sqrt(sum / n), aligned };
}

/** Unit eigenvector of the largest eigenvalue of a symmetric 4×4 matrix (cyclic Jacobi). */
function topEigenvector4(A: number[][]): [number, number, number, number] {
  const a = A.map((row) => row.slice());
  const V = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  for (let sweep = 0; sweep < 60; sweep++) {
    let off = 0, scale = 0;
    for (let p = 0; p < 4; p++) for (let q = 0; q < 4; q++) { if (p !== q) off += a[p][q] ** 2; scale += a[p][q] ** 2; }
    if (off <= 1e-30 * scale || scale === 0) break;
    for (let p = 0; p < 3; p++) {
      for (let q = p + 1; q < 4; q++) {
        if (a[p][q] === 0) continue;
        const tau = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const t = Math.sign(tau || 1) / (Math.abs(tau) + Math.sqrt(1 + tau * tau));
        const c = 1 / Math.sqrt(1 + t * t), s = t * c;
        for (let k = 0; k < 4; k++) {
          const akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (let k = 0; k < 4; k++) {
          const apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (let k = 0; k < 4; k++) {
          const vkp = V[k][p], vkq = V[k][q];
          V[k][p] = c * vkp - s * vkq;
          V[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  let best = 0;
  for (let k = 1; k < 4; k++) if (a[k][k] > a[best][best]) best = k;
  const q: [number, number, number, number] = [V[0][best], V[1][best], V[2][best], V[3][best]];
  const norm = Math.hypot(...q);
  return [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm];
}
