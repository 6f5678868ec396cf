import { describe, expect, it } from 'vitest';
import { detectFormat } from '../../../app/fold/format.ts';
import { FoldError } from '../../../app/fold/types.ts';

describe('detectFormat', () => {
  it('goes by extension first, case-insensitive, whatever the content', () => {
    expect(detectFormat('not json', 'a.FOLD')).toBe('fold');
    expect(detectFormat('{}', 'dir.v2/b.Svg')).toBe('svg');
    expect(detectFormat('<svg/>', 'c.cp')).toBe('cp');
    expect(detectFormat('', 'd.OPX')).toBe('opx');
  });
  it.each([
    ['FOLD JSON', '\uFEFF \n {"vertices_coords": []}', 'fold'],
    ['SVG', '<svg xmlns="http://www.w3.org/2000/svg"><line/></svg>', 'svg'],
    ['SVG with a prolog, doctype and comment', '<?xml version="1.0"?>\n<!DOCTYPE svg>\n<!-- by hand -->\n<svg\nwidth="1">', 'svg'],
    ['SVG root element in upper case', '<SVG>', 'svg'],
    ['ORIPA XMLEncoder', '<?xml version="1.0" encoding="UTF-8"?>\n<java version="1.8" class="java.beans.XMLDecoder">\n<object class="oripa.DataSet">', 'opx'],
    ['ORIPA .cp lines', '1 -200 -200 200 -200\n2 0 0 1.5e2 .5\n', 'cp'],
    ['.cp with CRLF and signs', '3 +1 -2.0 3. 4\r\n', 'cp'],
  ])('sniffs %s when the name does not tell', (_what, text, format) => {
    expect(detectFormat(text, 'upload.txt')).toBe(format);
    expect(detectFormat(text)).toBe(format);
  });
  it.each([
    ['plain text', 'hello world'],
    ['four numbers a line (not .cp)', '1 2 3 4\n'],
    ['XML that is neither SVG nor ORIPA', '<?xml version="1.0"?><html><body/></html>'],
    ['empty', ''],
  ])('refuses %s, naming the file', (_what, text) => {
    expect(() => detectFormat(text, 'upload.txt')).toThrow(FoldError);
    expect(() => detectFormat(text, 'upload.txt')).toThrow(/^upload\.txt: unknown pattern format/);
    expect(() => detectFormat(text)).toThrow(/^input: unknown pattern format/);
  });
});
