// Whether a WebGL renderer name is a software rasterizer (SwiftShader, llvmpipe: headless browsers, machines without
// a GPU driver). Pure: the MSAA choice (app/display/antialias.ts) and the start solver (defaultSolver.ts) both read it.
const SOFTWARE = /swiftshader|llvmpipe|softpipe|lavapipe|software rasterizer|microsoft basic render/i;

export function isSoftwareRenderer(rendererName: string): boolean {
  return SOFTWARE.test(rendererName);
}
