// Numerical health on the GPU: every K steps a reduction pyramid (state → … → 1×1) flags NaN/Inf or blow-up in the
// node state and NaN/Inf in the crease angles; a snapshot of both is kept ON THE GPU only when that flag is clean (a
// conditional copy, no readback), so the snapshot is always the last good state. The 1×1 flag is read back
// asynchronously; when it comes back bad the solver restores the snapshot with zero velocity and halves dt, or, at
// the floor, halts at rest (dtAdaptation.ts, which also restores dt after clean runs). (It does not raise the
// damping: the beams' damping is applied explicitly, so more of it shrinks the stable step — docs/STRESS.md.)
import type { WebGLRenderer, WebGLRenderTarget, Texture } from 'three';
import blockShader from '../shaders/healthBlock.frag.glsl?raw';
import reduceShader from '../shaders/reduceMax.frag.glsl?raw';
import copyShader from '../shaders/copy.frag.glsl?raw';
import { FullScreenPass } from './FullScreenPass.ts';
import { makeFloatTarget, PingPong } from './PingPong.ts';
import type { TextureLayout } from './textureLayout.ts';
import { DtAdaptation, type BadVerdict } from './dtAdaptation.ts';
import type { ReadbackCounter } from './readback.ts';

export interface SolverHealth {
  /** Health flags read back so far. */
  checks: number;
  /** Times a bad state was found and the last good snapshot restored. */
  recoveries: number;
  /** Solver step count at the check that last came back bad (−1: never). */
  lastBadStep: number;
  /** Multiplies the paper's dt; halved on each recovery, doubled back after clean runs (dtAdaptation.ts). */
  dtScale: number;
  /** Times a check came back bad at the floor scale: the solver went back to rest and halted until reset(). */
  halts: number;
  /** Largest |coordinate| of any node at the last clean check (internal frame). */
  maxAbsPosition: number;
}

const BLOCK = 8;

export class HealthMonitor {
  readonly state: SolverHealth = freshHealth();
  readonly adaptation = new DtAdaptation();
  private readonly levels: WebGLRenderTarget[] = [];
  private readonly blockPass: FullScreenPass;
  private readonly reducePass: FullScreenPass;
  private readonly select2: FullScreenPass;
  private readonly select1: FullScreenPass;
  private readonly snapState: PingPong;
  private readonly snapAngle: PingPong;
  private readonly flagBuffer = new Float32Array(4);
  private pending: Promise<void> | null = null;
  private epoch = 0;
  /** Step count of each check, for lastBadStep. */
  stepOfCheck = 0;

  constructor(
    private readonly renderer: WebGLRenderer,
    nodeLayout: TextureLayout,
    creaseLayout: TextureLayout,
    private readonly nodeCount: number,
    creaseCount: number,
    private readonly bound: number,
    private readonly copy2: FullScreenPass,
    private readonly copy1: FullScreenPass,
    private readonly nodeZero: Texture,
    private readonly creaseZero: Texture,
    private readonly reads: ReadbackCounter,
  ) {
    // Level 0 covers the node and the crease textures alike (each texel scans a tile of both).
    let w = Math.max(nodeLayout.width, creaseLayout.width);
    let h = Math.max(nodeLayout.height, creaseLayout.height);
    do {
      w = Math.ceil(w / BLOCK);
      h = Math.ceil(h / BLOCK);
      this.levels.push(makeFloatTarget(w, h));
    } while (w > 1 || h > 1);
    const u = () => ({ value: null as unknown });
    this.blockPass = new FullScreenPass(
      blockShader,
      { uPos: u(), uVel: u(), uAngle: u(), uCount: { value: 0 }, uCreaseCount: { value: creaseCount }, uBound: { value: 0 } },
      { BLOCK },
    );
    this.reducePass = new FullScreenPass(reduceShader, { uSrc: u() }, { BLOCK });
    const sel = () => ({ uSrc0: u(), uSrc1: u(), uOld0: u(), uOld1: u(), uFlag: u() });
    this.select2 = new FullScreenPass(copyShader, sel(), { OUTPUTS: 2, SELECT: 1 });
    this.select1 = new FullScreenPass(copyShader, sel(), { OUTPUTS: 1, SELECT: 1 });
    this.snapState = new PingPong(nodeLayout.width, nodeLayout.height, 2);
    this.snapAngle = new PingPong(creaseLayout.width, creaseLayout.height, 1);
  }

  /** Takes the current state as the good snapshot (load/reset) and forgets checks in flight. */
  reset(state: PingPong, crease: PingPong): void {
    this.epoch++;
    this.pending = null;
    this.copy(this.copy2, state.read.textures[0], state.read.textures[1], this.snapState.write);
    this.snapState.swap();
    this.copy(this.copy1, crease.read.textures[0], this.creaseZero, this.snapAngle.write);
    this.snapAngle.swap();
  }

