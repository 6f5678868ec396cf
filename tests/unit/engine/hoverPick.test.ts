// pickNearest: a vertex within its radius beats an edge; else the nearest edge within its radius; else nothing.
import { describe, expect, it } from 'vitest';
import { pickNearest, segmentDistance } from '../../../app/engine/hoverPick.ts';

// A unit square, its four sides and one diagonal 0–2.
const xy = [0, 0, 10, 0, 10, 10, 0, 10];
const edges = [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]];

describe('pickNearest', () => {
  it('picks the vertex within its radius, else the nearest edge, else null', () => {
    expect(pickNearest(xy, 4, edges, 9, 1, 3, 2)).toEqual({ kind: 'vertex', index: 1 });
    // (5, 0.5): 0.5 from the bottom side, 3.2 from the diagonal.
    expect(pickNearest(xy, 4, edges, 5, 0.5, 3, 2)).toEqual({ kind: 'edge', index: 0 });
    // (6, 5): on no side within 2, 0.707 from the diagonal.
    expect(pickNearest(xy, 4, edges, 6, 5, 3, 2)).toEqual({ kind: 'edge', index: 4 });
    expect(pickNearest(xy, 4, edges, 5, 3, 1, 1)).toBeNull();
  });

  it('measures to the segment, not its line, past an end', () => {
    expect(segmentDistance(0, 0, 10, 0, 13, 4)).toBeCloseTo(5, 14);
    expect(segmentDistance(0, 0, 10, 0, 4, -3)).toBeCloseTo(3, 14);
    expect(segmentDistance(2, 2, 2, 2, 5, 6)).toBeCloseTo(5, 14);
  });
});
