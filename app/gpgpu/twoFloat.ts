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
