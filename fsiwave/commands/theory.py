"""``fsiwave theory``: gain, phase and orbit shapes of the linear viscous pedal-wavemaker theory.

Prints the dimensionless groups, the surface response (gain, phase, eta) to a bottom orbit, the inviscid gain
for comparison, optionally the orbit designed for a target amplitude, and a table of particle-orbit semi-axes
through the depth; ``--plot FILE.png`` draws the orbits (the kind of the paper's Fig. 7).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from fsiwave.constants import GRAVITY

_DEFAULTS = dict(depth=1.0, wavelength=3.0, omega_bar=1.0, nu=1.0e-6, points=11)


def add_arguments(parser):
    """Register the options of ``fsiwave theory`` on ``parser``."""
    parser.add_argument("--depth", type=float, default=_DEFAULTS["depth"], help="water depth h in m (default 1)")
    parser.add_argument("--wavelength", type=float, default=_DEFAULTS["wavelength"],
                        help="wavelength in m (default 3)")
    freq = parser.add_mutually_exclusive_group()
    freq.add_argument("--omega-bar", type=float, default=None,
                      help="omega / sqrt(g k) (default 1: the deep-water frequency)")
    freq.add_argument("--omega", type=float, default=None, help="angular frequency in rad/s (instead of --omega-bar)")
    freq.add_argument("--free-wave", action="store_true",
                      help="use the finite-depth frequency omega^2 = g k tanh(kh) (resonant; needs --nu > 0)")
    visc = parser.add_mutually_exclusive_group()
    visc.add_argument("--nu", type=float, default=None, help="kinematic viscosity in m^2/s (default 1e-6, water)")
    visc.add_argument("--Theta-bar", dest="Theta_bar", type=float, default=None,
                      help="viscosity as Theta_bar = 2 nu / sqrt(g h^3) (instead of --nu)")
    parser.add_argument("--x-b", dest="x_b", type=float, default=None,
                        help="horizontal bottom-orbit amplitude x_b in m (default h/24)")
    parser.add_argument("--y-b", dest="y_b", type=float, default=None,
                        help="vertical bottom-orbit amplitude y_b in m (default h/24)")
    parser.add_argument("--amplitude", type=float, default=None,
                        help="target surface amplitude in m: also print the designed bottom orbit")
    parser.add_argument("--points", type=int, default=_DEFAULTS["points"],
                        help="number of depths in the orbit table (default 11)")
    parser.add_argument("--gravity", type=float, default=GRAVITY, help=f"gravity in m/s^2 (default {GRAVITY})")
    parser.add_argument("--plot", default=None, metavar="FILE.png", help="draw the orbit shapes through the depth")


def _require(condition, message):
    if not condition:
        raise ValueError(message)


def _validate(args):
    finite = lambda v: v is not None and math.isfinite(v)  # noqa: E731
    _require(finite(args.depth) and args.depth > 0, f"--depth must be a positive number of metres, got {args.depth}")
    _require(finite(args.wavelength) and args.wavelength > 0,
             f"--wavelength must be a positive number of metres, got {args.wavelength}")
    _require(finite(args.gravity) and args.gravity > 0, f"--gravity must be > 0, got {args.gravity}")
    if args.omega_bar is not None:
        _require(finite(args.omega_bar) and args.omega_bar > 0, f"--omega-bar must be > 0, got {args.omega_bar}")
    if args.omega is not None:
        _require(finite(args.omega) and args.omega > 0, f"--omega must be > 0 rad/s, got {args.omega}")
    if args.nu is not None:
        _require(finite(args.nu) and args.nu >= 0, f"--nu must be >= 0 m^2/s, got {args.nu}")
    if args.Theta_bar is not None:
        _require(finite(args.Theta_bar) and args.Theta_bar >= 0, f"--Theta-bar must be >= 0, got {args.Theta_bar}")
    for name, value in (("--x-b", args.x_b), ("--y-b", args.y_b)):
        if value is not None:
            _require(finite(value), f"{name} must be a finite number of metres, got {value}")
    if args.amplitude is not None:
        _require(finite(args.amplitude) and args.amplitude > 0, f"--amplitude must be > 0 m, got {args.amplitude}")
    _require(args.points >= 2, f"--points must be at least 2, got {args.points}")
    if args.plot is not None:
        _require(str(args.plot).lower().endswith(".png"), f"--plot must name a .png file, got {args.plot!r}")
        _require_writable(Path(args.plot))
    if args.amplitude is not None and finite(args.wavelength) and finite(args.depth):
        from fsiwave.scenes.config import BREAKING_STEEPNESS

        # a linear design above Miche's breaking limit describes no wave that can exist
        kh = 2.0 * math.pi / args.wavelength * args.depth
        steepness, limit = 2.0 * args.amplitude / args.wavelength, BREAKING_STEEPNESS * math.tanh(kh)
        _require(steepness <= limit, f"--amplitude: wave height 2a/lambda = {steepness:.4g} exceeds the breaking "
                                     f"limit {BREAKING_STEEPNESS} tanh(kh) = {limit:.4g} at this depth")


def _require_writable(path: Path):
    """Refuse a plot path whose directory is missing or not writable, before any computing."""
    import tempfile

    directory = path.parent
    _require(directory.is_dir(), f"--plot: directory {str(directory)!r} does not exist")
    try:
        with tempfile.NamedTemporaryFile(dir=directory, prefix=".plot.", suffix=".probe"):
            pass
    except OSError as exc:
        raise ValueError(f"--plot: directory {str(directory)!r} is not writable ({exc.strerror or exc})") from None


def run(args) -> int:
    """Run ``fsiwave theory`` with parsed ``args``; returns the exit code."""
    from fsiwave.theory import (
        airy_deep,
        dispersion_omega,
        inviscid_pedal_gain,
        pedal_design,
        pedal_groups,
        pedal_response,
    )

    _validate(args)
    g = args.gravity
    h = args.depth
    wavelength = args.wavelength
    k = 2.0 * np.pi / wavelength
    if args.Theta_bar is not None:
        nu = 0.5 * args.Theta_bar * math.sqrt(g * h**3)
    else:
        nu = _DEFAULTS["nu"] if args.nu is None else args.nu
    if args.free_wave:
        _require(nu > 0, "--free-wave needs --nu > 0 (the inviscid response is resonant there)")
        omega = float(dispersion_omega(k, h, g))
    elif args.omega is not None:
        omega = args.omega
    else:
        omega = (_DEFAULTS["omega_bar"] if args.omega_bar is None else args.omega_bar) * math.sqrt(g * k)
    x_b = h / 24.0 if args.x_b is None else args.x_b
    y_b = h / 24.0 if args.y_b is None else args.y_b
    _require(x_b != 0 or y_b != 0, "--x-b and --y-b cannot both be zero")

    groups = pedal_groups(h, wavelength, omega, nu, g)
    response = pedal_response(h, wavelength, omega, nu, x_b, y_b, g)
    print(f"pedal theory: h = {h:g} m, lambda = {wavelength:g} m, omega = {omega:.6g} rad/s "
          f"(T = {2 * math.pi / omega:.6g} s), nu = {nu:.4g} m^2/s, g = {g:g} m/s^2")
    print(f"  k h = {groups.k_bar:.6g}   lambda/h = {groups.lambda_bar:.6g}   omega_bar = {groups.omega_bar:.6g}   "
          f"theta_bar = {groups.theta_bar:.4g}   Theta_bar = {groups.Theta_bar:.4g}")
    print(f"  bottom orbit: x_b = {x_b:.6g} m, y_b = {y_b:.6g} m   "
          "(chi, zeta) = Re(i x_b e^{i(kx-wt)}, y_b e^{i(kx-wt)})")
    eta = complex(response.eta)
    print(f"  gain |eta|/max(|x_b|,|y_b|) = {response.gain:.6g}   phase arg(eta/y_b) = "
          f"{math.degrees(response.phase):.3f} deg   |eta| = {abs(eta):.6g} m")
    if y_b != 0:
        inviscid = inviscid_pedal_gain(groups.k_bar, groups.omega_bar) * abs(y_b) / max(abs(x_b), abs(y_b))
        shown = f"{inviscid:.6g}" if inviscid < 1e10 else "unbounded (free-wave resonance)"
        print(f"  inviscid gain (nu = 0, slip bottom) = {shown}   deep-water target |y_b| e^(kh) = "
              f"{abs(y_b) * math.exp(groups.k_bar):.6g} m")
    if args.amplitude is not None:
        mode = "free-wave" if args.free_wave else "deep-water"
        design = pedal_design(h, wavelength, args.amplitude, omega=omega, nu=nu, mode=mode, g=g)
        print(f"  designed orbit for amplitude {args.amplitude:g} m ({mode} shape): x_b = y_b = "
              f"{design.x_b.real:.6g}{design.x_b.imag:+.6g}i m (|x_b| = {abs(design.x_b):.6g} m, "
              f"diameter {design.diameter:.6g} m)")
    y = np.linspace(-h, 0.0, args.points)
    major, minor, angle = (np.asarray(a) for a in response.orbit_ellipse(y))
    u, v = np.abs(np.asarray(response.u(y))), np.abs(np.asarray(response.v(y)))
    print("  orbits through the depth (semi-axes; minor < 0: clockwise; angle of the major axis from +x,")
    print("  '-' where the orbit is a circle to 0.1 % and the angle is undefined):")
    print("      y/h   major (m)    minor (m)  angle (deg)    |u| (m/s)    |v| (m/s)")
    for yj, a, b, ang, uj, vj in zip(y / h, major, minor, np.degrees(angle), u, v):
        ang_text = "-" if a - abs(b) < 1e-3 * a else f"{ang:.2f}"
        print(f"  {yj:7.3f}  {a:10.4g}  {b:11.4g}  {ang_text:>11}  {uj:11.4g}  {vj:11.4g}")
    if args.plot is not None:
        from fsiwave.analysis.theory_plots import orbit_figure

        ref = airy_deep(k, abs(eta), g) if omega > 0 else None
        label = f"lambda/h={groups.lambda_bar:.3g}\ngain={response.gain:.3g}"
        orbit_figure([response], [label], args.plot, n_depths=min(args.points, 21), airy_references=[ref],
                     title=f"Theta_bar={groups.Theta_bar:.3g}, omega_bar={groups.omega_bar:.3g}")
        print(f"  orbit plot written to {args.plot}")
    return 0
