"""Batched tridiagonal solves, in numpy alone (the Thomas algorithm over many systems at once).

Handle resolution solves one small tridiagonal system per run of keys (Blender's continuous
acceleration, the natural spline); a clip has thousands of them. :func:`solve` solves every
system of a batch together: the systems lie end to end in flat arrays, system k being the rows
``offsets[k]:offsets[k+1]``, each row i reading

    a_i x_{i-1} + b_i x_i + c_i x_{i+1} = d_i

with ``a`` of a system's first row and ``c`` of its last row ignored (periodic systems, below,
use them as the corner couplings). No scipy is needed (Blender's Python has numpy only).

Notes
-----
The Thomas algorithm (Gaussian elimination without pivoting, as Blender's
``BLI_tridiagonal_solve`` does):

    c'_0 = c_0 / b_0,   d'_0 = d_0 / b_0,
    c'_i = c_i / (b_i - a_i c'_{i-1}),   d'_i = (d_i - a_i d'_{i-1}) / (b_i - a_i c'_{i-1}),
    x_{m-1} = d'_{m-1},   x_i = d'_i - c'_i x_{i+1}.

It is exact in the algebra and backward stable for diagonally dominant systems (the natural
spline's rows are; Blender's are near enough for the spacings animation has). The batch is swept
position by position, all systems at once (systems sorted by length, so the systems still going
at position j are a prefix, laid out position-major so that each step works on contiguous
slices); the last systems that are much longer than the rest finish in a scalar loop. A solve
whose numpy estimate is large goes to the same loop compiled by numba once the compiled kernels
are loaded (see :data:`NUMBA_WHEN`; they load in the background under the evaluation kernels'
policy, never inside a solve's time beyond it); without numba everything runs in numpy. Every system goes
through the same floating-point operations in the same order whatever else is in its batch and
whichever loop serves it, so its solution is bit for bit the one it gets alone: batching never
changes a result.

A zero pivot gives non-finite values in that system only (callers test ``np.isfinite``), where
scipy's pivoting ``solve_banded`` would go on; Blender gives up there too.

Periodic systems (``periodic_solve``) couple the first and last unknowns through ``a_0`` and
``c_{m-1}``; they are solved by Sherman-Morrison around two solves of the same tridiagonal
matrix (:func:`solve` with two right-hand sides).
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["solve", "periodic_solve", "SCALAR_TAIL"]

#: When fewer systems than this are still going, the rest of each is solved in a scalar loop
#: (a numpy step costs microseconds whatever its size; a scalar step a fraction of one).
SCALAR_TAIL = 6


def solve(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Solve every tridiagonal system of a batch (see the module docstring).

    Parameters
    ----------
    a, b, c : (N,) float arrays
        Sub-diagonal, diagonal and super-diagonal coefficients of every row; ``a`` of each
        system's first row and ``c`` of its last row are ignored.
    d : (N,) or (N, r) float array
        Right-hand sides (r of them per system).
    offsets : (K+1,) int array
        System k is rows ``offsets[k]:offsets[k+1]``; ``offsets[0] = 0``, ``offsets[-1] = N``.
        Empty systems are allowed.

    Returns
    -------
    x : array of the shape of ``d``
        The solutions; non-finite in a system whose elimination meets a zero pivot.

    Notes
    -----
    The Thomas algorithm (the module docstring gives its recurrences), swept over all systems
    at once; a system's solution is bit for bit the one it gets alone.

    References
    ----------
    .. [1] Thomas, L. H., "Elliptic problems in linear difference equations over a network",
       Watson Sci. Comput. Lab. Rept., Columbia University, 1949.
    .. [2] Golub, G. H. and C. F. Van Loan, *Matrix Computations*, 4th ed., 2013, sec. 4.3.

    Examples
    --------
    >>> from motioncurves.tridiagonal import solve
    >>> import numpy as np
    >>> x = solve(np.array([0., 1, 1]), np.array([2., 2, 2]), np.array([1., 1, 0]), np.array([3., 4, 3]),
    ...           np.array([0, 3]))
    >>> x.round(12).tolist()
    [1.0, 1.0, 1.0]
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    d = np.asarray(d, dtype=float)
    offsets = np.asarray(offsets, dtype=np.int64)
    x = np.empty_like(d)
    if len(b) == 0:
        return x
    starts = offsets[:-1]
    lengths = np.diff(offsets)
    keep = lengths > 0
    starts, lengths = starts[keep], lengths[keep]
    order = np.argsort(-lengths, kind="stable")
    starts, lengths = starts[order], lengths[order]
    nsys = len(starts)
    # width[j]: how many systems are still going at position j (a prefix of the sorted ones)
    lmax = int(lengths[0])
    width = np.searchsorted(-lengths, -np.arange(1, lmax + 1), side="right")
    # positions served by numpy: those where at least SCALAR_TAIL systems go (and the first)
    nvec = max(1, int(np.count_nonzero(width >= SCALAR_TAIL)))
    multi = d.ndim == 2
    tail_rows = int(lengths[:int(width[nvec])].sum()) - int(width[nvec]) * nvec if nvec < lmax else 0
    estimate = nvec * NUMPY_STEP + tail_rows * PYTHON_ROW
    kernel = _use_numba(estimate)
    if kernel is not None:
        x2 = x if multi else x[:, None]
        kernel(a, b, c, d if multi else d[:, None], x2, starts, lengths)  # type: ignore[operator]
        return x
    t_start = time.perf_counter()
    # Position-major layout of those positions: row j holds position j of systems 0..width[j]-1,
    # so that every step works on contiguous slices.
    w = width[:nvec]
    rows = np.concatenate([[0], np.cumsum(w)])
    cut = np.minimum(lengths, nvec)
    flat = np.repeat(starts, cut) + _ranges(np.zeros(nsys, np.int64), cut)
    rank = np.repeat(np.arange(nsys), cut)
    pos = flat - np.repeat(starts, cut)
    pm = np.empty(len(flat), np.int64)
    pm[rows[pos] + rank] = flat
    A, B, C, D = a[pm], b[pm], c[pm], d[pm]
    CP = np.empty(len(pm))
    DP = np.empty_like(D)
    X = np.empty_like(D)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        k = int(w[0])
        CP[:k] = C[:k] / B[:k]
        DP[:k] = D[:k] / (B[:k, None] if multi else B[:k])
        for j in range(1, nvec):
            k = int(w[j])
            r0, p0 = int(rows[j]), int(rows[j - 1])
            sl, pv = slice(r0, r0 + k), slice(p0, p0 + k)
            aj = A[sl]
            den = B[sl] - aj * CP[pv]
            CP[sl] = C[sl] / den
            if multi:
                DP[sl] = (D[sl] - aj[:, None] * DP[pv]) / den[:, None]
            else:
                DP[sl] = (D[sl] - aj * DP[pv]) / den
        # the long tails, one system at a time, from position nvec on
        tail = int(width[nvec]) if nvec < lmax else 0
        if tail:
            last = int(rows[nvec - 1])
            d2 = d if multi else d[:, None]
            x2 = x if multi else x[:, None]
            dprev = DP if multi else DP[:, None]
            for q in range(tail):
                s0, m = int(starts[q]), int(lengths[q])
                _tail_python(a, b, c, d2, x2, s0 + nvec, s0 + m, float(CP[last + q]), dprev[last + q])
            nxt = x[starts[:tail] + nvec]
        # back substitution over the positions numpy served
        for j in range(nvec - 1, -1, -1):
            k = int(w[j])
            r0 = int(rows[j])
            go = tail if j == nvec - 1 else int(w[j + 1])  # systems that go on past position j
            if go:
                if j < nvec - 1:
                    n0 = int(rows[j + 1])
                    nxt = X[n0:n0 + go]
                cg = CP[r0:r0 + go]
                X[r0:r0 + go] = DP[r0:r0 + go] - (cg[:, None] if multi else cg) * nxt
            X[r0 + go:r0 + k] = DP[r0 + go:r0 + k]  # their last rows
    x[pm] = X
    _numpy_done(estimate, t_start)
    return x


def _tail_python(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, x: np.ndarray, lo: int, hi: int,
                 cp_prev: float, dp_prev: np.ndarray) -> None:
    """Rows lo..hi-1 of one system (its last row is hi-1), row lo-1 eliminated already (giving
    ``cp_prev`` and the ``dp_prev`` row): forward elimination, then back substitution down to row
    lo. ``d`` and ``x`` are (N, r). Plain Python floats: the same IEEE operations as numpy's."""
    aa = a[lo:hi].tolist()
    bb = b[lo:hi].tolist()
    cc = c[lo:hi].tolist()
    m = hi - lo
    ocp = [0.0] * m
    pc = float(cp_prev)
    if d.shape[1] == 1:
        dd = d[lo:hi, 0].tolist()
        pd = float(dp_prev[0])
        odp = [0.0] * m
        try:
            for r in range(m):
                ar = aa[r]
                den = bb[r] - ar * pc
                pc = cc[r] / den
                pd = (dd[r] - ar * pd) / den
                ocp[r] = pc
                odp[r] = pd
        except ZeroDivisionError:  # a zero pivot: numpy's inf/nan, as the sweep gives
            x[lo:hi] = np.nan
            return
        out = [0.0] * m
        nx = odp[-1]
        out[-1] = nx
        for r in range(m - 2, -1, -1):
            nx = odp[r] - ocp[r] * nx
            out[r] = nx
        x[lo:hi, 0] = out
        return
    rows = d[lo:hi].tolist()
    pv = np.asarray(dp_prev, dtype=float).tolist()
    odp2: list[list[float]] = [[]] * m
    try:
        for r in range(m):
            ar = aa[r]
            den = bb[r] - ar * pc
            pc = cc[r] / den
            pv = [(p - ar * q) / den for p, q in zip(rows[r], pv, strict=True)]
            ocp[r] = pc
            odp2[r] = pv
    except ZeroDivisionError:
        x[lo:hi] = np.nan
        return
    out2: list[list[float]] = [[]] * m
    nv = odp2[-1]
    out2[-1] = nv
    for r in range(m - 2, -1, -1):
        cr = ocp[r]
        nv = [p - cr * q for p, q in zip(odp2[r], nv, strict=True)]
        out2[r] = nv
    x[lo:hi] = out2


