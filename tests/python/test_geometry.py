import math

import pytest

import tread


def test_pose_fields_and_wrap():
    p = tread.Pose2(1.0, 2.0, 3 * math.pi / 2)
    assert (p.x, p.y) == (1.0, 2.0)
    assert p.heading == pytest.approx(-math.pi / 2)
    assert tuple(p) == (p.x, p.y, p.heading)


def test_compose_inverse_round_trip():
    a = tread.Pose2(1.0, -2.0, 0.7)
    b = tread.Pose2(0.3, 0.1, -0.2)
    back = a.compose(b).relative_to(a)
    assert back.x == pytest.approx(b.x) and back.y == pytest.approx(b.y)
    assert back.heading == pytest.approx(b.heading)


def test_exp_log_round_trip():
    t = tread.Twist2(1.0, 0.2, 0.5)
    back = tread.log(tread.exp(t))
    assert (back.dx, back.dy, back.dtheta) == pytest.approx((1.0, 0.2, 0.5))


def test_quarter_circle():
    p = tread.exp(tread.Twist2(math.pi / 2, 0.0, math.pi / 2))
    assert (p.x, p.y, p.heading) == pytest.approx((1.0, 1.0, math.pi / 2))


def test_wrap_angle():
    assert tread.wrap_angle(-math.pi) == pytest.approx(math.pi)


def test_version_is_the_cmake_version():
    import pathlib
    import re

    cmake = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    assert tread.__version__ == re.search(r"project\(tread VERSION ([0-9.]+)", cmake).group(1)


def test_unit_conversions():
    assert tread.in_to_m(1.0) == 0.0254
    assert tread.m_to_in(0.0254) == pytest.approx(1.0)
    assert tread.deg_to_rad(180.0) == pytest.approx(math.pi)
    assert tread.rad_to_deg(math.pi / 2) == pytest.approx(90.0)
