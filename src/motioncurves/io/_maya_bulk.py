"""Maya ``.ma`` and ``.anim`` files read in bulk: every key of every animCurve in one set of arrays.

:func:`read_ma` and :func:`read_anim` give what :func:`motioncurves.io.maya._read_ma` and
:func:`~motioncurves.io.maya._read_anim` give key by key (their reference), bit for bit, with
Python work per curve and per header statement only:

* a ``.ma`` is cut into statements by one regular expression that covers the whole text
  (blank and ``//`` comment lines between statements, strings closed on their line, a statement
  beginning with a command name: what the MEL tokeniser accepts). The statements that carry the
  keys, ``setAttr [-s N] ".ktv[a:b]" numbers;`` and the other key arrays, are matched whole and
  their numbers parsed together per array (``float`` of every token, as the tokeniser's reader
  parses each); ``createNode T -n "name"`` and ``connectAttr "a.o" "b.attr"`` are matched too;
  any other statement is tokenised and applied as the reference applies it
  (:class:`~motioncurves.io.maya._MaState`). The per-index key arrays (the last statement for an
  index winning) are then gathered with ``np.unique`` on (curve, index);
* an ``.anim`` has its ``keys { ... }`` bodies cut out by one regular expression; the header
  lines around them are read line by line as the reference reads them, and every key line of
  every body is matched by one regular expression (time, value, tangent types, lock, and the
  fixed tangents' angles and weights), its numbers parsed together;
* :func:`_curves` turns the columns of every curve into curves of one key table
  (:func:`motioncurves.columns.KeyTable`) in array operations, as
  :func:`~motioncurves.io.maya._build_columns` does per curve (handles from the stored tangents,
  weighted or by slope, the interpolation from the out tangent, linear infinity's slope from the
  end handle resolved in bulk).

Anything these patterns do not cover, and any file the reference would refuse, returns None:
the caller then reads the file with the per-curve path, which names the first bad key (file,
channel, key index, field) exactly as the reference does. The functions never raise.

Notes
-----
The arithmetic is the reference's, operation for operation: a weighted handle is
:math:`(x f / 3, y / 3)`, a non-weighted one :math:`(s/3, m s / 3)` with slope
:math:`m = y / (x f)` and :math:`s` the interval beside the key (the neighbouring one at an end,
1 for a single key); an ``.anim`` tangent is :math:`(w \\cos a, w \\sin a)` with ``math.cos`` and
``math.sin`` (numpy's may differ by an ulp) and ``math.radians``.
"""

from __future__ import annotations

import gc
import math
import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from itertools import chain, repeat
from typing import Any

import numpy as np

from ..clip import Clip
from ..errors import FormatError
from ..extrapolation import CYCLIC_MODES, Extrapolation
from ._notes import Note, record

__all__ = ["read_ma", "read_anim"]


class _Fallback(Exception):
    """The bulk path does not cover this file: read it with the per-curve path."""


# whitespace other than space, tab and newline changes what strip/split/splitlines do
_ODD_SPACE = re.compile(r"[^\S \t\n]|\x00")
_ODD_ASCII = ("\r", "\x0b", "\x0c", "\x1c", "\x1d", "\x1e", "\x1f", "\x00")


def _odd(text: str) -> bool:
    if text.isascii():
        return any(c in text for c in _ODD_ASCII)
    return _ODD_SPACE.search(text) is not None


def _plain(text: str) -> str:
    """The text with CRLF line ends made LF (the same lines for ``splitlines``); other line
    separators and odd whitespace are left to the per-curve path."""
    if _odd(text):
        text = text.replace("\r\n", "\n")
        if _odd(text):
            raise _Fallback
    return text


