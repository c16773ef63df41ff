"""``fsiwave rao``: RAO sweep of one hull over wave periods (or wavelengths) in pedal and/or paddle tanks.

``fsiwave rao --config FILE.toml [--out DIR] [--method pedal|paddle|both] [--scheduler ADDRESS]
[--workers N] [--set section.key=value]...`` runs the study of :mod:`fsiwave.rao` (one tank point per swept
value and wavemaker, each stored under ``DIR/points/`` as it finishes, a rerun skipping those there) and
writes ``DIR/rao.csv``, ``DIR/rao.h5`` and ``DIR/rao.png`` with the linear potential-flow reference beside
the SPH points; it prints one line per point. Bad input exits with code 2 and a message naming the key.
"""

from __future__ import annotations

import sys

__all__ = ["add_arguments", "run"]


def add_arguments(parser):
    """Register the options of ``fsiwave rao``."""
    parser.add_argument("--config", metavar="FILE.toml", required=True,
                        help="scene file with [body] (mesh, draft...) and [sweep] (periods or wavelengths)")
    parser.add_argument("--out", metavar="DIR", default="rao", help="output folder (default: ./rao)")
    parser.add_argument("--method", choices=("pedal", "paddle", "both"), default=None,
                        help="wavemaker(s) of the sweep (default: sweep.method)")
    parser.add_argument("--scheduler", metavar="ADDRESS", default=None,
                        help="address of a running Dask scheduler (needs fsiwave[sweep]); default: local processes")
    parser.add_argument("--workers", type=int, default=None, help="local worker processes (default: 1 or 2 by cores)")
    parser.add_argument("--set", dest="overrides", metavar="SECTION.KEY=VALUE", action="append", default=[],
                        help="override one key (value parsed as TOML); repeatable, applied last")
    parser.add_argument("--no-relaxation", action="store_true",
                        help="pedal tank without the relaxation zone (the body's waves circulate)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar and no summary")


def run(args) -> int:
    """Run the sweep of the command line; return the exit code (0 on success)."""
    from fsiwave.rao import load_study, run_study
    from fsiwave.sweep import default_workers

    base = load_study(args.config, args.overrides)
    workers = args.workers if args.workers is not None else default_workers()
    study = run_study(base, args.out, method=args.method, workers=workers, scheduler=args.scheduler,
                      relaxation=not args.no_relaxation, progress=not args.quiet)
    if not args.quiet:
        for r in study.rows:
            print(f"{r['method']:6s} T = {r['period']:.4g} s  λ/L = {r['wavelength'] / study.body_length:5.2f}  "
                  f"heave {r['heave_amplitude']:.3f}  pitch {r['pitch_amplitude']:.3f}  "
                  f"incident {r['incident_amplitude'] * 1e3:.2f} mm ({100 * r['incident_error']:+.1f} % vs target)"
                  + ("" if r.get("steady", True) else "  not steady (raise sweep.run_periods)"))
        paths = study.paths
        print(f"wrote {paths['csv']}, {paths['h5']}, {paths['png']}", file=sys.stderr)
    return 0
