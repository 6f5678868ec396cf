// window.origami.setPlasticity: checked and stored (the store is what the engine's sync forwards to the solver).
import { describe, expect, it } from 'vitest';
import { createOrigamiApi } from '../../../app/api/origamiApi.ts';
import type { Engine } from '../../../app/engine/engine.ts';
import { useOrigami } from '../../../app/store.ts';

describe('API setPlasticity', () => {
  // setPlasticity talks only to the store; the simulation is never reached.
  const api = createOrigamiApi({} as Engine, async () => undefined);

  it('is off by default, stores a valid setting and resolves to it', async () => {
    expect(useOrigami.getState().plasticity.mode).toBe('off');
    await expect(api.setPlasticity({ mode: 'hand', yieldDeg: 12 })).resolves.toEqual({ mode: 'hand', yieldDeg: 12 });
    expect(useOrigami.getState().plasticity).toEqual({ mode: 'hand', yieldDeg: 12 });
    // 'off' without a yield keeps the last one (the next 'on' may leave it out too).
    await expect(api.setPlasticity({ mode: 'off' } as never)).resolves.toEqual({ mode: 'off', yieldDeg: 12 });
  });

  it('rejects bad options naming the field, and changes nothing', async () => {
    await api.setPlasticity({ mode: 'pattern', yieldDeg: 8 });
    const before = useOrigami.getState().plasticity;
    await expect(api.setPlasticity({ mode: 'hand', yieldDeg: 0 })).rejects.toThrow(
      'setPlasticity: plasticity.yieldDeg must be a number in (0, 180], got 0',
    );
    await expect(api.setPlasticity({ mode: 'bent' as never, yieldDeg: 8 })).rejects.toThrow(/setPlasticity: plasticity\.mode must be/);
    await expect(api.setPlasticity(null as never)).rejects.toThrow(/setPlasticity: expected an object/);
    expect(useOrigami.getState().plasticity).toBe(before);
  });
});
