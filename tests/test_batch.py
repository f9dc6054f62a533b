"""Batch TRAJECT (issue 7): every variant equals its single run to 1e-9 relative."""

import numpy as np
import pytest

from masslib import validate
from masslib.cases import broadside
from masslib.physics import trajectory
from masslib.physics.tire import FrictionCurve
from masslib.physics.trajectory import Zone, simulate
from masslib.physics.vehicle import Vehicle
from masslib.studies import batch

CAR = Vehicle.from_mass(
    name="test car",
    mass=9.96,
    a_in=58.1,
    b_in=60.7,
    tread_in=60.0,
    front_bumper_in=97.3,
    rear_bumper_in=115.9,
    width_in=79.6,
    cornering_stiffness_lbf_per_deg=118.33,
)
REL = 1e-9


def broadside_variant(case, i, **over):
    x, y = case.scene.separation_ft[i]
    v = dict(
        vehicle=case.vehicles[i],
        speed_mph=case.post_speed_mph[i],
        heading_deg=case.scene.heading_deg[i],
        velocity_direction_deg=case.scene.post_direction_deg[i],
        yaw_rate_deg_s=case.post_yaw_rate_deg_s[i],
        x_ft=x,
        y_ft=y,
        steer_deg=case.steer_deg[i],
        tractive_effort_pct=case.tractive_effort_pct[i],
        mu=case.mu_asphalt,
        c_mu=case.c_mu,
        zones=case.zones(i),
    )
    v.update(over)
    return v


def assert_same(res, j, tr):
    scale = max(1.0, abs(tr.rest_position_ft[0]), abs(tr.rest_position_ft[1]))
    assert np.allclose(res.rest_position_ft[j], tr.rest_position_ft, rtol=REL, atol=REL * scale)
    assert res.rest_heading_deg[j] == pytest.approx(tr.rest_heading_deg, rel=REL, abs=REL)
    assert res.distance_ft[j] == pytest.approx(tr.distance_ft, rel=REL, abs=REL)
    assert res.rest_time_s[j] == pytest.approx(tr.rest_time_s, rel=REL, abs=REL)
    assert bool(res.stopped[j]) == tr.stopped
    assert res.n_samples[j] == len(tr.t_s)
    assert res.final_speed_mph[j] == pytest.approx(tr.final_speed_mph, rel=REL, abs=1e-9)


@pytest.mark.parametrize("kernel", ["engine", "fast"])
def test_broadside_runs_equal_single_engine(kernel):
    # the Table 5-9 post-crash runs of both cars (Ford partly on the grass zone)
    case = broadside()
    res = batch.simulate_batch(
        None, [broadside_variant(case, 0), broadside_variant(case, 1)], kernel=kernel
    )
    for i in (0, 1):
        assert_same(res, i, case.simulate(i))
    assert res.stopped.all()


def random_variant(rng):
    v = dict(
        speed_mph=rng.uniform(5, 70),
        heading_deg=rng.uniform(-180, 180),
        yaw_rate_deg_s=rng.uniform(-90, 90),
        x_ft=rng.uniform(-5, 5),
        y_ft=rng.uniform(-5, 5),
        steer_deg=tuple(rng.uniform(-25, 25, 2)) + (0.0, 0.0),
        tractive_effort_pct=tuple(rng.choice([-100.0, -60.0, 0.0, 30.0], 4)),
        mu=float(rng.uniform(0.3, 1.0)),
        c_mu=float(rng.uniform(-0.0005, 0.0)),
    )
    v["velocity_direction_deg"] = v["heading_deg"] + rng.uniform(-40, 40)
    if rng.random() < 0.5:
        a = rng.uniform(-np.pi, np.pi)
        p = (20 * np.cos(a), 20 * np.sin(a))
        q = (p[0] - 30 * np.sin(a), p[1] + 30 * np.cos(a))
        v["zones"] = [
            Zone(
                boundary_ft=(p, q),
                mu=float(rng.uniform(0.2, 0.6)),
                tractive_effort_pct=-100.0 if rng.random() < 0.5 else None,
            )
        ]
    if rng.random() < 0.2:
        v["t_end_s"] = float(rng.uniform(0.3, 2.0))
    if rng.random() < 0.2:
        v["mu"] = FrictionCurve((0.0, 20.0, 60.0), (0.9, 0.75, 0.6), "synthetic")
        v["c_mu"] = 0.0
    if rng.random() < 0.2:
        v["dt_s"] = 0.005
    return v


