"""A validated mechanism turned into T, V, M, p, generalised forces and point outputs.

The bodies of the model (``schema/mechanism.py``) become ``kinematics.Body`` objects of
symengine expressions; ``kinematics`` derives the frames (2.51, 2.63), the energies
(4.48, 4.55), the mass matrix and momenta, the generalised forces of the loads by
virtual work (4.13) and the motion of the named points (2.102, 2.106, 2.109). Hand-written
`lagrangian` terms (springs, extra inertia) are added to the derived ones.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from fractions import Fraction
from functools import partial

import symengine as se

from ..expr.symbolic import to_symengine
from ..kinematics.rigid_body_energy import gravity_potential, rigid_body_energy
from ..kinematics._linear import IDENTITY, ZERO, ZERO_VECTOR, mat_vec, transpose
from ..kinematics.inertia import centre_of_mass_inertia, inertia_matrix, shape_inertia
from ..kinematics.rigid_body_energy import generalised_force, motion_of
from ..kinematics.dalembert import bias_acceleration, bias_forces
from ..kinematics.rotation import about_axis, zyx
from ..kinematics.gimbal_lock import EULER_SINGULARITY_COS as _COS
from ..kinematics.gimbal_lock import SINGULARITY_SUFFIX as SINGULARITY_SUFFIX
from ..kinematics.tree import Body, Joint, body_frames
from .deferred import Deferred
from .mechanical_system import AttitudeStates, MechanicalSystem, StopExpression
from .internal_symbols import internal_symbol

QUATERNION_NORM_SUFFIX = "_quaternion_norm"  # the output |q| of a body's quaternion attitude
# Where a free joint's run stops (``kinematics/gimbal_lock.py``), as a symengine number.
EULER_SINGULARITY_COS = se.Rational(_COS.numerator, _COS.denominator)


def euler_singularity_stops(body: str, pitch) -> tuple[StopExpression, StopExpression]:
    """The two zero crossings that end a run where |cos θ| falls to EULER_SINGULARITY_COS, one per side of the pole.

    cos θ − ε falling catches the pitch coming from cos θ > 0 (θ → +π/2 from below, −π/2 from above), cos θ + ε
    rising the pitch coming from cos θ < 0 (θ → +π/2 from above, −π/2 from below). Each value changes sign on
    entering the band |cos θ| ≤ ε from its side, even when one step jumps the whole band, which a single event
    |cos θ| − ε would not. Both carry the name ``<body>_euler_singularity``.
    """
    name = body + SINGULARITY_SUFFIX
    return StopExpression(name, se.cos(pitch) - EULER_SINGULARITY_COS, -1), \
        StopExpression(name, se.cos(pitch) + EULER_SINGULARITY_COS, 1)  # fmt: skip


def exact_axis(axis, build=None) -> tuple:
    """A unit axis, exact: ±e_k stays integer, others are divided by their exact norm.

    Numbers become rationals; expressions of the parameters (``build`` turns them into
    symengine) stay symbolic, so the axis follows the run's parameter values.
    """
    parts = [se.Rational(Fraction(str(c)).numerator, Fraction(str(c)).denominator) if isinstance(c, (int, float))
             else build(c) for c in axis]  # fmt: skip
    norm_squared = sum((c * c for c in parts), se.Integer(0))
    if norm_squared == 1:
        return tuple(parts)
    norm = se.sqrt(norm_squared)
    return tuple(c / norm for c in parts)


def mechanism_bodies(mechanism, symbols) -> tuple[list[Body], dict]:
    """The ``kinematics.Body`` of every declared body, and each body's shape with built dimensions."""
    build = lambda e: to_symengine(e, symbols)  # noqa: E731
    vec = lambda v: tuple(build(c) for c in v) if v is not None else ZERO_VECTOR  # noqa: E731
    bodies, shapes = [], {}
    for decl in mechanism.bodies:
        mass = build(decl.mass)
        centre = vec(decl.centre_of_mass)
        orientation = IDENTITY
        if decl.orientation_axis is not None:
            orientation = about_axis(exact_axis(decl.orientation_axis, build), build(decl.orientation_angle))
        elif decl.orientation_zyx is not None:
            orientation = zyx(*vec(decl.orientation_zyx))
        shape = None
        if decl.shape is not None:
            dims = {k: (vec(v) if k == "size" else build(v)) if k != "axis" else v for k, v in decl.shape.dimensions.items()}
            shape = (decl.shape.kind, dims)
            shapes[decl.name] = shape
        inertia = _inertia(decl.inertia, mass, centre, shape, build)
        attitude = attitude_states(decl)
        joint = Joint(decl.joint.kind, exact_axis(decl.joint.axis, build) if decl.joint.axis else None,
                      tuple(build(c) for c in decl.joint.coordinates),
                      attitude.quaternion if attitude else (), attitude.angular_velocity if attitude else ())  # fmt: skip
        bodies.append(Body(decl.name, decl.parent, joint, vec(decl.offset), orientation, mass, centre, inertia))
    return bodies, shapes


