// The paper's explicit damped scheme on the GPU (app/model/cpuSolver.ts's method): crease pass, then node.frag.glsl
// integrates v and x per node from the gathered forces. Float32 crease geometry (its damping hides the noise).
import type { Binding } from '../passTable.ts';
import nodeShader from '../../shaders/node.frag.glsl?raw';
import { FullScreenPass } from '../FullScreenPass.ts';
import { contactStepUniforms, withContactLimit } from '../GpuContact.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { CONTACT_PASS, CREASE_PASS } from './hostPasses.ts';
import { NODE_INPUTS, nodeInputUniforms } from '../nodeInputs.ts';
import type { GpuMethod, HostPass } from './method.ts';

const NODE_PASS_INPUTS: readonly Binding[] = [...NODE_INPUTS, ['uDt', 'dt'], ['uZeta', 'damping']];

export class ExplicitMethod implements GpuMethod {
  readonly id = 'explicit';
  readonly preciseGeometry = false;
  readonly resources: readonly string[] = [];
  readonly restChecks = true;
  /** [compensated, plain] × [no contact, contact]; materials compile on first use, so an unused variant is free. */
  private readonly nodePasses: [FullScreenPass, FullScreenPass];
  private readonly contactNodePasses: [FullScreenPass, FullScreenPass];
  readonly passes: readonly HostPass[];

  constructor() {
    const nodeUniforms = () => ({ ...nodeInputUniforms(), uDt: { value: 0 }, uZeta: { value: 0 }, uOne: { value: 1 } });
    this.nodePasses = [
      new FullScreenPass(nodeShader, nodeUniforms(), { COMPENSATED: 1 }),
      new FullScreenPass(nodeShader, nodeUniforms()),
    ];
    const contactNode = () => ({ ...nodeUniforms(), ...contactStepUniforms() });
    this.contactNodePasses = [
      new FullScreenPass(withContactLimit(nodeShader), contactNode(), { COMPENSATED: 1, CONTACT: 1 }),
      new FullScreenPass(withContactLimit(nodeShader), contactNode(), { CONTACT: 1 }),
    ];
    this.passes = [CREASE_PASS, CONTACT_PASS, {
      name: 'node', inputs: NODE_PASS_INPUTS, alsoReads: ['contactForces'], writes: ['state'],
      variants: [...this.nodePasses, ...this.contactNodePasses],
      run: (h, l) => this.runNodePass(h, l),
    }];
  }

  source(name: string): null {
    throw new Error(`explicit: no source "${name}"`);
  }
  load(): void {}
  unload(): void {}
  changed(): void {} // v is physical here: no restart
  timeStep(dt: number): number {
    return dt;
  }
  restForceTexture(): null {
    return null;
  }

  /** The paper's update per node (also settle's step while the input moves). */
  runNodePass(h: GpuSolver, l: Loaded): void {
    const compensated = l.state.read.textures.length > 2;
    const c = h.contact;
    const pass = (c ? this.contactNodePasses : this.nodePasses)[compensated ? 0 : 1];
    const nu = pass.uniforms;
    if (c && h.contactForces) c.bindStep(nu, h.contactForces, l.crease.read.textures[0]);
    h.bind(nu, NODE_PASS_INPUTS, l);
    h.drawState(pass, l);
  }

  dispose(): void {
    for (const p of [...this.nodePasses, ...this.contactNodePasses]) p.dispose();
  }
}
