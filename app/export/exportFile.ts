// One entry point for the UI's export buttons: the loaded pattern, its compiled model and the positions read
// back (asynchronously) from the solver → a named file. Pure: the download itself is the UI's job.
import { foldedStatesToFold, stringifyFold } from '../fold/exportFold.ts';
import type { CreasePattern } from '../fold/types.ts';
import type { OrigamiModel } from '../model/types.ts';
import { creasePatternToSvg } from './creasePatternSvg.ts';
import { exportScaleFactor, sanitiseFileBase, type ExportOptions } from './exportOptions.ts';
import { meshToGlb } from './glb.ts';
import { flattenPositions, type MeshData } from './meshData.ts';
import { meshToObj } from './obj.ts';
import { strainVertexColors } from './strainColors.ts';
import { meshToStl } from './stl.ts';
import { creaseAngles, edgeFoldAnglesDeg } from '../model/metrics.ts';
import { selfIntersects } from '../model/selfIntersection.ts';
import type { PaperColors } from '../model/paperColors.ts';

export type ExportKind = 'fold' | 'obj' | 'stl' | 'glb' | 'svg';
export const EXPORT_KINDS: readonly ExportKind[] = ['fold', 'obj', 'stl', 'glb', 'svg'];

export interface ExportedFile {
  filename: string;
  mime: string;
  data: string | ArrayBuffer;
}

export interface ExportInput {
  pattern: CreasePattern;
  model: OrigamiModel;
  /** xyz per vertex, pattern frame (window.origami.positions()); not needed for 'svg'. */
  positions?: readonly (readonly number[])[];
  /** Base of the file name, e.g. 'miura-ori'. */
  baseName: string;
  /** Strain shown, full red at `clip` (|Δl|/l0): the GLB carries the strain colours per vertex instead of the paper's. */
  strain?: { clip: number };
  /** Scale and units (OBJ, STL, GLB only) and a file name (every kind): app/export/exportOptions.ts. */
  options?: ExportOptions;
  /** The paper's two colours as the view shows them (GLB only; the other formats carry no colour). */
  colors?: PaperColors;
}

const EXTENSIONS: Record<ExportKind, string> = { fold: 'fold', obj: 'obj', stl: 'stl', glb: 'glb', svg: 'svg' };

/** Async because the GLB writer (three's GLTFExporter) is. */
export async function exportFile(kind: ExportKind, input: ExportInput): Promise<ExportedFile> {
  const asked = input.options?.filename?.trim();
  const base = asked
    ? sanitiseFileBase(asked, EXTENSIONS[kind])
    : input.baseName.replace(/\.[a-z0-9]+$/i, '').replace(/[^\w.-]+/g, '_') || 'origami';
  if (kind === 'svg') {
    return { filename: `${base}-cp.svg`, mime: 'image/svg+xml', data: creasePatternToSvg(input.pattern) };
  }
  if (!input.positions) throw new Error(`${kind.toUpperCase()} export: no positions were read from the solver`);
  const flat = flattenPositions(input.positions);
  if (flat.length !== 3 * input.model.nodeCount) {
    throw new Error(`${kind.toUpperCase()} export: got ${flat.length / 3} positions for ${input.model.nodeCount} nodes`);
  }
  if (kind === 'fold') {
    // Fold angles measured on the shape (scale and offset of the pattern frame leave them unchanged).
    const angles = edgeFoldAnglesDeg(input.model, input.pattern.edges_vertices.length, creaseAngles(input.model, flat));
    // The exact judge on the very coordinates written: the frame says nonSelfIntersecting only when it is so.
    // (Non-finite coordinates are left to foldedStatesToFold, which names the vertex.)
    const selfIntersecting = flat.every(Number.isFinite) ? selfIntersects(flat, input.model.faces) : undefined;
    const state = { coords: flat, edgesFoldAngle: angles, selfIntersecting };
    const fold = foldedStatesToFold(input.pattern, [state], { title: input.pattern.file_title ?? base });
    return { filename: `${base}-folded.fold`, mime: 'application/json', data: stringifyFold(fold) };
  }
  // Scale and units: one factor on the pattern-frame coordinates (strain colours are measured before, unscaled).
  const factor = exportScaleFactor(input.pattern, input.options);
  const scaled = factor === 1 ? flat : flat.map((v) => v * factor);
  const mesh: MeshData = { positions: scaled, triangles: input.model.faces };
  if (kind === 'obj') return { filename: `${base}.obj`, mime: 'text/plain', data: meshToObj(mesh, base) };
  if (kind === 'stl') return { filename: `${base}.stl`, mime: 'model/stl', data: meshToStl(mesh) };
  const vertexColors = input.strain ? strainVertexColors(input.model, flat, input.strain.clip) : undefined;
  return { filename: `${base}.glb`, mime: 'model/gltf-binary', data: await meshToGlb(mesh, base, { vertexColors, colors: input.colors }) };
}