  /** Clears the dt adaptation (new parameters get a fresh start). */
  clearAdaptation(): void {
    this.adaptation.clear();
    this.state.dtScale = 1;
  }

  /** Forgets past failures (the pulls changed), keeping the scale: it climbs back by clean runs. */
  unlockAdaptation(): void {
    this.adaptation.unlock();
  }

  /** Runs the reduction and the conditional snapshot; reads the flag back asynchronously. */
  check(state: PingPong, crease: PingPong, step: number, onBad: (verdict: BadVerdict) => void): void {
    const bu = this.blockPass.uniforms;
    bu.uPos.value = state.read.textures[0];
    bu.uVel.value = state.read.textures[1];
    bu.uAngle.value = crease.read.textures[0];
    bu.uCount.value = this.nodeCount;
    bu.uBound.value = this.bound;
    this.blockPass.run(this.renderer, this.levels[0]);
    for (let i = 1; i < this.levels.length; i++) {
      this.reducePass.uniforms.uSrc.value = this.levels[i - 1].texture;
      this.reducePass.run(this.renderer, this.levels[i]);
    }
    const flag = this.levels[this.levels.length - 1];
    this.select(this.select2, state.read.textures[0], state.read.textures[1], this.snapState, flag);
    this.select(this.select1, crease.read.textures[0], this.creaseZero, this.snapAngle, flag);

    if (this.pending) return; // one read in flight at a time; the GPU-side snapshot guard covers the gap
    const epoch = this.epoch;
    this.pending = this.reads
      .read(flag, 1, 1, this.flagBuffer, 'health')
      .then(() => {
        if (epoch !== this.epoch) return;
        this.pending = null;
        this.state.checks++;
        const a = this.adaptation;
        if (this.flagBuffer[0] > 0) {
          this.state.lastBadStep = step;
          const verdict = a.bad();
          if (verdict === 'halt') this.state.halts++;
          else this.state.recoveries++;
          this.state.dtScale = a.scale;
          onBad(verdict);
        } else {
          this.state.maxAbsPosition = this.flagBuffer[1];
          a.clean();
          this.state.dtScale = a.scale;
        }
      })
      .catch(() => {
        if (epoch === this.epoch) this.pending = null;
      });
  }

  /** Resolves when the read in flight (if any) has been handled. */
  async settle(): Promise<void> {
    // A read whose epoch ended (reset/dispose while it was in flight) settles without clearing `pending`: stop on a
    // promise already awaited instead of awaiting it again forever in microtasks (the page then never ran a task).
    for (let p = this.pending; p; p = this.pending) {
      await p;
      if (this.pending === p) break;
    }
  }

  /**
   * Snapshot → state (zero velocity; `stateCopy` writes every state attachment, so a position compensation, when
   * the state has one, is zeroed), snapshot angles → crease state.
   */
  restoreInto(state: PingPong, crease: PingPong, stateCopy: FullScreenPass, copy3: FullScreenPass): void {
    this.copy(stateCopy, this.snapState.read.textures[0], this.nodeZero, state.write);
    state.swap();
    this.copy(copy3, this.snapAngle.read.textures[0], this.creaseZero, crease.write);
    crease.swap();
  }

  dispose(): void {
    for (const t of this.levels) t.dispose();
    this.blockPass.dispose();
    this.reducePass.dispose();
    this.select2.dispose();
    this.select1.dispose();
    this.snapState.dispose();
    this.snapAngle.dispose();
    this.epoch++;
    this.pending = null;
  }

  private copy(pass: FullScreenPass, a: Texture, b: Texture, target: WebGLRenderTarget): void {
    pass.uniforms.uSrc0.value = a;
    pass.uniforms.uSrc1.value = b;
    pass.run(this.renderer, target);
  }

  private select(pass: FullScreenPass, a: Texture, b: Texture, snap: PingPong, flag: WebGLRenderTarget): void {
    const su = pass.uniforms;
    su.uSrc0.value = a;
    su.uSrc1.value = b;
    su.uOld0.value = snap.read.textures[0];
    su.uOld1.value = snap.read.textures.length > 1 ? snap.read.textures[1] : this.creaseZero;
    su.uFlag.value = flag.texture;
    pass.run(this.renderer, snap.write);
    snap.swap();
  }
}

function freshHealth(): SolverHealth {
  return { checks: 0, recoveries: 0, lastBadStep: -1, dtScale: 1, halts: 0, maxAbsPosition: 0 };
}
