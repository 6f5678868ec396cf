// The in-headset panel, laid out with @react-three/uikit: the pattern (‹ title ›), a fold slider with its percent,
// fold mode, contact, strain, undo/redo, reset, and where the panel sits (the world, behind the sheet, or the left wrist).
// Every control takes @react-three/xr's pointers: a controller or hand ray (trigger/pinch) and a fingertip poke;
// hover and press change its colour. Shown only in an immersive session. panelProbe reports its layout for stats.
import { Container, Text } from '@react-three/uikit';
import { useXR, useXRInputSourceState, XRSpace } from '@react-three/xr';
import { useEffect, useRef, useState, type ReactNode } from 'react';
import { Euler, Vector3, type Object3D } from 'three';
import { EXAMPLES } from '../../patterns/exampleLibrary.ts';
import { useOrigami } from '../store.ts';
import { endFoldSlider, runPanelAction, setFoldFromSlider, sliderFraction, usePanelSettings, type PanelAction } from './panelActions.ts';
import { panelProbe, type PanelStats } from './panelProbe.ts';
import { XR_PLACEMENT } from './xrRuntime.ts';

/**
 * Left of the sheet and a little behind it, turned toward the user and tilted back: out of the way of rays aimed
 * past the sheet (a trigger pull on a node must not press a button behind it).
 */
const WORLD_POSITION: [number, number, number] = [XR_PLACEMENT[0] - 0.45, XR_PLACEMENT[1] + 0.22, XR_PLACEMENT[2] - 0.1];
const WORLD_ROTATION = new Euler(-0.3, 0.6, 0, 'YXZ');
/** On the wrist: above the back of the left hand, facing up toward the eyes, smaller. */
const WRIST_POSITION: [number, number, number] = [0, 0.06, 0.02];
const WRIST_ROTATION: [number, number, number] = [-Math.PI / 2, 0, 0];
const WRIST_SCALE = 0.6;
/** Metres per uikit pixel: the world panel is 320 px = 32 cm wide. */
const PIXEL_SIZE = 0.001;

const BG = '#20262f';
const BUTTON = '#38414f';
const HOVER = '#56657c';
const PRESS = '#7a8fb0';
const ON = '#3e7d5a';
const TEXT = '#f4f1ea';

const names: Partial<Record<string, Object3D>> = {};
/** Keeps the named uikit component (for panelProbe) and names its object in the scene graph `xr-<name>`. */
const reg = (name: string) => (o: Object3D | null) => {
  if (o) {
    o.name = `xr-${name}`;
    names[name] = o;
  } else delete names[name];
};

/**
 * Hover and press feedback by pointer id: the colour a control shows. Set as a plain background colour rather than
 * uikit's hover/active styles, which stayed on the pressed colour after a drag that re-rendered the control
 * (the slider's knob moving) even once uikit's own pressed list was empty (docs/decisions/xr-poke.md).
 */
function useFeedback(idle: string) {
  const [on, setOn] = useState<{ hover: readonly number[]; press: readonly number[] }>({ hover: [], press: [] });
  const edit = (key: 'hover' | 'press', id: number, add: boolean) =>
    setOn((s) => {
      const has = s[key].includes(id);
      if (has === add) return s;
      return { ...s, [key]: add ? [...s[key], id] : s[key].filter((x) => x !== id) };
    });
  return {
    color: on.press.length > 0 ? PRESS : on.hover.length > 0 ? HOVER : idle,
    enter: (e: PointerLike) => edit('hover', e.pointerId, true),
    leave: (e: PointerLike) => {
      edit('hover', e.pointerId, false);
      edit('press', e.pointerId, false);
    },
    down: (e: PointerLike) => edit('press', e.pointerId, true),
    up: (e: PointerLike) => edit('press', e.pointerId, false),
  };
}

/** A panel button acts on release over itself after a press on it, however long the press: pointer-events' click
 * needs the release within 300 ms, which a slow frame or a deliberate trigger pull overruns. */
