import { describe, expect, it } from 'vitest';
import { NAMED_COLORS, parseColor, parseDeclarations, parseSelector, parseStyleSheet, selectorMatches } from '../../../app/fold/css.ts';
import type { Rgba } from '../../../app/fold/css.ts';

const rgba = (s: string): Rgba => {
  const c = parseColor(s);
  if (c === null || typeof c === 'string') throw new Error(`not a colour: ${s}`);
  return c;
};
// Channel comparisons: hsl() and percentages give fractions; 1e-9 is far below any 8-bit step.
const near = (c: Rgba, r: number, g: number, b: number, a = 1): void => {
  expect(c.r).toBeCloseTo(r, 9);
  expect(c.g).toBeCloseTo(g, 9);
  expect(c.b).toBeCloseTo(b, 9);
  expect(c.a).toBeCloseTo(a, 9);
};

describe('parseColor', () => {
  it('reads #rgb #rgba #rrggbb #rrggbbaa in any case', () => {
    near(rgba('#f00'), 255, 0, 0);
    near(rgba('#F0F8'), 255, 0, 255, 0x88 / 255);
    near(rgba('#0000FF'), 0, 0, 255);
    near(rgba(' #12345680 '), 0x12, 0x34, 0x56, 0x80 / 255);
    for (const bad of ['#', '#12', '#12345', '#1234567', '#ggg', '#123456789']) expect(parseColor(bad)).toBeNull();
  });

  it('knows the 148 CSS named colours, and their aliases agree', () => {
    expect(NAMED_COLORS.size).toBe(148);
    // Aliases are the same colour under two names (CSS Color 4 §6.1), an invariant of the table.
    const pairs = [['aqua', 'cyan'], ['fuchsia', 'magenta'], ['gray', 'grey'], ['darkgray', 'darkgrey'], ['darkslategray', 'darkslategrey'],
      ['dimgray', 'dimgrey'], ['lightgray', 'lightgrey'], ['lightslategray', 'lightslategrey'], ['slategray', 'slategrey']];
    for (const [a, b] of pairs) expect(NAMED_COLORS.get(a)).toBe(NAMED_COLORS.get(b));
    // The sixteen HTML 4 colours are built from channels 0, 128 (0x80), 192 (silver) and 255.
    near(rgba('RED'), 255, 0, 0);
    near(rgba('lime'), 0, 255, 0);
    near(rgba('green'), 0, 128, 0);
    near(rgba('navy'), 0, 0, 128);
    near(rgba('silver'), 192, 192, 192);
    near(rgba('yellow'), 255, 255, 0);
    expect(parseColor('notacolour')).toBeNull();
  });

  it('reads rgb()/rgba() with numbers, percentages, commas or spaces and / alpha', () => {
    near(rgba('rgb(255, 0, 0)'), 255, 0, 0);
    near(rgba('rgba(0,0,255,0.5)'), 0, 0, 255, 0.5);
    near(rgba('rgb(100%, 50%, 0%)'), 255, 127.5, 0);
    near(rgba('rgb(0 255 0 / 25%)'), 0, 255, 0, 0.25);
    near(rgba('rgb(300, -5, 0)'), 255, 0, 0); // out-of-range channels clamp
    for (const bad of ['rgb(1,2)', 'rgb(1,2,3,4,5)', 'rgb(a,b,c)', 'rgb(1 2, 3)', 'rgb()']) expect(parseColor(bad)).toBeNull();
  });

  it('reads hsl()/hsla() against the closed-form hue wheel', () => {
    near(rgba('hsl(0, 100%, 50%)'), 255, 0, 0);
    near(rgba('hsl(120 100% 25%)'), 0, 127.5, 0);
    near(rgba('hsl(240,100%,50%)'), 0, 0, 255);
    near(rgba('hsl(60deg 100% 50%)'), 255, 255, 0);
    near(rgba('hsla(300, 100%, 50%, .5)'), 255, 0, 255, 0.5);
    // Equal angles in other units, and negative hues wrap around.
    near(rgba('hsl(0.5turn 100% 50%)'), 0, 255, 255);
    near(rgba(`hsl(${Math.PI}rad 100% 50%)`), 0, 255, 255);
    near(rgba('hsl(-120, 100%, 50%)'), 0, 0, 255);
    // Zero saturation is grey at lightness × 255, whatever the hue.
    for (const h of [0, 77, 200]) near(rgba(`hsl(${h}, 0%, 40%)`), 102, 102, 102);
  });

  it('returns the keywords none and currentColor, and transparent as alpha 0', () => {
    expect(parseColor('none')).toBe('none');
    expect(parseColor('currentColor')).toBe('currentColor');
    near(rgba('transparent'), 0, 0, 0, 0);
  });
});

describe('declarations and style sheets', () => {
  it('parses declaration lists with comments and !important', () => {
    expect(parseDeclarations('Stroke: #f00; /* c: d */ opacity : .5 !important;;junk')).toEqual([
      { prop: 'stroke', value: '#f00', important: false },
      { prop: 'opacity', value: '.5', important: true },
    ]);
  });

  it('computes specificity and matches compound selectors', () => {
    const s = parseSelector('path.st1.big#p7')!;
    expect(s.specificity).toBe(10000 + 200 + 1);
    expect(selectorMatches(s, 'path', 'p7', ['big', 'st1', 'x'])).toBe(true);
    expect(selectorMatches(s, 'line', 'p7', ['big', 'st1'])).toBe(false);
    expect(selectorMatches(s, 'path', 'p8', ['big', 'st1'])).toBe(false);
    expect(selectorMatches(s, 'path', 'p7', ['st1'])).toBe(false);
    expect(parseSelector('*')!.specificity).toBe(0);
    for (const bad of ['g > path', 'a b', '[x]', 'a:hover', '::before', '']) expect(parseSelector(bad)).toBeNull();
  });

  it('reads rules with comma lists, skips unsupported selectors and at-rules with warnings', () => {
    const sheet = parseStyleSheet(`
      /* Illustrator style */
      .st0{fill:none;stroke:#FF0000;stroke-opacity:5.5e-02;}
      line, #a, g .nested {stroke: blue}
      @media print { .st0 { stroke: green } }
      path { opacity: 0.5 }`);
    expect(sheet.rules.length).toBe(3);
    expect(sheet.rules[0].decls.map((d) => d.prop)).toEqual(['fill', 'stroke', 'stroke-opacity']);
    expect(sheet.rules[1].selectors.map((s) => s.type ?? s.id)).toEqual(['line', 'a']);
    expect(sheet.rules[2].order).toBe(2);
    expect(sheet.warnings.join('\n')).toMatch(/1 selector/);
    expect(sheet.warnings.join('\n')).toMatch(/1 at-rule/);
  });
});