@pytest.mark.parametrize("kernel", ["engine", "fast"])
def test_random_variants_equal_single_runs(kernel):
    # synthetic variants: every input the engine takes, zones, pre-crash runs, tables
    rng = np.random.default_rng(7)
    variants = [random_variant(rng) for _ in range(40)]
    res = batch.simulate_batch(CAR, variants, kernel=kernel)
    assert len(res) == 40
    for j, v in enumerate(variants):
        assert_same(res, j, simulate(CAR, **v))
    assert 0 < res.stopped.sum() < 40  # both kinds of ending are covered


def test_variants_with_different_vehicles_and_common_inputs():
    case = broadside()
    heavy = Vehicle.from_mass(
        name="heavy",
        mass=14.0,
        a_in=60.0,
        b_in=70.0,
        tread_in=62.0,
        front_bumper_in=100.0,
        rear_bumper_in=120.0,
        width_in=80.0,
    )
    common = dict(
        speed_mph=35.0,
        heading_deg=10.0,
        tractive_effort_pct=(-100, -100, 0, 0),
        yaw_rate_deg_s=20.0,
        mu=0.7,
    )
    res = batch.simulate_batch(
        case.ford, [{}, {"vehicle": heavy}, {"vehicle": case.chevrolet}], **common
    )
    for j, veh in enumerate((case.ford, heavy, case.chevrolet)):
        assert_same(res, j, simulate(veh, **common))


def test_histories_equal_single_trajectories():
    case = broadside()
    res = batch.simulate_batch(None, [broadside_variant(case, 1)], histories=True)
    tr, ref = res.trajectories[0], case.simulate(1)
    assert tr.vehicle is case.ford and tr.t_s.shape == ref.t_s.shape
    np.testing.assert_allclose(tr.x_ft, ref.x_ft, rtol=REL)
    np.testing.assert_allclose(tr.wheel_fl_lbf, ref.wheel_fl_lbf, rtol=REL, atol=1e-9)


def test_with_separation_equals_preparing_again():
    case = broadside()
    base = batch.prepare_batch(None, [broadside_variant(case, 1)] * 3)
    new = base.with_separation(
        speed_mph=[30.0, 40.0, 45.0], velocity_direction_deg=99.0, yaw_rate_deg_s=[0.0, 10.0, -5.0]
    )
    res = batch.run(new)
    for j, (s, w) in enumerate(zip((30.0, 40.0, 45.0), (0.0, 10.0, -5.0))):
        tr = case.simulate(1, speed_mph=s, velocity_direction_deg=99.0, yaw_rate_deg_s=w)
        assert res.rest_position_ft[j] == pytest.approx(tr.rest_position_ft, rel=1e-9, abs=1e-9)
    with pytest.raises(ValueError, match="speed_mph"):
        base.with_separation(speed_mph=[30.0, -1.0, 20.0])


def test_stack_pads_zone_counts():
    case = broadside()
    a = trajectory.prepare(CAR, speed_mph=30, heading_deg=0, tractive_effort_pct=-100)
    b = trajectory.prepare(
        case.ford, **{k: v for k, v in broadside_variant(case, 1).items() if k != "vehicle"}
    )
    st = batch.stack([a, b])
    assert st.arrays["steer"].shape == (2, 2, 4)
    assert list(st.arrays["nz"]) == [1, 2]


@pytest.mark.parametrize(
    "variants, word",
    [
        ([{"speed_mph": -3.0}], "variant 0: speed_mph"),
        ([{}, {"mu": 3.0}], "variant 1: mu"),
        ([{"spede_mph": 3.0}], "unknown input"),
        ([], "at least one variant"),
        (0, "at least 1 variant"),
    ],
)
def test_bad_input_names_variant_and_parameter(variants, word):
    with pytest.raises(ValueError, match=word):
        batch.simulate_batch(CAR, variants, speed_mph=30.0, heading_deg=0.0)


