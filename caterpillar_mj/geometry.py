"""Analytic relations of one segment (thesis 6.2-6.3, Appendix A/B; docs/equations.md sections 1, 4, 5, 9).

Symbols: b bar length (m), s strut length (m), theta bending angle (rad, > 0 when the top cable is
the longer), beta shear angle (rad), L1 / L2 top / bottom cable lengths (m), h leg length below the
bar bottom (m), alpha segment angle (rad, pi/2 for a rectangle). All functions accept numpy arrays.
"""

from __future__ import annotations

import math

import numpy as np


def cable_lengths(s_m, theta_rad, bar_length_m):
    """Pure bending (6.18): L1 = s + b sin(theta/2), L2 = s - b sin(theta/2)."""
    d = bar_length_m * np.sin(np.asarray(theta_rad) / 2)
    return s_m + d, s_m - d


def strut_and_bending(l1_m, l2_m, bar_length_m):
    """Inverse of :func:`cable_lengths`: s = (L1 + L2)/2, theta = 2 asin((L1 - L2)/(2b))."""
    l1, l2 = np.asarray(l1_m), np.asarray(l2_m)
    ratio = np.clip((l1 - l2) / (2 * bar_length_m), -1.0, 1.0)
    return 0.5 * (l1 + l2), 2 * np.arcsin(ratio)


def segment_angle_rad(l1_m, l2_m, bar_length_m):
    """Appendix B segment angle: cos(alpha) = (L2 - L1)/(2b); alpha = pi/2 + theta/2."""
    ratio = np.clip((np.asarray(l2_m) - np.asarray(l1_m)) / (2 * bar_length_m), -1.0, 1.0)
    return np.arccos(ratio)


def segment_area_m2(s_m, bar_length_m, beta_rad=0.0):
    """Area of a segment (6.7): S = s b cos(beta)."""
    return np.asarray(s_m) * bar_length_m * np.cos(beta_rad)


def single_segment_lengths(l1_m, l2_m, target_angle_rad, bar_length_m, leg_length_m):
    """Appendix B single-segment algorithm: new cable lengths for a target segment angle. The feet
    are pinned a distance d = L2 + 2 h cos(alpha) apart; the segment is an isosceles trapezoid. For
    the target alpha': L1' = d - 2 (h + b) cos(alpha'), L2' = d - 2 h cos(alpha'); returns
    (L1', L2') in metres."""
    b, h = bar_length_m, leg_length_m
    alpha = segment_angle_rad(l1_m, l2_m, b)
    d = np.asarray(l2_m) + 2 * h * np.cos(alpha)
    ca = np.cos(target_angle_rad)
    return d - 2 * (h + b) * ca, d - 2 * h * ca


# --- softness of the final segment (6.15-6.17), posterior bar fixed, L01 = L02 = L0 ----------

def axial_strut_length_m(rest_length_m, force_n, stiffness_n_m):
    """Axial compression F (6.15): s = L0 - F / (2K) (F > 0 compresses)."""
    return rest_length_m - np.asarray(force_n) / (2 * stiffness_n_m)


def axial_limit_n(strut_force_n):
    """A compressive axial load above F_s0 slackens both cables."""
    return strut_force_n


def bending_torque_angle_rad(torque_n_m, stiffness_n_m, bar_length_m):
    """Bending torque M (6.16): theta = asin(2 M / (K b^2))."""
    return np.arcsin(np.clip(2 * np.asarray(torque_n_m) / (stiffness_n_m * bar_length_m ** 2), -1, 1))


def bending_torque_limit_n_m(strut_force_n, bar_length_m, theta_rad=0.0):
    """|M| < (F_s0 b / 2) cos(theta / 2): beyond it one cable goes slack."""
    return 0.5 * strut_force_n * bar_length_m * np.cos(np.asarray(theta_rad) / 2)


def bending_force_angle_rad(force_n, rest_length_m, stiffness_n_m, bar_length_m):
    """Bending force F normal to the strut (6.17): theta ~ F L0 / (K b^2)."""
    return np.asarray(force_n) * rest_length_m / (stiffness_n_m * bar_length_m ** 2)


def bending_force_limit_n(strut_force_n, rest_length_m, bar_length_m, theta_rad=0.0):
    """|F| < F_s0 b cos(theta / 2) / L0."""
    return strut_force_n * bar_length_m * np.cos(np.asarray(theta_rad) / 2) / rest_length_m


def shear_angle_under_lateral_force_rad(force_n, strut_length_m, shear_stiffness_n_m_rad):
    """With finite K_M a lateral force shears the segment: beta ~ F s / (2 K_M)."""
    return np.asarray(force_n) * strut_length_m / (2 * shear_stiffness_n_m_rad)


# --- force development of a cable (Table 8.2) ------------------------------------------------

def tetanic_fraction(time_s, tau_s, stiffness_relaxed_n_m, stiffness_shrunk_n_m):
    """Isometric tension rise at L = L0r after a 0 -> 1 command step, as a fraction of its peak.
    cf = 1 - exp(-t / tau); f = (r cf + cf^2) / (1 + r) with r = Kmin / (Kmax - Kmin)."""
    cf = 1.0 - np.exp(-np.asarray(time_s) / tau_s)
    r = stiffness_relaxed_n_m / (stiffness_shrunk_n_m - stiffness_relaxed_n_m)
    return (r * cf + cf ** 2) / (1 + r)


def tetanic_time_to_fraction_s(fraction, tau_s, stiffness_relaxed_n_m, stiffness_shrunk_n_m):
    """Time (s) for :func:`tetanic_fraction` to reach ``fraction`` (solves the quadratic in cf)."""
    r = stiffness_relaxed_n_m / (stiffness_shrunk_n_m - stiffness_relaxed_n_m)
    # cf^2 + r cf - fraction (1 + r) = 0
    cf = (-r + math.sqrt(r * r + 4 * fraction * (1 + r))) / 2
    return -tau_s * math.log(1.0 - cf)


# --- cable tensions of the loaded final segment (6.14-6.17) ----------------------------------

def axial_tension_n(strut_force_n, force_n):
    """Axial compression F (6.15): T1 = T2 = (F_s0 - F) / 2 (N); < 0 means slack."""
    return 0.5 * (strut_force_n - np.asarray(force_n))


def bending_tensions_n(strut_force_n, stiffness_n_m, bar_length_m, theta_rad):
    """Pure bending at s = L0 (6.16-6.18): T1,2 = F_s0/2 +- K b sin(theta/2) (N), top first."""
    d = stiffness_n_m * bar_length_m * np.sin(np.asarray(theta_rad) / 2)
    return 0.5 * strut_force_n + d, 0.5 * strut_force_n - d
