"""``fsiwave theory``: defaults print a useful summary, options are validated by name, --plot writes a PNG."""

import math

import numpy as np
import pytest

from fsiwave.cli import main
from fsiwave.theory import pedal_dimensional, pedal_response


def test_plain_theory_prints_gain_phase_and_orbit_table(capsys):
    assert main(["theory"]) == 0
    out = capsys.readouterr().out
    assert "gain" in out and "phase" in out and "major (m)" in out
    # default: h = 1 m, lambda = 3 m, omega_bar = 1, water viscosity -> nearly the inviscid e^{kh}
    gain = float(out.split("gain |eta|/max(|x_b|,|y_b|) = ")[1].split()[0])
    assert gain == pytest.approx(math.exp(2 * math.pi / 3), rel=1e-4)
    assert len([line for line in out.splitlines() if line.strip().startswith(("-", "0.000"))]) >= 11


def test_theory_with_Theta_bar_amplitude_and_plot(tmp_path, capsys):
    png = tmp_path / "orbits.png"
    code = main(["theory", "--depth", "2", "--wavelength", "8", "--Theta-bar", "0.1", "--amplitude", "0.05",
                 "--plot", str(png)])
    assert code == 0
    out = capsys.readouterr().out
    assert "designed orbit" in out
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    wavelength, omega, nu = pedal_dimensional(2.0, 4.0, 1.0, 0.1)
    expected = pedal_response(2.0, wavelength, omega, nu, 2 / 24, 2 / 24).gain
    gain = float(out.split("gain |eta|/max(|x_b|,|y_b|) = ")[1].split()[0])
    assert gain == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("argv, option", [
    (["--depth", "-1"], "--depth"), (["--wavelength", "0"], "--wavelength"), (["--nu=-1e-6"], "--nu"),
    (["--omega-bar", "nan"], "--omega-bar"), (["--amplitude", "-0.1"], "--amplitude"),
    (["--points", "1"], "--points"), (["--plot", "orbits.pdf"], "--plot"),
    (["--free-wave", "--nu", "0"], "--nu"), (["--x-b", "0", "--y-b", "0"], "--x-b"),
])
def test_bad_options_exit_2_naming_the_option(argv, option, capsys):
    assert main(["theory", *argv]) == 2
    assert option in capsys.readouterr().err


def test_free_wave_option_is_resonant_but_finite(capsys):
    assert main(["theory", "--free-wave", "--nu", "1e-3", "--points", "3"]) == 0
    out = capsys.readouterr().out
    gain = float(out.split("gain |eta|/max(|x_b|,|y_b|) = ")[1].split()[0])
    assert np.isfinite(gain) and gain > 10
