"""Reproduce the paper's Fig. 7 (orbit shapes through the depth) and Fig. 6(g-i) (velocity profiles) from the
linear viscous pedal theory, and check its qualitative claims with numbers.

Fig. 7: omega_bar = 1, x_b = y_b = h/24, Theta_bar = 2 nu / sqrt(g h^3) in {1e-2, 1e-1, 1}, lambda/h = 2..10.
Fig. 6(g-i): theta_bar = 2 nu k^2 / omega = 0.1, lambda/h = 10, pedalling diameter 0.01 h (x_b = y_b = h/200),
omega_bar = 1.

Writes PNG and CSV files into experiments/results/ and prints the gain table and the claim checks.
Run: python experiments/theory_orbits.py
"""

from __future__ import annotations

import csv
import pathlib
import time

import numpy as np

from fsiwave.analysis.theory_plots import orbit_figure, velocity_profile_figure
from fsiwave.constants import GRAVITY as G
from fsiwave.theory import airy_deep, pedal_dimensional, pedal_response

H = 1.0
THETAS = (1e-2, 1e-1, 1.0)
LAMBDAS = tuple(float(n) for n in range(2, 11))
ORBIT = H / 24.0
RESULTS = pathlib.Path(__file__).resolve().parent / "results"


def fig7_response(theta_big, lambda_bar):
    wavelength, omega, nu = pedal_dimensional(H, lambda_bar, 1.0, theta_big, G)
    return pedal_response(H, wavelength, omega, nu, ORBIT, ORBIT, G)


def slope_sign_changes(y, angle):
    """Depths where the principal axis passes through the vertical, i.e. its slope tan(angle) changes sign
    through infinity (angle jumps between about +90 and -90 degrees)."""
    crossings = []
    for j in range(len(y) - 1):
        if abs(angle[j + 1] - angle[j]) > np.pi / 2:  # wrapped through +-90 deg
            crossings.append(0.5 * (y[j] + y[j + 1]))
    return crossings


