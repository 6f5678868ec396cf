// `npx tsx bench/hostile.ts DIR`: writes the hostile probe files of issue 15 into DIR, one per table row, so that
// `npm run cli -- convert DIR/<file> --out /tmp/o.fold` can be timed before and after a change.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const dir = process.argv[2] ?? '/tmp/hostile';
mkdirSync(dir, { recursive: true });
const put = (name: string, text: string) => writeFileSync(join(dir, name), text);
const svg = (body: string) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">${body}</svg>`;
const square = '<rect x="0" y="0" width="100" height="100" stroke="black" fill="none"/>';
const long = '1'.repeat(50_000);

// 50,000-digit numbers that fail at their end: the backtracking number regexes were quadratic in the digits.
put('rgb-number.svg', svg(`${square}<line x1="0" y1="0" x2="100" y2="100" stroke="rgb(${long}!,0,0)"/>`));
put('length-number.svg', svg(`${square}<line x1="${long}!" y1="0" x2="100" y2="100" stroke="red"/>`));
put('long-number.cp', `1 0 0 100 0\n1 100 0 100 100\n1 100 100 0 100\n1 0 100 0 0\n2 ${long}! 0 100 100\n`);
put('long-number-cp.txt', `1 ${long}! 0 100 0\n`); // no extension: content sniffing reads the first line
// 50,000 universal rules × 2,000 lines.
{
  const rules = '*{}'.repeat(50_000);
  const lines: string[] = [];
  for (let i = 0; i < 2000; i++) lines.push(`<line x1="${i / 20}" y1="0" x2="${i / 20}" y2="100" stroke="red"/>`);
  put('universal-rules.svg', svg(`<style>${rules}</style>${square}${lines.join('')}`));
}
put('ampersands.svg', svg(`<desc>${'&'.repeat(1_000_000)}</desc>${square}`));
// 20,000 file_frames, each inheriting from the previous; the last one has the geometry.
{
  const n = 20_000;
  const frames: object[] = [{ frame_title: 'f0' }];
  for (let i = 1; i < n; i++) frames.push({ frame_parent: i, frame_inherit: true, frame_title: `f${i}` });
  Object.assign(frames[n - 1], {
    vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
    edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  });
  put('frames.fold', JSON.stringify({ file_spec: 1.2, file_frames: frames }));
}
// n × n vertex grids with quad faces (creases alternate M/V by row, border B).
function grid(n: number): string {
  const coords: string[] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) coords.push(`[${i},${j}]`);
  const ev: string[] = [];
  const asg: string[] = [];
  const v = (i: number, j: number) => j * n + i;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      if (i + 1 < n) { ev.push(`[${v(i, j)},${v(i + 1, j)}]`); asg.push(j === 0 || j === n - 1 ? '"B"' : j % 2 ? '"M"' : '"V"'); }
      if (j + 1 < n) { ev.push(`[${v(i, j)},${v(i, j + 1)}]`); asg.push(i === 0 || i === n - 1 ? '"B"' : '"F"'); }
    }
  }
  const faces: string[] = [];
  for (let j = 0; j + 1 < n; j++) for (let i = 0; i + 1 < n; i++) faces.push(`[${v(i, j)},${v(i + 1, j)},${v(i + 1, j + 1)},${v(i, j + 1)}]`);
  return `{"file_spec":1.2,"frame_classes":["creasePattern"],"vertices_coords":[${coords.join(',')}],` +
    `"edges_vertices":[${ev.join(',')}],"edges_assignment":[${asg.join(',')}],"faces_vertices":[${faces.join(',')}]}`;
}
put('grid400.fold', grid(400));
put('grid1000.fold', grid(1000));
// The same grids as line soups (no faces_vertices): faces and holes come from planarize + buildFaces.
const soup = (text: string) => text.replace(/,"faces_vertices":\[.*\]\}$/, '}');
put('grid400-soup.fold', soup(grid(400)));
put('grid1000-soup.fold', soup(grid(1000)));
// One face whose ring has 10^6 vertices: a square sheet with a sawtooth border (teeth far above the merge distance).
{
  const n = 250_000;
  const coords: string[] = [];
  const side = (k: number, t: number): [number, number] => {
    const tooth = k % 2 ? 0.001 : 0; // inward teeth, 1e-3 of the side (the merge distance is 1e-6 of it)
    return [[t, tooth], [1 - tooth, t], [1 - t, 1 - tooth], [tooth, 1 - t]][Math.floor(k / n)] as [number, number];
  };
  for (let k = 0; k < 4 * n; k++) coords.push(JSON.stringify(side(k, (k % n) / n)));
  const ev: string[] = [];
  for (let k = 0; k < 4 * n; k++) ev.push(`[${k},${(k + 1) % (4 * n)}]`);
  put('ring1e6.fold', `{"vertices_coords":[${coords.join(',')}],"edges_vertices":[${ev.join(',')}],"edges_assignment":[${ev.map(() => '"B"').join(',')}]}`);
}
const sq = (s: number) => JSON.stringify({
  vertices_coords: [[-s, -s], [s, -s], [s, s], [-s, s]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
});
put('huge-coords.fold', sq(1e308));
put('tiny-scale.svg', svg(`<g transform="scale(1e-300)">${square}<line x1="0" y1="0" x2="100" y2="100" stroke="blue"/></g>`));
{
  const n = 200_000;
  const coords: number[][] = [];
  const ev: [number, number][] = [];
  for (let k = 0; k < n; k++) {
    const t = (2 * Math.PI * k) / n;
    coords.push([Math.cos(t), Math.sin(t)]);
    ev.push([k, (k + 1) % n]);
  }
  put('circle.fold', JSON.stringify({ vertices_coords: coords, edges_vertices: ev, edges_assignment: ev.map(() => 'B') }));
}
put('singular.svg', svg(`${square}<g transform="matrix(0 0 0 0 0 0)"><line x1="0" y1="0" x2="100" y2="100" stroke="blue"/></g>`));
put('square.fold', sq(1));
console.log(`wrote the probes to ${dir}`);
