"""The bulk ``.ma`` parse (io._maya_bulk.read_ma: every key array of the file parsed in one pass)
against the statement-by-statement, key-by-key reference (``_read_ma(..., per_key=True)``) on
seeded random files: every tangent type, weighted and not, breakdown and lock flags, every
infinity (and a bad one), key arrays split over statements (out of order, overlapping: the last
statement for an index wins), line breaks, tabs, comments and several statements on a line,
numbers in every form ``float`` reads (and some it does not), unknown and unread attributes, added
attributes, a key array in a form the patterns do not take, a Maya header without its closing
line, fewer keys than declared, and files cut at any offset. Each file gives the reference's clip
(bit for bit, its samples too) or its error (the same one line, channel, key index and field), in
both ``strict`` modes; the bulk parse must cover most of the files the reference reads."""

from __future__ import annotations

import numpy as np
import pytest
from test_readers_bulk import assert_same_clip

import motioncurves as mc
from motioncurves.io import _maya_bulk, maya

CODES = sorted(maya.TANGENT_CODES)  # every tangent type Maya has
KINDS = ("animCurveTL", "animCurveTA", "animCurveTU", "animCurveTT")
ATTRS = {"animCurveTL": ("tx", "translateY"), "animCurveTA": ("rx", "rotateZ"), "animCurveTU": ("sx", "v"),
         "animCurveTT": ("fl", "ty")}


def _num(rng: np.random.Generator, x: float) -> str:
    """A number as a file may spell it (every form ``float`` reads the same)."""
    form = int(rng.integers(0, 9))
    if form == 0:
        return repr(float(x))
    if form == 1:
        return f"{x:.17g}"
    if form == 2:
        return f"{x:e}"
    if form == 3:
        return f"{x:+.4f}"
    if form == 4 and float(x).is_integer():
        return f"{int(x)}."
    if form == 5 and abs(x) < 1:
        return f"{x:.3f}".replace("0.", ".", 1)
    return f"{x:.6g}"


def _sep(rng: np.random.Generator) -> str:
    """The space between two values: mostly one, sometimes tabs or a line break."""
    return str(rng.choice([" "] * 12 + ["  ", "\t", "\n\t\t", " \n "]))


