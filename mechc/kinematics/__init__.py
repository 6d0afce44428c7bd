"""Symbolic kinematics of rigid bodies (notes ch. 2–4): rotations, inertia, frames, energies.

Pure functions of symengine expressions; nothing here knows about YAML.
"""

from .inertia import parallel_axis as parallel_axis
from .inertia import principal_axes as principal_axes
from .inertia import shape_inertia as shape_inertia
from .rigid_body_energy import rigid_body_energy as rigid_body_energy
from .rotation import axis_angle as axis_angle
from .rotation import quaternion_from_matrix as quaternion_from_matrix
from .rotation import skew as skew
from .rotation import zyx as zyx
from .tree import Body as Body
from .tree import Frame as Frame
from .tree import Joint as Joint
from .tree import body_frames as body_frames