@contextmanager
def _no_collection() -> Iterator[None]:
    """The cyclic garbage collector paused while a file is parsed: the parse makes 10^5 strings
    and tuples and no cycles, and each collection would walk them all (a third of the time of a
    1,000-curve ``.ma``); restored after, whatever happens."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def _bulk(parse: Callable[[str, str], Clip], text: str, file: str) -> Clip | None:
    try:
        with _no_collection():
            return parse(text, file)
    except (_Fallback, FormatError):
        return None


def _floats(tokens: Any, n: int, sep: bool = False) -> np.ndarray:
    """``float`` of every token (Python's parser, as the reference's), all finite (``sep``: the
    caller checks them, NaNs separating statements)."""
    try:  # (numpy converts a str item by Python's float itself)
        out = np.fromiter(tokens, float, n)
    except (ValueError, TypeError, OverflowError):
        raise _Fallback from None
    if not sep and not np.isfinite(out).all():
        raise _Fallback
    return out


# -------------------------------------------------------------------------------------------------
# columns -> curves
# -------------------------------------------------------------------------------------------------


def _type_tables() -> tuple[tuple[str, ...], np.ndarray, int, int, int, int, int]:
    from ..columns import TANGENT_CODE
    from .maya import _MODE, TANGENT_CODES

    names = tuple(TANGENT_CODES.values())
    modes = np.array([TANGENT_CODE[_MODE.get(n, "maya_auto")] for n in names], np.int8)
    return (names, modes, names.index("fixed"), names.index("step"), names.index("stepnext"),
            names.index("linear"), TANGENT_CODE["free"])


def _curves(ko: np.ndarray, t: np.ndarray, v: np.ndarray, it: np.ndarray, ot: np.ndarray, tin: np.ndarray,
            tout: np.ndarray, weighted: np.ndarray, fps: np.ndarray, pre: list[str], post: list[str],
            metas: list[dict[str, Any]], file: str, extras: list[dict[str, Any]] | None = None
            ) -> tuple[list[Any], tuple[list[list[str]], list[int]]]:
    """Curves of one key table from every curve's columns: ``ko`` (C+1) key offsets, ``t``,
    ``v`` (K), ``it``/``ot`` (K) indices into ``TANGENT_CODES``' names, ``tin``/``tout`` (K, 2)
    the stored tangents (x in seconds, y in value), ``weighted``/``fps`` (C), the infinity
    names and each curve's meta; as :func:`~motioncurves.io.maya._build_columns` and
    :func:`~motioncurves.io.maya._curves` make them curve by curve. Also every key's tangent
    type names and the key offsets, for :func:`_tangent_types` once the clip is made."""
    from .. import columns
    from ..columns import INTERP_CODE, KeyTable
    from ..curve import Curve

    names, modes, FIXED, STEP, STEPNEXT, LINEAR, FREE = _type_tables()
    C = len(ko) - 1
    K = len(t)
    counts = np.diff(ko)
    if C == 0 or (counts == 0).any():
        raise _Fallback
    chan = np.repeat(np.arange(C), counts)
    first = np.zeros(K, bool)
    first[ko[:-1]] = True
    last = np.zeros(K, bool)
    last[ko[1:] - 1] = True
    if K > 1 and (~(t[1:] > t[:-1]) & ~first[1:]).any():
        raise _Fallback  # times that do not increase: the reference names the key
    interp = np.full(K, INTERP_CODE["bezier"], np.int8)
    interp[ot == STEP] = INTERP_CODE["constant"]
    interp[ot == STEPNEXT] = INTERP_CODE["step_next"]
    lin = np.zeros(K, bool)
    lin[:-1] = (ot[:-1] == LINEAR) & (it[1:] == LINEAR) & ~last[:-1]
    interp[lin] = INTERP_CODE["linear"]
    # the interval beside each key: before it (in side), after it (out side); a curve's end takes
    # its only neighbour's, a single key 1
    d = np.empty(K)
    d[0] = math.nan
    d[1:] = t[1:] - t[:-1]
    single = first & last
    span_in = d.copy()
    fk = np.flatnonzero(first & ~single)
    span_in[fk] = d[fk + 1]
    span_out = np.empty(K)
    span_out[:-1] = d[1:]
    lk = np.flatnonzero(last & ~single)
    span_out[lk] = d[lk]
    span_in[single] = 1.0
    span_out[single] = 1.0
    w = weighted[chan]
    f = fps[chan]
    hs = []
    mm = []
    for side, typ, tan, span in (("in", it, tin, span_in), ("out", ot, tout, span_out)):
        fixed = typ == FIXED
        x, y = tan[:, 0], tan[:, 1]
        if (fixed & np.isnan(x)).any() or (fixed & ~w & (x == 0) & (y != 0)).any():
            raise _Fallback
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.where(x != 0, y / (x * f), 0.0)
        h = np.where(w[:, None], np.stack([x * f / 3.0, y / 3.0], axis=1),
                     np.stack([span / 3.0, slope * span / 3.0], axis=1))
        if side == "in":
            h = -h
        h[~fixed] = math.nan
        m = modes[typ]
        m[fixed] = FREE
        hs.append(h)
        mm.append(m)
    table = KeyTable(
        key_offsets=ko, t=t, v=v, vin=v, interp=interp, m_in=mm[0], m_out=mm[1], hin=hs[0], hout=hs[1],
        weighted=weighted.astype(bool), smoothing=np.zeros(C, np.int8),
        anti_regression=np.full(C, columns.ANTI_REGRESSIONS.index("keep_start"), np.int8),
        pre=(Extrapolation(),) * C, post=(Extrapolation(),) * C, frames_per_unit=np.ones(C))
    if columns.bad_channels(table).any():
        raise _Fallback
    # extrapolation: linear takes the slope of the end key's handle as resolved (held ends)
    rows = [c for c in range(C) if pre[c] == "linear" or post[c] == "linear"]
    slopes: dict[tuple[int, str], float] = {}
    if rows:
        sub = table.select(np.array(rows))
        hin, hout = columns.resolve_handles(sub)
        for j, c in enumerate(rows):
            a, b = int(sub.key_offsets[j]), int(sub.key_offsets[j + 1])
            for which, h in (("pre", hin[a]), ("post", hout[b - 1])):
                slopes[(c, which)] = float(h[1] / h[0]) if h[0] != 0 else 0.0
    cache: dict[tuple[str, bool], Extrapolation] = {}

    def end(mode: str, c: int, which: str) -> Extrapolation:
        if mode == "linear":
            return Extrapolation("linear", slope=slopes[(c, which)])
        key = (mode, bool(counts[c] < 2))
        e = cache.get(key)
        if e is None:
            if key[1] and mode != "constant":
                e = Extrapolation()
            else:
                e = Extrapolation(mode, seam="far") if mode in CYCLIC_MODES else Extrapolation(mode)
            cache[key] = e
        return e

    try:
        pres = tuple(end(m, c, "pre") for c, m in enumerate(pre))
        posts = tuple(end(m, c, "post") for c, m in enumerate(post))
    except FormatError:
        raise _Fallback from None
    table = KeyTable(**{**{k: getattr(table, k) for k in table.__dataclass_fields__}, "pre": pres, "post": posts})
    if extras is None:
        made = Curve.all_of_table(table, [{"meta": m} for m in metas])
    else:
        made = Curve.all_of_table(table, [{"meta": m, **x} for m, x in zip(metas, extras, strict=True)])
    names_o = np.array(names, dtype=object)
    return made, (np.stack([names_o[it], names_o[ot]], axis=1).tolist(), ko.tolist())


def _tangent_types(metas: list[dict[str, Any]], types: tuple[list[list[str]], list[int]]) -> None:
    """Every curve's ``tangent_types`` (its keys' [in, out] names) into its meta, once the clip
    is made."""
    pairs, kol = types
    for c, meta in enumerate(metas):
        meta["maya"]["tangent_types"] = pairs[kol[c]:kol[c + 1]]


def _clip(names: list[str], curves: list[Any], fps: float, fmt: str, notes: list[Note] | None = None) -> Clip:
    if len(set(names)) != len(names):
        raise _Fallback  # a later curve of the same name replaces an earlier one: left to the reference
    from .maya import meta_notes

    meta: dict[str, Any] = {"format": fmt}
    if notes:
        meta["notes"] = meta_notes(notes)
    clip = Clip(dict(zip(names, curves, strict=True)), fps=fps, time_unit="frame", meta={"maya": meta})
    record(notes or [])  # (here, not before: a read that falls back leaves its notes to the reference)
    return clip


# -------------------------------------------------------------------------------------------------
# .ma
# -------------------------------------------------------------------------------------------------

#: one statement of a .ma after the gap before it (spaces, newlines, blank and comment lines): a
#: ``setAttr ".attr[a:b]" numbers and words;`` (size, attr, index, values), a plain ``createNode``,
#: a plain ``connectAttr``, or any other statement (command, rest); else one character the
#: statements do not cover (the last group), so that the matches tile the text
_MA_STATEMENT = re.compile(r"""
    [ \t]*+(?:\n(?:[ \t]*+(?://[^\n]*+)?\n)*+[ \t]*+)?+
    (?:
        setAttr[ \t]+(?:-s[ \t]+([0-9]+)[ \t]+)?"\.([A-Za-z0-9_]+)(?:\[([0-9]+)(?::([0-9]+))?\])?"
            ([-+.0-9A-Za-z_ \t\n]*+)
      | createNode[ \t]+([A-Za-z0-9_]+)[ \t]+-n[ \t]+"([^"\\\n]*)"[ \t]*
      | connectAttr[ \t]+"([^"\\\n]*)"[ \t]+"([^"\\\n]*)"[ \t]*
      | ([A-Za-z_][A-Za-z0-9_]*)(?=[\s";])((?:[^;"]++|"(?:[^"\\\n]|\\.)*+")*+)
    );
    |([\s\S])""", re.X)
_MA_END = re.compile(r"[ \t]*(?:\n(?:[ \t]*(?://[^\n]*)?\n)*[ \t]*)?\Z")
_MEL_TOKEN = re.compile(r'"((?:[^"\\]|\\.)*)"|([^\s;"]+)')
#: the key arrays: of numbers (``float`` of every token, as the reference's ``_num``), and of
#: tangent types and flags (their tokens looked up in _KNOWN first)
_NUMBERS = ("ktv", "kix", "kiy", "kox", "koy")
_WORDS = ("kit", "kot", "kl", "kwl", "kbd")
_ARRAYS = _NUMBERS + _WORDS
#: the key arrays the curves are made of besides ktv (the lock and breakdown flags are checked only)
_APPLIED = ("kit", "kot", "kix", "kiy", "kox", "koy")
#: a statement's code: 1 + its key array's place in _ARRAYS, 0 for any other statement
_ARRAY_CODE = {a: i + 1 for i, a in enumerate(_ARRAYS)}
_SCALARS = {"tan": "default_tan", "wgt": "weighted", "pre": "pre", "pst": "post"}
#: the attributes read in bulk, which an ``addAttr`` of the same name makes the user's data
_RESERVED = frozenset(_ARRAYS) | frozenset(_SCALARS)
_BOOLS = {"yes": 1.0, "true": 1.0, "on": 1.0, "no": 0.0, "false": 0.0, "off": 0.0}
#: the words of the key arrays read as the reference reads them (yes/no as 1/0), and the small
#: integers of tangent codes and flags, whose float is known (any other token goes to ``float``)
_KNOWN = {**_BOOLS, **{str(i): float(i) for i in range(32)}}
#: the token put between two statements' values: ``float`` makes it NaN, which no value the
#: reference reads can be (it refuses a non-finite number), so the NaNs count the statements
_SEP = " nan "


def _numbers(vals: list[str], words: bool) -> tuple[np.ndarray, np.ndarray]:
    """The values of key array statements (``vals``, each its text of numbers or words) parsed in
    one pass: one split and one ``float`` per token of them all, as the reference parses each
    (``words``: yes/no and the like as 1/0 first); and how many each statement has."""
    if not vals:
        return np.zeros(0), np.zeros(0, np.int64)
    toks: Any = (_SEP.join(vals) + _SEP).split()
    n = len(toks)
    if words:
        toks = map(_KNOWN.get, toks, toks)
    out = _floats(toks, n, sep=True)
    at = np.flatnonzero(np.isnan(out))
    if len(at) != len(vals):
        raise _Fallback  # a NaN among the values: the reference refuses it, naming the key
    values = np.delete(out, at)
    if not np.isfinite(values).all():
        raise _Fallback  # (an infinity)
    counts = np.diff(at, prepend=-1) - 1
    return values, counts


def _gather(cur: np.ndarray, lo: np.ndarray, hi: np.ndarray, values: np.ndarray,
            width: int) -> tuple[np.ndarray, np.ndarray]:
    """The (curve, index) keys and values (``width`` numbers each) of one key array's statements
    (their curve rows, index ranges and values in file order), the last statement for an index
    winning, sorted by (curve, index)."""
    if not len(cur):
        return np.zeros(0, np.int64), np.zeros((0, width))
    values = values.reshape(-1, width)
    n = hi - lo + 1
    curve = np.repeat(cur, n)
    index = np.repeat(lo, n) + (np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n))
    key = curve * (1 << 32) + index
    if len(key) < 2 or bool((key[1:] > key[:-1]).all()):
        return key, values  # every index once, in order (the usual file)
    # the last statement for an index wins: the first in reverse
    ukey, where = np.unique(key[::-1], return_index=True)
    return ukey, values[::-1][where]


def _lookup(keys: np.ndarray, ukey: np.ndarray, values: np.ndarray, default: np.ndarray) -> tuple[np.ndarray,
                                                                                                 np.ndarray]:
    pos = np.searchsorted(ukey, keys)
    pos = np.minimum(pos, max(len(ukey) - 1, 0))
    have = (ukey[pos] == keys) if len(ukey) else np.zeros(len(keys), bool)
    out = default.copy()
    if len(ukey):
        out[have] = values[pos[have], 0]
    return out, have


def _indices(strs: list[str]) -> np.ndarray:
    if strs and max(map(len, strs)) > 9:
        raise _Fallback  # an index beyond 32 bits
    return np.fromiter(map(int, strs), np.int64, len(strs))  # (digits only, at most 9 of them)


def _key_arrays(cols: list[tuple[str, ...]], rows: np.ndarray) -> tuple[dict[str, tuple[np.ndarray, np.ndarray]],
                                                                           dict[int, int]]:
    """Every key array of every curve from its statements (``cols``: the statements' fields,
    ``rows``: the curve each statement sets, -1 for none), their numbers parsed in one pass per
    kind: for each array the sorted (curve, index) keys and values (:func:`_gather`), and the key
    count each curve's ``ktv`` statements declare (``-s N``, the largest)."""
    size_c, attr_c, lo_c, hi_c, vals_c = cols[:5]
    code = np.fromiter(map(_ARRAY_CODE.get, attr_c, repeat(0)), np.int8, len(attr_c))
    take = np.flatnonzero((code > 0) & (rows >= 0))
    code, rows = code[take], rows[take]
    lo_a = np.array(lo_c, dtype=object)[take]
    no_index = lo_a == ""
    if no_index.any():
        if (code[no_index] == _ARRAY_CODE["ktv"]).any():
            raise _Fallback  # a ktv without an index: the reference refuses it
        take, code, rows, lo_a = take[~no_index], code[~no_index], rows[~no_index], lo_a[~no_index]
    hi_a = np.array(hi_c, dtype=object)[take]
    hi_a = np.where(hi_a == "", lo_a, hi_a)
    vals_a = np.array(vals_c, dtype=object)[take]
    parts: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}
    for group, words in ((_NUMBERS, False), (_WORDS, True)):
        sels = [np.flatnonzero(code == _ARRAY_CODE[a]) for a in group]
        order = np.concatenate(sels)
        values, counts = _numbers(vals_a[order].tolist(), words)
        lo = _indices(lo_a[order].tolist())
        hi = _indices(hi_a[order].tolist())
        if (hi < lo).any():
            raise _Fallback  # an index range backwards: the reference names it
        width = np.concatenate([np.full(len(sel), 2 if a == "ktv" else 1, np.int64) for a, sel in zip(group, sels,
                                                                                                       strict=True)])
        if not np.array_equal(counts, (hi - lo + 1) * width):
            raise _Fallback  # the reference names the count
        ends = np.cumsum([len(sel) for sel in sels])
        vends = np.concatenate([[0], np.cumsum(counts)])[np.concatenate([[0], ends])]
        for j, a in enumerate(group):
            s0, s1 = (ends[j - 1] if j else 0), ends[j]
            parts[a] = (rows[order[s0:s1]], lo[s0:s1], hi[s0:s1], values[vends[j]:vends[j + 1]])
    arrays = {a: _gather(*parts[a], 2 if a == "ktv" else 1) for a in _ARRAYS}
    declared: dict[int, int] = {}
    ktv = np.flatnonzero(code == _ARRAY_CODE["ktv"])
    sizes = np.array(size_c, dtype=object)[take[ktv]]
    given = sizes != ""
    for r, n in zip(rows[ktv][given].tolist(), sizes[given].tolist(), strict=True):
        declared[r] = max(declared.get(r, 0), int(n))
    return arrays, declared