def _statement(rng: np.random.Generator, attr: str, lo: int, values: list[str], size: int | None = None,
               flags: str = "") -> str:
    hi = lo + (len(values) // 2 if attr == "ktv" else len(values)) - 1
    index = f"[{lo}]" if hi == lo and rng.random() < 0.5 else f"[{lo}:{hi}]"
    head = f"setAttr{flags}" + (f" -s {size}" if size is not None else "")
    body = "".join(_sep(rng) + v for v in values)
    return f'\t{head} ".{attr}{index}"{body};'


def _chunks(rng: np.random.Generator, n: int) -> list[tuple[int, int]]:
    """Index ranges covering 0..n-1 in one to three statements, in any order, sometimes
    overlapping (a later statement for an index winning)."""
    if n == 1 or rng.random() < 0.5:
        return [(0, n)]
    cut = sorted({int(x) for x in rng.integers(1, n, int(rng.integers(1, 3)))})
    parts = list(zip([0, *cut], [*cut, n], strict=True))
    order = [parts[i] for i in rng.permutation(len(parts))]
    if rng.random() < 0.3:
        a = int(rng.integers(0, n))
        order.insert(int(rng.integers(0, len(order) + 1)), (a, min(n, a + 2)))
    return order


def _curve(rng: np.random.Generator, c: int, bad: str | None) -> tuple[str, list[str]]:
    kind = str(rng.choice(KINDS))
    node = f"n{c}"
    attr = str(rng.choice(ATTRS[kind]))
    name = f"{node}_{attr}"
    n = int(rng.integers(1, 9))
    t = np.cumsum(rng.integers(1, 6, n)).astype(float) + float(rng.integers(-5, 5))
    if rng.random() < 0.3:
        t = t + rng.choice([0.0, 0.5, 0.25], n)
    v = rng.normal(size=n) * 10
    lines = [f'createNode {kind} -n "{name}";']
    if rng.random() < 0.7:
        lines.append(f'\tsetAttr ".tan" {rng.choice(CODES)};')
    weighted = rng.random() < 0.5
    if rng.random() < 0.8:
        lines.append(f'\tsetAttr ".wgt" {rng.choice(["yes", "1", "true"] if weighted else ["no", "0", "off"])};')
    declared = n if rng.random() < 0.7 else None
    if bad == "declared":
        declared = n + 2
    for a, b in _chunks(rng, n):
        pairs = [s for k in range(a, b) for s in (_num(rng, t[k]), _num(rng, v[k]))]
        lines.append(_statement(rng, "ktv", a, pairs, declared))
    # the other key arrays: all of them, some indices only, or none
    for arr in ("kit", "kot", "kix", "kiy", "kox", "koy", "kl", "kwl", "kbd"):
        r = rng.random()
        if r < 0.25:
            continue
        idx = list(range(n)) if r < 0.75 else sorted({int(x) for x in rng.integers(0, n, max(1, n // 2))})
        for a, b in _chunks(rng, len(idx)) if idx == list(range(n)) else [(i, i + 1) for i in idx]:
            if arr in ("kit", "kot"):
                vals = [str(rng.choice(CODES)) for _ in range(a, b)]
            elif arr in ("kl", "kwl", "kbd"):
                vals = [str(rng.choice(["yes", "no", "1", "0", "on", "off", "true", "false"])) for _ in range(a, b)]
            elif arr in ("kix", "kox"):
                vals = [_num(rng, float(rng.choice([rng.uniform(0.01, 1.0), 0.0, 1.0]))) for _ in range(a, b)]
            else:
                vals = [_num(rng, float(rng.normal())) for _ in range(a, b)]
            flags = " -k on" if rng.random() < 0.005 else ""
            lines.append(_statement(rng, arr, a, vals, b - a if rng.random() < 0.3 else None, flags))
    for code in ("pre", "pst"):
        if rng.random() < 0.7:
            lines.append(f'\tsetAttr ".{code}" {rng.choice([0, 1, 3, 4, 5] * 6 + [2])};')
    extra = rng.random()
    if extra < 0.04:
        lines.append('\tsetAttr ".tnn" 1;')  # unknown: a note (strict: the error)
    elif extra < 0.08:
        lines.append('\tsetAttr ".ri" 1;')  # Maya has it, the reader does not apply it: a note
    elif extra < 0.14:
        lines.append('\taddAttr -ci true -sn "motioncurvesChannel" -ln "motioncurvesChannel" -dt "string";')
        lines.append(f'\tsetAttr ".motioncurvesChannel" -type "string" "chan {c}";')
    rng.shuffle(lines[1:])  # (the node's statements in any order: the last for a setting wins)
    conns = [f'connectAttr "{name}.o" "{node}.{attr}";'] if rng.random() < 0.8 else []
    return "\n".join(lines), conns


def _random_ma(seed: int) -> str:
    rng = np.random.default_rng(seed)
    bad = str(rng.choice(["declared", "token", "time", "inf", "count"])) if rng.random() < 0.2 else None
    head = []
    if rng.random() < 0.8:
        head += ["//Maya ASCII 2020 scene", "//Name: random.ma"]
    unit = rng.choice(["film", "ntsc", "pal", "game", "show", "palf", "ntscf"])
    head += ['requires maya "2020";', f"currentUnit -l {rng.choice(['centimeter', 'meter'])} "
             f"-a {rng.choice(['degree', 'radian'])} -t {unit};"]
    body = []
    conns: list[str] = []
    for c in range(int(rng.integers(1, 6))):
        if rng.random() < 0.3:
            body.append(f'createNode transform -n "n{c}";\n\tsetAttr ".t" -type "double3" 0 1 0 ;')
            if rng.random() < 0.5:
                body.append(f'\tsetAttr ".ro" {rng.integers(0, 6)};')
        text, cc = _curve(rng, c, bad if c == 0 else None)
        body.append(text)
        conns += cc
    lines = head + body + conns
    out = []
    for line in lines:  # comments, blank lines, two statements on a line
        r = rng.random()
        if r < 0.05:
            out.append("// a comment; with \"quotes\"")
        elif r < 0.08:
            out.append("")
        if out and r > 0.96 and not out[-1].startswith("//") and out[-1]:
            out[-1] += " " + line.lstrip()
        else:
            out.append(line)
    if rng.random() < 0.85:
        out.append("// End of random.ma")
    text = "\n".join(out) + "\n"
    if bad in ("token", "inf", "count", "time"):
        # one key array value spoilt: a word float does not read, an infinity, one value too
        # many, or a time that does not follow the previous key
        spans = [i for i in range(len(text)) if text.startswith(".ktv[", i) or text.startswith(".kiy[", i)]
        at = spans[int(rng.integers(0, len(spans)))]
        at = text.index('"', at) + 1
        new = {"token": " 1.2.3", "inf": " inf", "count": " 0.5", "time": " -1e9"}[bad]
        text = text[:at] + new + (" 0" if bad == "time" else "") + text[at:]
    if rng.random() < 0.15:
        text = text[:int(rng.integers(1, len(text)))]  # cut short anywhere
    return text


def _outcome(read: object, text: str, strict: bool) -> tuple[str, object]:
    try:
        return "clip", read(text, "r.ma", strict=strict)  # type: ignore[operator]
    except mc.FormatError as e:
        return "error", (str(e), e.channel, e.key, e.field)


@pytest.mark.parametrize("chunk", range(4))
def test_random_ma_bulk_agrees_with_the_per_key_reference(chunk: int) -> None:
    covered = read = 0
    for seed in range(chunk * 60, chunk * 60 + 60):
        text = _random_ma(seed)
        for strict in (False, True):
            want = _outcome(lambda t, f, strict: maya._read_ma(t, f, per_key=True, strict=strict), text, strict)
            got = _outcome(maya._read_ma, text, strict)
            bulk = _maya_bulk.read_ma(text, "r.ma", strict)
            assert got[0] == want[0], (seed, strict, got, want)
            if want[0] == "error":
                assert got[1] == want[1], (seed, strict)
                assert bulk is None, (seed, strict)
                msg, channel, key, field = want[1]  # type: ignore[misc]
                assert msg.startswith("r.ma") and "\n" not in msg
                continue
            read += 1
            assert_same_clip(got[1], want[1])  # type: ignore[arg-type]
            if bulk is not None:
                covered += 1
                assert_same_clip(bulk, want[1])  # type: ignore[arg-type]
    assert read >= 40 and covered >= 0.6 * read, (covered, read)


def test_random_ma_files_cover_what_they_claim() -> None:
    """The generator makes what the test above says it covers (so that a change to it cannot
    quietly leave a form out): every tangent code in kit/kot, weighted and not, every infinity,
    split key arrays, comments, line breaks inside statements, cut files, notes and errors."""
    texts = [_random_ma(seed) for seed in range(240)]
    joined = "\n".join(texts)
    for code in CODES:
        assert any('".kit[' in t and f" {code};" in t for t in texts)
    for want in ('".wgt" yes', '".wgt" no', '".pre" 1', '".pst" 3', '".pre" 4', '".pst" 5', '".pre" 2', ".kbd[",
                 ".kwl[", "// a comment", "\n\t\t", '".tnn"', '".ri"', "motioncurvesChannel", "-k on", "e+0", "e-0",
                 " 1.2.3", " inf"):
        assert want in joined, want
    assert sum(not t.rstrip().endswith("random.ma") for t in texts) > 20  # no closing line, or cut
    outcomes = [_outcome(maya._read_ma, t, False)[0] for t in texts[:80]]
    assert 10 <= outcomes.count("error") <= 60


def test_a_key_array_with_a_flag_before_its_attribute_is_read() -> None:
    """``setAttr -k on ".kix[1]" 0.7``: the statement pattern does not take it (the reference
    reads it, flags dropped), so the bulk parse must not lose it (it used to: the key kept the
    tangent of its other statement)."""
    text = ('createNode animCurveTA -n "ball_rotateZ";\n\tsetAttr ".wgt" yes;\n'
            '\tsetAttr -s 3 ".ktv[0:2]" 0 0 5 90 9 45;\n\tsetAttr -k on ".kit[1]" 1;\n'
            '\tsetAttr ".kix[1]" 0.2;\n\tsetAttr -k on ".kiy[1]" 3;\nconnectAttr "ball_rotateZ.o" "ball.rz";\n')
    ref = maya._read_ma(text, "a.ma", per_key=True)
    assert ref["ball.rotateZ"].keys[1].tangent[0] == "free"
    assert_same_clip(maya._read_ma(text, "a.ma"), ref)
    plain = text.replace(" -k on", "")
    bulk = _maya_bulk.read_ma(plain, "a.ma")
    assert bulk is not None
    assert_same_clip(bulk, ref)


def test_the_numbers_of_all_statements_are_parsed_in_one_pass() -> None:
    """The bulk parse reads every key array's numbers with one split and one ``float`` pass per
    kind (numbers, words), counting each statement's values by the NaN put between them."""
    values, counts = _maya_bulk._numbers(["1 2.5", "\n\t-3e2", "", "4 5 6"], False)
    np.testing.assert_array_equal(values, [1.0, 2.5, -300.0, 4.0, 5.0, 6.0])
    np.testing.assert_array_equal(counts, [2, 1, 0, 3])
    values, counts = _maya_bulk._numbers(["yes no", "9 18", "on"], True)
    np.testing.assert_array_equal(values, [1.0, 0.0, 9.0, 18.0, 1.0])
    np.testing.assert_array_equal(counts, [2, 2, 1])
    for bad in (["1 nan"], ["1", "inf"], ["1 x"], ["yes"]):  # (yes is a word, not a number)
        with pytest.raises(_maya_bulk._Fallback):
            _maya_bulk._numbers(bad, False)
