// Independent readers for the recorder's output, written from the formats' specifications (not from the encoders):
// GIF89a's block structure with an LZW decoder for the pixels, and WebM's EBML element tree.

export interface GifFrame {
  left: number;
  top: number;
  width: number;
  height: number;
  /** Delay from the Graphic Control Extension before it, hundredths of a second (undefined: none). */
  delayCs?: number;
  /** RGB per pixel, row 0 at the top (through the local colour table, else the global one). */
  rgb: Uint8Array;
}

export interface GifFile {
  version: string;
  width: number;
  height: number;
  graphicControlCount: number;
  frames: GifFrame[];
  /** The file ends with the trailer byte 0x3B. */
  trailer: boolean;
}

function subBlocks(b: Uint8Array, at: number): { data: Uint8Array; end: number } {
  const parts: number[] = [];
  let p = at;
  for (;;) {
    const n = b[p++];
    if (n === undefined) throw new Error('GIF: sub-blocks run past the end of the file');
    if (n === 0) break;
    for (let i = 0; i < n; i++) parts.push(b[p + i]);
    p += n;
  }
  return { data: Uint8Array.from(parts), end: p };
}

/** GIF's variable-width LZW (codes LSB first, width grows when the table fills a power of two, at most 12 bits). */
export function lzwDecode(minCodeSize: number, data: Uint8Array, pixelCount: number): Uint8Array {
  const clear = 1 << minCodeSize;
  const eoi = clear + 1;
  let dict: number[][] = [];
  let codeSize = 0;
  const reset = () => {
    dict = [];
    for (let i = 0; i < clear; i++) dict.push([i]);
    dict.push([], []);
    codeSize = minCodeSize + 1;
  };
  reset();
  const out: number[] = [];
  let prev: number[] | null = null;
  let bit = 0;
  while (bit + codeSize <= 8 * data.length) {
    let code = 0;
    for (let k = 0; k < codeSize; k++, bit++) code |= ((data[bit >> 3] >> (bit & 7)) & 1) << k;
    if (code === clear) {
      reset();
      prev = null;
      continue;
    }
    if (code === eoi) break;
    let entry: number[];
    if (code < dict.length) entry = dict[code];
    else if (code === dict.length && prev) entry = [...prev, prev[0]];
    else throw new Error(`GIF: LZW code ${code} is not in the table (${dict.length} entries)`);
    out.push(...entry);
    if (prev && dict.length < 4096) dict.push([...prev, entry[0]]);
    if (dict.length === 1 << codeSize && codeSize < 12) codeSize++;
    prev = entry;
  }
  if (out.length < pixelCount) throw new Error(`GIF: LZW data holds ${out.length} pixels, the frame needs ${pixelCount}`);
  return Uint8Array.from(out.slice(0, pixelCount));
}

export function parseGif(bytes: Uint8Array): GifFile {
  const b = bytes;
  const u16 = (p: number) => b[p] | (b[p + 1] << 8);
  const version = String.fromCharCode(...b.subarray(0, 6));
  if (!/^GIF8[79]a$/.test(version)) throw new Error(`GIF: bad signature ${JSON.stringify(version)}`);
  const width = u16(6);
  const height = u16(8);
  const packed = b[10];
  let p = 13;
  let globalTable: Uint8Array | null = null;
  if (packed & 0x80) {
    const n = 3 * (1 << ((packed & 7) + 1));
    globalTable = b.subarray(p, p + n);
    p += n;
  }
  const frames: GifFrame[] = [];
  let graphicControlCount = 0;
  let delayCs: number | undefined;
  let trailer = false;
  while (p < b.length) {
    const intro = b[p++];
    if (intro === 0x3b) {
      trailer = p === b.length;
      break;
    }
    if (intro === 0x21) {
      const label = b[p++];
      if (label === 0xf9) {
        graphicControlCount++;
        delayCs = u16(p + 2); // block size (4), packed fields, then the delay
      }
      p = subBlocks(b, p).end;
    } else if (intro === 0x2c) {
      const [left, top, w, h] = [u16(p), u16(p + 2), u16(p + 4), u16(p + 6)];
      const fp = b[p + 8];
      p += 9;
      let table = globalTable;
      if (fp & 0x80) {
        const n = 3 * (1 << ((fp & 7) + 1));
        table = b.subarray(p, p + n);
        p += n;
      }
      if (fp & 0x40) throw new Error('GIF: interlaced frames are not read here');
      if (!table) throw new Error(`GIF: frame ${frames.length} has no colour table`);
      const minCode = b[p++];
      const { data, end } = subBlocks(b, p);
      p = end;
      const idx = lzwDecode(minCode, data, w * h);
      const rgb = new Uint8Array(3 * w * h);
      for (let i = 0; i < idx.length; i++) for (let k = 0; k < 3; k++) rgb[3 * i + k] = table[3 * idx[i] + k];
      frames.push({ left, top, width: w, height: h, delayCs, rgb });
      delayCs = undefined;
    } else {
      throw new Error(`GIF: unknown block 0x${intro.toString(16)} at byte ${p - 1}`);
    }
  }
  return { version, width, height, graphicControlCount, frames, trailer };
}

