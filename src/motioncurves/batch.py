"""Batch work: many files through one verb, on every core or on a Dask cluster.

The transforming verbs (``convert``, ``bake``, ``fit``, ``simplify``) and the inspecting ones
(``report``, ``check``) accept many inputs: globs, directories and list files (``@list.txt``, one
path per line). With ``--out-dir DIR`` every positional argument is an input and each input's
output is written to DIR under a name pattern; without it the transforming verbs keep their
``IN OUT`` form.

Many inputs run on a local pool of worker processes (:mod:`concurrent.futures`), or on an
existing Dask cluster given by ``--scheduler tcp://HOST:PORT`` (dask.distributed, the ``[batch]``
extra). ``--workers N`` bounds the pool. A local Dask ``LocalCluster`` is not started: for the same
work it cost twice the CPU of the pool (4 BVH takes converted: 13-17 s against 6-10 s of CPU,
20-27 s against 8-16 s wall on 2 cores). A worker killed outright breaks the pool; the chunks it
had not finished run again on a new pool (twice at most), as Dask retries a lost worker's tasks.
A single input runs in the calling process. Workers read and write files by path (shared storage),
never through the scheduler's memory: a task is (verb, options, input path, output path) and
returns a small result record.

Nothing is lost on failure: every output is written atomically by the verb itself (temporary
file + rename), so an interrupted run (Ctrl-C, a worker killed) leaves complete outputs and no
partial ones, and ``--resume`` skips inputs whose outputs exist and are newer. A worker killed
outright cannot remove its hidden temporary file; the run removes such leftovers beside its
outputs when its tasks have ended, and again before the next run starts. A bad file is
reported, counted and skipped; the run exits 1 at the end if any input failed. A summary (JSON
and text: per file status, time, key counts, errors) is written beside the outputs: ``keys_in``
and ``keys_out`` count the keys of every clip in the input and the output (a BVH frame is a key
of each channel; B-spline control points and rotation keys count as keys), ``null`` only for a
file that cannot be read (a failed job's output is not counted). A job counts them from the clips
its verb read and wrote (:data:`motioncurves.io._observer`), not by reading its files again: the
input as the verb read it, the output as the verb read it back or, for a motioncurves document,
as it wrote it; only a file the verb did not read that way (a CSV read with ``--fps``, a BVH or
glTF output not read back) is read once more.
"""

from __future__ import annotations

import argparse
import contextlib
import glob
import io
import json
import os
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from .errors import FormatError

#: extensions of files a directory input contributes
INPUT_EXTENSIONS = (".json", ".mc", ".gltf", ".glb", ".bvh", ".csv", ".usd", ".usda", ".usdc", ".ma", ".anim",
                    ".fbx")

Verb = Callable[[argparse.Namespace], int]
SUMMARY_NAME = "summary.json"


class BatchError(Exception):
    """A mistake in how the batch was asked for (no inputs, bad pattern, ...): exit 1."""


@dataclass
class Job:
    input: str
    output: str | None


@dataclass
class Result:
    input: str
    output: str | None
    status: str  # "ok", "error", "skipped"
    seconds: float = 0.0
    message: str = ""
    keys_in: int | None = None
    keys_out: int | None = None
    notes: list[str] = field(default_factory=list)  # the lines the verb printed on stderr, as run alone

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Summary:
    verb: str
    results: list[Result] = field(default_factory=list)
    seconds: float = 0.0
    workers: int = 1
    scheduler: str = "in-process"
    interrupted: bool = False

    @property
    def counts(self) -> dict[str, int]:
        out = {"ok": 0, "error": 0, "skipped": 0}
        for r in self.results:
            out[r.status] = out.get(r.status, 0) + 1
        return out

    def to_dict(self) -> dict[str, Any]:
        return {"verb": self.verb, "seconds": self.seconds, "workers": self.workers, "scheduler": self.scheduler,
                "interrupted": self.interrupted, "counts": self.counts,
                "files": [r.to_dict() for r in sorted(self.results, key=lambda r: r.input)]}

    def to_text(self) -> str:
        c = self.counts
        n = len(self.results)
        lines = [f"motioncurves {self.verb}: {n} input{'s' if n != 1 else ''}, {c['ok']} ok, {c['error']} failed, "
                 f"{c['skipped']} skipped in {self.seconds:.2f} s ({self.scheduler}, {self.workers} "
                 f"worker{'s' if self.workers != 1 else ''})"
                 + (" — INTERRUPTED" if self.interrupted else "")]
        for r in sorted(self.results, key=lambda r: r.input):
            keys = ""
            if r.keys_in is not None:
                keys = f"  keys {r.keys_in}" + (f" -> {r.keys_out}" if r.keys_out is not None else "")
            msg = f"  {r.message}" if r.message else ""
            lines.append(f"{r.status:<8} {r.seconds:7.3f} s  {r.input}{keys}{msg}")
            lines.extend(f"    {n}" for n in r.notes)
        return "\n".join(lines) + "\n"


