"""Benchmarks of motioncurves' evaluation against scipy, side by side in one process.

Run ``python -m benchmarks`` (``--help`` for options); docs/performance.md explains the table.
"""
