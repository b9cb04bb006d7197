"""Envelope analysis and kurtogram on synthetic bearing-fault signals of known content."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from rotorkit.plotting.signals import plot_envelope_spectrum, plot_kurtogram
from rotorkit.signals.envelope import envelope, envelope_spectrum, kurtogram

FS = 20000.0
DUR = 2.0
T = np.arange(int(FS * DUR)) / FS
# Impact rate: BPFO of the CWRU 6205-2RS drive-end bearing at 1797 rpm, 3.5848 x 29.95 Hz =
# 107.4 Hz (Smith & Randall, MSSP 64-65, 2015, 100-131, Table 2).
RATE = 107.4
F_RING, ZETA_RING = 3000.0, 0.02  # the resonance each impact excites (Hz, -)


def _fault_signal(noise=0.4, seed=0):
    """Impacts at RATE, each a decaying 3 kHz ringing, evaluated analytically at the sample
    times (no rounding of impact instants), plus a strong 1x shaft tone and Gaussian noise."""
    x = np.zeros_like(T)
    wd = 2 * np.pi * F_RING
    for k in range(int(DUR * RATE) + 1):
        tau = T - k / RATE
        on = (tau >= 0.0) & (tau < 0.02)
        x[on] += np.exp(-ZETA_RING * wd * tau[on]) * np.sin(wd * tau[on])
    x += 3.0 * np.sin(2 * np.pi * 29.95 * T)
    return x + noise * np.random.default_rng(seed).standard_normal(T.size)


def _peak_near(spec, f0, half_width):
    m = np.abs(spec.frequency_hz - f0) <= half_width
    i = np.argmax(spec.amplitude[m])
    return spec.frequency_hz[m][i], spec.amplitude[m][i]


def test_envelope_of_am_signal_recovers_modulation():
    # x = (1 + m cos(2 pi fm t)) cos(2 pi fc t): the envelope is 1 + m cos(2 pi fm t) exactly
    # (Randall 2011, Sec. 5.5.2), so the envelope spectrum reads m at fm.
    m_depth, fm, fc = 0.3, 50.0, 4000.0
    x = (1 + m_depth * np.cos(2 * np.pi * fm * T)) * np.cos(2 * np.pi * fc * T)
    env = envelope(x, FS, (3500.0, 4500.0))
    inner = slice(2000, -2000)
    np.testing.assert_allclose(env[inner], 1 + m_depth * np.cos(2 * np.pi * fm * T[inner]),
                               atol=2e-3)
    es = envelope_spectrum(x, FS, (3500.0, 4500.0))
    f, a = _peak_near(es, fm, 2.0)
    assert f == pytest.approx(fm) and a == pytest.approx(m_depth, rel=0.01)


def test_envelope_spectrum_shows_impact_rate_and_harmonics():
    x = _fault_signal()
    es = envelope_spectrum(x, FS, (2500.0, 3500.0))
    df = es.frequency_hz[1]
    floor = np.median(es.amplitude[(es.frequency_hz > 20) & (es.frequency_hz < 1000)])
    for h in (1, 2, 3):
        f, a = _peak_near(es, h * RATE, 3.0)
        assert abs(f - h * RATE) <= df  # within one bin (0.5 Hz)
        assert a > 10 * floor
    # the largest envelope line between 20 Hz and 1 kHz is the impact rate itself
    band = (es.frequency_hz > 20) & (es.frequency_hz < 1000)
    assert abs(es.frequency_hz[band][np.argmax(es.amplitude[band])] - RATE) <= df
    # the raw spectrum at RATE shows nothing comparable (the fault is only seen demodulated)
    raw = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    k = round(RATE * DUR)
    assert raw[k - 2 : k + 3].max() < 0.05 * raw.max()


def test_kurtogram_picks_band_of_the_ringing():
    kg = kurtogram(_fault_signal(), FS, max_level=6)
    lo, hi = kg.best_band_hz
    assert lo < F_RING < hi
    assert kg.best_kurtosis > 0.5  # Gaussian noise alone gives |K| < 0.25 (test below)
    # the levels follow Antoni's 1/3-binary tree: 0, 1, 1.6, 2, 2.6, ... (2007, Fig. 3)
    np.testing.assert_allclose(kg.levels[:5], [0, 1, np.log2(3), 2, 1 + np.log2(3)])
    assert [k.size for k in kg.kurtosis[:5]] == [1, 2, 3, 4, 6]
    df = kg.to_dataframe()
    assert df["kurtosis"].max() == pytest.approx(kg.best_kurtosis)


def test_kurtogram_of_gaussian_noise_is_near_zero():
    # spectral kurtosis of stationary Gaussian noise is 0 (Antoni & Randall 2006, Sec. 2);
    # its estimator's standard deviation ~ 2/sqrt(samples per band) (here <= 0.1 to level 4).
    x = np.random.default_rng(7).standard_normal(2**16)
    kg = kurtogram(x, FS, max_level=4)
    for k in kg.kurtosis:
        assert np.all(np.abs(k) < 0.25)


def test_envelope_spectrum_with_automatic_band():
    es = envelope_spectrum(_fault_signal(), FS, max_level=5)
    assert es.kurtogram is not None
    assert es.band_hz[0] < F_RING < es.band_hz[1]
    f, _ = _peak_near(es, RATE, 3.0)
    assert abs(f - RATE) <= es.frequency_hz[1]
    ax = plot_envelope_spectrum(es, marks={"BPFO": RATE}, unit="m/s^2")
    assert ax.get_xlabel() == "frequency [Hz]" and "m/s^2" in ax.get_ylabel()
    assert len(ax.lines) == 4  # spectrum + 3 harmonics of the mark
    ax = plot_kurtogram(es.kurtogram)
    assert ax.get_xlabel() == "frequency [Hz]"
    plt.close("all")


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: envelope(T, FS, (0.0, 100.0)), r"band_hz\[0\] = 0 Hz"),
        (lambda: envelope(T, FS, (100.0, 12000.0)), r"band_hz\[1\] = 12000 Hz"),
        (lambda: envelope(T, FS, (500.0, 100.0)), "f_low < f_high"),
        (lambda: envelope(T, FS, 100.0), "band_hz must be a pair"),
        (lambda: kurtogram(T[:1000], FS, max_level=8), "max_level = 8"),
        (lambda: envelope_spectrum(T, 0.0), "fs = 0 Hz"),
    ],
)
def test_bad_input_names_parameter(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_kurtosis_of_known_records():
    """Pearson's kurtosis: a sinusoid over whole periods 1.5 exactly, Gaussian noise 3, a constant
    record undefined."""
    from rotorkit.signals import kurtosis

    t = np.arange(4000) / 4000.0
    assert kurtosis(np.sin(2 * np.pi * 5 * t)) == pytest.approx(1.5, rel=1e-12)
    noise = np.random.default_rng(3).standard_normal(400_000)
    assert kurtosis(noise) == pytest.approx(3.0, abs=0.03)
    assert np.isnan(kurtosis(np.full(100, 2.0)))
