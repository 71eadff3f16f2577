"""Tests of the human timing: profiles, the fit and its leave-one-out, blended paths, metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hdrrt_ros.core.human_timing import (BlendedPath, beta_profile, demonstration_peaks,
                                         demonstration_timing, fit_human_timing,
                                         HumanTimingModel, load_timing_model, model_yaml,
                                         rest_profile, shortcut_path, SmoothedPath,
                                         timing_metrics, TimingModelError,
                                         time_parameterize_human, TIMING_HUMAN)
from hdrrt_ros.core.polyline import resample_polyline
from hdrrt_ros.core.timing import JointLimits, TrajectoryRepairError

N = 4
TAU = np.linspace(0.0, 1.0, 101)


def _limits(v: float = 3.0, a: float = 5.0, n: int = N) -> JointLimits:
    return JointLimits(tuple(f'j{i}' for i in range(n)), np.full(n, v), np.full(n, a))


def _minimum_jerk_motion(q0, q1, duration, rate=120.0):
    """Return a straight reach with the minimum-jerk time course x(τ) = 10τ³ − 15τ⁴ + 6τ⁵."""
    t = np.arange(0.0, duration + 1e-12, 1.0 / rate)
    tau = t / duration
    x = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
    return t, q0 + x[:, None] * (q1 - q0)


def _model(family='minimum_jerk', rule='linear', coef=(0.5, 0.2), lengths=(1.0, 4.0),
           ratio=(0.3, 0.7)) -> HumanTimingModel:
    values = rest_profile(beta_profile(TAU, 2.5, 2.5)) if family == 'mean' else None
    alpha = 3.0 if family == 'minimum_jerk' else 2.5
    return HumanTimingModel(family, alpha, alpha, rule, coef, lengths, ratio,
                            beta_profile(TAU, 3.0, 3.0), ('a', 'b'), values)


def test_beta_profile_is_a_normalised_bell_and_3_3_is_minimum_jerk():
    for a, b in ((2.0, 2.0), (3.0, 3.0), (2.5, 4.0)):
        assert np.trapezoid(beta_profile(TAU, a, b), TAU) == pytest.approx(1.0, abs=1e-3)
    np.testing.assert_allclose(beta_profile(TAU, 3, 3), 30 * TAU ** 2 * (1 - TAU) ** 2,
                               atol=1e-9)


def test_demonstration_timing_of_a_minimum_jerk_reach():
    q0, q1 = np.zeros(N), np.array([1.0, -2.0, 0.5, 1.5])
    t, q = _minimum_jerk_motion(q0, q1, 1.2)
    demo = demonstration_timing('mj', t, q)
    assert demo.duration == pytest.approx(1.2, abs=1e-9)
    assert demo.length == pytest.approx(np.linalg.norm(q1 - q0), rel=2e-3)
    np.testing.assert_allclose(demo.profile, beta_profile(TAU, 3, 3), atol=0.03)


def test_demonstration_peaks_of_a_minimum_jerk_reach():
    q0, q1 = np.zeros(N), np.array([1.0, -2.0, 0.5, 1.5])
    t, q = _minimum_jerk_motion(q0, q1, 2.0, rate=200.0)
    velocity, acceleration = demonstration_peaks(t, q, 0.1)
    # x(τ) = 10τ³ − 15τ⁴ + 6τ⁵: max ẋ = 1.875/T, max |ẍ| = (10/√3)/T²
    np.testing.assert_allclose(velocity, 1.875 * np.abs(q1 - q0) / 2.0, rtol=0.01)
    np.testing.assert_allclose(acceleration, 10 / math.sqrt(3) * np.abs(q1 - q0) / 4.0,
                               rtol=0.03)
    with pytest.raises(TimingModelError, match='at least 8'):
        demonstration_peaks(t[:5], q[:5])


def test_demonstration_timing_refuses_short_or_unordered_input():
    with pytest.raises(TimingModelError, match='at least 8'):
        demonstration_timing('x', np.arange(3.0), np.zeros((3, N)))
    with pytest.raises(TimingModelError, match='increasing'):
        demonstration_timing('x', np.r_[0.0, np.arange(9.0)], np.zeros((10, N)))


def test_fit_recovers_a_linear_duration_rule_and_the_bell():
    rng = np.random.default_rng(3)
    demos = []
    for i, length in enumerate((1.0, 2.0, 3.0, 4.0, 5.0)):
        direction = rng.normal(size=N)
        q1 = direction / np.linalg.norm(direction) * length
        t, q = _minimum_jerk_motion(np.zeros(N), q1, 0.6 + 0.25 * length)
        demos.append(demonstration_timing(f'd{i}', t, q))
    model, report = fit_human_timing(demos, _limits())
    assert report.duration_choice in ('linear', 'power')
    assert model.duration(2.5) == pytest.approx(0.6 + 0.25 * 2.5, abs=0.02)
    # the bell is closer to every held-out profile than TOPP-RA's and constant speed
    best = report.profile_rms[report.profile_choice]
    assert np.all(best < report.profile_rms['toppra'])
    assert np.all(best < report.profile_rms['constant_speed'])
    # inside the lengths of the others the rule interpolates; the extremes extrapolate
    # with T/L held (the documented rule), which a linear rule with intercept misses
    inner = slice(1, -1)
    assert np.all(report.duration_error[report.duration_choice][inner] < 0.01)
    assert np.all(report.duration_error[report.duration_choice][inner]
                  < report.duration_error['toppra'][inner])
    assert np.nanmin(report.profile_correlation[report.profile_choice]) > 0.95


def test_duration_holds_t_over_l_beyond_the_demonstrated_lengths():
    model = _model()
    t_lo, t_hi = model.duration(1.0), model.duration(4.0)
    assert model.duration(0.5) == pytest.approx(t_lo / 1.0 * 0.5)
    assert model.duration(8.0) == pytest.approx(t_hi / 4.0 * 8.0)
    assert model.duration(2.0) == pytest.approx(0.5 + 0.2 * 2.0)


def test_model_file_round_trip(tmp_path):
    for family in ('minimum_jerk', 'mean'):
        model = _model(family)
        path = tmp_path / f'{family}.yaml'
        path.write_text(model_yaml(model, None, '# test\n'))
        back = load_timing_model(path)
        assert back.profile_family == family
        np.testing.assert_allclose(back.profile(TAU), model.profile(TAU), atol=1e-4)
        np.testing.assert_allclose(back.cdf(TAU), model.cdf(TAU), atol=1e-5)
    (tmp_path / 'bad.yaml').write_text('human_timing: {alpha: 3}\n')
    with pytest.raises(TimingModelError, match='missing keys'):
        load_timing_model(tmp_path / 'bad.yaml')


@pytest.mark.parametrize('family', ['minimum_jerk', 'mean'])
def test_profile_cdf_and_its_inverse_agree(family):
    model = _model(family)
    assert model.cdf(0.0) == pytest.approx(0.0) and model.cdf(1.0) == pytest.approx(1.0)
    np.testing.assert_allclose(model.inverse_cdf(model.cdf(TAU)), TAU, atol=1e-3)
    # F' = σ
    np.testing.assert_allclose(np.gradient(model.cdf(TAU), TAU)[2:-2],
                               model.profile(TAU)[2:-2], atol=0.02)


def _corner_path():
    return np.array([[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.2, 0.0],
                     [2.0, 1.2, 0.2, 0.5]])


def test_blended_path_follows_the_segments_away_from_the_corners():
    w = _corner_path()
    curve = BlendedPath(w, np.array([0.2, 0.2]))
    np.testing.assert_allclose(curve.spline(0.0), w[0], atol=1e-12)
    np.testing.assert_allclose(curve.spline(1.0), w[-1], atol=1e-12)
    assert curve.deviation() <= 0.2 / 3 + 1e-3
    assert curve.length < np.linalg.norm(np.diff(w, axis=0), axis=1).sum()


def _free(q):
    return np.ones(len(q), dtype=bool)


@pytest.mark.parametrize('family', ['minimum_jerk', 'mean'])
def test_human_timing_holds_the_limits_and_follows_the_profile(family):
    model = _model(family)
    limits = _limits(v=100.0, a=1e4)
    traj = time_parameterize_human(_corner_path(), limits, _free, model, sample_period=0.005)
    assert traj.timing == TIMING_HUMAN and traj.time_stretch == 1.0
    assert not any('binds' in n for n in traj.notes)
    np.testing.assert_allclose(traj.positions[[0, -1]], _corner_path()[[0, -1]], atol=1e-12)
    np.testing.assert_allclose(traj.velocities[[0, -1]], 0.0, atol=1e-12)
    m = timing_metrics(traj.times, traj.positions, traj.velocities, model)
    assert np.corrcoef(m.profile, model.profile(TAU))[0, 1] > 0.99
    assert traj.duration == pytest.approx(model.duration(m.path_length), rel=0.01)
    # the positions' differences agree with the velocities (the timing is consistent)
    fd = np.diff(traj.positions, axis=0) / np.diff(traj.times)[:, None]
    mid = 0.5 * (traj.velocities[1:] + traj.velocities[:-1])
    assert np.max(np.abs(fd - mid)) < 0.02 * np.max(np.abs(traj.velocities))


def test_binding_limits_slow_down_uniformly_and_say_so():
    model = _model()
    free = time_parameterize_human(_corner_path(), _limits(100.0, 1e4), _free, model)
    slow = time_parameterize_human(_corner_path(), _limits(10.0, 0.5), _free, model,
                                   acceleration_scaling=0.5)
    assert free.time_stretch == 1.0 and slow.time_stretch > 1.0
    assert slow.duration == pytest.approx(free.duration * slow.time_stretch, rel=1e-6)
    assert any('acceleration limit' in n and 'slowed down uniformly' in n for n in slow.notes)
    # every point, and every difference of points, within the scaled limits
    dt = np.diff(slow.times)[:, None]
    assert np.all(np.abs(slow.accelerations) <= 0.25 * (1 + 1e-9))
    assert np.all(np.abs(np.diff(slow.velocities, axis=0) / dt) <= 0.25 * (1 + 1e-6))
    assert np.all(np.abs(slow.velocities) <= 10.0)
    mf = timing_metrics(free.times, free.positions, free.velocities)
    ms = timing_metrics(slow.times, slow.positions, slow.velocities)
    np.testing.assert_allclose(ms.profile, mf.profile, atol=0.02)   # same shape


def test_colliding_blends_are_halved_until_the_curve_is_free():
    w = _corner_path()

    def valid(q):
        # the inside of the first corner is an obstacle beyond 0.005 rad of both segments
        return ~((q[:, 0] < 0.995) & (q[:, 1] > 0.005) & (q[:, 1] < 0.5))

    traj = time_parameterize_human(w, _limits(100.0, 1e4), valid, _model(), max_rounds=12,
                                   geometry='blend')
    assert traj.repair_rounds > 0 and any('halved' in n for n in traj.notes)
    assert valid(traj.positions).all()
    with pytest.raises(TrajectoryRepairError, match='still collides'):
        time_parameterize_human(w, _limits(100.0, 1e4), valid, _model(), max_rounds=1,
                                geometry='blend')


def _clear_of_first_corner(q):
    """Tell the points outside the first corner (beyond 0.005 rad of its two segments)."""
    return ~((q[:, 0] < 0.995) & (q[:, 1] > 0.005) & (q[:, 1] < 0.5))


def test_smoothed_path_keeps_the_ends_and_cuts_the_corners():
    w = _corner_path()
    for spans in (1, 2, 3, 8):
        curve = SmoothedPath(w, spans)
        np.testing.assert_allclose(curve.spline(0.0), w[0], atol=1e-12)
        np.testing.assert_allclose(curve.spline(1.0), w[-1], atol=1e-12)
        assert curve.length < np.linalg.norm(np.diff(w, axis=0), axis=1).sum()
    # more spans follow the path more closely; heavier weights pull the curve onto it there
    samples = resample_polyline(w, 0.02)
    one = SmoothedPath(w, 1)
    near = one.samples_near(np.array([one.corner_u[0]]), 0.3)
    pulled = SmoothedPath(w, 1, np.where(near, 100.0, 1.0))

    def residual(c, mask):
        return float(np.mean(np.linalg.norm(c.spline(c.sample_u[mask]) - samples[mask], axis=1)))

    everywhere = np.ones(len(samples), dtype=bool)
    assert residual(SmoothedPath(w, 8), everywhere) < residual(one, everywhere)
    assert residual(pulled, near) < 0.5 * residual(one, near)
    # a path shorter than the resampling step is fitted, not lost
    tiny = 1e-3 * w + 0.5
    for spans in (1, 3):
        curve = SmoothedPath(tiny, spans)
        q = curve.spline(np.linspace(0.0, 1.0, 201))
        assert np.max(np.linalg.norm(q - 0.5, axis=1)) < 0.01
    with pytest.raises(ValueError, match='n_spans'):
        SmoothedPath(w, 0)


def test_shortcuts_keep_the_ends_and_stay_valid():
    w = _corner_path()
    rng = np.random.default_rng(3)
    free = shortcut_path(w, _free, 0.01, 50, rng)
    length = np.linalg.norm(np.diff(free, axis=0), axis=1).sum()
    assert length < np.linalg.norm(np.diff(w, axis=0), axis=1).sum()
    np.testing.assert_array_equal(free[[0, -1]], w[[0, -1]])
    blocked = shortcut_path(w, _clear_of_first_corner, 0.01, 50, np.random.default_rng(3))
    np.testing.assert_array_equal(blocked[[0, -1]], w[[0, -1]])
    assert _clear_of_first_corner(resample_polyline(blocked, 0.005)).all()
    # the same seed, the same path
    np.testing.assert_array_equal(
        blocked, shortcut_path(w, _clear_of_first_corner, 0.01, 50, np.random.default_rng(3)))


@pytest.mark.parametrize('family', ['minimum_jerk', 'mean'])
def test_smoothed_timing_is_valid_within_the_limits_and_never_slower(family):
    w, model = _corner_path(), _model(family)
    limits = _limits(1.0, 2.0)
    smooth = time_parameterize_human(w, limits, _clear_of_first_corner, model, max_rounds=12)
    blend = time_parameterize_human(w, limits, _clear_of_first_corner, model, max_rounds=12,
                                    geometry='blend')
    assert smooth.timing == TIMING_HUMAN
    assert smooth.duration <= blend.duration * (1 + 1e-9)
    # the points, joined at the resolution, are valid; the ends are the path's, at rest
    assert _clear_of_first_corner(resample_polyline(smooth.positions, 0.01)).all()
    np.testing.assert_allclose(smooth.positions[[0, -1]], w[[0, -1]], atol=1e-12)
    np.testing.assert_allclose(smooth.velocities[[0, -1]], 0.0, atol=1e-12)
    # every point, and every difference of points, within the limits
    dt = np.diff(smooth.times)[:, None]
    tol = 1 + 1e-6
    assert np.all(np.abs(smooth.velocities) <= 1.0 * tol)
    assert np.all(np.abs(smooth.accelerations) <= 2.0 * tol)
    assert np.all(np.abs(np.diff(smooth.positions, axis=0) / dt) <= 1.0 * tol)
    assert np.all(np.abs(np.diff(smooth.velocities, axis=0) / dt) <= 2.0 * tol)
    with pytest.raises(ValueError, match='geometry'):
        time_parameterize_human(w, limits, _free, model, geometry='spline')


def test_timing_metrics_of_a_minimum_jerk_reach():
    q0, q1 = np.zeros(N), np.array([1.0, -2.0, 0.5, 1.5])
    t, q = _minimum_jerk_motion(q0, q1, 1.0, rate=500.0)
    m = timing_metrics(t, q, None, _model())
    assert m.peak_to_mean_speed == pytest.approx(1.875, rel=1e-3)
    assert m.dimensionless_jerk == pytest.approx(720.0, rel=0.02)
    assert m.profile_correlation == pytest.approx(1.0, abs=1e-3)
    assert m.duration_per_length == pytest.approx(1.0 / np.linalg.norm(q1 - q0), rel=1e-6)
    assert m.within_demonstrated             # 0.36 s/rad within the model's [0.3, 0.7]
    with pytest.raises(Exception, match='length 0'):
        timing_metrics(t, np.zeros_like(q))


def test_model_validation():
    with pytest.raises(TimingModelError, match='profile_family'):
        _model('cubic')
    with pytest.raises(TimingModelError, match='T ≤ 0'):
        _model(coef=(-5.0, 0.1))
    assert math.isfinite(_model().duration(3.0))
