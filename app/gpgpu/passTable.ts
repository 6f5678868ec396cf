// A GPU method's step as data: an ordered table of passes, each naming the textures and values it reads (bound to
// its uniforms from the table) and what it writes, in the spirit of three's GPUComputationRenderer variables and
// dependencies. The host (GpuSolver.ts) resolves the names and runs the table; checkPassTable is its dependency check.

/** Textures the host holds: the state ping-pong's read side, the crease pass's, the pin table and the model's. */
export const HOST_TEXTURES = [
  'pos', 'vel', 'lo', 'creaseAngle', 'creaseFlapI', 'creaseFlapL', 'pins',
  'rest', 'zero', 'adjacency', 'info', 'beamEntries', 'creaseNodes', 'creaseInfo', 'creaseInitial', 'creaseZero',
  'creaseEntries', 'faceEntries',
] as const;
/** Values the host holds (counts, params, this step's dt). */
export const HOST_VALUES = [
  'nodeCount', 'creaseCount', 'EA', 'kFace', 'kFold', 'kFacet', 'foldFraction', 'bound', 'dt', 'damping',
] as const;
export type HostTexture = (typeof HOST_TEXTURES)[number];
export type HostValue = (typeof HOST_VALUES)[number];
/** What a pass writes into the host's state: the node state (pos, vel, lo) or the crease state (angle, flaps). */
export const HOST_TARGETS = { state: ['pos', 'vel', 'lo'], crease: ['creaseAngle', 'creaseFlapI', 'creaseFlapL'] } as const;

/** One uniform and the source it is bound from: a host texture or value, a method resource or an earlier output. */
export type Binding = readonly [uniform: string, source: string];

/** One pass of a step, as data; `run` draws it (binding `inputs` through the host first). */
export interface GpuPass<Host = unknown, L = unknown> {
  readonly name: string;
  /** Uniform ← source, bound by the host before the draw (GpuSolver.bind). */
  readonly inputs: readonly Binding[];
  /** Sources it reads beyond `inputs` (bound by a helper it calls, e.g. GpuContact.bindStep). */
  readonly alsoReads?: readonly string[];
  /** What it writes: 'state' or 'crease' (the host's ping-pongs, swapped after) or named method targets. */
  readonly writes: readonly string[];
  /** Skipped when there is nothing to do: no creases, or self-contact off. */
  readonly when?: 'creases' | 'contact';
  /** The shader variants it may draw (FullScreenPass), so the check can see each has every bound uniform. */
  readonly variants?: readonly { readonly uniforms: Readonly<Record<string, unknown>> }[];
  run(host: Host, loaded: L): void;
}

/** What a pass table needs from its method to be checked: its passes and the resources it makes itself. */
export interface PassTableOwner {
  readonly id: string;
  readonly passes: readonly Omit<GpuPass, 'run'>[];
  /** Textures and values the method holds outside any pass (masses, a constant mixing texel, FIRE's options). */
  readonly resources: readonly string[];
}

/** What each write name makes readable: a host target its textures, any other name itself. */
function produced(write: string): readonly string[] {
  return write in HOST_TARGETS ? HOST_TARGETS[write as keyof typeof HOST_TARGETS] : [write];
}

/**
 * The dependency check: every source a pass reads is a host texture or value, a resource of the method, or written
 * by an earlier pass of the same step; a pass output is written once a step; names are unique; every shader variant
 * has every uniform the table binds. Returns the problems, each naming the method and the pass ([] when sound).
 */
export function checkPassTable(owner: PassTableOwner): string[] {
  const problems: string[] = [];
  const known = new Set<string>([...HOST_TEXTURES, ...HOST_VALUES, ...owner.resources]);
  const written = new Set<string>();
  const names = new Set<string>();
  for (const p of owner.passes) {
    const where = `${owner.id}: pass "${p.name}"`;
    if (names.has(p.name)) problems.push(`${where} appears twice`);
    names.add(p.name);
    for (const s of [...p.inputs.map((b) => b[1]), ...(p.alsoReads ?? [])]) {
      if (!known.has(s)) problems.push(`${where} reads "${s}", which no earlier pass writes and no one holds`);
    }
    const uniforms = p.inputs.map((b) => b[0]);
    const dup = uniforms.find((u, i) => uniforms.indexOf(u) !== i);
    if (dup) problems.push(`${where} binds uniform ${dup} twice`);
    (p.variants ?? []).forEach((v, i) => {
      for (const u of uniforms) if (!(u in v.uniforms)) problems.push(`${where}: variant ${i} has no uniform ${u}`);
    });
    if (p.writes.length === 0) problems.push(`${where} writes nothing`);
    for (const w of p.writes) {
      if (!(w in HOST_TARGETS)) {
        if (written.has(w)) problems.push(`${where} writes "${w}" again`);
        written.add(w);
      }
      for (const t of produced(w)) known.add(t);
    }
  }
  return problems;
}

/** The table in one line per pass: name, what it reads, what it writes (for docs, logs and tests). */
export function describePasses(owner: Pick<PassTableOwner, 'passes'>): string[] {
  return owner.passes.map((p) => {
    const reads = [...p.inputs.map((b) => b[1]), ...(p.alsoReads ?? [])];
    return `${p.name}${p.when ? ` (${p.when})` : ''}: ${[...new Set(reads)].join(', ')} → ${p.writes.join(', ')}`;
  });
}
