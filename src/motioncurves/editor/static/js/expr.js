// Numbers typed into the editor's fields: arithmetic, and a leading operator meaning "each key's
// own value, changed so". No eval: a small recursive-descent parser of + - * / ( ) and numbers.
//
//   "1.5+0.25"  set to 1.75          "*2"  multiply each key's own value by 2
//   "+0.25"     add 0.25 to each      "/4"  divide each by 4
//   "-0.5"      set to -0.5 (a negative number; to subtract, type "+-0.5")

export function parseTyped(text) {
  const s = String(text).trim();
  if (!s) throw new Error("type a number");
  const lead = s[0];
  if (lead === "*" || lead === "/" || lead === "+") {
    const value = evaluate(s.slice(1));
    return { mode: lead === "*" ? "mul" : lead === "/" ? "div" : "add", value };
  }
  return { mode: "set", value: evaluate(s) };
}

// what a parsed entry makes of one value
export function applyTyped(p, x) {
  return p.mode === "set" ? p.value : p.mode === "add" ? x + p.value : p.mode === "mul" ? x * p.value : x / p.value;
}

export function evaluate(text) {
  const src = String(text);
  let i = 0;
  const ws = () => { while (i < src.length && /\s/.test(src[i])) i++; };
  const fail = (why) => { throw new Error(`${why} in “${src.trim()}”`); };
  const number = () => {
    ws();
    const m = /^(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?/.exec(src.slice(i));
    if (!m) fail("expected a number");
    i += m[0].length;
    return Number(m[0]);
  };
  const factor = () => {
    ws();
    if (src[i] === "-") { i++; return -factor(); }
    if (src[i] === "+") { i++; return factor(); }
    if (src[i] === "(") {
      i++;
      const v = expr();
      ws();
      if (src[i] !== ")") fail("expected )");
      i++;
      return v;
    }
    return number();
  };
  const term = () => {
    let v = factor();
    for (;;) {
      ws();
      if (src[i] === "*") { i++; v *= factor(); } else if (src[i] === "/") { i++; v /= factor(); } else return v;
    }
  };
  const expr = () => {
    let v = term();
    for (;;) {
      ws();
      if (src[i] === "+") { i++; v += term(); } else if (src[i] === "-") { i++; v -= term(); } else return v;
    }
  };
  const v = expr();
  ws();
  if (i < src.length) fail(`unexpected “${src[i]}”`);
  if (!Number.isFinite(v)) fail("not a finite number");
  return v;
}
