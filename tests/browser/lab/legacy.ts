// "Legacy emulation" for the benchmark (browser side, tests/browser/lab/page.ts): our GPU explicit solver run the way the
// original Origami Simulator runs its own — frames of 100 steps, each frame ending in one synchronous full
// readback of the position texture (readRenderTargetPixels) — so the cost of that per-frame readback is measured
// here on our solver, next to the same solver without it. Only the readback pattern is emulated: our solver keeps
// its two passes per step (the original has five), so this isolates the readback's share, not the whole app.
import { GpuSolver } from '../../../app/gpgpu/GpuSolver.ts';

export class LegacyReadbackSolver extends GpuSolver {
  private buffer = new Float32Array(0);
  /** xyz per node, rebuilt on every readback as the original rebuilds its geometry from the readback. */
  private positions = new Float64Array(0);

  /**
   * Runs `n` steps in frames of `perFrame`, each frame ending in a synchronous full readback. Returns the number of
   * readbacks. The last readback blocks until the GPU is done, so wall time around this call is the whole cost.
   */
  stepFrames(n: number, perFrame: number): number {
    const l = this.loaded;
    if (!l) throw new Error('LegacyReadbackSolver: load a model first');
    const lay = l.packed.restPositions.layout;
    const texels = lay.width * lay.height * 4;
    if (this.buffer.length !== texels) this.buffer = new Float32Array(texels);
    if (this.positions.length !== 3 * l.model.nodeCount) this.positions = new Float64Array(3 * l.model.nodeCount);
    const per = Math.max(1, Math.floor(perFrame));
    let readbacks = 0;
    for (let done = 0; done < n; ) {
      const k = Math.min(per, n - done);
      this.step(k);
      this.renderer.readRenderTargetPixels(l.state.read, 0, 0, lay.width, lay.height, this.buffer, undefined, 0);
      for (let v = 0, count = l.model.nodeCount; v < count; v++) {
        this.positions[3 * v] = this.buffer[4 * v];
        this.positions[3 * v + 1] = this.buffer[4 * v + 1];
        this.positions[3 * v + 2] = this.buffer[4 * v + 2];
      }
      readbacks++;
      done += k;
    }
    return readbacks;
  }

  /** The positions of the last synchronous readback (for a finite-ness check). */
  get lastPositions(): Float64Array {
    return this.positions;
  }
}
