"""Forced heave (or pitch) of a 2D box (prescribed motion): the SPH radiation force against bem2d.

Box 0.32 m x 0.2 m, draft 0.1 m, heaving ξ = A sin(ωt) (A = 5 mm, ramp 1 period) in a periodic tank 3.0 m
long and 0.4 m deep, dx = 0.02 m, at the library's numerical defaults (a no-slip bed, a free-slip hull);
the study itself is :func:`fsiwave.studies.radiation.forced_radiation` (added mass and damping against
bem2d, the damping the radiated wave carries, the vorticity at the bilges).
Writes experiments/results/body_radiation*.json.
Usage: python experiments/body_radiation.py [omega [alpha]] [--dx DX] [--h-factor H] [--slip no-slip|free-slip]
[--periods N] [--tank-length L] [--rao-box] [--pitch THETA] [--bilge-radius R] [--shifting A] [--delta D]:
``--slip`` sets the bed and the hull alike; N periods (default 3; names get ``_T<N>``), tank L m (default 3,
``_L<L>``); ``--rao-box`` forces the box of the RAO sweep instead (0.3 m x 0.16 m, draft 0.08 m, G 0.05 m
above the keel, water 0.3 m deep; ``_raobox_w<omega>``); ``--pitch THETA`` forces pitch about G, amplitude
THETA rad (``_pitch<THETA>``); ``--bilge-radius R`` rounds the two bilges (``_r<R>``), the reference being
the same rounded section; ``--shifting``, ``--delta`` set those SPHParams fields (``_shift<A>``, ``_delta<D>``).
"""

import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cli_options import float_option, options, slip_option  # noqa: E402

from fsiwave.studies.radiation import forced_radiation  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "results" / "body_radiation.json"
SECTION = {"beam": 0.32, "height": 0.2, "draft": 0.1, "depth": 0.4, "cog_above_keel": None, "bilge_radius": 0.0}
RAO_BOX = {"beam": 0.3, "height": 0.16, "draft": 0.08, "depth": 0.3, "cog_above_keel": 0.05}


def main(omega=6.7, alpha=None, periods=3.0, dx=0.02, h_factor=None, slip=None, out=OUT, pitch=None,
         length=3.0, shifting=None, delta=None, section=None):
    """Force the section (``SECTION`` updated by ``section``) in heave, or in pitch of amplitude ``pitch`` (rad),
    at ``omega`` (rad/s); ``slip`` sets the bed's and the hull's wall condition alike (None: the library's, a
    no-slip bed and a free-slip hull), the other numerical keywords None keep the library's defaults. Writes
    and returns the result of :func:`fsiwave.studies.radiation.forced_radiation`."""
    mode = "heave" if pitch is None else "pitch"
    walls = {} if slip is None else {"slip": slip, "body_slip": slip}
    result = forced_radiation(omega, mode=mode, amplitude=pitch, periods=periods, length=length, dx=dx,
                              alpha=alpha, h_factor=h_factor, shifting=shifting, delta=delta, **walls,
                              **{**SECTION, **(section or {})})
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    tag = "33" if pitch is None else "55"
    sph_a, bem_a, sph_b, bem_b = (result[f"{k}{tag}"] for k in ("sph_A", "bem_A", "sph_B", "bem_B"))
    vort = result["bilge_vorticity_rms"]
    print(f"omega {omega}: A{tag} SPH {sph_a:.4g} vs bem2d {bem_a:.4g} ({100 * (sph_a / bem_a - 1):+.1f} %); "
          f"B{tag} SPH {sph_b:.4g} vs bem2d {bem_b:.4g} ({100 * (sph_b / bem_b - 1):+.1f} %); "
          f"in-phase fit {result['fit_sin']:.4g} vs {result['expected_sin']:.4g}; radiated-wave B{tag} "
          f"{result[f'wave_B{tag}']:.4g} ({100 * (result[f'wave_B{tag}'] / bem_b - 1):+.1f} %); vorticity rms at the "
          f"bilges {vort[0]:.3g} / {vort[1]:.3g} 1/s, away {result['background_vorticity_rms']:.3g} 1/s; "
          f"{result['particles']} particles, {result['steps']} steps, {result['wall_seconds']:.0f} s")
    return result


if __name__ == "__main__":
    (dx, h_factor, suffix), argv = options(sys.argv[1:])
    slip, slip_suffix, argv = slip_option(argv)
    slip = slip if slip_suffix else None
    suffix += slip_suffix
    pitch_amplitude, pitch_suffix, argv = float_option(argv, "--pitch", "pitch", None)
    periods, periods_suffix, argv = float_option(argv, "--periods", "T", 3.0)
    length, length_suffix, argv = float_option(argv, "--tank-length", "L", 3.0)
    bilge, bilge_suffix, argv = float_option(argv, "--bilge-radius", "r", 0.0)
    shifting, shifting_suffix, argv = float_option(argv, "--shifting", "shift", None)
    delta, delta_suffix, argv = float_option(argv, "--delta", "delta", None)
    section = {"bilge_radius": bilge}
    if "--rao-box" in argv:
        argv.remove("--rao-box")
        section.update(RAO_BOX)
        suffix += f"_raobox_w{float(argv[0]) if argv else 6.7:g}"
    suffix += pitch_suffix + periods_suffix + length_suffix + bilge_suffix + shifting_suffix + delta_suffix
    values = [float(a) for a in argv[:2]]
    if suffix and len(values) > 1:
        suffix = f"_a{values[1]:g}" + suffix
    main(*values, dx=dx, h_factor=h_factor, slip=slip, out=OUT.with_name(f"body_radiation{suffix}.json"),
         pitch=pitch_amplitude, periods=periods, length=length, shifting=shifting, delta=delta, section=section)
