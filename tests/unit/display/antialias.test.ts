import { describe, expect, test } from 'vitest';
import { isSoftwareRenderer } from '../../../app/engine/softwareRenderer.ts';
import { wantAntialias } from '../../../app/display/antialias.ts';

const SWIFTSHADER = 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)';
const NVIDIA = 'ANGLE (NVIDIA, NVIDIA GeForce RTX 3080 (0x00002206) Direct3D11 vs_5_0 ps_5_0, D3D11)';
const QUEST = 'Adreno (TM) 650';

describe('antialias choice', () => {
  test('software rasterizers are recognised, hardware GPUs are not', () => {
    expect(isSoftwareRenderer(SWIFTSHADER)).toBe(true);
    expect(isSoftwareRenderer('llvmpipe (LLVM 15.0.6, 256 bits)')).toBe(true);
    expect(isSoftwareRenderer(NVIDIA)).toBe(false);
    expect(isSoftwareRenderer(QUEST)).toBe(false);
    expect(isSoftwareRenderer('')).toBe(false); // unknown: assume a GPU (MSAA on)
  });
  test('MSAA off only on software, unless the query says otherwise', () => {
    expect(wantAntialias('', SWIFTSHADER)).toBe(false);
    expect(wantAntialias('', QUEST)).toBe(true);
    expect(wantAntialias('?aa=1', SWIFTSHADER)).toBe(true);
    expect(wantAntialias('?xr=emulate&aa=0', NVIDIA)).toBe(false);
    expect(wantAntialias('?aa=maybe', NVIDIA)).toBe(true);
  });
});