def _parse_ma(text: str, file: str, strict: bool = False) -> Clip:
    from .maya import INFINITY, TANGENT_CODES, _bool, _ma_channel_name, _MaState, _num, end_note, ma_units, settings

    text = _plain(text)
    s = "\n" + text + "\n"
    found = _MA_STATEMENT.findall(s)
    # the statements tile the text up to the first character they do not cover (a match of one
    # character, the last group); from there to the end, blank and comment lines only
    n_st = len(found)
    while n_st and found[n_st - 1][-1]:
        n_st -= 1
    tail = len(found) - n_st
    del found[n_st:]
    cols: list[tuple[str, ...]] = list(zip(*found, strict=True)) if found else [()] * 12
    del found
    if any(cols[-1]) or not _MA_END.fullmatch(s, len(s) - tail):
        raise _Fallback
    size_c, attr_c, lo_c, hi_c, vals_c, ctype_c, cname_c, csrc_c, cdst_c, cmd_c, rest_c, _ = cols
    # statement by statement: all but the key arrays' (their curve: the current one where each is)
    state = _MaState(file)
    curves = state.curves
    seq = [i for i, a in enumerate(attr_c) if a not in _ARRAY_CODE]
    row_after: list[int] = []  # the current curve's row after each of them (-1: none)
    for i in seq:
        attr = attr_c[i]
        if attr:
            # a setAttr of numbers and words; a token the reference takes for a flag (-k, -inf,
            # ...) is not a finite number here, so such a file goes to the per-curve path
            cur = state.cur
            if cur is None:
                pass
            elif attr in _SCALARS:
                v0 = vals_c[i].split()[:1]
                if v0:  # as _MaState.statement reads them
                    if attr == "wgt":
                        cur.weighted = _bool(v0[0])
                    else:
                        setattr(cur, _SCALARS[attr], int(_num(v0[0], {})))
            elif attr == "fullname" or attr in cur.dynamic:
                lo, hi = lo_c[i], hi_c[i]
                state.statement(0, ["setAttr", f".{attr}" + (f"[{lo}:{hi}]" if hi else f"[{lo}]" if lo else ""),
                                    *vals_c[i].split()])
            else:
                raise _Fallback  # an attribute the reader reports (with its line): the reference does
        elif ctype_c[i]:
            state.create_node(ctype_c[i], cname_c[i], 0)
        elif not cmd_c[i]:  # connectAttr "a.o" "b.attr", as _MaState.statement reads it
            src = [x for x in (csrc_c[i], cdst_c[i]) if not x.startswith("-")]
            if len(src) >= 2 and src[0].endswith(".o"):
                state.conns.setdefault(src[0][:-2], src[1])
        else:
            tk = [m.group(1) if m.group(1) is not None else m.group(2)
                  for m in _MEL_TOKEN.finditer(cmd_c[i] + rest_c[i])]
            state.statement(0, tk)
            cur = state.cur
            if cur is not None and tk[0] == "setAttr" and (cur.times or any(map(cur.arrays.get, _APPLIED))):
                # a key array set in a form the pattern does not take (a flag before the attribute,
                # a quoted number): the reference has read it into its own tables (the lock and
                # breakdown flags, which the curves do not use, are checked there as here)
                raise _Fallback
        row_after.append(len(curves) - 1 if state.cur is not None else -1)
    if not curves or state.notes:
        raise _Fallback  # (notes name their line: the reference's)
    if any(r.dynamic & _RESERVED for r in curves):
        raise _Fallback  # an added attribute named as a key array or setting: user data to the reference
    # the key array statements' curves: the current one after the last statement before each
    before = np.searchsorted(np.array(seq, np.int64), np.arange(len(attr_c)), side="right") - 1
    rows = np.append(np.array(row_after, np.int64), -1)[before]  # (before -1: the -1 appended)
    arrays, declared = _key_arrays(cols, rows)
    del cols, size_c, attr_c, lo_c, hi_c, vals_c, ctype_c, cname_c, csrc_c, cdst_c, cmd_c, rest_c
    note = end_note(text)
    if note:
        if strict:
            raise _Fallback
        state.notes.append(Note("maya.no-end-line", note, file=file))
    C = len(curves)
    ktv_key, tv = arrays["ktv"]
    chan = (ktv_key >> 32).astype(np.int64)
    counts = np.bincount(chan, minlength=C)
    if declared and any(counts[r] < n for r, n in declared.items()):
        raise _Fallback  # fewer keys than declared: the reference names the first missing
    ko = np.zeros(C + 1, np.int64)
    np.cumsum(counts, out=ko[1:])
    default_tan = np.array([float(r.default_tan) for r in curves])[chan]
    type_index = np.full(max(TANGENT_CODES) + 1, -1, np.int64)
    type_index[list(TANGENT_CODES)] = np.arange(len(TANGENT_CODES))

    def types(arr: str) -> np.ndarray:
        code, _ = _lookup(ktv_key, *arrays[arr], default_tan)
        c = np.trunc(code)
        ok = (c >= 0) & (c < len(type_index))
        if not ok.all():
            raise _Fallback
        ti: np.ndarray = type_index[c.astype(np.int64)]
        if (ti < 0).any():
            raise _Fallback
        return ti

    it, ot = types("kit"), types("kot")
    nan = np.full(len(ktv_key), math.nan)

    def tangents(ax: str, ay: str) -> np.ndarray:
        x, hx = _lookup(ktv_key, *arrays[ax], nan)
        y, hy = _lookup(ktv_key, *arrays[ay], nan)
        both = hx & hy
        return np.stack([np.where(both, x, 1.0), np.where(both, y, 0.0)], axis=1)

    tin, tout = tangents("kix", "kiy"), tangents("kox", "koy")
    for r in curves:
        if r.pre not in INFINITY or r.post not in INFINITY:
            raise _Fallback
    names: list[str] = []
    metas: list[dict[str, Any]] = []
    extras: list[dict[str, Any]] = []
    taken: set[str] = set()
    units = ma_units(text)
    orders = state.rotate_orders
    for r in curves:
        name, dest = _ma_channel_name(r, state.conns, taken)
        taken.add(name)
        names.append(name)
        metas.append({"maya": {"node": r.name, "destination": dest, "type": r.kind}})
        extras.append(settings(r.kind, dest, units, orders))
    made = _curves(ko, tv[:, 0].copy(), tv[:, 1].copy(), it, ot, tin, tout, np.array([r.weighted for r in curves]),
                   np.full(C, state.fps), [INFINITY[r.pre] for r in curves], [INFINITY[r.post] for r in curves],
                   metas, file, extras)
    clip = _clip(names, made[0], state.fps, "ma", state.notes)
    _tangent_types(metas, made[1])
    return clip