def main():
    RESULTS.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    y = np.linspace(-H, 0.0, 401)
    gains, orbit_rows = [], []
    for theta_big in THETAS:
        responses, labels, refs = [], [], []
        for lam in LAMBDAS:
            r = fig7_response(theta_big, lam)
            responses.append(r)
            labels.append(f"λ/h={lam:g}\ngain={r.gain:.2f}")
            refs.append(airy_deep(r.k, abs(r.eta), G))
            major, minor, angle = (np.asarray(a) for a in r.orbit_ellipse(y))
            kh = r.k * H
            gains.append(dict(Theta_bar=theta_big, lambda_bar=lam, theta_bar=2 * r.nu * r.k**2 / r.omega,
                              gain=r.gain, phase_deg=np.degrees(r.phase),
                              eta_over_deep_target=abs(r.eta) / (ORBIT * np.exp(kh)),
                              inviscid_gain=np.exp(kh)))
            for yj, a, b, ang in zip(y[::20], major[::20], minor[::20], angle[::20]):
                orbit_rows.append(dict(Theta_bar=theta_big, lambda_bar=lam, y_over_h=yj / H, major_over_h=a / H,
                                       minor_over_h=b / H, angle_deg=np.degrees(ang)))
        path = RESULTS / f"theory_fig7_Theta_{theta_big:.0e}.png"
        orbit_figure(responses, labels, path, n_depths=11, airy_references=refs,
                     title=f"Fig. 7 kind: orbits, Θ̄ = {theta_big:g}, ω̄ = 1, x̄_b = ȳ_b = 1/24 "
                           "(dashed: Airy deep water with the same surface amplitude)")
        print(f"wrote {path}")
    _write_csv(RESULTS / "theory_fig7_gains.csv", gains)
    _write_csv(RESULTS / "theory_fig7_orbits.csv", orbit_rows)

    print("\ngain |eta|/|y_b| (omega_bar = 1, x_b = y_b = h/24); inviscid gain = e^{kh}")
    print("lambda/h " + "".join(f"  Theta={t:<8g}" for t in THETAS) + "   inviscid")
    for lam in LAMBDAS:
        row = [g for g in gains if g["lambda_bar"] == lam]
        print(f"{lam:8g} " + "".join(f"  {g['gain']:<14.4f}" for g in row) + f"   {row[0]['inviscid_gain']:.4f}")

    # --- Fig. 6(g-i): theta_bar = 0.1, lambda/h = 10, diameter 0.01 h -------------------------------------------
    lam = 10.0
    wavelength = lam * H
    k = 2 * np.pi / wavelength
    omega = np.sqrt(G * k)
    nu = 0.1 * omega / (2 * k * k)
    r6 = pedal_response(H, wavelength, omega, nu, 0.005 * H, 0.005 * H, G)
    airy6 = airy_deep(k, abs(r6.eta), G)
    velocity_profile_figure(r6, RESULTS / "theory_fig6_profiles.png", airy_reference=airy6,
                            title="Fig. 6(i) kind: θ̄ = 0.1, λ/h = 10, pedalling diameter 0.01 h")
    u6, v6 = np.abs(np.asarray(r6.u(y))), np.abs(np.asarray(r6.v(y)))
    ua, va = np.abs(np.asarray(airy6.u(y))), np.abs(np.asarray(airy6.v(y)))
    _write_csv(RESULTS / "theory_fig6_profiles.csv",
               [dict(y_over_h=yj, u_over_u0=a / u6[-1], v_over_v0=b / v6[-1], airy_u_over_u0=c / ua[-1],
                     airy_v_over_v0=d / va[-1]) for yj, a, b, c, d in zip(y, u6, v6, ua, va)])
    orbit_figure([r6], ["λ/h=10\nθ̄=0.1"], RESULTS / "theory_fig6_orbits.png", n_depths=11, airy_references=[airy6])

    # --- the paper's qualitative claims, as numbers -------------------------------------------------------------
    print("\nclaims:")
    r = fig7_response(1e-2, 2.0)
    major = np.asarray(r.orbit_ellipse(y)[0])
    j = int(np.argmin(major))
    print(f"  hourglass, lambda/h=2, Theta=1e-2: orbit major axis {major[0] / ORBIT:.2f} (bed), "
          f"min {major[j] / ORBIT:.2f} at y/h={y[j]:.2f}, {major[-1] / ORBIT:.2f} (surface) [x h/24]; "
          f"gain {r.gain:.3f}")
    r = fig7_response(1e-2, 3.0)
    print(f"  large gain, lambda/h=3, Theta=1e-2: gain {r.gain:.3f} (lambda/h=2: "
          f"{fig7_response(1e-2, 2.0).gain:.3f})")
    r = fig7_response(1e-1, 2.0)
    major = np.asarray(r.orbit_ellipse(y)[0])
    j = int(np.argmax(major))
    print(f"  Aryballos, lambda/h=2, Theta=0.1: widest orbit {major[j] / ORBIT:.2f} at y/h={y[j]:.2f}, "
          f"surface {major[-1] / ORBIT:.2f} [x h/24]; gain {r.gain:.3f}")
    for theta_big, lam, name in ((1e-1, 4.0, "tornado"), (1.0, 2.0, "cup")):
        r = fig7_response(theta_big, lam)
        _, _, angle = (np.asarray(a) for a in r.orbit_ellipse(y))
        inner = slice(4, None)  # leave out the circle at the bed, whose angle is undefined
        crossings = slope_sign_changes(y[inner], angle[inner])
        steep = y[inner][int(np.argmax(np.abs(np.tan(angle[inner]))))]
        print(f"  {name}, lambda/h={lam:g}, Theta={theta_big:g}: principal axis vertical (slope sign change) at "
              f"y/h = {[round(float(c), 3) for c in crossings]}; steepest at y/h={steep:.2f}; gain {r.gain:.3f}")
    r = fig7_response(1.0, 9.0)
    print(f"  lambda/h=9, Theta=1: gain |eta|/|y_b| = {r.gain:.3f}; |eta| / (y_b e^(kh)) = "
          f"{abs(r.eta) / (ORBIT * np.exp(r.k * H)):.3f}")
    j = int(np.argmax(u6))
    print(f"  Fig. 6: |u| maximum at y/h = {y[j]:.3f}, {u6[j] / u6[-1]:.4f} x its surface value; "
          f"|v| maximum at y/h = {y[int(np.argmax(v6))]:.3f}; gain {r6.gain:.3f}")
    print(f"\ndone in {time.perf_counter() - start:.2f} s")


def _write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        for row in rows:
            writer.writerow({key: (f"{val:.10g}" if isinstance(val, float) else val) for key, val in row.items()})
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