def attitude_states(decl) -> AttitudeStates | None:
    """The quaternion and angular-velocity symbols of a body with a quaternion attitude (named by the schema)."""
    if decl.joint.attitude != "quaternion":
        return None
    names = decl.joint.state_names(decl.name)
    return AttitudeStates(decl.name, tuple(se.Symbol(n) for n in names[:4]), tuple(se.Symbol(n) for n in names[4:]))


def _inertia(spec, mass, centre, shape, build):
    if spec is None:
        return tuple(tuple(ZERO for _ in range(3)) for _ in range(3))
    if spec == "shape":
        return shape_inertia(shape[0], mass, shape[1])
    about, values, products = spec
    if isinstance(values[0], tuple):
        matrix = tuple(tuple(build(c) for c in row) for row in values)
    else:
        matrix = inertia_matrix([build(c) for c in values], [build(c) for c in products] if products else (0, 0, 0))
    return matrix if about == "centre_of_mass" else centre_of_mass_inertia(matrix, mass, centre)


def with_mechanism(system: MechanicalSystem, mechanism, symbols) -> MechanicalSystem:
    """``system`` with the mechanism's energies, M, p, loads, point outputs and body poses added."""
    attitudes = tuple(a for a in (attitude_states(decl) for decl in mechanism.bodies) if a is not None)
    system = replace(system, attitudes=attitudes)
    t = system.time
    # With quaternion attitudes the velocities u = (q̇, ω) are not the rates of the positions (q, quaternions):
    # everything below takes q̇ = N(q) u (``position_rates``) for the chain rule and u for the Jacobians.
    q, qd = system.positions, system.velocities
    qdot = system.position_rates if attitudes else None
    chain = qdot if attitudes else qd
    bodies, shapes = mechanism_bodies(mechanism, symbols)
    frames = body_frames(bodies, q, chain, t)
    gravity = tuple(to_symengine(g, symbols) for g in mechanism.gravity) if mechanism.gravity else ZERO_VECTOR
    gravity_part = gravity_potential(bodies, frames, gravity)

    # Hand-written terms L₀ (springs, rotors): p₀ = ∂L₀/∂q̇, M₀ = ∂p₀/∂q̇.
    extra = system.lagrangian
    extra_momenta = [extra.diff(r) if r in extra.free_symbols else ZERO for r in qd]
    n = len(qd)
    extra_hamiltonian = sum((p * r for p, r in zip(extra_momenta, qd)), ZERO) - extra
    potential = gravity_part + system.potential
    # A tree (below) is simulated by the articulated-body recursion: its expanded T, H, M, p and h
    # are built when something reads them (deferred.py); otherwise they are built now.
    tree_applies = not set(qd) & extra.free_symbols and not attitudes
    expanded = Deferred(partial(_expanded_statement, bodies, frames, system, extra_momenta, extra_hamiltonian,
                                potential, gravity, qdot))  # fmt: skip
    if tree_applies:
        part = lambda name: Deferred(partial(_part, expanded, name))  # noqa: E731
        kinetic, lagrangian, hamiltonian = part("kinetic"), part("lagrangian"), part("hamiltonian")
        mass, momenta, bias = part("mass_matrix"), part("momenta"), part("bias_forces")
    else:
        built = expanded.value()
        kinetic, lagrangian, hamiltonian = built.kinetic, built.lagrangian, built.hamiltonian
        mass, momenta, bias = built.mass_matrix, built.momenta, built.bias_forces

    forces = list(system.forces) + [ZERO] * (n - len(system.forces))
    for load in mechanism.loads:
        frame = frames[load.body]
        build = lambda v: tuple(to_symengine(c, symbols) for c in v) if v is not None else ZERO_VECTOR  # noqa: E731
        force, torque = build(load.force), build(load.torque)
        if load.frame == "body":
            force = mat_vec(frame.rotation, force)
        else:
            torque = mat_vec(transpose(frame.rotation), torque)
        Q = generalised_force(frame, build(load.point), force, torque, q, qd, t, qdot)
        forces = [f + g for f, g in zip(forces, Q)]

    accelerations = tuple(internal_symbol("bodies_ddot", name) for name in system.coordinate_names) + tuple(
        internal_symbol("bodies_omega_dot", name) for a in attitudes for name in a.angular_velocity_names)
    outputs = dict(system.outputs)
    observed_extra = {}
    for point in mechanism.points:
        frame = frames[point.body]
        local = tuple(to_symengine(c, symbols) for c in point.position) if point.position else ZERO_VECTOR
        r = tuple(o + c for o, c in zip(frame.origin, mat_vec(frame.rotation, local)))
        if point.frame is not None:
            seen = frames[point.frame]
            r = mat_vec(transpose(seen.rotation), tuple(a - b for a, b in zip(r, seen.origin)))
        r, v, a = motion_of(r, q, qd, t, accelerations if point.acceleration else None, qdot)
        names = point.output_names
        outputs.update(zip(names[:6], r + v))
        if a is not None:
            observed_extra.update(zip(names[6:], a))

    for attitude in attitudes:  # |q| is logged: 1 to round-off under the projection
        outputs[attitude.body + QUATERNION_NORM_SUFFIX] = se.sqrt(sum((c * c for c in attitude.quaternion), ZERO))
    tree = None
    if tree_applies:
        # H = Σ (pᵀq̇ − T)_body + V_g + pᵀ₀q̇ − L₀; each body's part is its T when nothing moves with t
        # (what the articulated-body algorithm requires), so H = T_bodies + (V_g − L₀) there.
        tree = RigidBodyTree(tuple(bodies), gravity, extra, kinetic_rest=system.kinetic,
                             hamiltonian_rest=gravity_part + extra_hamiltonian, kinetic=kinetic,
                             hamiltonian=hamiltonian, depends_on_time=_depends_on_time(bodies, gravity, system, t))  # fmt: skip
    stops = list(system.stop_conditions)
    for body in bodies:
        if body.joint.kind == "free" and not body.joint.quaternion:
            pitch = body.joint.coordinates[4]
            stops.extend(euler_singularity_stops(body.name, pitch))
    poses = {body.name: (frames[body.name].rotation, frames[body.name].origin) for body in bodies}
    return replace(
        system,
        lagrangian=lagrangian,
        kinetic=kinetic,
        potential=potential,
        forces=tuple(forces),
        outputs=outputs,
        stop_conditions=tuple(stops),
        mass_matrix=mass,
        hamiltonian=hamiltonian,
        momenta=momenta,
        accelerations=accelerations,
        observed_extra=observed_extra,
        body_poses=poses,
        body_shapes=shapes,
        bias_forces=bias,
        tree=tree,
    )


