import numpy as np
import pytest

from cobra_joint_ctrl.pid import JointPID, PIDGains, load_gains

N = 11


def pid(**over):
    values = dict(kp=10.0, ki=2.0, kd=0.5, i_clamp=1.0, effort_limit=5.0, kb=5.0)
    values.update(over)
    return JointPID(N, PIDGains.create(N, **values))


def test_proportional_and_derivative_on_measurement():
    c = pid(ki=0.0)
    u = c.update(np.full(N, 0.1), np.zeros(N), np.full(N, 2.0), 0.01)
    assert u == pytest.approx(np.full(N, 10 * 0.1 - 0.5 * 2.0))
    # A step in the target moves only the P term: no derivative kick.
    u2 = c.update(np.full(N, 0.3), np.zeros(N), np.full(N, 2.0), 0.01)
    assert u2 - u == pytest.approx(np.full(N, 10 * 0.2))


def test_effort_clamp_and_anti_windup():
    c = pid(kp=100.0, ki=50.0, i_clamp=100.0 / 100, kb=20.0)
    for _ in range(500):       # a big error held for 5 s: the output saturates
        u = c.update(np.ones(N), np.zeros(N), np.zeros(N), 0.01)
    assert np.all(u == 5.0)
    # Back-calculation keeps the integral from winding up to the clamp.
    assert np.all(c.integral < 1.0)
    # Once the error is gone the command comes off the limit at once.
    u = c.update(np.zeros(N), np.zeros(N), np.zeros(N), 0.01)
    assert np.all(np.abs(u) < 5.0)


def test_integral_clamp():
    c = pid(kp=0.0, ki=100.0, kb=0.0, i_clamp=0.5)
    for _ in range(100):
        c.update(np.ones(N), np.zeros(N), np.zeros(N), 0.01)
    assert c.integral == pytest.approx(np.full(N, 0.5))


def test_nonfinite_target_holds_last_valid():
    c = pid(ki=0.0, kd=0.0)
    c.update(np.full(N, 0.2), np.zeros(N), np.zeros(N), 0.01)
    target = np.full(N, 0.4)
    target[3] = np.nan
    target[5] = np.inf
    u = c.update(target, np.zeros(N), np.zeros(N), 0.01)
    assert u[3] == pytest.approx(2.0) and u[5] == pytest.approx(2.0) and u[0] == pytest.approx(4.0)


def test_nonfinite_velocity_drops_derivative_only():
    c = pid(ki=0.0)
    vel = np.zeros(N)
    vel[2] = np.nan
    u = c.update(np.full(N, 0.1), np.zeros(N), vel, 0.01)
    assert np.all(np.isfinite(u)) and u[2] == pytest.approx(1.0)


def test_bad_dt_keeps_command():
    c = pid()
    u = c.update(np.full(N, 0.1), np.zeros(N), np.zeros(N), 0.01)
    for dt in (0.0, -0.01, float("nan")):
        assert np.array_equal(c.update(np.full(N, 1.0), np.zeros(N), np.zeros(N), dt), u)


def test_wrong_sizes_are_refused():
    c = pid()
    with pytest.raises(ValueError, match="target: expected 11"):
        c.update(np.zeros(10), np.zeros(N), np.zeros(N), 0.01)
    with pytest.raises(ValueError, match="velocity"):
        c.update(np.zeros(N), np.zeros(N), np.zeros(12), 0.01)


def test_gain_validation():
    with pytest.raises(ValueError, match=r"kp: -1.0 outside \[0.0, 1000.0\]"):
        PIDGains.create(N, kp=-1.0, ki=0, kd=0, i_clamp=0, effort_limit=1, kb=0)
    with pytest.raises(ValueError, match="kd: expected a number or a list of 11"):
        PIDGains.create(N, kp=1, ki=0, kd=[1, 2], i_clamp=0, effort_limit=1, kb=0)
    with pytest.raises(ValueError, match="missing"):
        PIDGains.create(N, kp=1)
    c = pid()
    with pytest.raises(ValueError, match="ki"):
        c.set_gains(ki=float("nan"))
    c.set_gains(kp=[float(i) for i in range(N)])
    assert c.gains.kp[4] == 4.0


def test_config_file_loads(tmp_path):
    gains = load_gains(N)
    assert gains.effort_limit == pytest.approx(np.full(N, 10.0))
    bad = tmp_path / "pid.yaml"
    bad.write_text("other_node:\n  ros__parameters: {}\n")
    with pytest.raises(ValueError, match="joint_ctrl"):
        load_gains(N, bad)