function Button({ action, label, active = false, width }: { action: PanelAction; label: string; active?: boolean; width?: number }) {
  const pressedBy = useRef<number | null>(null);
  const fb = useFeedback(active ? ON : BUTTON);
  const forget = (e: PointerLike) => {
    fb.leave(e);
    if (pressedBy.current === e.pointerId) pressedBy.current = null;
  };
  return (
    <Container
      ref={reg(`button-${action}`)}
      width={width}
      flexGrow={width === undefined ? 1 : 0}
      height={36}
      borderRadius={8}
      justifyContent="center"
      alignItems="center"
      backgroundColor={fb.color}
      cursor="pointer"
      onPointerEnter={fb.enter}
      onPointerDown={(e) => {
        e.stopPropagation();
        fb.down(e);
        pressedBy.current = e.pointerId;
      }}
      onPointerUp={(e) => {
        e.stopPropagation();
        fb.up(e);
        if (pressedBy.current !== e.pointerId) return;
        pressedBy.current = null;
        runPanelAction(action);
      }}
      onPointerLeave={forget}
      onPointerCancel={forget}
    >
      <Text ref={reg(`label-${action}`)} fontSize={15} color={TEXT} pointerEvents="none">
        {label}
      </Text>
    </Container>
  );
}

function Row({ children }: { children: ReactNode }) {
  return (
    <Container flexDirection="row" gap={8} alignItems="center" width="100%">
      {children}
    </Container>
  );
}

type PointerLike = { point: Vector3; pointerId: number; stopPropagation(): void; object?: Object3D };
const a = new Vector3();
const b = new Vector3();
const d = new Vector3();

/** Where a world point falls along the track (0 left end … 1 right end), projected on its centre line. */
function trackFraction(track: Object3D, p: Vector3): number {
  track.updateWorldMatrix(true, false);
  a.set(-0.5, 0, 0).applyMatrix4(track.matrixWorld);
  b.set(0.5, 0, 0).applyMatrix4(track.matrixWorld);
  d.subVectors(b, a);
  return d.lengthSq() > 0 ? d.dot(b.subVectors(p, a)) / d.lengthSq() : 0;
}

function FoldSlider() {
  const fold = useOrigami((s) => s.foldPercent);
  const track = useRef<Object3D | null>(null);
  const dragging = useRef<number | null>(null);
  const move = (e: PointerLike) => {
    if (dragging.current !== e.pointerId || !track.current) return;
    e.stopPropagation();
    setFoldFromSlider(trackFraction(track.current, e.point));
  };
  const fb = useFeedback(BUTTON);
  const end = (e: PointerLike) => {
    fb.up(e);
    if (dragging.current !== e.pointerId) return;
    dragging.current = null;
    endFoldSlider();
  };
  return (
    <Container
      ref={(o) => {
        track.current = o;
        reg('slider')(o);
      }}
      width="100%"
      height={30}
      borderRadius={15}
      backgroundColor={fb.color}
      cursor="pointer"
      onPointerEnter={fb.enter}
      onPointerLeave={fb.leave}
      onPointerDown={(e) => {
        e.stopPropagation();
        fb.down(e);
        dragging.current = e.pointerId;
        (e.object as Object3D & { setPointerCapture?(id: number): void }).setPointerCapture?.(e.pointerId);
        move(e);
      }}
      onPointerMove={move}
      onPointerUp={end}
      onPointerCancel={end}
    >
      <Container
        positionType="absolute"
        positionLeft={`${Number((sliderFraction(fold) * 100).toFixed(2))}%` as `${number}%`}
        positionTop={3}
        marginLeft={-12}
        width={24}
        height={24}
        borderRadius={12}
        backgroundColor={TEXT}
        pointerEvents="none"
      />
    </Container>
  );
}