# -------------------------------------------------------------------------------------------------
# inputs and outputs
# -------------------------------------------------------------------------------------------------


def expand_inputs(paths: Sequence[str]) -> list[Path]:
    """Globs, directories (their motion files, recursively) and ``@list`` files -> sorted unique paths."""
    found: list[Path] = []
    for spec in paths:
        if spec.startswith("@"):
            lst = Path(spec[1:])
            try:
                lines = lst.read_text(encoding="utf-8").splitlines()
            except OSError as e:
                raise BatchError(f"{lst}: cannot read the list file: {e.strerror}") from None
            found.extend(expand_inputs([ln.strip() for ln in lines if ln.strip() and not ln.startswith("#")]))
            continue
        p = Path(spec)
        if p.is_dir():
            # a folder gives its motion files, not hidden files nor a previous batch's summary
            found.extend(q for q in sorted(p.rglob("*")) if q.is_file() and q.suffix.lower() in INPUT_EXTENSIONS
                         and not q.name.startswith(".") and q.name != SUMMARY_NAME)
        elif any(ch in spec for ch in "*?["):
            matches = sorted(glob.glob(spec, recursive=True))
            if not matches:
                raise BatchError(f"{spec}: no file matches")
            found.extend(Path(m) for m in matches if Path(m).is_file())
        else:
            found.append(p)
    seen: set[str] = set()
    unique = []
    for p in found:
        key = str(p.resolve()) if p.exists() else str(p)
        if key not in seen:
            seen.add(key)
            unique.append(p)
    return unique


def output_path(src: Path, out_dir: Path, pattern: str, ext: str, clip: str | None = None) -> Path:
    """The output for ``src``: ``pattern`` with {stem}, {name}, {ext} (with the dot) and {parent};
    {clip} too when ``clip`` is given (``convert --all`` passes ``"{clip}"``, which the verb fills
    in for each clip it writes)."""
    fields = {"stem": src.stem, "name": src.name, "ext": ext, "parent": src.parent.name}
    if clip is not None:
        fields["clip"] = clip
    try:
        name = pattern.format(**fields)
    except (KeyError, IndexError, ValueError) as e:
        raise BatchError(f"bad --name pattern {pattern!r}: {e}; use {{stem}}, {{name}}, {{ext}}, {{parent}}"
                         + (", {clip}" if clip is not None else " ({clip} with convert --all)")) from None
    if not name or "/" in name or name in (".", ".."):
        raise BatchError(f"--name pattern {pattern!r} gives the bad file name {name!r} for {src}")
    return out_dir / name


def up_to_date(src: Path, dst: Path) -> bool:
    try:
        return dst.stat().st_mtime >= src.stat().st_mtime and dst.stat().st_size > 0
    except OSError:
        return False


# -------------------------------------------------------------------------------------------------
# running one job (in a worker process or in-process)
# -------------------------------------------------------------------------------------------------


