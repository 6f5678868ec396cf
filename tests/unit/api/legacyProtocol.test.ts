// The original Origami Simulator's embed messages (app/api/legacyProtocol.ts).
import { describe, expect, it } from 'vitest';
import { MAX_MESSAGE_TEXT, OPEN_METHODS } from '../../../app/api/embedPolicy.ts';
import { LEGACY_METHOD, parseLegacyMessage, READY_MESSAGE } from '../../../app/api/legacyProtocol.ts';
import { importPattern } from '../../../app/fold/import.ts';

const FOLD = { file_title: 'tri', vertices_coords: [[0, 0], [1, 0], [0, 1]], edges_vertices: [[0, 1], [1, 2], [2, 0]], edges_assignment: ['B', 'B', 'B'] };

describe('parseLegacyMessage', () => {
  it('importFold: the FOLD object as text that imports to the same vertices, named by file_title', () => {
    const m = parseLegacyMessage({ op: 'importFold', fold: FOLD });
    if (!m || 'error' in m) throw new Error(`expected an import, got ${JSON.stringify(m)}`);
    expect(m.format).toBe('fold');
    expect(m.filename).toBe('tri.fold');
    expect(importPattern(m.text, { filename: m.filename }).fold.vertices_coords).toEqual(FOLD.vertices_coords);
    const untitled = parseLegacyMessage({ op: 'importFold', fold: { ...FOLD, file_title: undefined } });
    expect(untitled).toMatchObject({ filename: 'message.fold' });
  });
  it('importSVG: the string as is, with its filename or "message"', () => {
    const svg = '<svg xmlns="http://www.w3.org/2000/svg"><line x1="0" y1="0" x2="1" y2="1" stroke="#000"/></svg>';
    expect(parseLegacyMessage({ op: 'importSVG', svg, filename: 'crane' })).toEqual({ text: svg, format: 'svg', filename: 'crane.svg' });
    expect(parseLegacyMessage({ op: 'importSVG', svg, filename: 'a.svg' })).toMatchObject({ filename: 'a.svg' });
    expect(parseLegacyMessage({ op: 'importSVG', svg })).toMatchObject({ filename: 'message.svg' });
  });
  it('names what is wrong in a bad one', () => {
    expect(parseLegacyMessage({ op: 'importFold' })).toEqual({ error: expect.stringMatching(/importFold message: "fold" must be a FOLD object/) });
    expect(parseLegacyMessage({ op: 'importFold', fold: [1] })).toEqual({ error: expect.stringMatching(/"fold" must be a FOLD object/) });
    expect(parseLegacyMessage({ op: 'importSVG', svg: 3 })).toEqual({ error: expect.stringMatching(/importSVG message: "svg" must be the SVG file/) });
    const big = 'x'.repeat(MAX_MESSAGE_TEXT + 1);
    expect(parseLegacyMessage({ op: 'importSVG', svg: big })).toEqual({ error: expect.stringMatching(/at most 16777216/) });
  });
  it('leaves every other message to the other protocol or to no one', () => {
    for (const d of [null, 'importFold', 3, {}, { op: 'other' }, { id: 1, method: 'load', op: 'importFold', fold: FOLD }, READY_MESSAGE]) {
      expect(parseLegacyMessage(d)).toBeNull();
    }
  });
  it('is an open method for the origin policy, and the ready message is the original one', () => {
    expect(OPEN_METHODS.has(LEGACY_METHOD)).toBe(true);
    expect(READY_MESSAGE).toEqual({ from: 'OrigamiSimulator', status: 'ready' });
  });
});
