"""Where a run with ZYX Euler angles stops: near the gimbal lock θ = ±π/2 of eqs. 2.84–2.87.

Numbers only (no symengine), so that a warm run's start check (``check/euler_singularity.py``)
and the schema (``schema/vehicle_section.py``) read the same value the symbolic stop conditions
are built from (``system/rigid_bodies.euler_singularity_stops``).
"""

from __future__ import annotations

from fractions import Fraction

# A free joint's (or a 6-DOF Euler-angle vehicle's) run stops where |cos θ| falls to this, from either
# side (θ within 0.06° of ±π/2). The motion touches the pole tangentially (θ turns back while φ and ψ jump
# by π), so cos θ itself rarely changes sign; near the pole E_d (2.85) has det cos θ, the Euler rates grow
# like 1/cos θ and the mass matrix's condition number like 1/cos² θ (1e6 here).
EULER_SINGULARITY_COS = Fraction(1, 1000)
SINGULARITY_SUFFIX = "_euler_singularity"  # the name of those stop conditions: ``<body>_euler_singularity``