def _count_keys(path: str | None) -> int | None:
    """Keys (B-spline control points, rotation keys) of every clip in a file, or None when it
    cannot be read.

    A motioncurves file is counted from its JSON without building curves; any other format (BVH,
    glTF, USD, Maya, CSV, Lottie, FBX) through its reader (:func:`motioncurves.io.read_clips`),
    counting each channel's keys as that reader gives them (a BVH frame is a key of each channel).
    """
    if path is None or not os.path.exists(path):
        return None
    if not path.lower().endswith(".json"):
        return _count_clip_keys(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        if "channels" not in doc:  # a .json that is not a motioncurves document (Lottie)
            return _count_clip_keys(path)
        total = 0
        for ch in doc["channels"].values():
            if "keys" in ch:
                total += len(ch["keys"])
            elif "bspline" in ch:
                total += len(ch["bspline"]["control"])
            elif "quaternion" in ch:
                total += len(ch["quaternion"]["keys"])
        return total
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def _count_clip_keys(path: str) -> int | None:
    """Keys of every clip of any readable file (see :func:`_count_keys`)."""
    from .io import read_clips

    try:
        clips = read_clips(path)
    except Exception:  # noqa: BLE001 - an unreadable file has no count (its error is the verb's to report)
        return None
    return _clips_keys(clips.values())


def _clips_keys(clips: Iterable[Any]) -> int:
    """Keys (B-spline control points, rotation keys) of clips, without making key objects."""
    from .bspline import BSplineCurve
    from .curve import Curve

    total = 0
    for clip in clips:
        for ch in clip.channels.values():
            total += len(ch.control) if isinstance(ch, BSplineCurve) else ch.n_keys if isinstance(ch, Curve) \
                else len(ch.keys)
    return total


class _Tally:
    """The keys of a job's input and output, from what its verb read and wrote
    (:data:`motioncurves.io._observer`): ``None`` where the verb did not read or write that file."""

    def __init__(self, job: Job) -> None:
        self.input = _same_file(job.input)
        self.output = None if job.output is None else _same_file(job.output)
        self.keys_in: int | None = None
        self.keys_out: int | None = None

    def __call__(self, event: str, path: str, clips: Any, fmt: str) -> None:
        where = _same_file(path)
        if event == "read":
            if where == self.input and self.keys_in is None:
                self.keys_in = _clips_keys(clips.values())
            elif where == self.output:  # read back after it was written: the file as it is
                self.keys_out = _clips_keys(clips.values())
        elif where == self.output:
            from .clip import Clip

            # a motioncurves document holds every key of the clip as it is; other formats are what
            # their reader makes of them (counted when read back, else by reading the file)
            self.keys_out = _clips_keys([clips]) if fmt == "motioncurves" and isinstance(clips, Clip) else None


def _same_file(path: str) -> str:
    return os.path.normcase(os.path.abspath(path))


def run_job(verb: Verb, options: dict[str, Any], job: Job) -> Result:
    """Run ``verb`` on one input; every failure becomes an ``error`` result, never an exception."""
    from .errors import UserError

    start = time.perf_counter()
    stdout_output = bool(options.get("_batch_stdout_output"))
    ns = argparse.Namespace(**{k: v for k, v in options.items() if k != "_batch_stdout_output"})
    ns.input = job.input
    ns.file = job.input
    if job.output is not None and not stdout_output:
        ns.output = job.output
    out, err = io.StringIO(), io.StringIO()
    status, message = "ok", ""
    notes: list[str] = []
    from .io import _observer

    tally = _Tally(job)
    token = _observer.set(tally)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = int(verb(ns) or 0)
        if code != 0:
            status = "error"
            message = err.getvalue().strip().splitlines()[-1] if err.getvalue().strip() else f"exit code {code}"
    except (FormatError, UserError, BatchError) as e:
        status, message = "error", str(e)
    except (ValueError, OSError) as e:
        status, message = "error", f"{job.input}: {e}"
    except Exception as e:  # a bug must not stop the batch; report it with its type
        status, message = "error", f"{job.input}: internal error {type(e).__name__}: {e}"
    finally:
        _observer.reset(token)
    if status == "ok" and stdout_output and job.output is not None:
        from .format import write_atomic

        try:
            write_atomic(job.output, out.getvalue())
        except FormatError as e:  # a device or pipe where the output goes (it names the file)
            status, message = "error", str(e)
        except OSError as e:
            status, message = "error", f"{job.output}: cannot write: {e.strerror}"
    if status == "ok":  # what the verb said of this input (its verdict, a clip kept of several, a channel
        # resampled): every line it printed on stderr, as the single-file command prints it
        notes = [ln.rstrip() for ln in err.getvalue().splitlines() if ln.strip()]
    res = Result(job.input, job.output, status, time.perf_counter() - start, message, notes=notes)
    res.keys_in = tally.keys_in if tally.keys_in is not None else _count_keys(job.input)
    if status == "ok":
        res.keys_out = tally.keys_out if tally.keys_out is not None or job.output is None else _count_keys(job.output)
        first = out.getvalue().strip().splitlines()[0][:200] if out.getvalue().strip() else ""
        if job.output is None and first and first != "ok":
            res.message = first
    return res


def run_jobs(verb: Verb, options: dict[str, Any], jobs: Sequence[Job]) -> list[Result]:
    """Several jobs in one task (each one still atomic and reported on its own)."""
    return [run_job(verb, options, j) for j in jobs]


# -------------------------------------------------------------------------------------------------
# the batch driver
# -------------------------------------------------------------------------------------------------


def _progress(total: int, verb: str) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, desc=f"motioncurves {verb}", unit="file", file=sys.stderr,
                disable=total <= 1 or not sys.stderr.isatty() and os.environ.get("MOTIONCURVES_PROGRESS") != "1")