@dataclass(frozen=True)
class RigidBodyTree:
    """What the articulated-body algorithm needs besides the system's forces Q: the bodies,
    gravity in the world and the hand-written L₀ (free of rates: a potential), whose
    ∂L₀/∂q joins Q in the joint forces τ."""

    bodies: tuple[Body, ...]
    gravity: tuple
    hand_written: object
    # T = T_bodies + kinetic_rest and H = T_bodies + hamiltonian_rest, for the system's ``kinetic``
    # and ``hamiltonian`` (these objects), when the algorithm applies: the observe kernel then takes
    # T_bodies as ½ Σ vᵀ I v of the recursion's velocities instead of the expanded T.
    kinetic_rest: object = 0
    hamiltonian_rest: object = None
    kinetic: object = None
    hamiltonian: object = None
    # Whether t can appear in T, V or H (a body's placement, axis, mass or prescribed coordinate, gravity,
    # the hand-written terms): when not, ∂L/∂t = ∂H/∂t = 0 without building the expanded T and H.
    depends_on_time: bool = True


@dataclass(frozen=True)
class _ExpandedStatement:
    """T, L = T − V, H, M, p and the bias forces h of M q̈ + h = Q, expanded (the statement)."""

    kinetic: object
    lagrangian: object
    hamiltonian: object
    mass_matrix: tuple
    momenta: tuple
    bias_forces: tuple