def test_kernel_argument_is_ignored_and_every_variant_is_bit_identical():
    # one kernel since issue 13: "engine" and "fast" give the same bits as simulate, also
    # with positive tractive effort (the old fast kernel's one exception)
    rng = np.random.default_rng(11)
    variants = [random_variant(rng) for _ in range(12)]
    assert any(t > 0 for v in variants for t in v["tractive_effort_pct"])
    default = batch.simulate_batch(CAR, variants)
    engine = batch.simulate_batch(CAR, variants, kernel="engine")
    fast = batch.simulate_batch(CAR, variants, kernel="fast")
    for res in (engine, fast):
        for name in ("rest_position_ft", "rest_heading_deg", "rest_time_s", "n_samples", "code"):
            assert np.array_equal(getattr(res, name), getattr(default, name))
    for j, v in enumerate(variants):
        tr = simulate(CAR, **v)
        assert tuple(default.rest_position_ft[j]) == tr.rest_position_ft
        assert default.rest_heading_deg[j] == tr.rest_heading_deg
        assert default.rest_time_s[j] == tr.rest_time_s
    with pytest.raises(ValueError, match="kernel"):
        batch.simulate_batch(CAR, 1, speed_mph=30.0, heading_deg=0.0, kernel="gpu")


def test_run_accepts_stacked_arrays_of_other_dtypes():
    # studies build BatchInputs by hand; int or read-only arrays must neither fail nor
    # compile a second kernel
    case = broadside()
    base = batch.prepare_batch(None, [broadside_variant(case, 1)] * 2)
    ref = batch.run(base)
    odd = dict(base.arrays)
    odd["nk"] = odd["nk"].astype(np.int32)
    odd["max_steps"] = odd["max_steps"].astype(np.int32)
    odd["loads"] = np.broadcast_to(odd["loads"][:1], odd["loads"].shape)
    res = batch.run(batch.BatchInputs(odd))
    assert np.array_equal(res.rest_position_ft, ref.rest_position_ft)


# -- the fast path of prepare_batch (issue 13): groups of variants prepared together ----------


