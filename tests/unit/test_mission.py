"""Missions against closed forms: the reference of a path (eqs. 5-7 hold exactly), a circle
written as a path and as segments, speed profiles and arrival times, waypoint fillets, and
the scenario keys that describe them."""

import math

import numpy as np
import pytest

from tests.helpers.scenarios import KINEMATIC, scenario
from tracker.reference.generator import ReferenceGenerator, Segment
from tracker.reference.mission import build_mission
from tracker.reference.timing import SegmentTiming, SpeedProfile
from tracker.reference.waypoints import waypoint_pieces
from tracker.sim.scenario import ScenarioError, load_scenario

pytestmark = pytest.mark.unit
V, R = 25.0, 500.0
RACETRACK = [(800.0, 0.0, "l"), (300 * math.pi, 1 / 300, "a")] * 2


def test_a_circle_written_as_a_path_and_as_segments_is_the_same_reference_to_1e_6_m():
    """The arc of 360 deg repeated, in closed form, against eq. (29)'s RK4 at 5 Hz."""
    path = build_mission(
        (0, 0, 0), [(2 * math.pi * R, 1 / R, "arc")], True, SpeedProfile([(0, V)]), 500
    )
    gen = ReferenceGenerator(0.0, 0.0, 0.0, [Segment(500.0, V, V / R)], 5.0, "rk4")
    worst = 0.0
    for k in range(2501):
        a, b = gen.pose(), path.pose_at_t(k * 0.2)
        worst = max(worst, math.hypot(a.x_m - b.x_m, a.y_m - b.y_m))
        assert b.omega_radps == pytest.approx(a.omega_radps) and b.v_mps == a.v_mps
        assert b.psi_rad == pytest.approx(a.psi_rad, abs=1e-9)
        gen.advance()
    assert worst < 1e-6


def test_the_reference_of_a_path_obeys_eqs_5_to_7_with_omega_r_v_r_kappa():
    """Central differences of (x_r, y_r, psi_r) on a racetrack flown on a speed profile."""
    prof = SpeedProfile([(0.0, 22.0), (2000.0, 30.0)])
    m = build_mission((0, 0, 0.3), RACETRACK, 2, prof, 400)
    h = 1e-3
    for t in np.linspace(1.0, 300.0, 97):
        p0, p1, p = m.pose_at_t(t - h), m.pose_at_t(t + h), m.pose_at_t(t)
        assert (p1.x_m - p0.x_m) / (2 * h) == pytest.approx(p.v_mps * math.cos(p.psi_rad), abs=1e-4)
        assert (p1.y_m - p0.y_m) / (2 * h) == pytest.approx(p.v_mps * math.sin(p.psi_rad), abs=1e-4)
        _, _, _, kappa = m.geometry.pose_at(m.s_at(t))
        assert p.omega_radps == pytest.approx(p.v_mps * kappa)
        if abs(m.s_at(t) - 800) > 1 and kappa:  # away from a curvature step
            assert (p1.psi_rad - p0.psi_rad) / (2 * h) == pytest.approx(p.omega_radps, rel=1e-6)


def test_a_speed_profile_is_linear_in_arc_length_and_its_schedule_is_ds_dt_equal_v():
    prof = SpeedProfile([(0.0, 22.0), (2000.0, 30.0), (3000.0, 24.0)])
    t = np.linspace(0.0, 200.0, 20_001)
    s = np.asarray(prof.s_at(t))
    ds = np.gradient(s, t)[1:-1]  # central differences
    assert np.abs(ds / prof.v_at_s(s[1:-1]) - 1.0).max() < 1e-4
    assert prof.v_at_s(1000.0) == pytest.approx(26.0)
    assert prof.t_at(s[::997]) == pytest.approx(t[::997], abs=1e-9)
    # beyond the last knot its V_r is held
    assert prof.s_at(prof.t_at(3000.0) + 10.0) == pytest.approx(3240.0)


def test_segment_timing_integrates_v_r_of_t_and_inverts_it():
    segs = [Segment(10.0, 20.0, 0.0, 30.0), Segment(5.0, 30.0, 0.1)]
    tm = SegmentTiming(segs)
    assert tm.s_at(10.0) == pytest.approx(250.0) and tm.s_at(20.0) == pytest.approx(550.0)
    assert tm.t_at(np.array([100.0, 250.0, 400.0])) == pytest.approx([4.49489743, 10.0, 15.0])


def test_arrive_at_is_the_constant_v_r_that_ends_the_repeated_path_then():
    m = build_mission((0, 0, 0), RACETRACK, 3, 300.0, 400)
    lap = 2 * 800 + 2 * 300 * math.pi
    assert m.length_m == pytest.approx(3 * lap)
    assert m.timing.v_at_s(0.0) == pytest.approx(3 * lap / 300.0)
    assert m.timing.t_at(m.end_s_m) == pytest.approx(300.0)
    with pytest.raises(ValueError, match="arrive_at_s"):
        build_mission((0, 0, 0), RACETRACK, True, 300.0, 400)


def test_a_negative_arc_angle_turns_left():
    """{arc: {radius_m: 200, angle_deg: -90}} from heading north: the path ends 200 m north and
    200 m west (y = -200), heading west, with omega_r = -V_r / R."""
    scn = scenario(
        _path_scenario(
            {"path": [{"arc": {"radius_m": 200, "angle_deg": -90}}], "speed": {"v_r_mps": 20}},
            duration_s=20,
        )
    )
    m = scn.mission()
    x, y, chi, kappa = m.geometry.pose_at(m.length_m)
    assert (x, y, chi) == pytest.approx((200.0, -200.0, -math.pi / 2))
    assert m.pose_at_t(1.0).omega_radps == pytest.approx(-20.0 / 200.0)


