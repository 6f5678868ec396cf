import { describe, expect, it } from 'vitest';
import { framePlan, framesForSeconds, type RecordSettings } from '../../../app/export/recordPlan.ts';

const base: RecordSettings = { format: 'gif', fps: 25, frames: 5, width: 64, height: 48, fromPercent: -20, toPercent: 80, stepsPerFrame: 10 };

describe('framePlan', () => {
  it('sweeps the fold percent linearly from the first frame to the last, both ends exact', () => {
    const p = framePlan(base);
    expect(p.frames).toBe(5);
    // (80 − (−20)) / 4 = 25 per frame.
    expect([0, 1, 2, 3, 4].map((i) => p.percentAt(i))).toEqual([-20, 5, 30, 55, 80]);
    const odd = framePlan({ ...base, frames: 3, fromPercent: 0, toPercent: 33.3 });
    expect(odd.percentAt(2)).toBe(33.3);
  });

  it('times frames at 1/fps and rounds the GIF delay to the 10 ms a GIF stores', () => {
    const p = framePlan(base);
    expect(p.frameDuration).toBe(0.04);
    expect(p.timestampAt(3)).toBeCloseTo(0.12, 15);
    expect(p.gifDelayMs).toBe(40);
    expect(framePlan({ ...base, fps: 30 }).gifDelayMs).toBe(30); // 33.3 ms → 30
    expect(framePlan({ ...base, fps: 60 }).gifDelayMs).toBe(20); // 16.7 ms → 20
  });

  it('turns seconds into frames (at least a first and a last)', () => {
    expect(framesForSeconds(2, 24)).toBe(48);
    expect(framesForSeconds(0.01, 10)).toBe(2);
    expect(() => framesForSeconds(0, 10)).toThrow(/length must be a positive number of seconds/);
  });

  it('names the bad setting', () => {
    expect(() => framePlan({ ...base, frames: 1 })).toThrow(/frames must be an integer in 2…2000, got 1/);
    expect(() => framePlan({ ...base, width: 8 })).toThrow(/width must be an integer in 16…4096/);
    expect(() => framePlan({ ...base, fps: 0 })).toThrow(/fps must be a number in 1…60/);
    expect(() => framePlan({ ...base, toPercent: 120 })).toThrow(/fold percent to must be/);
    expect(() => framePlan({ ...base, stepsPerFrame: 1.5 })).toThrow(/steps per frame must be an integer/);
    expect(() => framePlan({ ...base, format: 'webm', width: 65 })).toThrow(/even width and height, got 65×48/);
    expect(() => framePlan({ ...base, format: 'avi' as 'gif' })).toThrow(/format must be 'gif' or 'webm'/);
  });
});