def run_batch(verb_name: str, verb: Verb, options: dict[str, Any], jobs: Sequence[Job], *,
              workers: int | None = None, scheduler: str | None = None,
              on_result: Callable[[Result], None] | None = None) -> Summary:
    """Run ``jobs`` through ``verb``: in-process for one job, else on a local process pool, or on
    the Dask cluster at ``scheduler``."""
    summary = Summary(verb_name)
    start = time.perf_counter()
    if not jobs:
        return summary
    bar = _progress(len(jobs), verb_name)

    def record(res: Result) -> None:
        summary.results.append(res)
        bar.update(1)
        if on_result is not None:
            on_result(res)

    _remove_stale_temporaries(jobs)  # left by an earlier run whose worker was killed
    try:
        if len(jobs) == 1 and scheduler is None:
            record(run_job(verb, options, jobs[0]))
        elif scheduler is None:  # (a Dask LocalCluster took twice the CPU of this pool for the same work)
            _run_pool(verb, options, jobs, workers, summary, record)
        else:
            _run_dask(verb, options, jobs, workers, scheduler, summary, record)
    except KeyboardInterrupt:
        summary.interrupted = True
    finally:
        bar.close()
        summary.seconds = time.perf_counter() - start
    if not summary.interrupted:  # every task has ended: any temporary file left is a killed worker's
        _remove_stale_temporaries(jobs)
    return summary


def _remove_stale_temporaries(jobs: Sequence[Job]) -> None:
    """Remove the temporary files of atomic writes to the jobs' outputs that a killed process left.

    Outputs themselves are never partial (they appear by rename); this removes only the hidden
    ``.NAME.XXXXXXXX.tmp`` files beside them, which nothing else would ever clean up.
    """
    from .format import stale_temporaries

    for job in jobs:
        if job.output is None:
            continue
        for tmp in stale_temporaries(job.output):
            with contextlib.suppress(OSError):
                tmp.unlink()