def _systems_kernel(a, b, c, d, x, starts, lengths):  # type: ignore[no-untyped-def]
    """Every system, one after the other, for numba (compiled, cached and loaded with the
    evaluation kernels, :mod:`motioncurves._kernels`): the operations of the numpy sweep, in the
    same order. ``d`` and ``x`` are (N, r)."""
    nr = d.shape[1]
    lmax = 0
    for q in range(len(lengths)):
        lmax = max(lmax, lengths[q])
    cp = np.empty(lmax)
    dp = np.empty((lmax, nr))
    for q in range(len(starts)):
        lo = starts[q]
        m = lengths[q]
        pc = c[lo] / b[lo]
        cp[0] = pc
        for k in range(nr):
            dp[0, k] = d[lo, k] / b[lo]
        for r in range(1, m):
            i = lo + r
            den = b[i] - a[i] * pc
            pc = c[i] / den
            cp[r] = pc
            for k in range(nr):
                dp[r, k] = (d[i, k] - a[i] * dp[r - 1, k]) / den
        for k in range(nr):
            x[lo + m - 1, k] = dp[m - 1, k]
        for r in range(m - 2, -1, -1):
            for k in range(nr):
                x[lo + r, k] = dp[r, k] - cp[r] * x[lo + r + 1, k]


