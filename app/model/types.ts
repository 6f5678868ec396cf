// The compiled simulation model and the one interface every solver (CPU float64, GPU float32) implements.
// Pure data: flat typed arrays, no three.js, no DOM.
import type { ContactOptions, ContactStats } from './contact.ts';

import type { PlasticityOptions } from './plasticity.ts';

/** Crease kinds. A crease is an edge shared by two triangles. */
export const CREASE_FOLD = 0; // M/V: driven toward fold percent × its target angle, stiffness L0·kFold
export const CREASE_FACET = 1; // F/J: driven to its rest angle (flat for a flat sheet), stiffness L0·kFacet
export const CREASE_FREE = 2; // U: a hinge with no stiffness

/**
 * Internal frame: pattern coordinates (FOLD x, y and z along the normal of CCW faces), shifted by `center`
 * and divided by `scale`, so that a pattern's size does not change its physics.
 * pattern = internal · scale + center.
 */
export interface OrigamiModel {
  readonly nodeCount: number;
  /** xyz per node, internal frame: the stress-free geometry (flat, or the given 3D state). */
  readonly restPositions: Float64Array;
  readonly nodeMass: Float64Array;

  readonly beamCount: number;
  /** Two node indices per beam. Every edge of the triangulated pattern is a beam. */
  readonly beams: Uint32Array;
  readonly beamRestLength: Float64Array;

  readonly creaseCount: number;
  /**
   * Four node indices per crease: i (flap 1), j, k (the hinge j–k), l (flap 2), ordered so that the fold
   * angle is positive for a valley (flaps move toward +z of a flat CCW sheet).
   */
  readonly creases: Uint32Array;
  /** CREASE_FOLD, CREASE_FACET or CREASE_FREE. */
  readonly creaseKind: Uint8Array;
  /** Hinge length in the rest state. */
  readonly creaseRestLength: Float64Array;
  /** Fold angle of the rest geometry, radians (0 for a flat sheet). */
  readonly creaseRestAngle: Float64Array;
  /** Radians, at fold percent 100 % (file's edges_foldAngle for M/V; rest angle for facets). */
  readonly creaseTargetAngle: Float64Array;

  readonly faceCount: number;
  /** Three node indices per triangle, CCW. */
  readonly faces: Uint32Array;
  /** Interior angle at each of the three corners, radians. */
  readonly faceRestAngles: Float64Array;

  /** FOLD edge index of each beam and each crease; for reporting per edge. */
  readonly beamEdge: Uint32Array;
  readonly creaseEdge: Uint32Array;

  /**
   * Node → element adjacency in CSR form, for gathering forces per node (no cap on elements per node).
   * Entries are element·slots + role: beams ×2 (end 0/1), creases ×4 (i, j, k, l), faces ×3 (corner).
   */
  readonly nodeBeamStart: Uint32Array;
  readonly nodeBeams: Uint32Array;
  readonly nodeCreaseStart: Uint32Array;
  readonly nodeCreases: Uint32Array;
  readonly nodeFaceStart: Uint32Array;
  readonly nodeFaces: Uint32Array;

  readonly scale: number;
  /**
   * R / scale, R the largest distance of a vertex from the bounding box's centre (Origami Simulator's length
   * unit): faceStiffness (creaseConstants.ts) multiplies kFace by it. docs/NUMERICS.md "Units".
   */
  readonly faceStiffnessScale: number;
  readonly center: readonly [number, number, number];
}

export interface SolverParams {
  /** Axial stiffness; a beam's k is EA / L0. */
  EA: number;
  /** Crease stiffness per unit length, M/V creases. */
  kFold: number;
  /** Crease stiffness per unit length, facet (F/J) creases. */
  kFacet: number;
  /** Face-angle spring stiffness. */
  kFace: number;
  /** Damping ratio ζ. */
  damping: number;
  /** Multiplies the stable time step of the paper's rule (eqs. 7–8). */
  dtFactor: number;
}

export const DEFAULT_PARAMS: Readonly<SolverParams> = Object.freeze({
  EA: 20,
  kFold: 0.7,
  kFacet: 0.7,
  kFace: 0.2,
  damping: 0.45,
  dtFactor: 1,
});

/**
 * A moving boundary condition, internal frame. Without `stiffness` (or with Infinity) the node is pinned:
 * it sits exactly at the target. With a finite stiffness it is pulled by a spring of that stiffness.
 */
export interface Pin {
  node: number;
  x: number;
  y: number;
  z: number;
  stiffness?: number;
}

/**
 * The interface the CPU and GPU solvers share; tests hold them to each other through it. A solver has no name of its
 * own: what runs is named by its registry id (app/engine/solvers.ts), which whoever built it knows.
 */
export interface Solver {
  load(model: OrigamiModel): void;
  setParams(params: Partial<SolverParams>): void;
  /** −100 … 100; negative swaps mountains and valleys. */
  setFoldPercent(percent: number): void;
  /** Replaces the whole set of pins and pulls. */
  setPins(pins: readonly Pin[]): void;
  /** Plastic creases (plasticity.ts): on with a mode and yield, or off (null / mode 'off'). Bad options throw. */
  setPlasticity?(options: PlasticityOptions | null): void;
  step(n: number): void;
  /** xyz per node, internal frame. */
  readPositions(): Promise<Float64Array>;
  /** Back to the rest state with zero velocity. */
  reset(): void;
  /** Starts from these positions (xyz per node, internal frame) with zero velocity (undo); absent: not supported. */
  setState?(positions: Float64Array): void;
  dispose(): void;
  /** Self-contact on (options) or off (null); solvers without it (the GPU ones, for now) leave this out. */
  setContact?(options: ContactOptions | null): void;
  /** Contact counts of the newest state; null while contact is off. */
  readonly contactStats?: Readonly<ContactStats> | null;
}