def _chunks(jobs: Sequence[Job], workers: int) -> list[list[Job]]:
    # small files: several jobs per task, so the per-task cost is amortised; a chunk still
    # records one result per job
    size = max(1, min(16, len(jobs) // (workers * 8)))
    return [list(jobs[i:i + size]) for i in range(0, len(jobs), size)]


def _run_pool(verb: Verb, options: dict[str, Any], jobs: Sequence[Job], workers: int | None,
              summary: Summary, record: Callable[[Result], None]) -> None:
    """Many jobs on a local pool of worker processes (no Dask): the same tasks and results."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    n = max(1, min(workers or os.cpu_count() or 1, len(jobs)))
    summary.scheduler = "local process pool"
    summary.workers = n
    pending = _chunks(jobs, n)
    for attempt in range(3):  # a killed worker breaks the pool: its unfinished chunks go to a new one (twice)
        pool = ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"))
        lost: list[list[Job]] = []
        try:
            by_future = {pool.submit(run_jobs, verb, options, c): c for c in pending}
            for fut in as_completed(by_future):
                try:
                    results = fut.result()
                except BrokenProcessPool as e:
                    if attempt < 2:
                        lost.append(by_future[fut])
                        continue
                    results = [Result(j.input, j.output, "error", 0.0, f"{j.input}: task failed: {e}")
                               for j in by_future[fut]]
                except Exception as e:  # the task itself could not run
                    results = [Result(j.input, j.output, "error", 0.0, f"{j.input}: task failed: {e}")
                               for j in by_future[fut]]
                for res in results:
                    record(res)
        except KeyboardInterrupt:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
        if not lost:
            return
        pending = lost


def _run_dask(verb: Verb, options: dict[str, Any], jobs: Sequence[Job], workers: int | None,
              scheduler: str | None, summary: Summary, record: Callable[[Result], None]) -> None:
    import logging

    from .errors import require

    require("dask.distributed", "batch", "--scheduler (a Dask cluster)" if scheduler else "a Dask cluster")
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is not None:
        client = Client(scheduler, timeout="20s")
        summary.scheduler = scheduler
        summary.workers = len(client.scheduler_info().get("workers", {}))
    else:
        n = workers or os.cpu_count() or 1
        n = max(1, min(n, len(jobs)))
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", silence_logs=logging.ERROR)
        client = Client(cluster)
        summary.scheduler = "dask LocalCluster"
        summary.workers = n
    futures = []
    chunks = _chunks(jobs, summary.workers)  # (a lost worker's chunk is retried elsewhere)
    try:
        futures = client.map(run_jobs, [verb] * len(chunks), [options] * len(chunks), chunks, pure=False,
                             retries=2, key=[f"motioncurves-{i}-{Path(c[0].input).name}" for i, c in enumerate(chunks)])
        by_key = {f.key: c for f, c in zip(futures, chunks, strict=True)}
        for fut in as_completed(futures):
            try:
                results = fut.result()
            except Exception as e:  # the task itself could not run (worker lost too often, ...)
                results = [Result(j.input, j.output, "error", 0.0, f"{j.input}: task failed: {e}")
                           for j in by_key[fut.key]]
            for res in results:
                record(res)
    except KeyboardInterrupt:
        client.cancel(futures)
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# -------------------------------------------------------------------------------------------------
# CLI glue
# -------------------------------------------------------------------------------------------------


def _paths_usage(base: Any, usage: str) -> Any:
    """``base`` writing the ``paths`` positional as ``usage`` in the usage line."""

    class PathsFormatter(base):  # type: ignore[valid-type,misc]
        def _format_args(self, action: argparse.Action, default_metavar: str) -> str:
            if action.dest == "paths":
                return usage
            return super()._format_args(action, default_metavar)  # type: ignore[no-any-return]

    return PathsFormatter


def add_io_arguments(parser: argparse.ArgumentParser, *, transform: bool, default_ext: str = ".json") -> None:
    """Positionals and batch options for a verb: ``IN OUT`` (transform) or ``FILE`` (inspect)."""
    if transform:
        parser.add_argument("paths", nargs="+", metavar="IN OUT",
                            help="IN OUT; with --out-dir, every path is an input (globs, folders, @list files)")
        # the usage line says both forms (argparse's own, "IN [OUT] [IN [OUT] ...]", read as pairs)
        parser.formatter_class = _paths_usage(parser.formatter_class, "IN OUT | --out-dir DIR IN [IN ...]")
    else:
        parser.add_argument("paths", nargs="+", metavar="FILE",
                            help="one file, or many (globs, folders, @list files)")
    g = parser.add_argument_group("batch")
    g.add_argument("--out-dir", metavar="DIR", help="write one output per input into DIR (many inputs)")
    g.add_argument("--name", metavar="PATTERN",
                   help="output name pattern in --out-dir: {stem} {name} {ext} {parent} (default {stem}{ext}; "
                        "convert --all: {clip} too, default {stem}_{clip}{ext})")
    g.add_argument("--workers", type=int, metavar="N", help="at most N parallel workers (default: all cores)")
    g.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="send the work to an existing Dask cluster")
    g.add_argument("--resume", action="store_true", help="skip inputs whose outputs are complete and newer")
    g.add_argument("--summary", metavar="PATH", help="where to write the JSON summary (default DIR/summary.json)")
    parser.set_defaults(_batch_transform=transform, _batch_ext=default_ext)


def dispatch(args: argparse.Namespace, verb_name: str, verb: Verb, *, ext: str | None = None,
             stdout_output: bool = False) -> int:
    """Run a verb declared with :func:`add_io_arguments` on one input or many.

    Transforming verbs write their OUT themselves. For an inspecting verb with ``stdout_output``
    (``report``), each input's standard output becomes its output file in ``--out-dir`` (with
    extension ``ext``); without it (``check``) the summary is the only output.
    """
    from .errors import UsageError, UserError

    transform = args._batch_transform
    paths: list[str] = list(args.paths)
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be >= 1, got {args.workers}")
    every_clip = bool(getattr(args, "all", False))
    if every_clip and getattr(args, "clip", None) is not None:
        raise UsageError("give --clip NAME (one clip) or --all (every clip), not both")
    if every_clip and args.out_dir is None:
        raise UsageError("--all writes one file per clip: give --out-dir DIR")
    pattern = args.name if args.name is not None else ("{stem}_{clip}{ext}" if every_clip else "{stem}{ext}")
    if every_clip and "{clip}" not in pattern:
        raise UsageError(f"with --all, --name needs {{clip}} (one file per clip), got {pattern!r}")
    options = {k: v for k, v in vars(args).items() if k not in ("paths", "func")}
    options["_batch_stdout_output"] = stdout_output and not transform
    if args.out_dir is None:
        single = (len(paths) == 2) if transform else (len(paths) == 1 and not _is_multi(paths[0]))
        if single and args.scheduler is None:
            if transform:
                args.input, args.output = paths
                args.file = paths[0]
                _check_output(args.output)
            else:
                args.file = args.input = paths[0]
            return int(verb(args) or 0)
        if transform:
            if len(paths) == 1:
                raise UsageError("OUT is missing: give IN OUT (or --out-dir DIR for many inputs)")
            raise UsageError(f"expected IN OUT, got {len(paths)} paths; for many inputs give --out-dir DIR")
    out_ext = ext or args._batch_ext
    if args.out_dir is not None:  # a bad --name is a usage error, said before any work
        try:
            output_path(Path("input.json"), Path(args.out_dir), pattern, out_ext, "{clip}" if every_clip else None)
        except BatchError as e:
            raise UsageError(str(e)) from None
    inputs = expand_inputs(paths)
    if not inputs:
        raise UserError("no input files")
    out_dir = Path(args.out_dir) if args.out_dir else None
    if out_dir is not None:
        if out_dir.exists() and not out_dir.is_dir():
            raise UserError(f"{out_dir}: --out-dir names a file, not a folder: give a folder (it is made if missing)")
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise UserError(f"{out_dir}: cannot create the output folder: {e.strerror}") from None
    writes = out_dir is not None and (transform or stdout_output)
    jobs: list[Job] = []
    skipped: list[Result] = []
    seen_out: dict[str, str] = {}
    for src in inputs:
        try:
            dst = output_path(src, out_dir, pattern, out_ext, "{clip}" if every_clip else None) \
                if writes and out_dir is not None else None
        except BatchError as e:  # a --name that gives this input a bad file name
            raise UsageError(str(e)) from None
        if dst is not None:
            if str(dst) in seen_out:
                raise UserError(f"{src} and {seen_out[str(dst)]} would both write {dst}; use --name with {{parent}}")
            seen_out[str(dst)] = str(src)
            if args.resume and up_to_date(src, dst):
                skipped.append(Result(str(src), str(dst), "skipped", 0.0, "output complete and newer"))
                continue
        jobs.append(Job(str(src), None if dst is None else str(dst)))
    summary = run_batch(verb_name, verb, options, jobs, workers=args.workers, scheduler=args.scheduler)
    summary.results.extend(skipped)
    target = Path(args.summary) if args.summary else (out_dir / SUMMARY_NAME if out_dir is not None else None)
    if target is not None:  # (otherwise the whole summary goes to stderr): each input's notes and failures
        # first, so that they are said even when the summary cannot be written
        _say_results(summary, verb_name, target)
    _write_summary(summary, args, out_dir)
    if summary.interrupted:
        print(f"motioncurves {verb_name}: interrupted; complete outputs are kept, rerun with --resume",
              file=sys.stderr)
        return 130
    return 1 if summary.counts["error"] else 0


#: how many inputs' notes a batch run with a summary file prints on stderr (the rest: see summary.txt)
NOTED_FILES = 3


def _say_results(summary: Summary, verb_name: str, target: Path) -> None:
    """On stderr, for a run whose summary goes to a file: the notes of the first
    :data:`NOTED_FILES` inputs that have notes (each input's lines as the verb says them run alone,
    collapsed as it collapses them, under the input's name, as ``check``'s summary shows them), how
    many more inputs have notes, then every failed input in one line."""
    ordered = sorted(summary.results, key=lambda r: r.input)
    noted = [r for r in ordered if r.status == "ok" and r.notes]
    for r in noted[:NOTED_FILES]:
        print(f"motioncurves {verb_name}: {r.input}:", file=sys.stderr)
        for n in r.notes:
            print(f"    {n}", file=sys.stderr)
    if len(noted) > NOTED_FILES:
        more = len(noted) - NOTED_FILES
        print(f"motioncurves {verb_name}: {more} more input{'s have' if more != 1 else ' has'} notes: see "
              f"{target.with_suffix('.txt')}", file=sys.stderr)
    for r in ordered:
        if r.status == "error":
            print(f"motioncurves {verb_name}: failed: {_one_line(r)}", file=sys.stderr)


def _check_output(path: str) -> None:
    """A transforming verb's OUT, before any work: ``-`` is a usage error (outputs are files, written
    atomically), an existing device, pipe or folder is refused (exit 1; the atomic save would turn
    it into a plain file)."""
    from .errors import UsageError
    from .format import refuse_special_target

    if path == "-":
        raise UsageError("OUT '-': the output goes to a file (written atomically), not to standard output; "
                         "give a file name")
    refuse_special_target(path)


def _one_line(r: Result) -> str:
    """A failed input's reason in one line that names the input."""
    lines = r.message.strip().splitlines()
    msg = lines[0] if lines else "failed"
    return msg if r.input in msg else f"{r.input}: {msg}"


