import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FoldError } from '../../../app/fold/types.ts';
import { localName, parseXml, textOf } from '../../../app/fold/xml.ts';
import type { XmlElement } from '../../../app/fold/xml.ts';
import { errorOf } from './errorOf.ts';

const el = (n: XmlElement['children'][number]): XmlElement => {
  if (typeof n === 'string') throw new Error('expected an element');
  return n;
};

describe('parseXml', () => {
  it('builds the element tree with attributes, text and self-closing tags', () => {
    const { root } = parseXml('<?xml version="1.0"?>\n<a x="1" y=\'two\'><b/>hi<c k="v"></c></a>');
    expect(root.name).toBe('a');
    expect(root.attrs).toEqual({ x: '1', y: 'two' });
    expect(root.children.length).toBe(3);
    expect(el(root.children[0]).name).toBe('b');
    expect(root.children[1]).toBe('hi');
    expect(el(root.children[2]).attrs.k).toBe('v');
    expect(el(root.children[2]).line).toBe(2);
  });

  it('decodes the five predefined entities and numeric references, in text and attributes', () => {
    const { root } = parseXml('<a t="&lt;&gt;&amp;&quot;&apos;">&#65;&#x42;&#x1F600;</a>');
    expect(root.attrs.t).toBe('<>&"\'');
    expect(textOf(root)).toBe('AB\u{1F600}');
  });

  it('skips comments, processing instructions and the DOCTYPE, keeps CDATA verbatim', () => {
    const src =
      '<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "x.dtd" [ <!ENTITY e "]>"> <!-- ] > --> ]>\n' +
      '<!-- a <b> comment --><a><?pi stuff?><![CDATA[<not a tag> &amp;]]></a>';
    const { root } = parseXml(src);
    expect(root.name).toBe('a');
    expect(root.children).toEqual(['<not a tag> &amp;']);
  });

  it('never expands DOCTYPE entities (billion laughs costs nothing)', () => {
    let decls = '<!ENTITY lol0 "lol">';
    for (let k = 1; k < 10; k++) decls += `<!ENTITY lol${k} "${`&lol${k - 1};`.repeat(10)}">`;
    const src = `<!DOCTYPE lolz [${decls}]><lolz a="&lol9;">&lol9;</lolz>`;
    const { root, warnings } = parseXml(src);
    expect(textOf(root)).toBe('&lol9;');
    expect(root.attrs.a).toBe('&lol9;');
    expect(warnings.join()).toMatch(/not expanded/);
  });

  it('handles 10^5 nested elements without recursion', () => {
    const n = 100_000;
    const { root } = parseXml('<g>'.repeat(n) + '</g>'.repeat(n));
    let depth = 1;
    for (let e = root; e.children.length; e = el(e.children[0])) depth++;
    expect(depth).toBe(n);
  });

  it('reads a 10 MB attribute value', () => {
    const big = 'x'.repeat(10_000_000);
    expect(parseXml(`<a v="${big}"/>`).root.attrs.v.length).toBe(big.length);
  });

  it('treats "__proto__" as an ordinary attribute name', () => {
    const { root } = parseXml('<a __proto__="p" constructor="c"/>');
    expect(root.attrs.__proto__).toBe('p');
    expect(Object.keys(root.attrs)).toEqual(['__proto__', 'constructor']);
  });

  it.each([
    ['<svg>\n  <g>\n</svg>', /line 3 column 1.*<\/svg>.*<g> opened at line 2 column 3/],
    ['<svg>\n<g>', /line 2 column 1.*<g> is never closed/],
    ['<a>\n <b x="1></b></a>', /line 2 column 7.*unclosed value/],
    ['<a>\n<!-- never ends', /line 2 column 1.*unclosed comment/],
    ['<a x="1" x="2"/>', /line 1 column 10.*duplicate attribute/],
    ['<a>&#0;</a>', /line 1 column 4.*invalid character reference/],
    ['<a/><b/>', /second root/],
    ['', /no root element/],
    ['text<a/>', /text before the root/],
    ['<a x=1/>', /quoted value/],
    ['<a\n  b', /line 1 column 1.*unclosed tag/],
  ])('rejects %j with a located FoldError', (src, re) => {
    const e = errorOf(() => parseXml(src, { source: 'f.xml' }));
    expect(e.message).toMatch(/^f\.xml/);
    expect(e.message).toMatch(re);
  });

  it('localName strips a namespace prefix', () => {
    expect(localName('svg:path')).toBe('path');
    expect(localName('path')).toBe('path');
  });

  it('throws nothing but FoldError on arbitrary input (property)', () => {
    const alphabet = fc.constantFrom('<', '>', '/', '!', '?', '-', '[', ']', '&', ';', '#', 'x', '=', '"', "'", ' ', '\n', 'a', 'b', 'CDATA', 'DOCTYPE', '1');
    fc.assert(
      fc.property(fc.array(alphabet, { maxLength: 60 }), (parts) => {
        try {
          parseXml(parts.join(''));
        } catch (e) {
          if (!(e instanceof FoldError)) throw e;
        }
      }),
      { numRuns: 3000 },
    );
  });
});
