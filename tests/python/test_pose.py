"""Pose from and to numpy: matrices, xyz + quaternion, rpy; composition and inverse."""

import math

import numpy as np
import pytest

import centric
from centric import Pose


def test_matrix_round_trip_is_exact_to_1e_12():
    X = Pose.from_xyz_rpy(0.7, -0.35, 0.15, 0.3, -1.1, 2.4)
    M = X.matrix()
    assert M.shape == (4, 4)
    np.testing.assert_allclose(Pose(M).matrix(), M, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.asarray(Pose.from_matrix(M)), M, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(M[3], [0, 0, 0, 1])


def test_xyz_quaternion_round_trip():
    q = np.array([0.5, 0.5, -0.5, 0.5])  # (w, x, y, z)
    X = Pose([1.0, -2.0, 3.5], q)
    np.testing.assert_allclose(X.translation, [1.0, -2.0, 3.5], rtol=0, atol=1e-12)
    np.testing.assert_allclose(X.quaternion, q, rtol=0, atol=1e-12)
    # A quarter turn about z maps x onto y.
    Rz = Pose.from_quaternion([math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)])
    np.testing.assert_allclose(Rz * np.array([1.0, 0, 0]), [0, 1, 0], rtol=0, atol=1e-12)


def test_rpy_round_trip_and_urdf_convention():
    X = Pose.from_xyz_rpy(0, 0, 0, 0.1, 0.2, 0.3)
    np.testing.assert_allclose(X.rpy(), [0.1, 0.2, 0.3], rtol=0, atol=1e-12)
    c, s = math.cos, math.sin
    Rz = np.array([[c(0.3), -s(0.3), 0], [s(0.3), c(0.3), 0], [0, 0, 1]])
    Ry = np.array([[c(0.2), 0, s(0.2)], [0, 1, 0], [-s(0.2), 0, c(0.2)]])
    Rx = np.array([[1, 0, 0], [0, c(0.1), -s(0.1)], [0, s(0.1), c(0.1)]])
    np.testing.assert_allclose(X.rotation_matrix, Rz @ Ry @ Rx, rtol=0, atol=1e-12)


def test_compose_inverse_and_points_match_the_matrices():
    X_AB = Pose.from_xyz_rpy(1, 2, 3, 0.4, -0.2, 1.0)
    X_BC = Pose.from_xyz_rpy(-0.5, 0.1, 0.2, -1.2, 0.3, 0.7)
    np.testing.assert_allclose((X_AB * X_BC).matrix(), X_AB.matrix() @ X_BC.matrix(), rtol=0, atol=1e-12)
    np.testing.assert_allclose((X_AB * X_AB.inverse()).matrix(), np.eye(4), rtol=0, atol=1e-12)
    p = np.array([0.3, -0.7, 2.0])
    np.testing.assert_allclose(X_AB * p, X_AB.matrix()[:3, :3] @ p + X_AB.translation, rtol=0, atol=1e-12)
    assert X_AB.inverse_times(X_AB * X_BC).is_approx(X_BC, 1e-12, 1e-12)


def test_invalid_inputs_raise_invalid_argument_with_the_cpp_message():
    with pytest.raises(centric.InvalidArgument) as bottom_row:
        Pose(np.diag([1.0, 1.0, 1.0, 2.0]))
    assert str(bottom_row.value) == "Pose: 4x4 matrix bottom row is [0, 0, 0, 2], expected [0, 0, 0, 1]"
    with pytest.raises(centric.InvalidArgument):
        Pose([0, 0, 0], [1.0, 1.0, 0, 0])  # not a unit quaternion
    assert issubclass(centric.InvalidArgument, centric.Error)
    assert issubclass(centric.Error, RuntimeError)
