"""The command line and the result files that every validation study in ``experiments/<study>/run.py`` shares.

A study is a set of named cases; each case is a function of the parsed arguments that yields result rows
(dicts), one per spacing or point, each stamped by :func:`stamp` with what made it. :func:`main` parses
``CASE [CASE ...] | all [--smoke] [--out DIR] [--dx A,B]`` (plus the study's own options), runs the cases
and writes ``DIR/<case>.json`` (``<case>_smoke.json`` in smoke mode) after every row, so that an
interrupted study keeps what it finished and a rerun replaces only the rows it measures.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Callable, Iterable, Iterator

from fsiwave.io.provenance import provenance

__all__ = ["numbers", "parser", "stamp", "main"]

Case = Callable[[argparse.Namespace], Iterator[dict]]


def numbers(text: str) -> tuple:
    """``A,B,...`` as a tuple of floats (an argparse ``type``)."""
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got {text!r}") from None


def parser(description: str, cases: dict[str, Case], results: Path) -> argparse.ArgumentParser:
    """The study's argument parser: the cases, ``--smoke``, ``--out`` (default ``results``) and ``--dx``;
    a study adds its own options to it before calling :func:`main`."""
    out = argparse.ArgumentParser(description=description)
    out.add_argument("cases", nargs="+", choices=[*cases, "all"], metavar="CASE",
                     help=f"one or more of {', '.join(cases)}, or all")
    out.add_argument("--smoke", action="store_true",
                     help="one coarse spacing and a few steps or periods: a check that the study runs, not a result")
    out.add_argument("--out", type=Path, default=results, help=f"result folder (default: {results})")
    out.add_argument("--dx", type=numbers, help="particle spacings A,B,... (m) instead of the case's own")
    return out


def stamp(row: dict, config) -> dict:
    """``row`` with its ``provenance``: version, commit, machine and the resolved configuration ``config``
    (a :class:`fsiwave.scenes.config.Config`, or TOML text for a study that builds no scene, e.g. from
    :func:`fsiwave.scenes.config.tables_toml`)."""
    if not isinstance(config, str):
        from fsiwave.scenes.config import dump_toml

        config = dump_toml(config)
    return {**row, "provenance": provenance(config)}


def _write(path: Path, rows: list) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(rows, indent=1))
    tmp.replace(path)  # atomic: a run stopped mid-write leaves the previous file whole


def main(cases: dict[str, Case], args: argparse.Namespace, identity: Iterable[str] = ("dx",)) -> int:
    """Run the cases named in ``args`` (all for ``all``), writing each row as it comes; a rerun replaces the
    stored rows with the same values of the ``identity`` keys. Returns the exit code (0)."""
    identity = tuple(identity)
    names = list(cases) if "all" in args.cases else list(dict.fromkeys(args.cases))
    args.out.mkdir(parents=True, exist_ok=True)
    for name in names:
        path = args.out / f"{name}{'_smoke' if args.smoke else ''}.json"
        rows = json.loads(path.read_text()) if path.exists() else []
        for row in cases[name](args):
            key = tuple(row.get(k) for k in identity)
            rows = [r for r in rows if tuple(r.get(k) for k in identity) != key] + [row]
            _write(path, rows)
            shown = {k: v for k, v in row.items() if k not in ("provenance", "summary", "settle")}
            print(name, json.dumps(shown, default=str), flush=True)
    return 0

