// GLSL written once and spliced into every pass that uses it, at a marker line of its own (three's #include
// resolves only its own ShaderChunk names). FullScreenPass applies it to every fragment shader.
import atan2SafeGlsl from '../shaders/atan2Safe.glsl?raw';
import reduceTileGlsl from '../shaders/reduceTile.glsl?raw';

const CHUNKS: Readonly<Record<string, string>> = { '// @atan2-safe': atan2SafeGlsl, '// @reduce-tile': reduceTileGlsl };

/** `source` with each chunk in place of its marker line. */
export function withChunks(source: string): string {
  let out = source;
  for (const [marker, chunk] of Object.entries(CHUNKS)) out = out.split(marker).join(chunk);
  return out;
}
