"""Hard cases for the SPH tank: steep, breaking, resonant, very shallow and deep pedal waves, a steep
paddle wave, a 100-period pedal run, a body pitching in steep waves, and a box dropped onto the water.

Each case runs to its end or stops with the solver's diagnosis (``SimulationError``: NaN, a particle out
of the domain); either way the script records whether every particle stayed inside the solver box, the
fitted steady amplitude against the target and the linear theory, the relative drift of the fluid
volume Σm/ρ, the mean surface level, and the energy budget (fluid energy gained vs. work done by the
moving walls: the difference is what the scheme dissipated). Results go to
``experiments/results/stability.json`` (one entry per case, written as each case ends) and the Markdown
table ``experiments/results/stability.md`` that ``docs/stability.md`` quotes.

Usage: ``python experiments/stability.py [--reduced] [case ...]`` (default: all cases at full size;
``--reduced`` uses the tiny sizes of ``tests/test_hard_cases.py``).
"""

from __future__ import annotations

import json
import math
import pathlib
import sys
from fsiwave.studies.hard_cases import breaking_diameter, pedal_overrides, run_tank, slamming_drop

HERE = pathlib.Path(__file__).resolve().parent
RESULTS = HERE / "results"


def cases(reduced: bool):
    """(name, callable) of every hard case at full or reduced size."""
    s = 0.5 if reduced else 1.0  # resolution factor: reduced runs use twice the spacing
    per = 4.0 if reduced else 8.0
    shallow_depth, deep_depth = 0.05, 0.5
    body = ["body.mesh=\"" + str(HERE / "hulls_rao" / "box_030.stl") + "\"", "body.draft=0.08", "body.cog=[0.0, 0.05]",
            "body.x=0.5"]
    return [
        ("pedal steep H/λ=0.10", lambda: run_tank(
            "pedal steep H/λ=0.10", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per), "deep-water design, h/λ = 0.5")),
        ("pedal steep H/λ=0.10, 24 periods", lambda: run_tank(
            "pedal steep H/λ=0.10, 24 periods", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, 3 * per, fit=3.0),
            "as above, run three times longer: the deep-water response builds up over the viscous time 1/(2νk²)")),
        ("pedal breaking", lambda: run_tank(
            "pedal breaking", pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per, **{"wave.pedal_diameter": breaking_diameter(
                pedal_overrides(0.5, 1.0, 0.10, 0.025 / s, per))}),
            "prescribed circular orbit for which linear theory predicts H/λ = 0.18 > Miche 0.142")),
        ("pedal at resonance", lambda: run_tank(
            "pedal at resonance", pedal_overrides(0.1, 1.0, 0.02, 0.025, per, **{
                "wave.omega_bar": round(math.sqrt(math.tanh(2 * math.pi * 0.1)), 9), "wave.mode": '"free-wave"'}),
            "ω² = gk tanh kh, free-wave orbit design, h/λ = 0.1")),
        ("pedal very shallow h/λ=0.025", lambda: run_tank(
            "pedal very shallow h/λ=0.025", pedal_overrides(shallow_depth, 2.0, 0.005, 0.0125, 3.0 if reduced else per,
                                                           ramp=1.0 if reduced else 2.0, fit=1.0 if reduced else 2.0),
            "h = 0.05 m, λ = 2 m, a/h = 0.1")),
        ("pedal deep h/λ=0.5", lambda: run_tank(
            "pedal deep h/λ=0.5", pedal_overrides(deep_depth, 1.0, 0.02, 0.025 / s, per), "H/λ = 0.02")),
        ("pedal 100 periods", lambda: run_tank(
            "pedal 100 periods", pedal_overrides(0.1, 1.0, 0.01, 0.025, 20.0 if reduced else 100.0, ramp=2.0,
                                                 fit=3.0), "coarse: h/dx = 4, λ/dx = 40")),
        ("paddle steep H/λ=0.10", lambda: run_tank(
            "paddle steep H/λ=0.10", ["tank.kind=\"paddle\"", "tank.depth=0.5", "tank.length=3.0",
                                      "wave.wavelength=1.0", "wave.amplitude=0.05", "wave.ramp_periods=2.0",
                                      f"sph.dx={0.05 / s:g}" if reduced else "sph.dx=0.025", "sph.threads=1",
                                      f"run.periods={per}", "output.fit_periods=2.0",
                                      "output.probes_x=[0.75, 1.0, 1.25]", "paddle.type=\"piston\""],
            "piston, damping beach one wavelength long, h/λ = 0.5")),
        ("body in steep waves", lambda: run_tank(
            "body in steep waves", pedal_overrides(0.3, 1.0, 0.08, 0.02 if not reduced else 0.025, per, **{
                "tank.length": 2.0, "output.probes_x": "[0.25, 1.25, 1.75]"}) + body,
            "box 0.3 m x draft 0.08 m, heave + pitch, h = 0.3 m, λ = 1 m, H/λ = 0.08")),
        ("slamming drop", lambda: slamming_drop(dx=0.04 if reduced else 0.02, t_end=0.6 if reduced else 1.0)),
    ]


