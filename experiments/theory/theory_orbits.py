"""The paper's Fig. 7 (orbit shapes through the depth) and Fig. 6(g-i) (velocity profiles) from the linear
viscous pedal theory, and its qualitative claims as numbers (theory only, no SPH).

Fig. 7: ω̄ = 1, x_b = y_b = h/24, Θ̄ = 2ν/√(g h³) in {1e-2, 1e-1, 1}, λ/h = 2..10: one row per (Θ̄, λ/h)
with the gain |η|/|y_b|, the phase and the orbit ellipses at 21 depths (``table = "fig7"``). Fig. 6(g-i):
θ̄ = 2νk²/ω = 0.1, λ/h = 10, pedalling diameter 0.01 h (x_b = y_b = h/200), ω̄ = 1: the through-depth
profiles of |u| and |v| against Airy deep water (``fig6``). The claims (``claims``): hourglass, large gain,
Aryballos, tornado, cup, λ/h = 9 and the velocity maximum below the surface. Draws ``theory_fig7.png``
(every Θ̄ and λ/h) and ``theory_fig6_profiles.png``. Rows are stamped with the TOML text of their parameters.

Smoke: λ/h = 2 and 10 only in the Fig. 7 table and figure.
"""

from __future__ import annotations

import numpy as np

from fsiwave.constants import GRAVITY as G
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml
from fsiwave.theory import airy_deep, pedal_dimensional, pedal_response

H = 1.0
THETAS = (1e-2, 1e-1, 1.0)
LAMBDAS = tuple(float(n) for n in range(2, 11))
ORBIT = H / 24.0
Y = np.linspace(-H, 0.0, 401)


def fig7_response(theta_big: float, lambda_bar: float):
    """The pedal response of Fig. 7 at Θ̄ = ``theta_big`` and λ/h = ``lambda_bar`` (h = 1 m)."""
    wavelength, omega, nu = pedal_dimensional(H, lambda_bar, 1.0, theta_big, G)
    return pedal_response(H, wavelength, omega, nu, ORBIT, ORBIT, G)


def _fig7_config(theta_big, lambda_bar, **extra) -> str:
    return tables_toml(theory={"figure": "7", "h": H, "omega_bar": 1.0, "x_b": ORBIT, "y_b": ORBIT,
                                   "Theta_bar": theta_big, "lambda_bar": lambda_bar, "g": G, **extra})


def fig6_response():
    """The pedal response of Fig. 6(g-i) (θ̄ = 0.1, λ/h = 10, diameter 0.01 h) and its Airy deep-water wave."""
    wavelength = 10.0 * H
    k = 2 * np.pi / wavelength
    omega = np.sqrt(G * k)
    r = pedal_response(H, wavelength, omega, 0.1 * omega / (2 * k * k), 0.005 * H, 0.005 * H, G)
    return r, airy_deep(k, abs(r.eta), G)


FIG6_CONFIG = tables_toml(theory={"figure": "6", "h": H, "omega_bar": 1.0, "theta_bar": 0.1, "lambda_bar": 10.0,
                                      "x_b": 0.005 * H, "y_b": 0.005 * H, "g": G})


def slope_sign_changes(y, angle) -> list[float]:
    """Depths (m) where the principal axis passes through the vertical: its angle (rad) jumps between about
    +90° and -90°."""
    return [0.5 * (y[j] + y[j + 1]) for j in range(len(y) - 1) if abs(angle[j + 1] - angle[j]) > np.pi / 2]


def fig7_rows(lambdas):
    """The stamped Fig. 7 rows at every Θ̄ and each λ/h of ``lambdas``."""
    for theta_big in THETAS:
        for lam in lambdas:
            r = fig7_response(theta_big, lam)
            major, minor, angle = (np.asarray(a)[::20] for a in r.orbit_ellipse(Y))
            yield runner.stamp({
                "table": "fig7", "Theta_bar": theta_big, "lambda_bar": lam, "theta_bar": 2 * r.nu * r.k ** 2 / r.omega,
                "gain": float(r.gain), "phase_deg": float(np.degrees(r.phase)),
                "eta_over_deep_target": float(abs(r.eta) / (ORBIT * np.exp(r.k * H))),
                "inviscid_gain": float(np.exp(r.k * H)), "y_over_h": (Y[::20] / H).round(4).tolist(),
                "major_over_h": (major / H).tolist(), "minor_over_h": (minor / H).tolist(),
                "angle_deg": np.degrees(angle).tolist()}, _fig7_config(theta_big, lam))


