"""Editor server under load: a normal client's latency while hundreds of sockets misbehave.

Runs the real command (``motioncurves edit FILE --no-browser``) on a generated clip and, in a
separate process, an attack of the kinds the server must survive on a shared machine:

* ``--idle`` connections that connect and send nothing (reopened as the server closes them);
* ``--slow`` connections that send a request's headers a byte per second ("slowloris");
* ``--stalled`` authenticated WebSocket clients (hostile or frozen tabs) that never read a byte,
  with a 4 KiB receive buffer, while every commit is broadcast to them.

Meanwhile a normal client, in this process, measures every ``--interval`` seconds: a new
connection's ``GET`` of a static file, a commit's round trip over its WebSocket (a key of a
1,000-key channel moved, automatic tangents recomputed, the update broadcast to every tab) and,
once a second, the whole document (``GET /document``). Four phases: before the attack, during it,
during it plus a flood of ``--flood`` more idle connections (beyond the server's connection cap:
each new one makes the server close the connection that has waited longest for its headers, and
the attacker reconnects at once), and after it. Reported per phase: p50/p99/max latency of each
request, failures, the CPU time of the server and of the attack, what the server did to the
attackers (connections it closed), and the load average.

    python -m benchmarks.bench_server [--seconds 15] [--idle 200] [--slow 100] [--stalled 20]
                                      [--flood 1200] [--json]

Nothing leaves 127.0.0.1.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import multiprocessing as mp
import os
import socket
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def make_clip(path: Path, channels: int = 20, keys: int = 1000) -> None:
    from .bench_editor import make_clip as make

    make(path, channels, keys)


# -------------------------------------------------------------------------------------------------
# the attack (its own process, one asyncio loop)
# -------------------------------------------------------------------------------------------------


async def _idle_loop(port: int, stats: dict[str, int], stop: asyncio.Event) -> None:
    while not stop.is_set():
        try:
            r, w = await asyncio.open_connection("127.0.0.1", port)
        except OSError:
            stats["refused"] += 1
            await asyncio.sleep(0.2)
            continue
        stats["opened"] += 1
        try:
            while not stop.is_set():
                try:
                    data = await asyncio.wait_for(r.read(1024), 1.0)
                except TimeoutError:
                    continue
                if not data:
                    break
        except OSError:
            pass
        if not stop.is_set():
            stats["closed_by_server"] += 1
        w.close()


async def _slow_loop(port: int, stats: dict[str, int], stop: asyncio.Event) -> None:
    while not stop.is_set():
        try:
            r, w = await asyncio.open_connection("127.0.0.1", port)
        except OSError:
            stats["refused"] += 1
            await asyncio.sleep(0.2)
            continue
        stats["opened"] += 1
        try:
            w.write(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Slow: ".encode())
            while not stop.is_set():
                await asyncio.sleep(1.0)
                w.write(b"a")
                await w.drain()
                if r.at_eof():
                    break
                try:
                    if not await asyncio.wait_for(r.read(1024), 0.01):
                        break
                except TimeoutError:
                    pass
        except OSError:
            pass
        if not stop.is_set():
            stats["closed_by_server"] += 1
        w.close()


async def _stalled_loop(port: int, token: str, stats: dict[str, int], stop: asyncio.Event) -> None:
    loop = asyncio.get_running_loop()
    while not stop.is_set():
        sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        sock.setblocking(False)
        try:
            await loop.sock_connect(sock, ("127.0.0.1", port))
            await loop.sock_sendall(sock, (
                f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
                f"Sec-WebSocket-Protocol: motioncurves, motioncurves.token.{token}\r\n"
                f"Origin: http://127.0.0.1:{port}\r\n\r\n").encode())
            head = b""
            while b"\r\n\r\n" not in head:
                b = await loop.sock_recv(sock, 1)
                if not b:
                    raise ConnectionError
                head += b
        except OSError:
            stats["refused"] += 1
            sock.close()
            await asyncio.sleep(0.5)
            continue
        stats["opened"] += 1
        # never read again; notice the server cutting the socket (a write fails)
        while not stop.is_set():
            await asyncio.sleep(0.5)
            try:
                sock.send(b"")  # no-op on a live socket
                err = sock.getsockopt(socket.SOL_SOCKET, socket.SO_ERROR)
                if err:
                    raise OSError(err)
                # a reset peer shows as readable with an error / EOF under MSG_PEEK
                try:
                    peek = sock.recv(1, socket.MSG_PEEK | socket.MSG_DONTWAIT)
                    if peek == b"":
                        raise ConnectionError
                except BlockingIOError:
                    pass
            except OSError:
                break
        if not stop.is_set():
            stats["closed_by_server"] += 1
        sock.close()


def attack(port: int, token: str, idle: int, slow: int, stalled: int, stop: Any, out: Any) -> None:
    """The attack process: runs until ``stop`` is set, then puts its counters on ``out``."""
    async def main() -> dict[str, dict[str, int]]:
        ev = asyncio.Event()
        stats = {k: {"opened": 0, "closed_by_server": 0, "refused": 0} for k in ("idle", "slow", "stalled")}
        tasks = [asyncio.create_task(_idle_loop(port, stats["idle"], ev)) for _ in range(idle)]
        tasks += [asyncio.create_task(_slow_loop(port, stats["slow"], ev)) for _ in range(slow)]
        tasks += [asyncio.create_task(_stalled_loop(port, token, stats["stalled"], ev)) for _ in range(stalled)]
        while not stop.is_set():
            await asyncio.sleep(0.1)
        ev.set()
        await asyncio.wait(tasks, timeout=5)
        return stats

    out.put(asyncio.run(main()))


# -------------------------------------------------------------------------------------------------
# the normal client (this process)
# -------------------------------------------------------------------------------------------------


def _get(port: int, path: str, headers: str = "", timeout: float = 30) -> int:
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n{headers}Connection: close\r\n\r\n".encode())
        data = b""
        while True:
            b = s.recv(1 << 20)
            if not b:
                break
            data += b
    return int(data.split(b" ", 2)[1]) if data else 0


def _cpu_seconds(pid: int) -> float:
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _loadavg() -> str:
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def measure(port: int, token: str, seconds: float, interval: float, ws: Any, counter: list[int]) -> dict[str, Any]:
    """The normal client's requests for ``seconds``; latencies in ms."""
    lat: dict[str, list[float]] = {"static GET (new connection)": [], "commit round trip": [], "document GET": []}
    fails: dict[str, int] = {k: 0 for k in lat}

    def timed(kind: str, fn: Any) -> None:
        t0 = time.perf_counter()
        try:
            ok = fn()
        except Exception:  # noqa: BLE001 - a failure is counted, not fatal
            ok = False
        if ok:
            lat[kind].append(1e3 * (time.perf_counter() - t0))
        else:
            fails[kind] += 1

    def commit() -> bool:
        counter[0] += 1
        ws.send(json.dumps({"id": counter[0], "op": "commit", "edit": {"type": "move", "channels": {
            "object00.channel0": {"idx": [500], "dt": 0, "dv": 0.001 * (1 if counter[0] % 2 else -1)}}}}))
        while True:
            raw = ws.recv(timeout=60)
            (n,) = struct.unpack("<I", raw[:4])
            h = json.loads(raw[4:4 + n])
            if h.get("id") == counter[0]:
                return bool(h.get("ok"))

    end = time.monotonic() + seconds
    last_doc = 0.0
    while time.monotonic() < end:
        t_round = time.perf_counter()
        timed("static GET (new connection)", lambda: _get(port, "/static/js/wire.js") == 200)
        timed("commit round trip", commit)
        if time.monotonic() - last_doc > 1.0:
            last_doc = time.monotonic()
            timed("document GET", lambda: _get(port, "/document", f"Authorization: Bearer {token}\r\n") == 200)
        rest = interval - (time.perf_counter() - t_round)
        if rest > 0:
            time.sleep(rest)
    out: dict[str, Any] = {}
    for k, v in lat.items():
        v.sort()
        out[k] = {"n": len(v), "failed": fails[k],
                  "p50_ms": statistics.median(v) if v else None,
                  "p99_ms": v[min(len(v) - 1, int(0.99 * len(v)))] if v else None,
                  "max_ms": v[-1] if v else None}
    return out


