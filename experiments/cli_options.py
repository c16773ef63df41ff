"""Command-line options shared by the experiment scripts (``--dx``, ``--h-factor``, ``--slip`` and numeric flags).

Each helper splits its flag off the argument list and returns the value with the file-name suffix that
records it in the script's result name.
"""

from __future__ import annotations

from fsiwave.sph import SPHParams


def options(argv):
    """Split ``--dx DX`` and ``--h-factor H`` off a script's arguments: ((dx m, h_factor or None, file-name
    suffix), remaining arguments); dx defaults to 0.02 m and the suffix is empty when neither is given."""
    argv = list(argv)
    values = {"--dx": None, "--h-factor": None}
    for flag in values:
        if flag in argv:
            k = argv.index(flag)
            values[flag] = float(argv[k + 1])
            del argv[k:k + 2]
    dx, h_factor = values["--dx"] or 0.02, values["--h-factor"]
    suffix = "" if values["--dx"] is None and h_factor is None else f"_dx{dx:g}_h{h_factor or SPHParams.h_factor:g}"
    return (dx, h_factor, suffix), argv


def float_option(argv, flag: str, tag: str, default: float = 0.0):
    """Split ``flag VALUE`` (a number) off a script's arguments: (value, file-name suffix ``_<tag><value>``
    or empty when the flag is absent, remaining arguments)."""
    argv = list(argv)
    if flag not in argv:
        return default, "", argv
    k = argv.index(flag)
    value = float(argv[k + 1])
    del argv[k:k + 2]
    return value, f"_{tag}{value:g}", argv


def slip_option(argv):
    """Split ``--slip no-slip|free-slip`` off a script's arguments: (slip, file-name suffix, remaining
    arguments); the default is no-slip with an empty suffix."""
    argv = list(argv)
    if "--slip" not in argv:
        return "no-slip", "", argv
    k = argv.index("--slip")
    slip = argv[k + 1]
    del argv[k:k + 2]
    return slip, f"_{slip}", argv
