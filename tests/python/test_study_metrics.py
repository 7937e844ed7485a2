"""gallop_study.metrics on signals whose amplitude, growth and onset are known in closed form."""
import math

import numpy as np
import pytest

from gallop_study.metrics import MetricSettings, extract, parse_metric, tail_start

DT = 0.01
T = np.arange(0, 60 + DT / 2, DT)       # 1 Hz signals: samples land on every crest and trough
SETTINGS = MetricSettings(extract=("amplitude(y)", "peak(y)", "rms(y)", "mean(y)"), tail=0.25,
                          window=2.0, gallop_amplitude=0.01, sustain=0.9, onset_fraction=0.5)


def test_limit_cycle_amplitude_mean_peak_and_rms():
    y = 0.2 + 0.03 * np.sin(2 * math.pi * T)
    m = extract(T, {"y": y}, SETTINGS)
    assert m["amplitude_y"] == pytest.approx(0.03, rel=1e-12)
    assert m["peak_y"] == pytest.approx(0.23, rel=1e-12)
    # the tail holds 15 periods plus one sample: the RMS of a sine about its mean, to O(1/n)
    assert m["rms_y"] == pytest.approx(0.03 / math.sqrt(2), rel=2e-3)
    assert m["mean_y"] == pytest.approx(0.2, abs=1e-5)
    assert m["tail_ratio_y"] == pytest.approx(1.0, rel=1e-12)
    assert m["galloping"] is True
    # constant from the start: the envelope never drops below half of it
    assert m["onset_time"] == pytest.approx(SETTINGS.window)


@pytest.mark.parametrize("t0", [15.0, 30.0])
def test_onset_of_a_growing_oscillation_is_where_its_envelope_reaches_half_the_limit(t0):
    """a(t) = A / (1 + exp(-(t - t0)/tau)) reaches A/2 at t0; the trailing-window envelope of a
    growing oscillation is the amplitude at the window's last crest (within a quarter period)."""
    a = 0.05 / (1 + np.exp(-(T - t0) / 2.0))
    m = extract(T, {"y": a * np.sin(2 * math.pi * T)}, SETTINGS)
    assert m["galloping"] is True
    assert m["amplitude_y"] == pytest.approx(0.05, rel=1e-3)
    assert abs(m["onset_time"] - t0) <= 0.26


def test_a_decaying_oscillation_does_not_gallop_and_its_tail_ratio_is_the_decay():
    sigma = 0.02                                   # 1/s: e^(-sigma t) envelope
    y = 0.05 * np.exp(-sigma * T) * np.cos(2 * math.pi * T)
    m = extract(T, {"y": y}, SETTINGS)
    start = tail_start(len(T), SETTINGS.tail)
    # envelope at the end (its window starts at T[-1] - 2 s) over the one at the tail's start
    assert m["tail_ratio_y"] == pytest.approx(math.exp(-sigma * (T[-1] - 2.0 - T[start])),
                                              rel=1e-2)
    assert m["amplitude_y"] > SETTINGS.gallop_amplitude     # large, but decaying
    assert m["galloping"] is False
    assert math.isnan(m["onset_time"])


def test_a_sustained_oscillation_below_the_threshold_amplitude_does_not_gallop():
    m = extract(T, {"y": 0.004 * np.sin(2 * math.pi * T)}, SETTINGS)
    assert m["amplitude_y"] == pytest.approx(0.004)
    assert m["tail_ratio_y"] == pytest.approx(1.0)
    assert m["galloping"] is False


def test_the_release_transient_larger_than_the_limit_cycle_is_not_mistaken_for_decay():
    """A section released away from its static deflection swings down to a smaller limit cycle:
    the tail ratio looks only at the tail, where the limit cycle holds."""
    y = 0.02 * np.sin(2 * math.pi * T) + 0.1 * np.exp(-T / 3) * np.cos(2 * math.pi * T)
    m = extract(T, {"y": y}, SETTINGS)
    assert m["amplitude_y"] == pytest.approx(0.02, rel=1e-6)
    assert m["galloping"] is True


def test_metric_specs_are_parsed_strictly():
    assert parse_metric(" rms( R_y ) ") == ("rms", "R_y")
    for bad in ("max(y)", "amplitude", "amplitude(y", "amplitude(y, theta)"):
        with pytest.raises(ValueError, match="is not one of"):
            parse_metric(bad)


def test_buffeting_a_randomly_modulated_response_is_not_galloping():
    """A lightly damped 1 Hz oscillator driven by white noise (the buffeting response to
    turbulence): sustained and large, but its envelope varies randomly — not a limit cycle."""
    from scipy.signal import lfilter

    t = np.arange(0, 600 + DT / 2, DT)
    r, w = math.exp(-0.02 * 2 * math.pi * DT), 2 * math.pi * DT
    noise = np.random.default_rng(1).standard_normal(len(t))
    y = lfilter([1.0], [1.0, -2 * r * math.cos(w), r * r], noise)
    y *= 0.05 / np.std(y)
    m = extract(t, {"y": y}, SETTINGS)
    assert m["amplitude_y"] > 5 * SETTINGS.gallop_amplitude
    assert m["tail_ratio_y"] >= SETTINGS.sustain     # with this seed it happens to end high:
    assert m["envelope_cv_y"] > 2 * SETTINGS.steadiness   # only the envelope's variation tells
    assert m["galloping"] is False
    # the same amplitude as a limit cycle: steady envelope, galloping
    steady = extract(t, {"y": 0.05 * np.sin(2 * math.pi * t)}, SETTINGS)
    assert steady["envelope_cv_y"] < 1e-9 and steady["galloping"] is True


def test_an_oscillation_still_growing_in_the_tail_gallops():
    """e^(0.1 t): not yet at its limit cycle when the run ends, but plainly unstable. Its envelope
    varies a lot, yet smoothly: about its trend it is steady (unlike buffeting)."""
    y = 0.001 * np.exp(0.1 * T) * np.sin(2 * math.pi * T)
    m = extract(T, {"y": y}, SETTINGS)
    assert m["tail_ratio_y"] == pytest.approx(math.exp(0.1 * (T[-1] - 2.0 - T[tail_start(len(T),
                                              SETTINGS.tail)])), rel=2e-2)
    assert m["envelope_cv_y"] < SETTINGS.steadiness / 2
    assert m["galloping"] is True
    # the envelope stays above half the tail amplitude from where a(t) = 0.001 e^(0.1 t) reaches
    # it; the windowed envelope (crest and trough before t) lags a(t) by less than one period
    exact_onset = 10 * math.log(0.5 * m["amplitude_y"] / 0.001)
    assert 0 <= m["onset_time"] - exact_onset <= 1.0