function PanelBody() {
  const fold = useOrigami((s) => s.foldPercent);
  const strain = useOrigami((s) => s.strain);
  const hand = useOrigami((s) => s.plasticity.mode === 'hand'); // what the solver does, set by the API or the Mode button
  const contact = useOrigami((s) => s.contact.enabled);
  const current = useOrigami((s) => s.current);
  const attach = usePanelSettings((s) => s.attach);
  const title = (current?.id ? EXAMPLES.find((e) => e.id === current.id)?.title : undefined) ?? current?.name ?? 'no pattern';
  return (
    <Container
      ref={reg('root')}
      pixelSize={PIXEL_SIZE}
      width={320}
      flexDirection="column"
      padding={14}
      gap={10}
      backgroundColor={BG}
      borderRadius={14}
    >
      <Row>
        <Button action="prev" label="‹" width={40} />
        <Container flexGrow={1} justifyContent="center">
          <Text ref={reg('label-title')} fontSize={16} color={TEXT}>
            {title}
          </Text>
        </Container>
        <Button action="next" label="›" width={40} />
      </Row>
      <Text ref={reg('label-fold')} fontSize={15} color={TEXT}>
        {`Fold ${Math.round(fold)} %`}
      </Text>
      <FoldSlider />
      <Row>
        <Button action="mode" label={hand ? 'Mode: hand' : 'Mode: pattern'} active={hand} />
      </Row>
      <Row>
        <Button action="contact" label={contact ? 'Contact on' : 'Contact off'} active={contact} />
        <Button action="strain" label={strain ? 'Strain on' : 'Strain off'} active={strain} />
      </Row>
      <Row>
        <Button action="undo" label="Undo" />
        <Button action="redo" label="Redo" />
        <Button action="reset" label="Reset" />
      </Row>
      <Row>
        <Button action="attach" label={attach === 'world' ? 'Panel: in world' : 'Panel: on wrist'} />
      </Row>
    </Container>
  );
}

/** The left hand's wrist joint, else the left controller's grip: where the wrist panel rides. */
function useLeftWristSpace(): XRSpace | undefined {
  const controller = useXRInputSourceState('controller', 'left');
  const hand = useXRInputSourceState('hand', 'left');
  return hand?.inputSource.hand.get('wrist') ?? controller?.inputSource.gripSpace;
}

/** The background colour uikit resolved for a control (its hover and active styles applied). */
function shownColor(o: Object3D): string {
  return String((o as unknown as { properties?: { value?: { backgroundColor?: unknown } } }).properties?.value?.backgroundColor ?? '');
}

function describe(attach: PanelStats['attach']): PanelStats {
  const labels: string[] = [];
  const buttons: Record<string, [number, number, number]> = {};
  const colors: Record<string, string> = {};
  for (const [name, o] of Object.entries(names)) {
    if (!o) continue;
    if (name === 'slider') colors.slider = shownColor(o);
    else if (name.startsWith('button-')) colors[name.slice(7)] = shownColor(o);
    if (name.startsWith('label-')) {
      const t = (o as unknown as { properties?: { value?: { text?: unknown } } }).properties?.value?.text;
      labels.push(Array.isArray(t) ? t.join('') : String(t ?? ''));
    } else if (name.startsWith('button-')) {
      o.updateWorldMatrix(true, false);
      const p = a.setFromMatrixPosition(o.matrixWorld);
      buttons[name.slice(7)] = [p.x, p.y, p.z];
    }
  }
  const s = names.slider;
  let slider: PanelStats['slider'] = null;
  if (s) {
    s.updateWorldMatrix(true, false);
    const l = a.set(-0.5, 0, 0).applyMatrix4(s.matrixWorld);
    const left: [number, number, number] = [l.x, l.y, l.z];
    const r = b.set(0.5, 0, 0).applyMatrix4(s.matrixWorld);
    const n = d.set(0, 0, 1).transformDirection(s.matrixWorld);
    slider = { left, right: [r.x, r.y, r.z], normal: [n.x, n.y, n.z] };
  }
  return { attach, labels, buttons, colors, slider };
}

export function XrPanel() {
  const session = useXR((s) => s.session);
  const attach = usePanelSettings((s) => s.attach);
  const wrist = useLeftWristSpace();
  const onWrist = attach === 'wrist' && wrist !== undefined;
  useEffect(() => {
    if (!session) return;
    panelProbe.describe = () => describe(onWrist ? 'wrist' : 'world');
    return () => {
      panelProbe.describe = null;
    };
  }, [session, onWrist]);
  if (!session) return null;
  if (onWrist) {
    return (
      <XRSpace space={wrist}>
        <group name="xr-panel" position={WRIST_POSITION} rotation={WRIST_ROTATION} scale={WRIST_SCALE}>
          <PanelBody />
        </group>
      </XRSpace>
    );
  }
  return (
    <group name="xr-panel" position={WORLD_POSITION} rotation={WORLD_ROTATION}>
      <PanelBody />
    </group>
  );
}
