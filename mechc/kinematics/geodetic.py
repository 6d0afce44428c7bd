"""WGS-84 navigation frames (notes §2.17): NED positions to ECEF and to latitude, longitude, height.

Geodetic (latitude μ, longitude l, height h) to ECEF (eq. 2.113):

    x_e = (N + h) cos μ cos l,   y_e = (N + h) cos μ sin l,   z_e = (r_p²/r_e² N + h) sin μ,
    N = r_e² / √(r_e² cos² μ + r_p² sin² μ),

and NED to ECEF by the rotation of eq. 2.114, R_n^e(l, μ) = R_{z,l} R_{y,−μ−π/2}:

    r^e = r_O^e + R_n^e(l_O, μ_O) r^n,      r^n = R_n^e(l_O, μ_O)ᵀ (r^e − r_O^e).

(The notes print the last row of R_n^e as (0, 0, −sin μ); it is (cos μ, 0, −sin μ): the columns are the
north axis (−sin μ cos l, −sin μ sin l, cos μ), east (−sin l, cos l, 0) and down −(cos μ cos l, cos μ sin l, sin μ).)

The notes round the polar semi-axis to r_p = 6356752 m; WGS-84 defines r_e = 6378137 m and the
flattening f = 1/298.257223563, so r_p = r_e (1 − f) = 6356752.314245 m, used here (a 0.3 m
difference in r_p moves heights by up to 0.3 m). ECEF back to geodetic has no closed form in μ;
it is solved by the fixed-point iteration μ ← atan2(z_e, p (1 − e² N/(N + h))), p = √(x_e² + y_e²),
with h = p cos μ + z_e sin μ − r_e²/N (exact for any μ, also near the poles), from the start
μ = atan2(z_e, p (1 − e²)); it converges by a factor of about e² h/r_e per step near the surface
and is run until μ changes by less than 1e-15 rad (at most ``MAX_ITERATIONS``).

``geodetic_columns`` is the hook for any formulation that has NED positions (``bodies:`` with a
``navigation`` origin, vehicles): NED columns in, latitude/longitude/height and ECEF columns out.
Plain numpy over arrays; angles in the arguments and results of the public functions are degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EQUATORIAL_RADIUS = 6378137.0  # r_e, m (WGS-84)
FLATTENING = 1.0 / 298.257223563  # f (WGS-84)
POLAR_RADIUS = EQUATORIAL_RADIUS * (1.0 - FLATTENING)  # r_p = 6356752.314245 m
ECCENTRICITY_SQUARED = FLATTENING * (2.0 - FLATTENING)  # e² = 1 − r_p²/r_e²
MAX_ITERATIONS = 10


@dataclass(frozen=True)
class GeodeticOrigin:
    """The origin O of the NED frame: latitude and longitude in degrees, height above the ellipsoid in metres."""

    latitude: float
    longitude: float
    height: float = 0.0


def prime_vertical_radius(latitude_rad):
    """N(μ) = r_e² / √(r_e² cos² μ + r_p² sin² μ) (after eq. 2.113)."""
    c, s = np.cos(latitude_rad), np.sin(latitude_rad)
    return EQUATORIAL_RADIUS**2 / np.sqrt(EQUATORIAL_RADIUS**2 * c * c + POLAR_RADIUS**2 * s * s)


def geodetic_to_ecef(latitude, longitude, height):
    """(x_e, y_e, z_e) in metres of eq. 2.113; angles in degrees."""
    mu, l = np.radians(latitude), np.radians(longitude)
    N = prime_vertical_radius(mu)
    return ((N + height) * np.cos(mu) * np.cos(l), (N + height) * np.cos(mu) * np.sin(l),
            (POLAR_RADIUS**2 / EQUATORIAL_RADIUS**2 * N + height) * np.sin(mu))  # fmt: skip


def ned_rotation(latitude, longitude) -> np.ndarray:
    """R_n^e(l, μ) of eq. 2.114 (NED components to ECEF components); angles in degrees."""
    mu, l = np.radians(latitude), np.radians(longitude)
    cl, sl, cm, sm = np.cos(l), np.sin(l), np.cos(mu), np.sin(mu)
    return np.array([[-cl * sm, -sl, -cl * cm], [-sl * sm, cl, -sl * cm], [cm, 0.0, -sm]])


def ned_to_ecef(north, east, down, origin: GeodeticOrigin):
    """ECEF coordinates of NED positions relative to ``origin``: r^e = r_O^e + R_n^e r^n."""
    R = ned_rotation(origin.latitude, origin.longitude)
    o = geodetic_to_ecef(origin.latitude, origin.longitude, origin.height)
    n, e, d = (np.asarray(v, dtype=np.float64) for v in (north, east, down))
    return tuple(o[k] + R[k, 0] * n + R[k, 1] * e + R[k, 2] * d for k in range(3))


def ecef_to_geodetic(x, y, z):
    """(latitude°, longitude°, height m) of ECEF points, by the iteration of the module docstring."""
    x, y, z = (np.asarray(v, dtype=np.float64) for v in (x, y, z))
    p = np.hypot(x, y)
    mu = np.arctan2(z, p * (1.0 - ECCENTRICITY_SQUARED))
    for _ in range(MAX_ITERATIONS):
        N = prime_vertical_radius(mu)
        h = p * np.cos(mu) + z * np.sin(mu) - EQUATORIAL_RADIUS**2 / N
        updated = np.arctan2(z, p * (1.0 - ECCENTRICITY_SQUARED * N / (N + h)))
        converged = np.all(np.abs(updated - mu) < 1e-15)
        mu = updated
        if converged:
            break
    N = prime_vertical_radius(mu)
    h = p * np.cos(mu) + z * np.sin(mu) - EQUATORIAL_RADIUS**2 / N
    return np.degrees(mu), np.degrees(np.arctan2(y, x)), h


def geodetic_columns(north, east, down, origin: GeodeticOrigin) -> dict[str, np.ndarray]:
    """The hook: NED position columns (m) to ``latitude``, ``longitude`` (°), ``height`` (m) and ``ecef_x/y/z`` (m)."""
    xe, ye, ze = ned_to_ecef(north, east, down, origin)
    latitude, longitude, height = ecef_to_geodetic(xe, ye, ze)
    return {"latitude": latitude, "longitude": longitude, "height": height, "ecef_x": xe, "ecef_y": ye, "ecef_z": ze}