export interface WebmInfo {
  docType: string;
  codecId: string;
  pixelWidth: number;
  pixelHeight: number;
  simpleBlocks: number;
  /** Blocks inside BlockGroups (a muxer may write one, e.g. the last frame with its duration). */
  groupBlocks: number;
  /** The first SimpleBlock has the keyframe flag (a WebM must start on one). */
  firstBlockKeyframe: boolean;
  /** Every block's frame data in file order, and whether it is a keyframe (SimpleBlock flag; a Block without ReferenceBlock). */
  frames: { data: Uint8Array; key: boolean }[];
}

/** EBML master elements descended into: EBML header, Segment, Tracks, TrackEntry, Video, Cluster, BlockGroup. */
const MASTERS = new Set([0x1a45dfa3, 0x18538067, 0x1654ae6b, 0xae, 0xe0, 0x1f43b675, 0xa0]);
const BLOCK_GROUP = 0xa0;

export function parseWebm(bytes: Uint8Array): WebmInfo {
  const b = bytes;
  const info: WebmInfo = { docType: '', codecId: '', pixelWidth: 0, pixelHeight: 0, simpleBlocks: 0, groupBlocks: 0, firstBlockKeyframe: false, frames: [] };
  if (b[0] !== 0x1a || b[1] !== 0x45 || b[2] !== 0xdf || b[3] !== 0xa3) throw new Error('WebM: no EBML header');
  const vint = (p: number, keepMarker: boolean): { value: number; len: number; unknown: boolean } => {
    const first = b[p];
    let len = 1;
    while (len <= 8 && !(first & (0x80 >> (len - 1)))) len++;
    if (len > 8) throw new Error(`WebM: bad variable-length integer at byte ${p}`);
    let value = keepMarker ? first : first & (0xff >> len);
    let allOnes = value === (0xff >> len);
    for (let i = 1; i < len; i++) {
      value = value * 256 + b[p + i];
      if (b[p + i] !== 0xff) allOnes = false;
    }
    return { value, len, unknown: !keepMarker && allOnes };
  };
  const uint = (p: number, n: number) => {
    let v = 0;
    for (let i = 0; i < n; i++) v = v * 256 + b[p + i];
    return v;
  };
  const text = (p: number, n: number) => String.fromCharCode(...b.subarray(p, p + n)).replace(/\0+$/, '');
  /** A (Simple)Block's frame: after the track number (a vint), a 16-bit relative timecode and the flags byte. */
  const blockFrame = (body: number, size: number) => b.subarray(body + vint(body, false).len + 3, body + size);
  let group: { data: Uint8Array | null; hasRef: boolean } | null = null;
  const walk = (start: number, end: number) => {
    let p = start;
    while (p < end) {
      const id = vint(p, true);
      const size = vint(p + id.len, false);
      const body = p + id.len + size.len;
      const bodyEnd = size.unknown ? end : body + size.value;
      if (id.value === BLOCK_GROUP) {
        group = { data: null, hasRef: false };
        walk(body, bodyEnd);
        if (group.data) info.frames.push({ data: group.data, key: !group.hasRef });
        group = null;
      } else if (MASTERS.has(id.value)) walk(body, bodyEnd);
      else if (id.value === 0x4282) info.docType = text(body, size.value);
      else if (id.value === 0x86) info.codecId = text(body, size.value);
      else if (id.value === 0xb0) info.pixelWidth = uint(body, size.value);
      else if (id.value === 0xba) info.pixelHeight = uint(body, size.value);
      else if (id.value === 0xa3) {
        if (info.simpleBlocks === 0) info.firstBlockKeyframe = (b[body + vint(body, false).len + 2] & 0x80) !== 0;
        info.simpleBlocks++;
        info.frames.push({ data: blockFrame(body, size.value), key: (b[body + vint(body, false).len + 2] & 0x80) !== 0 });
      } else if (id.value === 0xa1) {
        info.groupBlocks++;
        if (group) group.data = blockFrame(body, size.value);
      } else if (id.value === 0xfb && group) group.hasRef = true;
      p = bodyEnd;
    }
  };
  walk(0, b.length);
  return info;
}
