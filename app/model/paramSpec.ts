// The one table of the material and integration parameters: label, help, unit and the accepted range. The desktop
// panel, the automation API (setParams) and the CLI's material flags all read it, so a value one accepts the others
// accept and show unchanged. Pure data and checks, no DOM. Meanings: docs/NUMERICS.md §Units and triangulation:
// every value means what it means in the original Origami Simulator (lengths per the sheet's bounding-sphere
// radius, unit node mass), so it does not depend on the file's units.
import { DEFAULT_PARAMS, type SolverParams } from './types.ts';

export interface ParamSpec {
  key: keyof SolverParams;
  /** What the panel shows. */
  label: string;
  /** One or two lines of help (the panel's hint). */
  help: string;
  /** Unit words, or '' for a pure number. */
  unit: string;
  /** The unit in symbols (UNIT_SYMBOLS), shown after the label in the panel and the CLI's help; '' for none. */
  symbol: string;
  /** Inclusive bounds. */
  min: number;
  max: number;
  /** The panel's slider step (also its display precision). */
  step: number;
  /** The model's default (the app starts ζ lower: store.ts APP_DEFAULT_PARAMS). */
  default: number;
  /** The CLI flag (`simulate --ea 20`). */
  flag: string;
}

const spec = (s: Omit<ParamSpec, 'default'>): ParamSpec => Object.freeze({ ...s, default: DEFAULT_PARAMS[s.key] });

/**
 * Ranges: wide enough for every documented use (the stiff material EA 1e5 / kFacet 1e4, the Kresling tower's kFold
 * 0.001, the divergence tests' dtFactor 50), narrow enough that a slider means something.
 */
export const PARAM_SPECS: readonly ParamSpec[] = Object.freeze([
  spec({
    key: 'EA',
    label: 'axial stiffness (EA)',
    help: 'Bar (edge) stiffness: a bar of rest length L0 has spring constant EA / L0. Higher keeps the paper inextensible but needs smaller time steps.',
    unit: 'force; lengths per sheet radius (as Origami Simulator)',
    symbol: 'F',
    min: 0.1,
    max: 1e6,
    step: 0.1,
    flag: 'ea',
  }),
  spec({
    key: 'kFold',
    label: 'fold stiffness',
    help: 'Mountain/valley crease stiffness per unit length: a crease of length L0 has torsional constant L0·kFold toward its target angle.',
    unit: 'torque per radian per length; lengths per sheet radius (as Origami Simulator)',
    symbol: 'F/rad',
    min: 0,
    max: 1e4,
    step: 0.001,
    flag: 'k-fold',
  }),
  spec({
    key: 'kFacet',
    label: 'facet stiffness',
    help: 'Stiffness per unit length of facet (F) and triangulation (J) creases, which keep panels flat.',
    unit: 'torque per radian per length; lengths per sheet radius (as Origami Simulator)',
    symbol: 'F/rad',
    min: 0,
    max: 1e5,
    step: 0.001,
    flag: 'k-facet',
  }),
  spec({
    key: 'kFace',
    label: 'face stiffness',
    help: "Spring on each triangle corner's angle, against shearing the paper. In Origami Simulator's units (lengths per the sheet's bounding-sphere radius), so 0.2 there is 0.2 here.",
    unit: 'torque per radian; lengths per sheet radius (as Origami Simulator)',
    symbol: 'F·R/rad',
    min: 0,
    max: 1e4,
    step: 0.001,
    flag: 'k-face',
  }),
  spec({
    key: 'damping',
    label: 'damping ratio ζ',
    help: 'Of one bar with one end held: 1 is critical, 0 none. Only the explicit solvers use it (FIRE and heavy ball ignore it).',
    unit: '',
    symbol: '',
    min: 0,
    max: 2,
    step: 0.01,
    flag: 'damping',
  }),
  spec({
    key: 'dtFactor',
    label: 'time step (× stable dt)',
    help: 'Multiplies the stable explicit step (paper eqs. 7–8, damping-limited). Above 1 the explicit solver may diverge.',
    unit: '× stable dt',
    symbol: '',
    min: 0.01,
    max: 100,
    step: 0.01,
    flag: 'dt-factor',
  }),
]);

export const PARAM_SPEC: Readonly<Record<keyof SolverParams, ParamSpec>> = Object.freeze(
  Object.fromEntries(PARAM_SPECS.map((s) => [s.key, s])) as Record<keyof SolverParams, ParamSpec>,
);

/** What the unit symbols mean (the panel's hints, the CLI's help, app/api/README.md, docs/NUMERICS.md). */
export const UNIT_SYMBOLS =
  "F force, R length, in Origami Simulator's units (R: the sheet's bounding-sphere radius; node mass 1)";

/** The label with its unit symbol, e.g. "fold stiffness [F/rad]". */
export function labelWithUnit(s: ParamSpec): string {
  return s.symbol ? `${s.label} [${s.symbol}]` : s.label;
}

/** The inclusive range as message text, e.g. "0.1 … 1000000". */
export function rangeText(s: ParamSpec): string {
  return `${s.min} … ${s.max}`;
}

/**
 * Null when `value` is an accepted value of parameter `key`, else the reason, naming the parameter and its range.
 * `name` is how the caller spells it (the API's key, the CLI's --flag).
 */
export function paramProblem(key: string, value: unknown, name: string = key): string | null {
  if (!Object.hasOwn(PARAM_SPEC, key)) return `unknown parameter "${key}"; known: ${PARAM_SPECS.map((s) => s.key).join(', ')}`;
  const s = PARAM_SPEC[key as keyof SolverParams];
  if (typeof value !== 'number' || !Number.isFinite(value) || value < s.min || value > s.max) {
    const got = typeof value === 'number' ? String(value) : JSON.stringify(value) ?? String(value);
    return `${name} (${s.label}) must be a number in ${rangeText(s)}, got ${got}`;
  }
  return null;
}

/** The most steps per rendered frame (the store, the panel and the API share it). */
export const MAX_STEPS_PER_FRAME = 100_000;