def _is_multi(path: str) -> bool:
    return path.startswith("@") or any(ch in path for ch in "*?[") or Path(path).is_dir()


def _write_summary(summary: Summary, args: argparse.Namespace, out_dir: Path | None) -> None:
    """The summary as JSON and text beside the outputs (or --summary PATH); on stderr otherwise."""
    from .format import write_atomic

    text = summary.to_text()
    target = Path(args.summary) if args.summary else (out_dir / SUMMARY_NAME if out_dir is not None else None)
    if target is None:
        sys.stderr.write(text)
        return
    for where, data in ((target, json.dumps(summary.to_dict(), indent=1) + "\n"), (target.with_suffix(".txt"), text)):
        try:
            write_atomic(where, data)
        except (OSError, FormatError) as e:
            from .errors import UserError

            why = e.strerror if isinstance(e, OSError) and e.strerror else e.message if isinstance(e, FormatError) \
                else str(e)
            print(text.splitlines()[0], file=sys.stderr)
            raise UserError(f"{where.parent}: cannot write the summary {where.name} there: {why} (the per-file "
                            "results are above; --summary PATH writes it elsewhere)") from None
    print(text.splitlines()[0] + f" (summary: {target})", file=sys.stderr)


def jobs_for(inputs: Iterable[Path], out_dir: Path, pattern: str = "{stem}{ext}", ext: str = ".json") -> list[Job]:
    """Jobs writing each input's output into ``out_dir`` (for library use)."""
    return [Job(str(p), str(output_path(p, out_dir, pattern, ext))) for p in inputs]
