// Hand-written number scanning for every importer: one left-to-right pass, so a 50,000-digit number costs
// 50,000 steps whatever follows it (the regexes it replaces backtracked quadratically on a bad last character).

function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}

/**
 * End index of the decimal number starting at i ([+-]? digits [. digits] [e[+-]digits], or [+-]? .digits), or -1.
 * An exponent without digits ("1e") is not part of the number. Accepts "1.", ".5", "-.5" ("-.5.5" is two numbers).
 */
export function scanNumber(s: string, i: number): number {
  const n = s.length;
  let j = i;
  if (s[j] === '+' || s[j] === '-') j++;
  let digits = 0;
  while (j < n && isDigit(s.charCodeAt(j))) (j++, digits++);
  if (s[j] === '.') {
    j++;
    while (j < n && isDigit(s.charCodeAt(j))) (j++, digits++);
  }
  if (!digits) return -1;
  if (s[j] === 'e' || s[j] === 'E') {
    let k = j + 1;
    if (s[k] === '+' || s[k] === '-') k++;
    const k0 = k;
    while (k < n && isDigit(s.charCodeAt(k))) k++;
    if (k > k0) j = k;
  }
  return j;
}

/** Whether all of s is one number as scanNumber reads it (no spaces, no units). */
export function isNumber(s: string): boolean {
  return s.length > 0 && scanNumber(s, 0) === s.length;
}

/** Whether all of s is a run of digits, with a leading sign when `signed` (an integer, no exponent). */
export function isInteger(s: string, signed = false): boolean {
  let j = 0;
  if (signed && (s[0] === '+' || s[0] === '-')) j++;
  if (j >= s.length) return false;
  for (; j < s.length; j++) if (!isDigit(s.charCodeAt(j))) return false;
  return true;
}

/** XML/CSS white space (space, tab, CR, LF, FF). */
export function isSpaceCode(c: number): boolean {
  return c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d || c === 0x0c;
}
