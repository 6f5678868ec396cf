// simulate CLI: folds a Miura FOLD to its closed-form state (static and explicit), writes FOLD + report,
// and rejects bad arguments with exit 2.
import { describe, expect, it } from 'vitest';
import { run } from '../../../app/cli/simulate.ts';
import { PARAM_SPECS } from '../../../app/model/paramSpec.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { alignedError } from '../../../app/model/metrics.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { memoryIo } from './memoryIo.ts';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = dirname(fileURLToPath(import.meta.url));

// A 2×2 Miura in pattern units with an offset (so a lost center or scale shows), rigid-path angles at θ 35°.
const a = 1.5, b = 2;
const { pattern, folded } = miuraOri({ cellsX: 2, cellsY: 2, a, b, gamma: Math.PI / 3, theta: (35 * Math.PI) / 180 });
const shifted = { ...pattern, vertices_coords: pattern.vertices_coords.map(([x, y]) => [x + 10, y - 3]) };
const input = JSON.stringify(shifted);

function foldedCoords(text: string): { flat: number[][]; xyz: Float64Array } {
  const fold = JSON.parse(text);
  const frame = fold.file_frames[0];
  expect(frame.frame_classes).toContain('foldedForm');
  return { flat: fold.vertices_coords, xyz: Float64Array.from(frame.vertices_coords.flat()) };
}

