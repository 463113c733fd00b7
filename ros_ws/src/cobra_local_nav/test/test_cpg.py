import numpy as np
import pytest

from cobra_local_nav.cpg import CPG, coupling_matrices


def run(cpg, seconds):
    out = []
    for _ in range(int(round(seconds / cpg.dt))):
        out.append(cpg.step())
    return np.array(out)


def test_matrices_of_eq2():
    A, B = coupling_matrices(4, [1.0, 2.0, 3.0, 4.0])
    assert A.tolist() == [[-1, 1, 0, 0], [2, -4, 2, 0], [0, 3, -6, 3], [0, 0, 4, -4]]
    assert B.tolist() == [[1, 0, 0], [-1, 1, 0], [0, -1, 1], [0, 0, -1]]


def test_amplitude_converges_to_R():
    cpg = CPG(11, a=20.0, dt=0.01)
    R = np.linspace(0.2, 1.2, 11)
    cpg.set_inputs(R, np.full(11, 3.0), np.zeros(10), np.zeros(11))
    run(cpg, 1.5)                                   # 15 time constants of 2/a
    assert cpg.r == pytest.approx(R, rel=1e-4)
    out = run(cpg, 2 * np.pi / 3.0)                 # one period: peaks are R
    assert out.max(axis=0) == pytest.approx(R, rel=0.01)


def test_phase_lags_converge_to_theta():
    cpg = CPG(11, mu=1.0, dt=0.01)
    theta = np.linspace(-1.0, 1.5, 10)
    cpg.reset(at_equilibrium=False)                 # start far from it: all phases 0
    cpg.set_inputs(np.ones(11), np.full(11, 2.0), theta, np.zeros(11))
    run(cpg, 80.0)
    lags = cpg.phi[:-1] - cpg.phi[1:]
    assert lags == pytest.approx(theta, abs=1e-3)


def test_frequency_follows_omega_and_phase_is_unwrapped():
    cpg = CPG(11, dt=0.01)
    cpg.set_inputs(np.ones(11), np.full(11, 3.0), np.full(10, 0.5), np.zeros(11))
    cpg.reset()
    run(cpg, 1.0)
    cpg.set_inputs(np.ones(11), np.full(11, 5.0), np.full(10, 0.5), np.zeros(11))
    start = cpg.phi.copy()
    run(cpg, 4.0)
    assert (cpg.phi - start) / 4.0 == pytest.approx(np.full(11, 5.0), rel=1e-6)
    assert cpg.phi.max() > 2 * np.pi                 # never wrapped


def test_output_and_offset():
    cpg = CPG(3, dt=0.01)
    cpg.set_inputs(np.zeros(3), np.zeros(3), np.zeros(2), np.array([0.1, -0.1, 0.05]))
    assert cpg.step() == pytest.approx([0.1, -0.1, 0.05])


def test_bad_inputs():
    cpg = CPG(11)
    with pytest.raises(ValueError, match="theta: expected 10"):
        cpg.set_inputs(np.zeros(11), np.zeros(11), np.zeros(11), np.zeros(11))
    with pytest.raises(ValueError, match="omega: values must be finite"):
        cpg.set_inputs(np.zeros(11), np.full(11, np.nan), np.zeros(10), np.zeros(11))
    with pytest.raises(ValueError, match="dt"):
        CPG(11, a=20.0, dt=0.1)
    with pytest.raises(ValueError, match="mu"):
        CPG(11, mu=-1.0)


def test_bank_runs_each_gait_like_its_own_cpg_and_selects_per_joint():
    from cobra_local_nav.cpg import CPGBank
    rng = np.random.default_rng(0)
    m, n = 3, 11
    inputs = [(rng.uniform(0, 1.5, n), rng.uniform(-5, 5, n), rng.uniform(-3, 3, n - 1), rng.uniform(-0.1, 0.1, n))
              for _ in range(m)]
    bank = CPGBank(m, n)
    bank.set_inputs(*(np.stack([g[k] for g in inputs]) for k in range(4)))
    bank.reset()
    singles = []
    for g in inputs:
        c = CPG(n)
        c.set_inputs(*g)
        c.reset()
        singles.append(c)
    for _ in range(150):
        x = bank.step()
        ref = np.stack([c.step() for c in singles])
    assert x == pytest.approx(ref, abs=1e-9)
    sel = np.array([0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1])
    assert CPGBank.select(x, sel) == pytest.approx(ref[sel, np.arange(n)])
    with pytest.raises(ValueError, match="omega: expected shape"):
        bank.set_inputs(np.zeros((m, n)), np.zeros((m, n - 1)), np.zeros((m, n - 1)), np.zeros((m, n)))


