// Health reports of a backend that rolls back blow-ups itself (the GPU's HealthMonitor): each recovery or halt
// told once on the banner, a halt paused and reset to rest, and a check still in flight when the loop stops drawn.
import type { SolverBackend } from './backend.ts';
import type { EngineSettings } from './settings.ts';
import type { WakeReason } from './sleep.ts';

/** What the reports reach of the engine. */
export interface HealthHost {
  backend(): SolverBackend | null;
  hasModel(): boolean;
  settings(): EngineSettings;
  wake(reason: WakeReason): void;
  requestRender(): void;
}

export class HealthReports {
  private recoveriesSeen = 0;
  private haltsSeen = 0;
  private watching = false;

  constructor(private readonly host: HealthHost) {}

  /** A backend has just taken a model: its counts so far are not news. */
  seen(b: SolverBackend): void {
    const h = b.health;
    this.recoveriesSeen = h ? h.recoveries : 0;
    this.haltsSeen = h ? h.halts : 0;
  }

  /**
   * With the frame loop stopped (paused, asleep) a health flag still in flight must reach report(), which runs per
   * frame: ask for one frame when the reads settle with a recovery among them.
   */
  watch(): void {
    const b = this.host.backend();
    if (!b || !this.host.hasModel() || this.watching || !b.settleHealth || !b.health) return;
    this.watching = true;
    b.settleHealth().then(
      () => {
        this.watching = false;
        if (b !== this.host.backend()) return; // replaced (and disposed): its health is gone
        const h = b.health!;
        if (h.recoveries > this.recoveriesSeen || h.halts > this.haltsSeen) this.host.requestRender();
      },
      () => {
        this.watching = false;
      },
    );
  }

  /**
   * Per frame: the backend caught a NaN/blow-up and restored a good state, or (at the smallest time step) gave up
   * and went back to rest; tell the user once per event, and pause on the latter.
   */
  report(): void {
    const b = this.host.backend();
    const h = b?.health;
    if (!b || !h) return;
    const n = h.recoveries;
    if (h.halts > this.haltsSeen) {
      this.haltsSeen = h.halts;
      this.recoveriesSeen = n;
      const st = this.host.settings();
      st.setPaused(true);
      b.reset(); // the solver halted at rest until reset: resuming starts from rest
      this.host.wake('recovery');
      st.setError(
        'The simulation stayed unstable even with a 1024× smaller time step, so it was paused and reset to rest. ' +
          'A softer or nearer pull, softer stiffness or a lower dtFactor avoids it; press play to run again.',
      );
    } else if (n > this.recoveriesSeen) {
      this.recoveriesSeen = n;
      this.host.wake('recovery');
      this.host.settings().setError(
        `The simulation became unstable and was rolled back (${n} time${n === 1 ? '' : 's'}); ` +
          'the solver runs with a smaller time step until it is stable again. Softer stiffness or a lower dtFactor avoids it.',
      );
    }
  }
}
