"""``fsiwave tank``: run an SPH wave tank from a TOML scene and print a short summary.

With no arguments it runs the built-in default 2D pedal tank (:data:`fsiwave.scenes.config.DEFAULT_TANK_TOML`), sized to
finish in about two minutes on two cores. ``--config FILE.toml`` replaces the built-in scene (keys
it does not set take the documented defaults), ``--set section.key=value`` (repeatable, value parsed
as TOML) overrides last, ``--out`` names the run file, ``--plot`` writes PNG figures next to it,
``--quiet`` prints nothing but errors. A bad key or value exits with code 2, a message naming the
key, and no output file.
"""

from __future__ import annotations

import sys
from pathlib import Path


def add_arguments(parser):
    """Register the options of ``fsiwave tank``."""
    parser.add_argument("--config", metavar="FILE.toml", help="scene file (default: the built-in 2D pedal tank)")
    parser.add_argument("--set", dest="overrides", metavar="SECTION.KEY=VALUE", action="append", default=[],
                        help="override one key (value parsed as TOML); repeatable, applied last")
    parser.add_argument("--out", metavar="FILE.h5", help="run file to write (default: output.file)")
    parser.add_argument("--plot", action="store_true",
                        help="write PNGs of the surface elevation history and a particle snapshot next to the run file")
    parser.add_argument("--quiet", action="store_true", help="no progress bar and no summary")


def load(args):
    """The validated Config of the command line (built-in default, file, --out, then --set overrides)."""
    from fsiwave.scenes.config import DEFAULT_TANK_TOML, load_config

    overrides = list(args.overrides)
    if args.out:
        overrides.insert(0, f"output.file={_quote(args.out)}")
    if args.config:
        try:
            return load_config(args.config, overrides)
        except ValueError as exc:
            if str(exc).startswith("invalid TOML"):  # name the file: the parser's message only gives line/column
                raise type(exc)(f"--config {args.config}: {exc}") from None
            raise
    return load_config(text=DEFAULT_TANK_TOML, overrides=overrides)


def _check_writable_directory(path: Path, key: str) -> None:
    """Refuse, before any work, a file whose directory is missing, not a directory, or not writable.

    The test is a real temporary file created and removed in that directory (permission bits alone do
    not tell, e.g. for a read-only file system or a privileged user), so a run never fails at its end
    for want of a place to write its results.
    """
    import tempfile

    directory = path.parent
    if not directory.exists():
        raise ValueError(f"{key}: directory {str(directory)!r} does not exist")
    if not directory.is_dir():
        raise ValueError(f"{key}: {str(directory)!r} is not a directory")
    if path.is_dir():
        raise ValueError(f"{key}: {str(path)!r} is a directory")
    try:
        with tempfile.NamedTemporaryFile(dir=directory, prefix=f".{path.name}.", suffix=".probe"):
            pass
    except OSError as exc:
        raise ValueError(f"{key}: directory {str(directory)!r} is not writable ({exc.strerror or exc})") from None


def _check_restart_history(checkpoint: Path) -> None:
    """Refuse a restart whose probe history (``<checkpoint>.history.npz``) ends before the checkpoint time.

    The simulation writes the history before the checkpoint, so an interrupted checkpoint leaves a
    history that reaches past the checkpoint (trimmed on restart); a history that ends earlier was
    replaced or damaged by hand, and continuing from it would silently lose the samples in between.
    A missing checkpoint is left to the simulation's own message.
    """
    import numpy as np

    from fsiwave.io.checkpoint import read_checkpoint

    history = checkpoint.with_name(checkpoint.name + ".history.npz")
    if not checkpoint.is_file() or not history.is_file():
        return
    _, _, scalars, _ = read_checkpoint(checkpoint)
    try:
        with np.load(history) as data:
            times = np.asarray(data["time"], dtype=float)
    except (OSError, ValueError, KeyError) as exc:
        raise ValueError(f"run.restart: the probe history {str(history)!r} is unreadable ({exc})") from None
    t = float(scalars["t"])
    if times.size == 0 or float(times[-1]) < t - 1e-9 * max(1.0, abs(t)):
        last = f"{float(times[-1]):.6g} s" if times.size else "no sample"
        raise ValueError(f"run.restart: the probe history {str(history)!r} ends at {last} but the checkpoint is at "
                         f"t = {t:.6g} s (the run was stopped while writing its checkpoint); the samples in "
                         "between are lost, so the run must be started again")


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def run(args) -> int:
    """Run the tank of the command line; return the exit code (0 on success)."""
    from fsiwave.scenes import build_scene
    from fsiwave.simulation import Simulation

    config = load(args)
    out_path = Path(config.output.file)
    _check_writable_directory(out_path, "output.file")
    if config.run.checkpoint_every > 0 or config.run.checkpoint_file:
        from fsiwave.simulation import checkpoint_path

        _check_writable_directory(checkpoint_path(config, out_path), "run.checkpoint_file")
    if config.run.restart:
        _check_restart_history(Path(config.run.restart))
    scene = build_scene(config)
    if not args.quiet:
        print(scene.summary(), file=sys.stderr)
    result = Simulation(scene, out_path=out_path, progress=not args.quiet).run()
    if not args.quiet:
        print(result.summary())
    if args.plot:
        from fsiwave.analysis.tank_plots import plot_run

        paths = plot_run(out_path)
        if not args.quiet:
            for path in paths:
                print(f"plot: {path}")
    return 0