#: The numpy sweep costs about this per position swept and the scalar loop per row (seconds) ...
NUMPY_STEP, PYTHON_ROW = 6e-5, 1e-6
#: ... and a solve estimated to cost more than this goes to the compiled loop when it is loaded.
NUMBA_WHEN = 0.003


def _use_numba(seconds: float) -> object | None:
    """The compiled solver if the numpy estimate ``seconds`` justifies it and it is loaded, else
    None (the numpy path serves).

    The loop is compiled, cached and loaded with the evaluation kernels and under their policy
    (:func:`motioncurves._kernels.serves`, docs/performance.md "When the kernels load"): a solve
    of :data:`motioncurves._kernels.LOAD_CALL_SECONDS` or more starts loading them in the
    background once its numpy path is done; one of ``WAIT_SECONDS`` or more waits for them only
    when they load from the cache; no solve ever waits for a compile (a fresh install compiles
    in a child process while numpy serves).
    """
    if seconds < NUMBA_WHEN:
        return None
    from . import _kernels

    return _kernels._State.tridiagonal if _kernels.serves(seconds) else None


def _numpy_done(seconds: float, start: float) -> None:
    """Report a numpy solve whose estimate asked for the kernels (starts their background load)."""
    if seconds >= NUMBA_WHEN:
        from . import _kernels

        _kernels.note_numpy_seconds(time.perf_counter() - start)