def _expanded_statement(bodies, frames, system, extra_momenta, extra_hamiltonian, potential, gravity,
                        qdot) -> _ExpandedStatement:  # fmt: skip
    """The bodies' T, M and p by their velocity Jacobians (``rigid_body_energy``), h by d'Alembert,
    with the hand-written L₀'s parts added: M₀ = ∂p₀/∂q̇."""
    q, qd, t = system.positions, system.velocities, system.time
    chain = qdot if qdot is not None else qd
    n = len(qd)
    derived = rigid_body_energy(bodies, frames, q, qd, t, gravity, qdot)
    momenta = tuple(derived.momenta[i] + extra_momenta[i] for i in range(n))
    mass = tuple(tuple(derived.mass_matrix[i][j] + (extra_momenta[i].diff(qd[j]) if extra_momenta[i] != ZERO else ZERO)
                       for j in range(n)) for i in range(n))  # fmt: skip
    kinetic = derived.kinetic + system.kinetic
    hamiltonian = derived.hamiltonian + extra_hamiltonian
    bias = _bias_forces(bodies, derived, system.lagrangian, extra_momenta, q, chain, t, gravity)
    return _ExpandedStatement(kinetic, kinetic - potential, hamiltonian, mass, momenta, bias)


def _part(expanded: Deferred, name: str):
    return getattr(expanded.value(), name)


def _depends_on_time(bodies, gravity, system, t) -> bool:
    """Whether t is in anything T, V and H of the tree are made of (see ``RigidBodyTree``)."""
    pieces = [system.lagrangian, system.kinetic, system.potential, *gravity]
    for body in bodies:
        pieces += [*body.offset, *(e for row in body.orientation for e in row), body.mass, *body.centre_of_mass,
                   *(e for row in body.inertia for e in row), *(body.joint.axis or ()), *body.joint.coordinates]  # fmt: skip
    return any(isinstance(e, se.Basic) and t in e.free_symbols for e in pieces)


def _bias_forces(bodies, derived, extra, extra_momenta, q, qd, t, gravity) -> tuple:
    """h of M q̈ + h = Q: the bodies' part by d'Alembert (kinematics/dalembert.py), plus the
    hand-written L₀'s d/dt ∂L₀/∂q̇ − ∂L₀/∂q − M₀ q̈ (as in derive/lagrange.py)."""
    h = list(bias_forces(bodies, derived.motions, q, qd, t, gravity))
    for i in range(len(extra_momenta)):  # q̇ first among the velocities; L₀ cannot use a quaternion
        if extra_momenta[i] != ZERO:
            h[i] += bias_acceleration((extra_momenta[i],), q, qd, t)[0]
        if q[i] in extra.free_symbols:
            h[i] -= extra.diff(q[i])
    return tuple(h)
