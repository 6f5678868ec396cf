// ?xr=emulate: an emulated Meta Quest 3 (IWER) in a synthetic room (emulatedRoom.ts), the same runtime the browser tests use, so anyone can try
// the immersive mode without a headset. Installed before the app starts (the XR store asks for support
// early); forceInstall because Chromium exposes a native navigator.xr even with no headset attached.
// iwer is loaded only when asked for, so the normal bundle stays lean.
import type { XRDevice } from 'iwer';

declare global {
  interface Window {
    /** The emulated device when ?xr=emulate is on (tests move its controllers and hands). */
    __xrDevice?: XRDevice;
  }
}

export function wantsEmulation(search: string): boolean {
  return new URLSearchParams(search).get('xr') === 'emulate';
}

export async function installEmulatedQuest3(): Promise<XRDevice> {
  const [{ XRDevice, metaQuest3 }, { SyntheticEnvironmentModule }, { emulatedRoomJson }] = await Promise.all([
    import('iwer'),
    import('@iwer/sem'),
    import('./emulatedRoom.ts'),
  ]);
  const device = new XRDevice(metaQuest3);
  // IWER renders mono by default (the right eye gets a zero-width viewport); a headset is stereo.
  device.stereoEnabled = true;
  device.installRuntime({ forceInstall: true });
  // A synthetic room (floor and table) for immersive-ar: hit-test and planes need one; shown behind the app in AR.
  device.installSEM(SyntheticEnvironmentModule);
  device.sem!.loadEnvironment(emulatedRoomJson());
  window.__xrDevice = device;
  return device;
}

/** Installs the emulator when the page asks for it; never rejects (an error is logged and the app runs on). */
export async function maybeInstallEmulator(search: string): Promise<void> {
  if (!wantsEmulation(search)) return;
  try {
    await installEmulatedQuest3();
  } catch (e) {
    console.warn(`XR emulation could not start: ${(e as Error).message}`);
  }
}