def periodic_solve(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, offsets: np.ndarray,
                   split: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """Solve periodic tridiagonal systems: row 0 also reads ``a_0 x_{m-1}``, row m-1 ``c_{m-1} x_0``.

    Parameters
    ----------
    a, b, c : (N,) float arrays
        Sub-diagonal, diagonal and super-diagonal coefficients of every row; ``a`` of each
        system's first row and ``c`` of its last row are the corner couplings.
    d : (N,) float array
        Right-hand sides.
    offsets : (K+1,) int array
        System k is rows ``offsets[k]:offsets[k+1]``.
    split : (p, q) pair of (K,) float arrays, optional
        The Sherman-Morrison split of each system's corner (below).

    Returns
    -------
    x : (N,) float array
        The solutions; non-finite in a system whose elimination meets a zero pivot.

    Notes
    -----
    Sherman-Morrison: A = T + u v^T with u = (p, 0, ..., 0, c_{m-1}) and v = (1, 0, ..., 0, q),
    p q = a_0, T tridiagonal with ``b_0 - p`` and ``b_{m-1} - q c_{m-1}`` on its diagonal; then
    x = y - z (v.y) / (1 + v.z) with T y = d and T z = u (one batched solve of two right-hand
    sides). ``split = (p, q)`` per system; by default p = -b_0, q = a_0 / p (the usual choice;
    Blender's continuous acceleration uses p = a_0, q = 1). Systems of one or two rows are solved
    directly (the corner terms fold into the diagonal and the off-diagonal element).

    References
    ----------
    .. [1] Sherman, J. and W. J. Morrison, "Adjustment of an inverse matrix corresponding to a
       change in one element of a given matrix", Ann. Math. Statist. 21 (1950).
    .. [2] Press, W. H. et al., *Numerical Recipes*, 3rd ed., 2007, sec. 2.7.2 (cyclic
       tridiagonal systems).

    Examples
    --------
    >>> from motioncurves.tridiagonal import periodic_solve
    >>> import numpy as np
    >>> a, b, c = np.full(4, 1.0), np.full(4, 4.0), np.full(4, 1.0)
    >>> periodic_solve(a, b, c, np.full(4, 6.0), np.array([0, 4])).round(12).tolist()
    [1.0, 1.0, 1.0, 1.0]
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c = np.asarray(c, dtype=float)
    d = np.asarray(d, dtype=float)
    offsets = np.asarray(offsets, dtype=np.int64)
    x = np.empty(len(b))
    starts, lengths = offsets[:-1], np.diff(offsets)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        s1 = starts[lengths == 1]
        x[s1] = d[s1] / (a[s1] + b[s1] + c[s1])
        s2 = starts[lengths == 2]
        if len(s2):
            # [[b0, c0 + a0], [a1 + c1, b1]]
            p2, q2, r2, t2 = b[s2], c[s2] + a[s2], a[s2 + 1] + c[s2 + 1], b[s2 + 1]
            det = p2 * t2 - q2 * r2
            x[s2] = (d[s2] * t2 - q2 * d[s2 + 1]) / det
            x[s2 + 1] = (p2 * d[s2 + 1] - r2 * d[s2]) / det
        big = lengths > 2
        if not big.any():
            return x
        st, ln = starts[big], lengths[big]
        rows = _ranges(st, ln)
        sub_off = np.concatenate([[0], np.cumsum(ln)])
        first, last = st, st + ln - 1
        if split is None:
            p = -b[first]
            q = a[first] / p
        else:
            p = np.asarray(split[0], dtype=float)[big]
            q = np.asarray(split[1], dtype=float)[big]
        bb = b.copy()
        bb[first] -= p
        bb[last] -= q * c[last]
        u = np.zeros(len(b))
        u[first] = p
        u[last] = c[last]
        sol = solve(a[rows], bb[rows], c[rows], np.column_stack([d[rows], u[rows]]), sub_off)
        y, z = sol[:, 0], sol[:, 1]
        f0, l0 = sub_off[:-1], sub_off[1:] - 1
        vy = y[f0] + q * y[l0]
        vz = z[f0] + q * z[l0]
        x[rows] = y - z * np.repeat(vy / (1.0 + vz), ln)
    return x


def _ranges(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The concatenation of ``arange(s, s + m)`` for every (s, m), vectorised."""
    total = int(lengths.sum())
    off = np.cumsum(lengths) - lengths
    out: np.ndarray = np.repeat(starts - off, lengths) + np.arange(total)
    return out
