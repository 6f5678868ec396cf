// The scene around the sheet while in a session. Always: lights and a generated room environment map, so
// controllers and hands (glTF MeshStandardMaterial) show their own colours instead of black silhouettes. In VR
// (an opaque display) also a world to stand in: a sky-to-ground gradient dome, a floor grid at y = 0 (local-floor)
// and a soft blob shadow of the sheet on the floor. In AR the room is the background: none of that is drawn.
import { Grid } from '@react-three/drei';
import { useFrame, useThree } from '@react-three/fiber';
import { useXR } from '@react-three/xr';
import { useEffect, useMemo, useRef } from 'react';
import { BackSide, BufferAttribute, CanvasTexture, Color, type Mesh, PMREMGenerator, SphereGeometry, Vector3 } from 'three';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';
import { useOrigami } from '../store.ts';
import { modelTransform } from './modelTransform.ts';

const SKY_ZENITH = '#6f9fd8';
const SKY_HORIZON = '#dfe8f0';
const GROUND = '#5b5f66';
/** Well inside the camera's far plane, which CameraFraming sets to 100× the desktop view distance (≥ ~10 m). */
const DOME_RADIUS_M = 8;
const SHADOW_DIAMETER_M = 0.9;

/** The dome: zenith → horizon colour above, the ground colour below, as vertex colours by the vertex's height. */
function domeGeometry(): SphereGeometry {
  const g = new SphereGeometry(DOME_RADIUS_M, 32, 24);
  const pos = g.getAttribute('position');
  const colours = new Float32Array(pos.count * 3);
  const [zenith, horizon, ground, c] = [new Color(SKY_ZENITH), new Color(SKY_HORIZON), new Color(GROUND), new Color()];
  for (let i = 0; i < pos.count; i++) {
    const h = pos.getY(i) / DOME_RADIUS_M;
    if (h >= 0) c.lerpColors(horizon, zenith, Math.pow(h, 0.6));
    else c.lerpColors(horizon, ground, Math.min(1, -h * 12));
    c.toArray(colours, 3 * i);
  }
  g.setAttribute('color', new BufferAttribute(colours, 3));
  return g;
}

/** A radial gradient, dark in the middle and clear at the rim: the sheet's soft shadow. */
function shadowTexture(): CanvasTexture {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d')!;
  const r = g.createRadialGradient(32, 32, 0, 32, 32, 32);
  r.addColorStop(0, 'rgba(0,0,0,0.55)');
  r.addColorStop(1, 'rgba(0,0,0,0)');
  g.fillStyle = r;
  g.fillRect(0, 0, 64, 64);
  return new CanvasTexture(c);
}

function Lights() {
  const { gl, scene } = useThree();
  // The environment map: three's RoomEnvironment through PMREM, made once per session (no HDR file to serve offline).
  useEffect(() => {
    const pmrem = new PMREMGenerator(gl);
    const room = new RoomEnvironment();
    const env = pmrem.fromScene(room, 0.04).texture;
    const before = scene.environment;
    scene.environment = env;
    room.dispose();
    pmrem.dispose();
    return () => {
      scene.environment = before;
      env.dispose();
    };
  }, [gl, scene]);
  return (
    <>
      <hemisphereLight name="xr-hemisphere-light" args={[SKY_HORIZON, GROUND, 1.2]} />
      <directionalLight name="xr-key-light" position={[0.5, 3, 1]} intensity={1.5} />
    </>
  );
}

function VrWorld() {
  const dome = useMemo(domeGeometry, []);
  const shadowTex = useMemo(shadowTexture, []);
  const shadow = useRef<Mesh>(null);
  const centre = useMemo(() => new Vector3(), []);
  useEffect(
    () => () => {
      dome.dispose();
      shadowTex.dispose();
    },
    [dome, shadowTex],
  );
  // The shadow follows the sheet's centre (placement, then the carried model transform) on the floor.
  useFrame(() => {
    const m = shadow.current;
    if (!m) return;
    const p = useOrigami.getState().placement;
    centre.set(p[0], p[1], p[2]).applyMatrix4(modelTransform);
    m.position.set(centre.x, 0.002, centre.z);
  });
  return (
    <>
      <mesh name="xr-sky" geometry={dome} renderOrder={-10} frustumCulled={false}>
        <meshBasicMaterial vertexColors side={BackSide} depthWrite={false} fog={false} />
      </mesh>
      <Grid
        name="xr-floor-grid"
        position={[0, 0.001, 0]}
        args={[40, 40]}
        cellSize={0.25}
        cellThickness={0.6}
        cellColor="#8a9099"
        sectionSize={1}
        sectionThickness={1.2}
        sectionColor="#c3c8cf"
        fadeDistance={DOME_RADIUS_M}
        fadeStrength={1.5}
        infiniteGrid
      />
      <mesh name="xr-sheet-shadow" ref={shadow} rotation-x={-Math.PI / 2} renderOrder={-5}>
        <planeGeometry args={[SHADOW_DIAMETER_M, SHADOW_DIAMETER_M]} />
        <meshBasicMaterial map={shadowTex} transparent depthWrite={false} />
      </mesh>
    </>
  );
}

export function XrEnvironment() {
  const session = useXR((s) => s.session);
  if (!session) return null;
  // 'opaque' is VR; 'alpha-blend' (passthrough) and 'additive' (see-through) are AR: the real room shows.
  const opaque = (session.environmentBlendMode ?? 'opaque') === 'opaque';
  return (
    <>
      <Lights />
      {opaque && <VrWorld />}
    </>
  );
}