def fig6_row() -> dict:
    """The stamped Fig. 6 row: |u| and |v| through the depth over their surface values, and Airy's."""
    r6, airy6 = fig6_response()
    u, v = np.abs(np.asarray(r6.u(Y))), np.abs(np.asarray(r6.v(Y)))
    ua, va = np.abs(np.asarray(airy6.u(Y))), np.abs(np.asarray(airy6.v(Y)))
    j = int(np.argmax(u))
    return runner.stamp({
        "table": "fig6", "gain": float(r6.gain), "u_max_y_over_h": float(Y[j] / H), "u_max_over_surface": float(u[j] / u[-1]),
        "v_max_y_over_h": float(Y[int(np.argmax(v))] / H), "y_over_h": (Y[::20] / H).round(4).tolist(),
        "u_over_u0": (u / u[-1])[::20].tolist(), "v_over_v0": (v / v[-1])[::20].tolist(),
        "airy_u_over_u0": (ua / ua[-1])[::20].tolist(), "airy_v_over_v0": (va / va[-1])[::20].tolist()}, FIG6_CONFIG)


def claim_rows():
    """The stamped rows of the paper's qualitative claims, one each."""
    def claim(name, theta_big, lam, **numbers):
        return runner.stamp({"table": "claims", "claim": name, "Theta_bar": theta_big, "lambda_bar": lam, **numbers},
                            _fig7_config(theta_big, lam))

    r = fig7_response(1e-2, 2.0)
    major = np.asarray(r.orbit_ellipse(Y)[0])
    j = int(np.argmin(major))
    yield claim("hourglass", 1e-2, 2.0, bed_major_over_orbit=float(major[0] / ORBIT),
                min_major_over_orbit=float(major[j] / ORBIT), min_at_y_over_h=float(Y[j] / H),
                surface_major_over_orbit=float(major[-1] / ORBIT), gain=float(r.gain))
    yield claim("large gain", 1e-2, 3.0, gain=float(fig7_response(1e-2, 3.0).gain), gain_at_lambda_2=float(r.gain))
    r = fig7_response(1e-1, 2.0)
    major = np.asarray(r.orbit_ellipse(Y)[0])
    j = int(np.argmax(major))
    yield claim("Aryballos", 1e-1, 2.0, widest_major_over_orbit=float(major[j] / ORBIT), widest_at_y_over_h=float(Y[j] / H),
                surface_major_over_orbit=float(major[-1] / ORBIT), gain=float(r.gain))
    for theta_big, lam, name in ((1e-1, 4.0, "tornado"), (1.0, 2.0, "cup")):
        r = fig7_response(theta_big, lam)
        angle = np.asarray(r.orbit_ellipse(Y)[2])
        inner = slice(4, None)  # leave out the circle at the bed, whose angle is undefined
        crossings = slope_sign_changes(Y[inner], angle[inner])
        steep = Y[inner][int(np.argmax(np.abs(np.tan(angle[inner]))))]
        yield claim(name, theta_big, lam, axis_vertical_at_y_over_h=[round(float(c), 3) for c in crossings],
                    steepest_at_y_over_h=float(steep), gain=float(r.gain))
    r = fig7_response(1.0, 9.0)
    yield claim("deep-water-like", 1.0, 9.0, gain=float(r.gain),
                eta_over_deep_target=float(abs(r.eta) / (ORBIT * np.exp(r.k * H))))


def plot_fig7(rows, path) -> None:
    """Orbit panels of every Θ̄ (one line each) and λ/h of the Fig. 7 ``rows``, written to ``path``."""
    from matplotlib.figure import Figure

    from fsiwave.analysis.theory_plots import draw_orbits

    lambdas = sorted({r["lambda_bar"] for r in rows})
    fig = Figure(figsize=(1.3 * len(lambdas) + 0.8, 3.6 * len(THETAS)))
    axes = fig.subplots(len(THETAS), len(lambdas), sharey=True, squeeze=False)
    for i, theta_big in enumerate(THETAS):
        for j, lam in enumerate(lambdas):
            r = fig7_response(theta_big, lam)
            draw_orbits(axes[i, j], r, n_depths=11, label=f"Θ̄={theta_big:g}, λ/h={lam:g}\ngain={r.gain:.2f}",
                        airy_reference=airy_deep(r.k, abs(r.eta), G))
        axes[i, 0].set_ylabel("y / h")
    stamp = rows[0]["provenance"]
    fig.suptitle("Fig. 7 kind: orbits, ω̄ = 1, x̄_b = ȳ_b = 1/24 (dashed: Airy deep water, same surface amplitude); "
                 f"fsiwave {stamp['version']}, commit {stamp['commit'][:12]}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def run(args):
    """Every table above (smoke: λ/h = 2 and 10 in Fig. 7); draws the two figures in ``--out``."""
    from fsiwave.analysis.theory_plots import velocity_profile_figure

    suffix = "_smoke" if args.smoke else ""
    rows = list(fig7_rows((2.0, 10.0) if args.smoke else LAMBDAS))
    yield from rows
    plot_fig7(rows, args.out / f"theory_fig7{suffix}.png")
    row6 = fig6_row()
    yield row6
    r6, airy6 = fig6_response()
    velocity_profile_figure(r6, args.out / f"theory_fig6_profiles{suffix}.png", airy_reference=airy6,
                            title=f"Fig. 6(i) kind: θ̄ = 0.1, λ/h = 10, pedalling diameter 0.01 h; fsiwave "
                                  f"{row6['provenance']['version']}, commit {row6['provenance']['commit'][:12]}")
    yield from claim_rows()
