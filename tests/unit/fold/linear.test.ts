// Importers are linear in the size of hostile input: each adversarial kind of issue 15 (a long number that fails
// at its last character, a run of bare '&', many universal CSS rules × many elements, a long frame_inherit
// chain) is fed at 10 KB, 100 KB and 1 MB, and the time must grow about tenfold per step, not a hundredfold.
//
// The bound: linear work gives a ratio of 10 per tenfold size and n log n about 12; the worst measured here is
// ~16 (the 1 MB cases allocate enough to pay for major GCs). We allow 30: that is under n^1.5's 31.6 and far
// under quadratic work's ~100, so a regression to either fails. Noise only ever adds time, so each size is
// timed as the minimum over several rounds, each running the import repeatedly for at least MIN_ROUND_MS (so
// timer resolution and a single GC pause do not count; CPU time, not wall time, so other processes' load does not count either). The 10 KB → 100 KB ratio is checked first, so a quadratic importer fails in seconds rather than running
// its 1 MB case for minutes.
import { describe, expect, it } from 'vitest';
import { detectFormat } from '../../../app/fold/format.ts';
import { cpToFold } from '../../../app/fold/oripa.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { svgToFold } from '../../../app/fold/svg.ts';
import { parsePathData } from '../../../app/fold/svgPath.ts';
import { parseTransform } from '../../../app/fold/svgTransform.ts';
import { FoldError } from '../../../app/fold/types.ts';
import { parseXml } from '../../../app/fold/xml.ts';

const SIZES = [10_000, 100_000, 1_000_000];
const MAX_RATIO = 30;
const ROUNDS = 5;
const MIN_ROUND_MS = 20;

/** Runs f, which may throw a FoldError (hostile input usually is an error); any other exception fails. */
function attempt(f: () => unknown): void {
  try {
    f();
  } catch (e) {
    if (!(e instanceof FoldError)) throw e;
  }
}

/** This process's CPU time in ms (user + system). Unlike wall time, it leaves out other processes' turns on the
 * cores, which on a loaded machine (a paired suite, other engineers' builds) dwarf the work measured. */
function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

/** CPU time per call of f in one round of at least MIN_ROUND_MS of CPU time (ms). */
function round(f: () => void): number {
  let calls = 0;
  const t0 = cpuMs();
  let t = t0;
  do {
    f();
    calls++;
    t = cpuMs();
  } while (t - t0 < MIN_ROUND_MS);
  return (t - t0) / calls;
}

/**
 * Least time per call of f, and of a linear baseline on the same text, over ROUNDS rounds taken in turn: the same
 * moments of the machine for both, so a slowdown that hits everything (load, a 1 MB working set's GC) hits both.
 */
function minTimes(f: () => void, baseline: () => void): [number, number] {
  f(); // warm-up (JIT)
  baseline();
  let best = Infinity;
  let base = Infinity;
  for (let r = 0; r < ROUNDS; r++) {
    best = Math.min(best, round(f));
    base = Math.min(base, round(baseline));
  }
  return [best, base];
}

/** Splits at every '&', '<', digit run boundary and joins again: linear work and allocation, like an importer's. */
const linearBaseline = (text: string) => text.split(/[&<1]/).join('|').length;

/**
 * t(100 KB)/t(10 KB) and t(1 MB)/t(100 KB), each checked against MAX_RATIO as soon as it is known. Where the
 * linear baseline itself grew more than tenfold between the two sizes (a loaded machine, GC of a large working
 * set: a paired suite run once saw 48× on the 1 MB step), the bound grows by the same factor.
 */
function expectLinear(make: (bytes: number) => string, run: (text: string) => void): void {
  const times: number[] = [];
  const bases: number[] = [];
  for (const size of SIZES) {
    const text = make(size);
    expect(text.length).toBeGreaterThanOrEqual(size * 0.9);
    expect(text.length).toBeLessThanOrEqual(size * 1.1);
    const [t, b] = minTimes(() => attempt(() => run(text)), () => linearBaseline(text));
    times.push(t);
    bases.push(b);
    const k = times.length - 1;
    if (k > 0) {
      const ms = times.map((x) => x.toPrecision(3)).join(' / ');
      const baseRatio = bases[k] / bases[k - 1];
      const bound = MAX_RATIO * Math.max(1, baseRatio / 10);
      expect(times[k] / times[k - 1], `t(${SIZES[k]})/t(${SIZES[k - 1]}); ms per call: ${ms}; baseline ×${baseRatio.toFixed(1)}`).toBeLessThan(bound);
    }
  }
  if (process.env.LINEAR_LOG) console.log(`${make.toString().slice(0, 60)}: ${times.map((t) => t.toPrecision(3)).join(' / ')} ms; baseline ${bases.map((t) => t.toPrecision(3)).join(' / ')}`);
}