def counting_prepare(monkeypatch):
    """Count the calls of trajectory.prepare (the fast path makes one per group)."""
    calls = []
    real = trajectory.prepare

    def prepare(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(trajectory, "prepare", prepare)
    return calls


def assert_same_bits(fast, slow):
    """Every stacked array of ``fast`` equals ``slow``'s: keys, dtype, shape and bytes."""
    assert list(fast.arrays) == list(slow.arrays)
    for key, ref in slow.arrays.items():
        got = fast.arrays[key]
        assert got.dtype == ref.dtype and got.shape == ref.shape, key
        assert np.array_equal(got, ref), key
        assert got.tobytes() == ref.tobytes(), key  # also the sign of every zero


CURVE = FrictionCurve((0.0, 20.0, 60.0), (0.9, 0.75, 0.6), "synthetic")
EDGE = ((20.0, -50.0), (20.0, 50.0))  # a boundary 20 ft ahead of the start positions below
SHAPES = [
    # (mu rule, c_mu, zones, steer, tractive effort, dt_s, t_end_s): the inputs a group shares
    ("plain", -0.0002, [], (-20.0, 0.0, 0.0, 0.0), (-100.0, -100.0, 0.0, 0.0), 0.01, None),
    ("plain", 0.0, [], 0, -100, 0.01, None),
    ("plain", (-0.0002, -0.0003, 0.0, -0.0001), [], (5, 0, 0, 0), (-100, 0, -60, 0), 0.01, None),
    ("plain", -0.0004, [Zone(EDGE, mu=0.4)], 0.0, -100.0, 0.01, None),
    ("plain", -0.0004, [Zone(EDGE, c_mu=-0.001)], 0.0, (-100, -100, 0, 0), 0.005, None),
    ("plain", -0.0002, [Zone(EDGE, tractive_effort_pct=-100.0)], 10.0, 0.0, 0.01, None),
    (
        "plain",
        -0.0002,
        [Zone(EDGE, mu=(0.3, 0.3, 0.4, 0.4)), Zone(((40.0, -50.0), (40.0, 50.0)), steer_deg=5)],
        0.0,
        (-100, -100, 30, 30),
        0.01,
        None,
    ),
    ("plain", 0.0, [Zone(EDGE, mu=CURVE, c_mu=None)], 0.0, -60.0, 0.01, None),
    ("plain", -0.0003, [], 0.0, (-100, -100, 0, 0), 0.01, 1.5),
    ("plain", -0.0003, [Zone(EDGE, mu=0.3)], 0.0, -100.0, 0.02, 0.8),
    ("wheels", -0.0002, [], (-10.0, 0.0, 0.0, 0.0), -100.0, 0.01, None),
    ("curve", 0.0, [], 0.0, (-100, -100, 0, 0), 0.01, None),
    ("curve", 0.0, [Zone(EDGE, mu=0.45, c_mu=-0.0002)], 0.0, -100.0, 0.01, 1.0),
]


def shaped_variant(rng, shape):
    """A variant of ``CAR`` of one of the SHAPES with a random initial state and friction."""
    rule, c_mu, zones, steer, te, dt_s, t_end_s = shape
    mu = {
        "plain": float(rng.uniform(0.3, 1.1)),
        "wheels": (0.7, 0.7, 0.6, 0.6),
        "curve": CURVE,
    }[rule]
    v = dict(
        speed_mph=float(rng.uniform(15.0, 60.0)),
        heading_deg=float(rng.uniform(-180.0, 180.0)),
        yaw_rate_deg_s=float(rng.normal(0.0, 40.0)),
        steer_deg=steer,
        tractive_effort_pct=te,
        mu=mu,
        c_mu=c_mu,
        dt_s=dt_s,
        t_end_s=t_end_s,
    )
    if zones:
        # a new list of equal Zone objects, as case.zones(i) makes; the start position is
        # part of a zone group, so it is one of two points, on either side of EDGE
        v["zones"] = [
            Zone(z.boundary_ft, z.mu, z.c_mu, z.steer_deg, z.tractive_effort_pct) for z in zones
        ]
        v["x_ft"], v["y_ft"] = [(0.0, 0.0), (30.0, 2.0)][int(rng.integers(2))]
    else:
        v["x_ft"], v["y_ft"] = float(rng.uniform(-50, 50)), float(rng.uniform(-50, 50))
    r = rng.random()
    if r < 0.3:
        v["velocity_direction_deg"] = v["heading_deg"] + float(rng.normal(0.0, 20.0))
    elif r < 0.4:
        v["velocity_direction_deg"] = np.float64(v["heading_deg"] - 10.0)
    elif r < 0.5:
        v["speed_mph"] = int(v["speed_mph"])  # plain ints take the fast path too
        v["yaw_rate_deg_s"] = -0.0
    elif r < 0.55 and rule == "plain":
        v["mu"] = -0.0  # accepted; its clamped end knot must be +0.0, as in a single run
    return v


def mixed_variants(n, seed):
    """Broadside slides (as benchmarks/bench_batch.py), shaped CAR variants and a few odd ones."""
    rng = np.random.default_rng(seed)
    case = broadside()
    out = []
    for _ in range(n):
        r = rng.random()
        if r < 0.35:
            i = int(rng.integers(2))
            out.append(
                broadside_variant(
                    case,
                    i,
                    speed_mph=case.post_speed_mph[i] * rng.uniform(0.85, 1.15),
                    velocity_direction_deg=case.scene.post_direction_deg[i] + rng.normal(0, 3),
                    yaw_rate_deg_s=case.post_yaw_rate_deg_s[i] + rng.normal(0, 5),
                    mu=case.mu_asphalt * rng.uniform(0.9, 1.1),
                )
            )
        elif r < 0.95:
            out.append(shaped_variant(rng, SHAPES[int(rng.integers(len(SHAPES)))]))
        else:
            # the per-variant way: numpy ints, a bool, lists, a random zone of its own
            v = random_variant(rng)
            v["speed_mph"] = np.int64(int(v["speed_mph"])) if rng.random() < 0.5 else v["speed_mph"]
            v["steer_deg"] = list(v["steer_deg"])
            out.append(v)
    return out


def test_fast_path_arrays_and_end_states_equal_the_per_variant_path(monkeypatch):
    variants = mixed_variants(600, seed=2026)
    slow = batch.prepare_batch(CAR, variants, fast_path=False)
    calls = counting_prepare(monkeypatch)
    fast = batch.prepare_batch(CAR, variants)
    # one prepare per group and per lone variant, far fewer than the variants
    assert len(calls) < len(variants) // 4
    assert_same_bits(fast, slow)
    monkeypatch.undo()
    r_fast, r_slow = batch.run(fast), batch.run(slow)
    for name in (
        "rest_position_ft",
        "rest_heading_deg",
        "distance_ft",
        "rest_time_s",
        "stopped",
        "final_speed_mph",
        "final_yaw_rate_deg_s",
        "code",
        "n_samples",
    ):
        a, b = getattr(r_fast, name), getattr(r_slow, name)
        assert np.array_equal(a, b) and a.tobytes() == b.tobytes(), name
    assert 0 < r_fast.stopped.sum() < len(variants)  # pre-crash and post-crash runs


def test_fast_path_equals_single_runs_bit_for_bit():
    # a group against trajectory.simulate itself (not only the per-variant batch path)
    rng = np.random.default_rng(5)
    variants = [shaped_variant(rng, SHAPES[4]) for _ in range(6)]
    res = batch.simulate_batch(CAR, variants)
    for j, v in enumerate(variants):
        tr = simulate(CAR, **v)
        assert tuple(res.rest_position_ft[j]) == tr.rest_position_ft
        assert res.rest_heading_deg[j] == tr.rest_heading_deg
        assert res.rest_time_s[j] == tr.rest_time_s


def test_identical_variants_and_common_inputs_take_the_fast_path(monkeypatch):
    calls = counting_prepare(monkeypatch)
    common = dict(speed_mph=30.0, heading_deg=0.0, tractive_effort_pct=-100)
    fast = batch.prepare_batch(CAR, 50, **common)
    assert len(calls) == 1
    monkeypatch.undo()
    assert_same_bits(fast, batch.prepare_batch(CAR, 50, fast_path=False, **common))


def slide(speed):
    """A plain CAR slide: every one of these falls into one group."""
    return dict(speed_mph=speed, heading_deg=10.0, tractive_effort_pct=-100.0, mu=0.75, dt_s=0.05)


def error_text(variants, **kw):
    with pytest.raises(validate.InputError) as e:
        batch.prepare_batch(CAR, variants, **kw)
    return str(e.value)


@pytest.mark.parametrize(
    "bad, word",
    [
        ({"speed_mph": float("nan")}, "speed_mph"),
        ({"speed_mph": 250.0}, "speed_mph"),
        ({"yaw_rate_deg_s": 2000.0}, "yaw_rate_deg_s"),
        ({"yaw_rate_deg_s": float("-inf")}, "yaw_rate_deg_s"),
        ({"heading_deg": float("nan")}, "heading_deg"),
        ({"velocity_direction_deg": float("inf")}, "velocity_direction_deg"),
        ({"x_ft": 20000.0}, "x_ft"),
        ({"mu": 3.0}, "mu"),
        ({"mu": -0.1}, "mu"),
        ({"speed_mph": 5.0}, "dt_s"),  # 0.05 s leaves < 20 steps of a 5 mph slide
        ({"mu": 1.9}, "dt_s"),  # nor of a 30 mph stop at mu 1.9
    ],
)
def test_bad_value_in_a_fast_group_raises_the_per_variant_message(bad, word):
    variants = [slide(30.0 + 0.1 * j) for j in range(40)]
    variants[23] = {**variants[23], **bad}
    variants[31] = {**variants[31], "speed_mph": -1.0}  # a later bad variant is not reported
    text = error_text(variants)
    assert text == error_text(variants, fast_path=False)
    assert text.startswith(f"variant 23: {word}")


def test_first_bad_variant_is_reported_across_groups_and_kinds_of_error():
    rng = np.random.default_rng(3)
    variants = [shaped_variant(rng, SHAPES[j % 3]) for j in range(30)]
    variants[17] = {**variants[17], "spede_mph": 3.0}  # unknown name
    variants[12] = {**variants[12], "yaw_rate_deg_s": 1500.0}  # in another group, earlier
    text = error_text(variants)
    assert text == error_text(variants, fast_path=False)
    assert text.startswith("variant 12: yaw_rate_deg_s")
    variants[12] = {**variants[12], "yaw_rate_deg_s": 0.0}
    text = error_text(variants)
    assert text == error_text(variants, fast_path=False) and text.startswith("variant 17: ")
