// Drawing a backend's CPU positions (main thread, worker; the GPU draws from its own textures): read them without
// waiting where the backend can, never draw a blown-up state (non-finite or far-flung: pause, back to rest, say
// so), and compute the per-node strain colouring. Scratch sized on load; no allocation per frame.
import { blowUpBound, extentOf, firstOutOfBound } from '../model/blowUp.ts';
import { beamStrain } from '../model/metrics.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { SolverBackend } from './backend.ts';
import type { EngineDisplay } from './engine.ts';
import type { EngineSettings } from './settings.ts';

/** What the drawing reaches of the engine. */
export interface DrawHost {
  backend(): SolverBackend | null;
  model(): OrigamiModel | null;
  settings(): EngineSettings;
  epoch(): number;
}

export class CpuDrawing {
  private uploadPending = false;
  private bound = Infinity;
  private boundModel: OrigamiModel | null = null;
  private beamScratch = new Float64Array(0);
  private nodeScratch = new Float64Array(0);

  constructor(
    private readonly display: EngineDisplay,
    private readonly host: DrawHost,
  ) {}

  /** A new model: strain scratch sized for it. */
  resize(model: OrigamiModel): void {
    this.beamScratch = new Float64Array(model.beamCount);
    this.nodeScratch = new Float64Array(model.nodeCount);
  }

  /** The first coordinate of `p` out of the model's blow-up bound (app/model/blowUp.ts), or −1. */
  private firstBad(model: OrigamiModel | null, p: Float64Array): number {
    if (this.boundModel !== model) {
      this.boundModel = model;
      this.bound = model ? blowUpBound(extentOf(model.restPositions)) : Infinity;
    }
    return firstOutOfBound(p, this.bound);
  }

  /** The paper's per-node strain (mean |Δl|/l0 of the node's beams), into scratch. */
  private nodeStrain(m: OrigamiModel, p: Float64Array): Float64Array {
    const beam = beamStrain(m, p, this.beamScratch);
    const node = this.nodeScratch;
    for (let v = 0; v < m.nodeCount; v++) {
      const s = m.nodeBeamStart[v];
      const e = m.nodeBeamStart[v + 1];
      let sum = 0;
      for (let t = s; t < e; t++) sum += beam[m.nodeBeams[t] >> 1];
      node[v] = e > s ? sum / (e - s) : 0;
    }
    return node;
  }

  /** Backends without their own textures: their positions into the upload texture (synchronously when they can). */
  request(): void {
    const b = this.host.backend();
    if (!b || b.textures) return;
    const direct = b.positions();
    if (direct) {
      // Off-thread: the copy last drawn (its newest positions come with its next frame), once it fits the model.
      const m = this.host.model();
      if (!b.run || (m && direct.length === 3 * m.nodeCount)) this.draw(direct);
      return;
    }
    if (b.run || this.uploadPending) return;
    this.uploadPending = true;
    b.readPositions().then(
      (p) => {
        this.uploadPending = false;
        if (b === this.host.backend()) this.draw(p);
      },
      (e: unknown) => {
        this.uploadPending = false;
        this.host.settings().setError(`The solver failed: ${(e as Error).message}`);
      },
    );
  }

  draw(p: Float64Array): void {
    const display = this.display;
    const bad = this.firstBad(this.host.model(), p);
    if (bad >= 0) {
      // Never draw a blown-up state (non-finite, or far outside the sheet as the GPU's bound): stop, go back to
      // rest, say so.
      const st = this.host.settings();
      st.setPaused(true);
      st.setError(
        `The simulation became unstable (${Number.isFinite(p[bad]) ? 'positions far outside the sheet' : 'non-finite positions'}) ` +
          'and was reset to rest. Try a lower time step factor (dtFactor), softer stiffness or a nearer pull.',
      );
      const b = this.host.backend()!;
      // Stop a free-running backend before the reset, not at the next frame: it would diverge again at once.
      b.run?.(false, st.stepsPerFrame, this.host.epoch());
      b.reset();
      display.upload(this.host.model()!.restPositions);
      return;
    }
    display.upload(p);
    if (this.host.settings().strain) display.uploadStrain(this.nodeStrain(this.host.model()!, p));
    else if (display.hasUploadStrain) display.uploadStrain(null);
  }
}