def _random_gaits(rng, m, n):
    """m travelling waves: per-channel amplitudes, lags and offsets, one omega each (the wave action's)."""
    return [(rng.uniform(0.2, 1.5, n), np.full(n, rng.uniform(-5, 5)), rng.uniform(-3, 3, n - 1),
             rng.uniform(-0.1, 0.1, n)) for _ in range(m)]


def test_shared_phase_bank_with_every_joint_on_one_gait_is_that_gaits_cpg():
    from cobra_local_nav.cpg import CPGBank
    rng = np.random.default_rng(1)
    m, n = 3, 11
    gaits = _random_gaits(rng, m, n)
    for k in range(m):
        bank = CPGBank(m, n, phase="shared")
        bank.set_inputs(*(np.stack([g[i] for g in gaits]) for i in range(4)))
        w = CPGBank.one_hot(np.full(n, k), m)
        bank.reset(w)
        single = CPG(n)
        single.set_inputs(*gaits[k])
        single.reset()
        for _ in range(200):
            x = bank.step(weights=w)
            ref = single.step()
        assert x[k] == pytest.approx(ref, abs=1e-9)
        # every gait's oscillator shares gait k's phases (only their amplitudes and offsets differ)
        assert np.ptp(bank.phi, axis=0) == pytest.approx(np.zeros(n))


def test_shared_phase_keeps_a_switching_joint_in_step_with_its_neighbours():
    """Two gaits travelling in opposite directions: with independent phases, a joint that
    switches to the other gait takes up a phase far from its neighbours'; with the shared
    phase it keeps its own, and the neighbouring lags stay those of the equations."""
    from cobra_local_nav.cpg import CPGBank
    m, n = 2, 11
    R, theta, delta = np.full((m, n), 1.0), np.full((m, n - 1), 0.5), np.zeros((m, n))
    omega = np.stack([np.full(n, 5.0), np.full(n, -5.0)])
    lags = {}
    for phase in ("independent", "shared"):
        bank = CPGBank(m, n, phase=phase)
        bank.set_inputs(R, omega, theta, delta)
        on0 = CPGBank.one_hot(np.zeros(n, int), m)
        bank.reset(on0)
        for _ in range(300):                       # 3 s: the two gaits' phases have moved 30 rad apart
            bank.step(weights=on0)
        sel = np.zeros(n, int)
        sel[5] = 1                                 # joint 5 switches to gait 1
        before = bank.phi[0, 5]
        bank.step(weights=CPGBank.one_hot(sel, m))
        lags[phase] = abs(bank.phi[sel[5], 5] - before)
    assert lags["independent"] > 10.0
    assert lags["shared"] < 0.1


def test_shared_phase_runs_a_mixture_of_two_frequencies_as_one_wave():
    """Half the body on a gait at 2 rad/s, half on one at 5 rad/s, same lags: independent,
    the halves slip against each other; shared, every joint turns at the mean frequency and
    the neighbouring lags settle at the gaits' lag."""
    from cobra_local_nav.cpg import CPGBank
    m, n = 2, 11
    R, theta, delta = np.ones((m, n)), np.full((m, n - 1), 0.5), np.zeros((m, n))
    omega = np.stack([np.full(n, 2.0), np.full(n, 5.0)])
    sel = np.array([0] * 6 + [1] * 5)
    w = CPGBank.one_hot(sel, m)
    for phase in ("independent", "shared"):
        bank = CPGBank(m, n, phase=phase)
        bank.set_inputs(R, omega, theta, delta)
        bank.reset(w)
        for _ in range(6000):                      # 60 s
            bank.step(weights=w)
        executed = bank.phi[sel, np.arange(n)]
        if phase == "independent":
            assert np.ptp(np.diff(executed)) > 10.0
        else:
            assert -np.diff(executed) == pytest.approx(np.full(n - 1, 0.5), abs=0.02)
            before = executed.copy()
            bank.step(weights=w)
            assert (bank.phi[0] - before) / bank.dt == pytest.approx(np.full(n, (6 * 2.0 + 5 * 5.0) / 11), abs=1e-3)


def test_bank_refuses_an_unknown_phase_mode_and_misshapen_weights():
    from cobra_local_nav.cpg import CPGBank
    with pytest.raises(ValueError, match="phase: expected one of"):
        CPGBank(2, 11, phase="locked")
    bank = CPGBank(2, 11, phase="shared")
    with pytest.raises(ValueError, match="weights: expected shape"):
        bank.step(weights=np.ones((11, 2)))
