// The scene around the sheet while in a session. Always: lights and a generated room environment map, so
// controllers and hands (glTF MeshStandardMaterial) show their own colours instead of black silhouettes. In VR
// (an opaque display) also a world to stand in: a sky-to-ground gradient dome, a floor grid at y = 0 (local-floor)
// and a soft blob shadow of the sheet on the floor. In AR the room is the background: none of that is drawn.
import { Grid } from '@react-three/drei';
import { useFrame, useThree } from '@react-three/fiber';
import { useXR } from '@react-three/xr';
import { useEffect, useMemo, useRef } from 'react';
import { BackSide, CanvasTexture, Color, type Mesh, PMREMGenerator, ShaderMaterial, Vector3 } from 'three';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';
import { useOrigami } from '../store';
import { modelTransform } from './modelTransform';

const SKY_ZENITH = '#6f9fd8';
const SKY_HORIZON = '#dfe8f0';
const GROUND = '#5b5f66';
/** Inside the camera's far plane (100 m). */
const DOME_RADIUS_M = 60;
const SHADOW_DIAMETER_M = 0.9;

/** The dome: zenith → horizon colour above, the ground colour below, by the view direction's height. */
function domeMaterial(): ShaderMaterial {
  return new ShaderMaterial({
    side: BackSide,
    depthWrite: false,
    uniforms: { zenith: { value: new Color(SKY_ZENITH) }, horizon: { value: new Color(SKY_HORIZON) }, ground: { value: new Color(GROUND) } },
    vertexShader: `varying vec3 vDir; void main() { vDir = normalize(position); gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }`,
    fragmentShader: `uniform vec3 zenith; uniform vec3 horizon; uniform vec3 ground; varying vec3 vDir;
      void main() { float h = normalize(vDir).y;
        vec3 c = h >= 0.0 ? mix(horizon, zenith, pow(h, 0.6)) : mix(horizon, ground, min(1.0, -h * 12.0));
        gl_FragColor = vec4(c, 1.0);
        #include <colorspace_fragment>
      }`,
  });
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
  const dome = useMemo(domeMaterial, []);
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
      <mesh name="xr-sky" material={dome} renderOrder={-10} frustumCulled={false}>
        <sphereGeometry args={[DOME_RADIUS_M, 32, 16]} />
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
        fadeDistance={25}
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