def run(seconds: float = 15.0, idle: int = 200, slow: int = 100, stalled: int = 20, flood: int = 1200,
        interval: float = 0.1) -> dict[str, Any]:
    from websockets.sync.client import connect

    tmp = Path(tempfile.mkdtemp(prefix="mc-bench-server-"))
    clip = tmp / "clip.json"
    make_clip(clip)
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip), "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    from motioncurves.editor.connections import Limits, connection_cap

    result: dict[str, Any] = {"clip": "20 channels x 1,000 keys", "attack": {"idle": idle, "slow_headers": slow,
                              "stalled_websockets": stalled, "flood": flood},
                              "connection_cap": connection_cap(Limits.max_connections),
                              "phase_seconds": seconds, "loadavg": {}}
    try:
        assert proc.stdout is not None
        url = proc.stdout.readline().strip()
        base, token = url.split("#token=")
        port = int(base.rstrip("/").rsplit(":", 1)[1])
        with connect(f"ws://127.0.0.1:{port}/ws", origin=f"http://127.0.0.1:{port}", compression=None,
                     max_size=None, subprotocols=["motioncurves", f"motioncurves.token.{token}"],
                     open_timeout=60) as ws:
            ws.recv(timeout=60)
            counter = [0]
            measure(port, token, 2.0, interval, ws, counter)  # warm up
            phases: dict[str, Any] = {}
            result["loadavg"]["start"] = _loadavg()
            cpu = _cpu_seconds(proc.pid)
            phases["before"] = measure(port, token, seconds, interval, ws, counter)
            phases["before"]["server_cpu_s"] = _cpu_seconds(proc.pid) - cpu
            ctx = mp.get_context("spawn")
            stop, out = ctx.Event(), ctx.Queue()
            attacker = ctx.Process(target=attack, args=(port, token, idle, slow, stalled, stop, out), daemon=True)
            attacker.start()
            time.sleep(3.0)  # the attack ramps up
            result["loadavg"]["attack"] = _loadavg()
            cpu, acpu = _cpu_seconds(proc.pid), _cpu_seconds(attacker.pid or 0)
            phases["during"] = measure(port, token, seconds, interval, ws, counter)
            phases["during"]["server_cpu_s"] = _cpu_seconds(proc.pid) - cpu
            phases["during"]["attacker_cpu_s"] = _cpu_seconds(attacker.pid or 0) - acpu
            if flood:
                stop2, out2 = ctx.Event(), ctx.Queue()
                flooder = ctx.Process(target=attack, args=(port, token, flood, 0, 0, stop2, out2), daemon=True)
                flooder.start()
                time.sleep(3.0)
                result["loadavg"]["flood"] = _loadavg()
                cpu, acpu = _cpu_seconds(proc.pid), _cpu_seconds(attacker.pid or 0) + _cpu_seconds(flooder.pid or 0)
                phases["flood"] = measure(port, token, seconds, interval, ws, counter)
                phases["flood"]["server_cpu_s"] = _cpu_seconds(proc.pid) - cpu
                phases["flood"]["attacker_cpu_s"] = (_cpu_seconds(attacker.pid or 0) + _cpu_seconds(flooder.pid or 0)
                                                     - acpu)
                stop2.set()
                result["flooders"] = out2.get(timeout=60)["idle"]
                flooder.join(10)
            stop.set()
            result["attackers"] = out.get(timeout=60)
            attacker.join(10)
            cpu = _cpu_seconds(proc.pid)
            phases["after"] = measure(port, token, seconds, interval, ws, counter)
            phases["after"]["server_cpu_s"] = _cpu_seconds(proc.pid) - cpu
            result["loadavg"]["end"] = _loadavg()
            result["phases"] = phases
    finally:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
    return result


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_server", description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=15.0, help="length of each phase (default 15)")
    ap.add_argument("--idle", type=int, default=200)
    ap.add_argument("--slow", type=int, default=100)
    ap.add_argument("--stalled", type=int, default=20)
    ap.add_argument("--flood", type=int, default=1200, help="idle connections added in the flood phase (0: none)")
    ap.add_argument("--interval", type=float, default=0.1, help="seconds between the normal client's rounds")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    a = ap.parse_args(argv)
    r = run(a.seconds, a.idle, a.slow, a.stalled, a.flood, a.interval)
    if a.json:
        print(json.dumps(r, indent=1))
        return 0
    att = r["attack"]
    print(f"editor server, {r['clip']}; attack: {att['idle']} idle + {att['slow_headers']} slow-header "
          f"connections, {att['stalled_websockets']} stalled WebSocket readers; flood: {att['flood']} more idle "
          f"connections (connection cap {r['connection_cap']}); {r['phase_seconds']:g} s per phase")
    print("load average: " + ", ".join(f"{k} {v}" for k, v in r["loadavg"].items()))
    for phase, d in r["phases"].items():
        extra = f", attack processes {d['attacker_cpu_s']:.1f} s" if "attacker_cpu_s" in d else ""
        print(f"  {phase} (server CPU {d['server_cpu_s']:.1f} s{extra}):")
        for k, v in d.items():
            if not isinstance(v, dict):
                continue
            if v["n"]:
                print(f"    {k:30s} n={v['n']:4d} failed={v['failed']:3d}  p50 {v['p50_ms']:7.1f} ms  "
                      f"p99 {v['p99_ms']:7.1f} ms  max {v['max_ms']:7.1f} ms")
            else:
                print(f"    {k:30s} n=0 failed={v['failed']}")
    attackers = dict(r["attackers"])
    if "flooders" in r:
        attackers["flood"] = r["flooders"]
    for kind, st in attackers.items():
        print(f"  attackers {kind:8s}: {st['opened']} connections opened, {st['closed_by_server']} closed by the "
              f"server, {st['refused']} refused")
    return 0


if __name__ == "__main__":
    sys.exit(main())