def test_a_repeat_of_a_path_that_does_not_close_is_refused():
    with pytest.raises(ValueError, match=r"trajectory\.repeat: the path does not close"):
        build_mission((0, 0, 0), RACETRACK[:3], 2, SpeedProfile([(0, V)]), 100)


def test_waypoint_fillets_are_tangent_arcs_passing_r_sec_half_turn_minus_r_from_the_corner():
    """A right angle: the fillet's midpoint is R (sqrt 2 - 1) from the waypoint, its ends R
    tan 45 deg = R from it along each leg; the path starts at the first point toward the
    second."""
    for radius in (100.0, 250.0):
        start, pieces, marks = waypoint_pieces([[0, 0], [1000, 0], [1000, 800]], radius)
        assert start == pytest.approx((0.0, 0.0, 0.0))
        m = build_mission(start, pieces, 1, SpeedProfile([(0, V)]), 100, "waypoints", marks)
        wp2 = next(k for k in m.marks if k.label == "waypoint 2")
        x, y, chi, kappa = m.geometry.pose_at(wp2.s_m)
        assert math.hypot(x - 1000.0, y) == pytest.approx(radius * (math.sqrt(2) - 1))
        assert kappa == pytest.approx(1 / radius)  # north then east: a right turn
        assert m.geometry.pose_at(1000.0 - radius)[:3] == pytest.approx((1000 - radius, 0, 0))
        end = m.geometry.pose_at(m.length_m)
        assert end[:3] == pytest.approx((1000.0, 800.0, math.pi / 2))
        assert m.length_m == pytest.approx(1800 - 2 * radius + radius * math.pi / 2)


def test_a_fillet_that_does_not_fit_is_refused_naming_the_waypoint():
    with pytest.raises(ValueError, match=r"fillet_radius_m: the 150 m fillet at waypoint 3 \[600"):
        waypoint_pieces([[0, 0], [0, 1000], [600, 1000], [600, 900]], 150)
    with pytest.raises(ValueError, match="reverses at waypoint 2"):
        waypoint_pieces([[0, 0], [0, 1000], [0, 0]], 150)


def _path_scenario(traj: dict, **changes) -> dict:
    raw = dict(KINEMATIC, trajectory=traj)
    raw.update(changes)
    return raw


@pytest.mark.parametrize(
    ("traj", "key"),
    [
        ({"path": [{"line": {"length_m": 100}}]}, "speed"),
        (
            {
                "path": [{"line": {"length_m": 100}}],
                "segments": [{"duration_s": 9, "v_r_mps": 25}],
                "speed": {"v_r_mps": 25},
            },
            "exactly one of segments, path or waypoints",
        ),
        (
            {
                "path": [{"line": {"length_m": 100}, "arc": {"radius_m": 50, "angle_deg": 90}}],
                "speed": {"v_r_mps": 25},
            },
            "exactly one of line or arc",
        ),
        (
            {"path": [{"arc": {"radius_m": 50, "angle_deg": 0}}], "speed": {"v_r_mps": 25}},
            "angle_deg",
        ),
        (
            {"path": [{"line": {"length_m": 100}}], "speed": {"v_r_mps": 25, "arrive_at_s": 9}},
            "exactly one of v_r_mps, arrive_at_s or profile",
        ),
        ({"segments": [{"duration_s": 9, "v_r_mps": 25}], "repeat": 2}, "repeat"),
        ({"segments": [{"duration_s": 9, "v_r_mps": 25}], "repeat": True}, "repeat"),
        (
            {"path": [{"line": {"length_m": 100}}], "speed": {"v_r_mps": 25}, "method": "euler"},
            "method: applies to segments",
        ),
        (
            {
                "waypoints": {
                    "points": [[0, 0], [0, 1000], [600, 1000], [600, 900]],
                    "fillet_radius_m": 150,
                },
                "speed": {"v_r_mps": 25},
            },
            "trajectory.waypoints.fillet_radius_m",
        ),
        (
            {"path": [{"line": {"length_m": 100}}], "repeat": True, "speed": {"v_r_mps": 25}},
            "trajectory.repeat: the path does not close",
        ),
    ],
)
def test_malformed_trajectories_are_one_line_naming_the_key(tmp_path, traj, key):
    import yaml

    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(_path_scenario(traj)))
    with pytest.raises(ScenarioError, match=key) as exc:
        load_scenario(f)
    assert "\n" not in str(exc.value)


def test_a_path_scenario_flies_its_pieces_as_equivalent_segments_for_the_design():
    scn = scenario(
        _path_scenario(
            {
                "path": [{"line": {"length_m": 500}}, {"arc": {"radius_m": 250, "angle_deg": -90}}],
                "speed": {"profile": [{"s_m": 0, "v_r_mps": 20}, {"s_m": 500, "v_r_mps": 30}]},
            },
            duration_s=60,
        )
    )
    segs = scn.segments()
    assert segs[0].v_r_mps == 20 and segs[0].v_r_end_mps == pytest.approx(30.0)
    assert segs[1].omega_r_radps == pytest.approx(-30.0 / 250)
    assert segs[0].duration_s == pytest.approx(math.log(30 / 20) / (10 / 500))