def read_ma(text: str, file: str, strict: bool = False) -> Clip | None:
    """The clip of a ``.ma`` text read in bulk, or None where the per-curve path must read it
    (a form the patterns do not cover, a file it refuses, an attribute it reports)."""
    return _bulk(lambda t, f: _parse_ma(t, f, strict), text, file)


# -------------------------------------------------------------------------------------------------
# .anim
# -------------------------------------------------------------------------------------------------

_KEYS_BLOCK = re.compile(r"^[ \t]*keys[ \t]+\{[ \t]*\n((?:[ \t]*(?:[^\s}][^\n]*)?\n)*)(?=[ \t]*\})", re.M)
_KEY_LINE = re.compile(r"^[ \t]*([^ \t\n;]++)[ \t]++([^ \t\n;]++)[ \t]++([^ \t\n;]++)[ \t]++([^ \t\n;]++)"
                       r"[ \t]++([^ \t\n;]++)[ \t]++[^ \t\n;]++[ \t]++[^ \t\n;]++((?:[ \t]++[^ \t\n;]++)*+)"
                       r"[ \t]*+;*+[ \t]*+$", re.M)
_BLANK_LINE = re.compile(r"^[ \t]*$", re.M)
_MARK = "keys {\x01"


def _parse_anim(text: str, file: str) -> Clip:
    from .maya import (
        _INF_NAMES,
        _NAME_CODES,
        ANIM_STATEMENTS,
        INFINITY,
        LINEAR_UNITS,
        TANGENT_CODES,
        _fps_of,
        anim_comment,
        anim_tail,
        settings,
    )

    text = _plain(text)
    anim_tail(text, file)
    if "\x01" in text:
        raise _Fallback
    bodies: list[str] = []

    def cut(m: re.Match[str]) -> str:
        bodies.append(m.group(1))
        return _MARK + "\n"

    lines = _KEYS_BLOCK.sub(cut, text).splitlines()
    fps = 24.0
    ang_deg = True
    linear = "centimeter"
    current: str | None = None
    given: str | None = None  # the name a motioncurvesChannel comment gives the next anim line
    mine: str | None = None
    orders: dict[str, int] = {}
    extras: list[dict[str, Any]] = []
    names: list[str] = []
    chans: list[tuple[float, bool, bool, str, str, str, list[int]]] = []
    i = 0
    nb = 0
    n = len(lines)
    while i < n:
        raw = lines[i].strip()
        i += 1
        if not raw:
            continue
        if raw.startswith("//"):
            named = anim_comment(raw, orders)
            if named is not None:
                given = named
            continue
        tk = raw.rstrip(";").split()
        head = tk[0]
        if head not in ANIM_STATEMENTS or (head == "animData" and not raw.endswith("{")):
            raise _Fallback
        if head == "timeUnit" and len(tk) > 1:
            fps = _fps_of(tk[1], {"file": file})
        elif head == "angularUnit" and len(tk) > 1:
            ang_deg = tk[1].startswith("deg")
        elif head == "linearUnit" and len(tk) > 1:
            linear = LINEAR_UNITS.get(tk[1], tk[1])
        elif head == "anim":
            if len(tk) >= 7:
                current = f"{tk[3]}.{tk[1].rpartition('.')[2]}"
            else:
                current = tk[1] if len(tk) > 1 else None
            mine, given = given, None
        elif head == "animData":
            name = mine if mine is not None and mine not in set(names) else current or f"curve{len(names)}"
            weighted = False
            pre = post = "constant"
            kind = "animCurveTU"
            mine_blocks: list[int] = []
            in_keys = closed = False
            while i < n:
                raw = lines[i].strip()
                i += 1
                if not raw:
                    continue
                if raw.startswith("}"):
                    if in_keys:
                        in_keys = False
                        continue
                    closed = True
                    break
                if in_keys:
                    raise _Fallback
                if raw == _MARK:
                    mine_blocks.append(nb)
                    nb += 1
                    in_keys = True
                    continue
                tk = raw.rstrip(";").split()
                h = tk[0]
                if h == "keys" and raw.endswith("{"):
                    raise _Fallback  # a keys line the pattern did not take
                if h == "weighted" and len(tk) > 1:
                    weighted = tk[1] in ("1", "true")
                elif h in ("preInfinity", "postInfinity") and len(tk) > 1:
                    if tk[1] not in _INF_NAMES:
                        raise _Fallback
                    val = INFINITY[_INF_NAMES[tk[1]]]
                    if h == "preInfinity":
                        pre = val
                    else:
                        post = val
                elif h == "output" and len(tk) > 1:
                    kind = {"linear": "animCurveTL", "angular": "animCurveTA", "time": "animCurveTT"}.get(
                        tk[1], "animCurveTU")
            if not closed:
                raise _Fallback
            names.append(name)
            chans.append((fps, ang_deg, weighted, pre, post, kind, mine_blocks))
            extras.append(settings(kind, current, (linear, "degree" if ang_deg else "radian"), orders))
            current = mine = None
    if not chans or nb != len(bodies):
        raise _Fallback
    # every key line of every body, in one pattern
    per_body = list(map(str.count, bodies, repeat("\n")))
    order = [b for ch in chans for b in ch[6]]
    if order != list(range(len(bodies))):
        raise _Fallback
    K = sum(per_body)
    # the key lines' tokens as the reference splits them (a line's trailing ';' dropped), where
    # no other ';' and no blank line is among them; else one pattern for every line
    joined = "".join(bodies).replace(";\n", "\n")
    toks = list(map(str.split, joined.split("\n")[:-1])) if ";" not in joined else []
    lens = np.fromiter(map(len, toks), np.int64, len(toks))
    if len(toks) == K and (lens >= 7).all():
        flat = np.array(list(chain.from_iterable(toks)), dtype=object)
        lo = np.zeros(K + 1, np.int64)
        np.cumsum(lens, out=lo[1:])
        cols: list[Any] = [flat[lo[:-1] + j] for j in range(5)]
        extra = np.ones(len(flat), bool)
        for j in range(7):
            extra[lo[:-1] + j] = False
        rest_flat: Any = flat[extra]
        rc = lens - 7
    else:
        found = []
        per_body = []
        for body in bodies:
            got = _KEY_LINE.findall(body)
            # every line a key line or blank (the pattern's last blank match is the empty end)
            if len(got) != body.count("\n") and len(got) + len(_BLANK_LINE.findall(body)) - 1 != body.count("\n"):
                raise _Fallback
            per_body.append(len(got))
            found.extend(got)
        K = len(found)
        cols = list(zip(*found, strict=True)) if found else [()] * 6
        rest = list(map(str.split, cols[5]))
        rc = np.fromiter(map(len, rest), np.int64, K)
        rest_flat = list(chain.from_iterable(rest))
    counts = np.array([sum(per_body[b] for b in ch[6]) for ch in chans], np.int64)
    C = len(chans)
    ko = np.zeros(C + 1, np.int64)
    np.cumsum(counts, out=ko[1:])
    t = _floats(cols[0], K)
    v = _floats(cols[1], K)
    names_t = tuple(TANGENT_CODES.values())
    to_index = {nm: names_t.index(nm) for nm in _NAME_CODES}
    try:
        it = np.fromiter(map(to_index.__getitem__, cols[2]), np.int64, K)
        ot = np.fromiter(map(to_index.__getitem__, cols[3]), np.int64, K)
    except KeyError:
        raise _Fallback from None
    _floats(cols[4], K)  # the tangent lock: a number (not used: the stored tangents are evaluated)
    flat = _floats(rest_flat, int(rc.sum()))
    ro = np.zeros(K + 1, np.int64)
    np.cumsum(rc, out=ro[1:])
    fixed = names_t.index("fixed")
    fin, fout = it == fixed, ot == fixed
    if (rc < 2 * fin + 2 * fout).any():
        raise _Fallback
    chan = np.repeat(np.arange(C), counts)
    deg = np.array([ch[1] for ch in chans], bool)[chan]
    tin = np.full((K, 2), math.nan)
    tout = np.full((K, 2), math.nan)
    for side, sel, at in ((tin, fin, ro[:-1]), (tout, fout, ro[:-1] + 2 * fin)):
        k = np.flatnonzero(sel)
        a = flat[at[k]].tolist()
        wt = flat[at[k] + 1]
        ar = np.array([math.radians(x) if d else x for x, d in zip(a, deg[k].tolist(), strict=True)])
        side[k, 0] = wt * np.fromiter(map(math.cos, ar.tolist()), float, len(k))
        side[k, 1] = wt * np.fromiter(map(math.sin, ar.tolist()), float, len(k))
    metas = [{"maya": {"type": ch[5]}} for ch in chans]
    made = _curves(ko, t, v, it, ot, tin, tout, np.array([ch[2] for ch in chans], bool),
                   np.array([ch[0] for ch in chans]), [ch[3] for ch in chans], [ch[4] for ch in chans], metas, file,
                   extras)
    clip = _clip(names, made[0], fps, "anim")
    _tangent_types(metas, made[1])
    return clip


def read_anim(text: str, file: str) -> Clip | None:
    """The clip of an ``.anim`` text read in bulk, or None where the per-curve path must read it."""
    return _bulk(_parse_anim, text, file)