const digits = (n: number) => '1'.repeat(n);
const svg = (body: string) => `<svg xmlns="http://www.w3.org/2000/svg">${body}</svg>`;
const square = '<rect x="0" y="0" width="100" height="100" stroke="black"/>';
/** Text of about `bytes` characters: `head` + `unit` repeated + `tail`. */
const fill = (bytes: number, head: string, unit: string, tail: string) =>
  head + unit.repeat(Math.max(1, Math.floor((bytes - head.length - tail.length) / unit.length))) + tail;

describe('importers are linear in hostile input size', { timeout: 120_000 }, () => {
  it('SVG: a long number in a length attribute (parseLength)', () => {
    expectLinear((b) => fill(b, '<svg><line x1="', '1', '!" y1="0" x2="1" y2="1" stroke="red"/>' + square + '</svg>'), (t) => svgToFold(t));
  });
  it('SVG: a long number in an rgb() colour (css NUMBER)', () => {
    expectLinear((b) => fill(b, '<svg><line x1="0" y1="0" x2="1" y2="1" stroke="rgb(', '1', '!,0,0)"/>' + square + '</svg>'), (t) => svgToFold(t));
  });
  it('SVG: a long number in hsl() hue, points, transform and path data', () => {
    expectLinear((b) => fill(b, 'hsl(', '1', '!deg, 10%, 10%)'), (t) => svgToFold(svg(`<line x1="0" y1="0" x2="1" y2="1" stroke="${t}"/>${square}`)));
    expectLinear((b) => fill(b, '', '1', '!'), (t) => svgToFold(svg(`<polyline points="0 0 ${t}" stroke="red"/>${square}`)));
    expectLinear((b) => fill(b, 'scale(', '1', '!)'), (t) => parseTransform(t));
    expectLinear((b) => fill(b, 'M 0 0 L ', '1', '! 0'), (t) => parsePathData(t));
  });
  it('ORIPA .cp: a long number, by extension and by content sniffing (CP_LINE)', () => {
    expectLinear((b) => fill(b, '1 0 0 1 1\n2 ', '1', '! 0 1 1\n'), (t) => cpToFold(t));
    expectLinear((b) => fill(b, '1 ', '1', '! 0 1 1\n'), (t) => detectFormat(t));
  });
  it('XML: a run of bare "&" in text and in an attribute (entity decoding)', () => {
    expectLinear((b) => fill(b, '<svg><desc>', '&', `</desc>${square}</svg>`), (t) => parseXml(t));
    expectLinear((b) => fill(b, '<svg><desc title="', '&amp;&', `"/>${square}</svg>`), (t) => parseXml(t));
  });
  it('CSS: universal and repeated rules × many elements (rules indexed, applied once)', () => {
    // Half the bytes rules, half lines: the old matcher did rules × elements work.
    const line = '<line x1="0" y1="0" x2="1" y2="1" class="c"/>';
    for (const rule of ['*{}', '*{stroke:red}', '.c{stroke:blue}']) {
      expectLinear(
        (b) => svg(`<style>${rule.repeat(Math.floor(b / 2 / rule.length))}</style>${square}${line.repeat(Math.floor(b / 2 / line.length))}`),
        (t) => svgToFold(t),
      );
    }
  });
  it('FOLD: file_frames each inheriting from the previous (resolveFrame memoised)', () => {
    const chain = (bytes: number) => {
      const frames: string[] = ['{}'];
      let size = 40;
      for (let i = 1; size < bytes - 160; i++) {
        const f = `{"frame_parent":${i},"frame_inherit":true}`;
        frames.push(f);
        size += f.length + 1;
      }
      frames[frames.length - 1] = frames[frames.length - 1].slice(0, -1) +
        ',"vertices_coords":[[0,0],[1,0],[1,1]],"edges_vertices":[[0,1],[1,2],[2,0]]}';
      return `{"file_frames":[${frames.join(',')}]}`;
    };
    expectLinear(chain, (t) => parseFold(t));
    // And when no frame has coordinates: every frame's chain is looked at.
    expectLinear((b) => chain(b).replace(/,"vertices_coords".*\}\]\}$/, '}]}'), (t) => parseFold(t));
  });
});
