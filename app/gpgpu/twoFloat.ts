// Splices the two-float GLSL library (app/shaders/twoFloat.glsl) into a pass source at its `// @two-float` line,
// and the uniforms it reads. three's #include resolves only its own ShaderChunk names, hence a marker of our own.
import twoFloatGlsl from '../shaders/twoFloat.glsl?raw';

const MARKER = '// @two-float';

/** `source` with the library in place of its marker line (which it must have). */
export function withTwoFloat(source: string): string {
  if (!source.includes(MARKER)) throw new Error('withTwoFloat: the shader has no "// @two-float" line');
  return source.replace(MARKER, twoFloatGlsl);
}

/** The library's uniforms: uOne = 1 (opaque, so sums are not simplified away), uSplit = Dekker's 2^12 + 1. */
export function twoFloatUniforms(): { uOne: { value: number }; uSplit: { value: number } } {
  return { uOne: { value: 1 }, uSplit: { value: 4097 } };
}

/**
 * Whether creases of stiffness k need the two-float hinge (crease.frag.glsl, PRECISE), next to the other kind's.
 * float32 puts ~1e-7 rad of rounding on a fold angle: ×k it must stay well below the softest crease's forces at
 * the precision FIRE is asked for (1e-4 of equilibrium: ratio ~1e-4 / 1e-7 = 1e3), so above 100× the softer
 * stiffness. Stiff paper (kFold 0.1, kFacet 1e4): facets yes, folds no; default (0.7, 0.7): neither.
 */
export function needsTwoFloatHinge(k: number, other: number): boolean {
  const a = Math.abs(k), b = Math.abs(other);
  const soft = b > 0 ? Math.min(a, b) : a;
  return a > 100 * soft;
}
