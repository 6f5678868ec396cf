// `npx tsx patterns/tools/survey.ts DIR...`: imports every .svg/.fold under DIR and folds it with the float64 CPU
// solver (the app's material) at a few fold percents, to pick each example's opening percent. Prints JSON lines.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { beamStrain, maxMean } from '../../app/model/metrics.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';

const PERCENTS = (process.env.PERCENTS ?? '100,80,60,40').split(',').map(Number);
const STEPS = Number(process.env.STEPS ?? 2000);

function walk(dir: string): string[] {
  return readdirSync(dir).sort().flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? walk(p) : /\.(svg|fold)$/.test(f) ? [p] : [];
  });
}

for (const file of process.argv.slice(2).flatMap((d) => (statSync(d).isDirectory() ? walk(d) : [d]))) {
  const out: Record<string, unknown> = { file };
  try {
    const t0 = performance.now();
    const { fold, warnings } = importPattern(readFileSync(file, 'utf8'), { filename: file });
    const model = compileModel(fold);
    out.importMs = Math.round(performance.now() - t0);
    out.nodes = model.nodeCount;
    out.faces = model.faceCount;
    out.creases = model.creaseCount;
    out.warnings = warnings.length;
    out.firstWarning = warnings[0]?.slice(0, 160);
    const runs: string[] = [];
    for (const p of PERCENTS) {
      const s = new CpuSolver();
      s.load(model);
      s.setParams(APP_DEFAULT_PARAMS);
      s.setFoldPercent(p);
      const t1 = performance.now();
      s.step(STEPS);
      const pos = s.positions;
      const finite = pos.every(Number.isFinite);
      let zmin = Infinity, zmax = -Infinity;
      for (let i = 2; i < pos.length; i += 3) { zmin = Math.min(zmin, pos[i]); zmax = Math.max(zmax, pos[i]); }
      const strain = finite ? maxMean(beamStrain(model, pos)).max : NaN;
      runs.push(`${p}%:${finite ? 'ok' : 'NaN'} strain ${(strain * 100).toFixed(2)}% lift ${(zmax - zmin).toFixed(3)} ${Math.round(performance.now() - t1)}ms`);
    }
    out.runs = runs;
  } catch (e) {
    out.error = (e as Error).message.slice(0, 200);
  }
  process.stdout.write(JSON.stringify(out) + '\n');
}
