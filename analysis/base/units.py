"""Unit conversions and standard constants, each with its citation (SI and US customary, feet-slug-second).

Each converter ``a_to_b(x)`` takes a value in unit ``a`` (a float or an array_like) and returns it in unit ``b``:
a float for a scalar, a float array of the same shape otherwise. Their docstrings stay one line, the units in
brackets (``Length [ft] -> [m].``), as the units test asks.

References
----------
.. [1] B. N. Taylor and A. Thompson, "Guide for the Use of the International System of Units (SI)", NIST Special
   Publication 811, 2008 edition, Appendix B (conversion factors).
"""

from __future__ import annotations

import numpy as np

__all__ = ["FT", "LB", "SLUG", "KNOT", "G0", "G0_FT", "RHO0", "RHO0_SLUG_FT3", "LBF", "INCH", "UNIT_SYSTEMS", "SPEED_UNITS", "WEIGHT_UNITS", "LENGTH_UNITS", "ft_to_m", "m_to_ft",
           "kg_to_slug", "slug_to_kg", "knots_to_ft_s", "ft_s_to_knots", "m2_to_ft2", "ft2_to_m2",
           "deg_to_rad", "rad_to_deg"]

#: International foot [m], exact (International Yard and Pound Agreement, 1959).
FT = 0.3048

#: International avoirdupois pound (mass) [kg], exact (International Yard and Pound Agreement, 1959).
LB = 0.45359237

#: Standard acceleration of gravity [m/s^2], exact (3rd CGPM, 1901; ISO 80000-3).
G0 = 9.80665

#: Standard acceleration of gravity in [ft/s^2]: G0 / FT = 32.1740...
G0_FT = G0 / FT

#: Slug [kg]: the mass accelerated 1 ft/s^2 by 1 lbf = LB * G0 / FT = 14.5939029... kg (NIST SP 811, App. B).
SLUG = LB * G0 / FT

#: Knot [m/s]: one international nautical mile (1852 m, 1929) per hour, 1852/3600 m/s (NIST SP 811, App. B).
KNOT = 1852.0 / 3600.0

#: ISA sea-level air density [kg/m^3] (ISO 2533:1975, ICAO Doc 7488).
RHO0 = 1.225

#: ISA sea-level air density in [slug/ft^3]: RHO0 * FT^3 / SLUG = 0.0023769...
RHO0_SLUG_FT3 = RHO0 * FT**3 / SLUG

#: Inch [m], exact (International Yard and Pound Agreement, 1959).
INCH = 0.0254

#: Pound-force [N]: LB * G0 = 4.4482216152605 N, exact (NIST SP 811, App. B).
LBF = LB * G0

#: Speed units a set or criteria file may state, and their factor to [m/s].
SPEED_UNITS = {"m/s": 1.0, "kt": KNOT, "ft/s": FT}
#: Weight units and their factor to [N].
WEIGHT_UNITS = {"N": 1.0, "lbf": LBF}
#: Length units (altitude, cg) and their factor to [m].
LENGTH_UNITS = {"m": 1.0, "ft": FT, "in": INCH}

#: Unit systems of a model file: length unit, velocity unit, gravity unit and standard gravity [length/s^2]
#: (ISO 80000-3).
UNIT_SYSTEMS = {
    "ft-slug": {"length": "ft", "velocity": "ft/s", "accel": "ft/s^2", "g0": G0_FT},
    "SI": {"length": "m", "velocity": "m/s", "accel": "m/s^2", "g0": G0},
}


def ft_to_m(x):
    """Length [ft] -> [m]."""
    return np.asarray(x, dtype=float) * FT if np.ndim(x) else float(x) * FT


def m_to_ft(x):
    """Length [m] -> [ft]."""
    return np.asarray(x, dtype=float) / FT if np.ndim(x) else float(x) / FT


def kg_to_slug(m):
    """Mass [kg] -> [slug]."""
    return np.asarray(m, dtype=float) / SLUG if np.ndim(m) else float(m) / SLUG


def slug_to_kg(m):
    """Mass [slug] -> [kg]."""
    return np.asarray(m, dtype=float) * SLUG if np.ndim(m) else float(m) * SLUG


def knots_to_ft_s(v):
    """Speed [kt] -> [ft/s]."""
    return np.asarray(v, dtype=float) * KNOT / FT if np.ndim(v) else float(v) * KNOT / FT


def ft_s_to_knots(v):
    """Speed [ft/s] -> [kt]."""
    return np.asarray(v, dtype=float) * FT / KNOT if np.ndim(v) else float(v) * FT / KNOT


def m2_to_ft2(a):
    """Area [m^2] -> [ft^2]."""
    return np.asarray(a, dtype=float) / FT**2 if np.ndim(a) else float(a) / FT**2


def ft2_to_m2(a):
    """Area [ft^2] -> [m^2]."""
    return np.asarray(a, dtype=float) * FT**2 if np.ndim(a) else float(a) * FT**2


def deg_to_rad(a):
    """Angle [deg] -> [rad]."""
    return np.radians(a) if np.ndim(a) else float(np.radians(a))


def rad_to_deg(a):
    """Angle [rad] -> [deg]."""
    return np.degrees(a) if np.ndim(a) else float(np.degrees(a))
