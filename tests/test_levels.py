"""Overall levels (rotorkit.signals.levels) against analytic values and an independent meter.

References: ISO 2954:2012 (RMS velocity, 10-1000 Hz, third-order Butterworth band limiting);
a sinusoid of acceleration amplitude A at f has velocity amplitude A / (2 pi f); white noise of
one-sided PSD G0 has the mean-square velocity integral of G0 |H|^2 / (2 pi f)^2; Pearson's
kurtosis is 3 for Gaussian noise and 1.5 for a sinusoid, the crest factor of a sinusoid sqrt 2.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate
import scipy.signal

from rotorkit.signals import levels
from rotorkit.signals.levels import (
    STANDARD_GRAVITY,
    acceleration_in_si,
    band_velocity_rms,
    overall_levels,
)

FS = 10_000.0
T = np.arange(int(10 * FS)) / FS


def butterworth_weight(f, f1=10.0, f2=1000.0):
    """|H_hp|^2 |H_lp|^2 of ISO 2954's third-order band limiting."""
    return 1.0 / ((1.0 + (f1 / f) ** 6) * (1.0 + (f / f2) ** 6))


@pytest.mark.parametrize("f0", [50.0, 100.0, 315.0, 600.0])
def test_a_sinusoid_inside_the_band_has_velocity_a_over_omega(f0):
    amplitude = 3.0                                           # m/s^2
    v = band_velocity_rms(amplitude * np.sin(2 * np.pi * f0 * T + 0.4), FS)
    exact = amplitude / (2 * np.pi * f0 * np.sqrt(2)) * np.sqrt(butterworth_weight(f0))
    assert v == pytest.approx(exact, rel=2e-3)


@pytest.mark.parametrize("f0, rel", [(1000.0, 2e-3), (2000.0, 2e-3), (10.0, 2e-2)])
def test_at_and_past_a_band_edge_the_butterworth_filters_attenuate(f0, rel):
    """-3 dB at f_2 = 1000 Hz and f_1 = 10 Hz, -18 dB an octave above f_2 (third order). At 10 Hz
    the Hann line spreads over +-2.5 Hz of a steep weighting: within 2 %."""
    v = band_velocity_rms(np.sin(2 * np.pi * f0 * T), FS)
    exact = 1.0 / (2 * np.pi * f0 * np.sqrt(2)) * np.sqrt(butterworth_weight(f0))
    assert v == pytest.approx(exact, rel=rel)
    assert butterworth_weight(1000.0) == pytest.approx(0.5, rel=1e-4)


def test_white_noise_matches_the_integral_of_its_psd():
    rng = np.random.default_rng(7)
    sigma = 2.0
    a = sigma * rng.standard_normal(2_000_000)
    g0 = sigma**2 / (FS / 2)                                  # one-sided PSD, (m/s^2)^2/Hz
    mean_square, _ = scipy.integrate.quad(
        lambda f: g0 * butterworth_weight(f) / (2 * np.pi * f) ** 2, 0.01, FS / 2, limit=400,
        points=[10.0, 1000.0])
    assert band_velocity_rms(a, FS) == pytest.approx(np.sqrt(mean_square), rel=0.01)


def test_a_time_domain_meter_reads_the_same_velocity():
    """An independent meter: filter the acceleration with scipy's third-order Butterworth high-
    and low-pass (ISO 2954), integrate in time, take the RMS after the filters have settled."""
    rng = np.random.default_rng(3)
    n = 400_000
    a = rng.standard_normal(n) + 5.0 * np.sin(2 * np.pi * 29.0 * np.arange(n) / FS)
    hp = scipy.signal.butter(3, 10.0, "highpass", fs=FS, output="sos")
    lp = scipy.signal.butter(3, 1000.0, "lowpass", fs=FS, output="sos")
    v = scipy.integrate.cumulative_trapezoid(scipy.signal.sosfilt(lp, scipy.signal.sosfilt(hp, a)),
                                             dx=1.0 / FS)[int(5 * FS):]
    assert band_velocity_rms(a, FS) == pytest.approx(np.std(v), rel=0.02)


def test_a_record_in_g_gives_the_same_levels_in_si():
    rng = np.random.default_rng(11)
    in_g = 0.05 * rng.standard_normal(50_000) + 0.2 * np.sin(2 * np.pi * 80.0 * T[:50_000])
    si = overall_levels(acceleration_in_si(in_g, "g"), FS)
    plain = overall_levels(in_g, FS)
    assert si.acceleration_rms == pytest.approx(STANDARD_GRAVITY * plain.acceleration_rms, rel=1e-12)
    assert si.velocity_rms == pytest.approx(STANDARD_GRAVITY * plain.velocity_rms, rel=1e-12)
    assert si.kurtosis == pytest.approx(plain.kurtosis, rel=1e-12)
    assert acceleration_in_si([1000.0], "mm/s^2")[0] == pytest.approx(1.0)


