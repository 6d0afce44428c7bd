"""The model format's ``navigation`` section (pydantic): the geodetic origin of a NED world frame."""

from __future__ import annotations

from pydantic import Field

from .field_types import _Spec


class GeodeticOriginSpec(_Spec):
    """Where the NED frame's origin is on the WGS-84 ellipsoid."""

    latitude: float = Field(ge=-90.0, le=90.0, description="Geodetic latitude in degrees, north positive.")
    longitude: float = Field(ge=-180.0, le=360.0, description="Longitude in degrees, east positive.")
    height: float = Field(0.0, description="Height above the WGS-84 ellipsoid in metres.")


class NavigationSpec(_Spec):
    """The world frame of `bodies` (or a `vehicle`'s) is North-East-Down at `origin` (notes sec. 2.17)."""

    origin: GeodeticOriginSpec = Field(description="The geodetic origin {latitude, longitude, height} of the NED frame.")
    bodies: list[str] | None = Field(
        None, description="The bodies whose origins get latitude, longitude, height and ECEF outputs and a track on "
        "the map (default: every body on a free joint). Not with `vehicle:`: the vehicle itself is tracked."
    )