describe('simulate', () => {
  it('static: writes the closed-form folded state in pattern units, and a report', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    const code = await run(['miura.fold', '--fold-percent', '100', '--solver', 'static', '--out', 'o.fold', '--report', 'r.json'], io);
    expect(out.stderr).toBe('');
    expect(code).toBe(0);
    const { flat, xyz } = foldedCoords(out.written['o.fold']);
    expect(flat).toEqual(shifted.vertices_coords); // crease pattern and vertex order kept
    // Stress-free rigid state; residual 1e-9 → positions to ~1e-9 of the size; 1e-6 of a panel has margin.
    expect(alignedError(xyz, folded).max / a).toBeLessThan(1e-6);
    const report = JSON.parse(out.written['r.json']);
    expect(report.converged).toBe(true);
    expect(report.residual).toBeLessThan(1e-9);
    expect(report.maxStrain).toBeLessThan(1e-8);
    expect(report.maxFoldAngleErrorDeg).toBeLessThan(1e-6);
    for (const k of ['steps', 'wallTimeMs', 'meanStrain']) expect(typeof report[k]).toBe('number');
    expect(JSON.parse(out.stdout)).toEqual(report);
  });

  it('static --linear cg (Newton–Krylov) reaches the same closed-form state; small models default to cholesky', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '100', '--solver', 'static', '--linear', 'cg', '--out', 'o.fold'], io)).toBe(0);
    const report = JSON.parse(out.stdout);
    expect(report.linear).toBe('cg');
    expect(report.converged).toBe(true);
    expect(alignedError(foldedCoords(out.written['o.fold']).xyz, folded).max / a).toBeLessThan(1e-6);
    const plain = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '100', '--solver', 'static', '--out', 'o.fold'], plain.io)).toBe(0);
    expect(JSON.parse(plain.out.stdout).linear).toBe('cholesky'); // 2×2 Miura: far below LINEAR_CG_FROM_NODES
  });

  it('explicit --until-converged reaches the same state', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    const code = await run(['miura.fold', '--fold-percent', '100', '--until-converged', '--tol', '1e-7', '--out', 'o.fold'], io);
    expect(code).toBe(0);
    const report = JSON.parse(out.stdout);
    expect(report.solver).toBe('explicit');
    expect(report.converged).toBe(true);
    expect(report.residual).toBeLessThanOrEqual(1e-7);
    // Relative residual 1e-7 → position error ~1e-7 of the sheet (stiffness O(1) in the internal frame).
    expect(alignedError(foldedCoords(out.written['o.fold']).xyz, folded).max / a).toBeLessThan(1e-4);
  });

  it('explicit --steps runs exactly that many steps', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '-40', '--steps', '250', '--out', 'o.fold', '--damping', '0.2'], io)).toBe(0);
    const report = JSON.parse(out.stdout);
    expect(report.steps).toBe(250);
    expect(report.params.damping).toBe(0.2);
    expect(report.foldPercent).toBe(-40);
  });

  it('the folded frame is a 3D foldedForm whose edges_foldAngle is measured: the closed form’s angles', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '100', '--solver', 'static', '--out', 'o.fold'], io)).toBe(0);
    const fold = JSON.parse(out.written['o.fold']);
    expect(fold.file_classes).toEqual(['singleModel']);
    const frame = fold.file_frames[0];
    // The rigid Miura at its file's angles has no two panels through each other.
    expect(frame.frame_attributes).toEqual(['3D', 'nonSelfIntersecting']);
    // At 100 % the rigid state folds every crease to the file's angle, and leaves borders and facet joins flat:
    // the measured angle of each input edge (found by its vertices) is the input's, to the solve's 1e-9.
    const index = new Map<string, number>(fold.edges_vertices.map((e: number[], i: number) => [[...e].sort().join(), i]));
    shifted.edges_vertices.forEach((e, i) => {
      const k = index.get([...e].sort().join());
      expect(k, `edge ${e}`).toBeDefined();
      expect(Math.abs(frame.edges_foldAngle[k!] - (shifted.edges_foldAngle![i] ?? 0))).toBeLessThan(1e-6);
    });
    const joins = fold.edges_assignment.flatMap((a: string, i: number) => (a === 'J' ? [frame.edges_foldAngle[i]] : []));
    expect(joins.length).toBeGreaterThan(0);
    for (const a of joins) expect(Math.abs(a)).toBeLessThan(1e-6);
  });

  it('--frames writes one frame per state, each from the one before, and reads back through the importer', async () => {
    const lines: string[] = [];
    const { io, out } = memoryIo({ 'miura.fold': input });
    io.progress = (line) => lines.push(line);
    const args = ['miura.fold', '--frames', '0, 50,100', '--solver', 'static', '--out', 'o.fold', '--report', 'r.json'];
    expect(await run(args, io)).toBe(0);
    const fold = JSON.parse(out.written['o.fold']);
    expect(fold.file_frames.map((f: { frame_title: string }) => f.frame_title)).toEqual(['folded 0 %', 'folded 50 %', 'folded 100 %']);
    // 0 %: the flat sheet, every angle 0; 100 %: the state a single --fold-percent 100 run writes.
    const first = fold.file_frames[0];
    for (const c of first.vertices_coords) expect(Math.abs(c[2])).toBeLessThan(1e-9);
    for (const a of first.edges_foldAngle) expect(Math.abs(a)).toBeLessThan(1e-6);
    const single = memoryIo({ 'miura.fold': input });
    await run(['miura.fold', '--fold-percent', '100', '--solver', 'static', '--out', 'o.fold'], single.io);
    const alone = Float64Array.from(JSON.parse(single.out.written['o.fold']).file_frames[0].vertices_coords.flat());
    expect(alignedError(Float64Array.from(fold.file_frames[2].vertices_coords.flat()), alone).max / a).toBeLessThan(1e-6);
    const report = JSON.parse(out.written['r.json']);
    expect(report.frames.map((r: { foldPercent: number; converged: boolean }) => [r.foldPercent, r.converged])).toEqual([[0, true], [50, true], [100, true]]);
    expect(report.steps).toBe(report.frames.reduce((n: number, r: { steps: number }) => n + r.steps, 0));
    // Progress went to the progress line (a terminal's), once per Newton solve here; stderr got only its end.
    expect(lines.map((l) => l.split(':')[1].trim())).toEqual(['frame 1/3 (0 %)', 'frame 2/3 (50 %)', 'frame 3/3 (100 %)']);
    expect(out.stderr).toBe('\n');
    // The importer reads the written file: the crease pattern of the key frame, its vertices unchanged.
    const back = importPattern(out.written['o.fold'], { filename: 'o.fold' }).fold;
    expect(back.vertices_coords).toEqual(fold.vertices_coords);
  });

  it('--contact keeps the bird base from passing through itself; without it the folded frame says selfIntersecting', async () => {
    const bird = readFileSync(join(HERE, '../../../patterns/library/bird-base.fold'), 'utf8');
    const frames = '10,20,30,40,50,60,70,80,90,100';
    const attributes = async (extra: string[]) => {
      const { io, out } = memoryIo({ 'bird.fold': bird });
      expect(await run(['bird.fold', '--frames', frames, '--steps', '1000', '--damping', '0.1', '--out', 'o.fold', ...extra], io)).toBe(0);
      const report = JSON.parse(out.stdout);
      return { report, attrs: JSON.parse(out.written['o.fold']).file_frames.map((f: { frame_attributes: string[] }) => f.frame_attributes[1]) };
    };
    const withContact = await attributes(['--contact', '--thickness', '0.01']);
    expect(withContact.attrs).toEqual(Array(10).fill('nonSelfIntersecting'));
    expect(withContact.report.contact.thickness).toBe(0.01);
    expect(withContact.report.contacts).toBeGreaterThan(0);
    // The gap in pattern units: the bird base is a unit square, so internal and pattern units agree; the barrier
    // keeps every listed pair apart (it may be squeezed below t, never to zero).
    expect(withContact.report.minGap).toBeGreaterThan(0);
    const without = await attributes([]);
    expect(without.attrs[9]).toBe('selfIntersecting');
    expect(without.report.selfIntersectingPairs).toBeGreaterThan(0);
  });

  it('rejects bad arguments and bad input with exit 2 and one line', async () => {
    const cases: [string[], RegExp][] = [
      [['miura.fold', '--out', 'o.fold'], /--fold-percent is required/],
      [['miura.fold', '--fold-percent', '150', '--out', 'o.fold'], /-100 … 100/],
      [['miura.fold', '--frames', '0,abc', '--out', 'o.fold'], /--frames entry 2 must be a number in -100 … 100, got "abc"/],
      [['miura.fold', '--frames', '0,50', '--fold-percent', '50', '--out', 'o.fold'], /not both/],
      [['miura.fold', '--fold-percent', '50'], /--out/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--solver', 'magic'], /explicit or static/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--steps', '10', '--until-converged'], /not both/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--solver', 'static', '--linear', 'lu'], /--linear must be cg or cholesky, got "lu"/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--linear', 'cg'], /--linear goes with --solver static/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--steps', '2.5'], /--steps/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--ea', '-1'], /--ea \(axial stiffness \(EA\)\) must be a number in 0\.1 … 1000000, got -1/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--damping', '2.5'], /--damping \(damping ratio ζ\) must be a number in 0 … 2, got 2\.5/],
      [['miura.fold', '--fold-percent', 'x', '--out', 'o'], /needs a number/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--thickness', '0.01'], /--thickness needs --contact/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--contact', '--thickness', '2'], /--thickness must be a fraction of the sheet between 0 and 1, got 2/],
      [['miura.fold', '--fold-percent', '50', '--out', 'o', '--contact', '--solver', 'static'], /--contact works with --solver explicit/],
      [['missing.fold', '--fold-percent', '50', '--out', 'o'], /cannot read missing.fold/],
      [['bad.fold', '--fold-percent', '50', '--out', 'o'], /bad.fold/],
      [[], /one input file/],
    ];
    for (const [args, re] of cases) {
      const { io, out } = memoryIo({ 'miura.fold': input, 'bad.fold': '{"vertices_coords": [[0,0]' });
      expect(await run(args, io)).toBe(2);
      expect(out.stderr).toMatch(re);
      expect(out.stderr.trim().split('\n')).toHaveLength(1);
      expect(Object.keys(out.written)).toHaveLength(0);
    }
  });
  it('a diverged run exits 1 with one line and writes nothing', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '90', '--out', 'o.fold', '--steps', '400', '--dt-factor', '30'], io)).toBe(1);
    expect(out.stderr).toMatch(/^simulate: miura\.fold: the simulation diverged \(non-finite positions after 400 steps\)/);
    expect(out.stderr.trim().split('\n')).toHaveLength(1);
    expect(Object.keys(out.written)).toHaveLength(0);
  });
  it('an unwritable --report exits 2 before anything is written or even read', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '50', '--out', 'o.fold', '--steps', '5', '--report', '/nonexistent/r.json'], io)).toBe(2);
    expect(out.stderr).toBe('simulate: cannot write --report /nonexistent/r.json: folder /nonexistent does not exist\n');
    expect(out.events).toEqual(['check o.fold', 'check /nonexistent/r.json']);
    expect(out.written).toEqual({});
    expect(out.stdout).toBe('');
  });
  it('--out and --report naming one file is refused', async () => {
    const { io, out } = memoryIo({ 'miura.fold': input });
    expect(await run(['miura.fold', '--fold-percent', '50', '--out', 'x', '--steps', '5', '--report', 'x'], io)).toBe(2);
    expect(out.stderr).toBe('simulate: --report and --out name the same file x\n');
    expect(out.written).toEqual({});
  });
  it('--help prints the usage and exits 0', async () => {
    const { io, out } = memoryIo();
    expect(await run(['--help'], io)).toBe(0);
    expect(out.stdout).toMatch(/^usage: npm run cli -- simulate IN/);
  });
  it('--help names the unit of every material flag and says what its symbols mean', async () => {
    const { io, out } = memoryIo();
    await run(['--help'], io);
    const material = PARAM_SPECS.filter((p) => p.unit !== '' && p.unit.includes('length'));
    expect(material.map((p) => p.key)).toEqual(['EA', 'kFold', 'kFacet', 'kFace']);
    for (const p of material) {
      const line = out.stdout.split('\n').find((l) => l.startsWith(`  --${p.flag} `));
      expect(line).toMatch(/\[[^\]]*F[^\]]*\]:/); // a unit in brackets, in terms of the force F
    }
    expect(out.stdout).toMatch(/F force, R length, in Origami Simulator's units \(R: the sheet's bounding-sphere radius/);
  });
});