def test_statistics_of_a_sinusoid_noise_and_impacts():
    sine = overall_levels(np.sin(2 * np.pi * 100.0 * T), FS)
    assert sine.crest_factor == pytest.approx(np.sqrt(2), rel=1e-4)
    assert sine.kurtosis == pytest.approx(1.5, rel=1e-3)
    noise = overall_levels(np.random.default_rng(5).standard_normal(400_000), FS)
    assert noise.kurtosis == pytest.approx(3.0, abs=0.05)
    impacts = np.random.default_rng(5).standard_normal(T.size) * 0.1
    impacts[:: int(FS / 107)] += 5.0                          # an outer-race defect's impacts, 107 Hz
    hit = overall_levels(impacts, FS)
    assert hit.kurtosis > 10 * noise.kurtosis and hit.crest_factor > 1.5 * noise.crest_factor
    d = hit.to_dict()
    assert (d["velocity_band_low_hz"], d["velocity_band_high_hz"]) == (10.0, 1000.0)
    assert d["resolution_hz"] == pytest.approx(1.25)


def test_another_band_and_resolution():
    """The 2-1000 Hz band of slow machines: a 5 Hz line is inside it, outside ISO 2954's."""
    a = np.sin(2 * np.pi * 5.0 * T)
    slow = overall_levels(a, FS, velocity_band_hz=(2.0, 1000.0))
    exact = 1.0 / (2 * np.pi * 5.0 * np.sqrt(2)) * np.sqrt(butterworth_weight(5.0, 2.0))
    assert slow.velocity_rms == pytest.approx(exact, rel=0.02)
    assert slow.resolution_hz == pytest.approx(0.25)
    assert overall_levels(a, FS).velocity_rms < 0.15 * slow.velocity_rms


@pytest.mark.parametrize("call, match", [
    (lambda: band_velocity_rms(np.ones(5000) + T[:5000], FS, (10.0, 6000.0)),
     r"band_hz\[1\] = 6000 Hz is out of range"),
    (lambda: band_velocity_rms(T[:20000], FS, (500.0, 100.0)), r"f_low < f_high"),
    (lambda: overall_levels(np.sin(T[:3000]), FS), r"record is 0.3 s long, shorter than the 0.8 s .* "
                                                   r"resolution of 1.25 Hz \(f_low / 8\)"),
    (lambda: overall_levels(np.sin(T[:3000]), FS, resolution_hz=-1.0), r"resolution_hz = -1 Hz"),
    (lambda: overall_levels(np.full(20000, 0.3), FS), r"acceleration is flat"),
    (lambda: overall_levels(np.sin(T[:20000]), FS, velocity_band_hz=(0.0, 100.0)),
     r"velocity_band_hz\[0\] = 0 Hz"),
    (lambda: acceleration_in_si([1.0], "m/s/s"), r"unit = 'm/s/s' is not an acceleration unit.*'g'"),
])
def test_bad_input_is_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_the_module_names_its_band_and_units():
    assert levels.ISO_2954_BAND_HZ == (10.0, 1000.0)
    assert set(levels.ACCELERATION_UNITS) == {"m/s^2", "mm/s^2", "g"}


def test_an_integrated_spectrum_has_each_line_over_omega():
    """Velocity and displacement amplitudes of on-bin sinusoids: A / (2 pi f) and A / (2 pi f)^2;
    the mean has none."""
    from rotorkit.signals import amplitude_spectrum, integrate_spectrum

    a = 2.0 + 3.0 * np.sin(2 * np.pi * 30.0 * T) + 0.5 * np.sin(2 * np.pi * 400.0 * T)
    spec = amplitude_spectrum(a, FS)
    v, d = integrate_spectrum(spec), integrate_spectrum(spec, times=2)
    k30, k400 = int(30.0 * T.size / FS), int(400.0 * T.size / FS)
    assert v.amplitude[k30] == pytest.approx(3.0 / (2 * np.pi * 30.0), rel=1e-9)
    assert v.amplitude[k400] == pytest.approx(0.5 / (2 * np.pi * 400.0), rel=1e-9)
    assert d.amplitude[k30] == pytest.approx(3.0 / (2 * np.pi * 30.0) ** 2, rel=1e-9)
    assert v.amplitude[0] == d.amplitude[0] == 0.0
    assert (v.scaling, v.window) == (spec.scaling, spec.window)
    with pytest.raises(ValueError, match=r"times = 3 is not valid; valid values: 1 \(velocity\)"):
        integrate_spectrum(spec, times=3)
    with pytest.raises(ValueError, match=r"spectrum must be a Spectrum from amplitude_spectrum\(\)"):
        integrate_spectrum(a)
