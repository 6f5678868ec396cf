/** Folder (under the app's base URL) that serves the WebXR input profiles; see profilesPlugin.ts. */
export const PROFILES_URL_DIR = 'xr-profiles';