def table(results) -> str:
    """The Markdown table of ``docs/stability.md``."""
    lines = ["| case | particles | ran to (s) | status | in domain | amplitude / target (theory) | volume drift | "
             "mean level end (mm) | energy: gained / wall work | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        status = r["status"] if r["status"] == "complete" else "stopped: " + r["status"].split(":", 1)[1][:90]
        amp = ""
        if "amplitude" in r:
            amp = (f"{r['amplitude'] * 1e3:.2f} / {r['target_amplitude'] * 1e3:.2f} "
                   f"({r['theory_amplitude'] * 1e3:.2f}) mm")
        elif "peak_force_over_weight" in r:
            amp = (f"peak Fy/mg {r['peak_force_over_weight']:.2f}, max sink {r['max_submergence_over_draft']:.2f} "
                   f"draft, end heave {r['heave_end_over_draft']:+.3f} draft")
        if "body_pitch_max_deg" in r:
            amp += f"; pitch max {r['body_pitch_max_deg']:.1f}°, heave range {r['body_heave_range'] * 1e3:.1f} mm"
        energy = ""
        if "wall_work" in r:
            energy = f"{r['energy_gained']:.3g} / {r['wall_work']:.3g} J/m"
        level = f"{r['mean_level_end'] * 1e3:+.2f}" if "mean_level_end" in r else ""
        inside = "yes" if r.get("max_outside_domain", 0) == 0 else f"no ({r['max_outside_domain']})"
        lines.append(f"| {r['case']} | {r['particles']} | {r['t_end']:.2f} / {r['t_target']:.2f} | {status} | "
                     f"{inside} | {amp} | {r.get('volume_drift', math.nan):.2e} | {level} | {energy} | {r['wall_s']} |")
    return "\n".join(lines) + "\n"


def main(argv):
    """Run the named cases (all by default); ``--part=NAME`` keeps their results in a file of their own
    (``stability_NAME.json``) so that groups of cases can run side by side; the table merges all parts."""
    reduced = "--reduced" in argv
    part = next((a.split("=", 1)[1] for a in argv if a.startswith("--part=")), "")
    wanted = [a for a in argv if not a.startswith("--")]
    RESULTS.mkdir(exist_ok=True)
    stem = "stability_reduced" if reduced else "stability"
    path = RESULTS / (f"{stem}_{part}.json" if part else f"{stem}.json")
    done = json.loads(path.read_text()) if path.exists() else []
    for name, fn in cases(reduced):
        if wanted and not any(w in name for w in wanted):
            continue
        print(f"--- {name}", flush=True)
        r = fn()
        done = [d for d in done if d["case"] != name] + [r]
        path.write_text(json.dumps(done, indent=1))
        print({k: v for k, v in r.items() if k != "energy_history"}, flush=True)
    merged = {}
    for file in sorted(RESULTS.glob(f"{stem}*.json")):
        if reduced or "reduced" not in file.name:
            for d in json.loads(file.read_text()):
                merged[d["case"]] = d
    order = [n for n, _ in cases(reduced)]
    results = sorted(merged.values(), key=lambda d: order.index(d["case"]) if d["case"] in order else 99)
    (RESULTS / f"{stem}.md").write_text(table(results))
    print(table(results))


if __name__ == "__main__":
    main(sys.argv[1:])
