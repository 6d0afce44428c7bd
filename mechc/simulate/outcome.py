"""How a simulation ended: an enum whose values are the user messages.

The jitted integrator loops return an integer code (``Outcome.code``); Python
maps it back with :meth:`Outcome.from_code`.
"""

from __future__ import annotations

from enum import Enum


class Outcome(Enum):
    finished = "Reached the end time."
    stop_condition = "A stop condition was met; the run ended at its zero crossing."
    max_steps_reached = "Reached max_steps before the end time."
    non_finite_state = (
        "The state became NaN or infinite (or beyond ±1e150); the model blew up (try a smaller step or check the model)."
    )
    step_size_underflow = "The adaptive step size fell below what floating point can resolve; the problem is stiff or singular here."
    singular_mass_matrix = "The mass matrix stopped being positive definite; the coordinates are singular at this configuration."
    singular_constraints = "The constraint equations became singular (dependent rows of the augmented system) at this configuration."
    no_hamiltonian_structure = "This integrator needs a Hamiltonian structure that the model does not have."
    newton_not_converged = "The implicit step's Newton iteration did not converge; use a smaller step."
    interrupted = "Interrupted (Ctrl-C or SIGTERM); the rows computed up to here are kept."

    @property
    def code(self) -> int:
        return _CODES[self]

    @property
    def ok(self) -> bool:
        """True when the run ended as asked (end time or stop condition), not by a failure."""
        return self in (Outcome.finished, Outcome.stop_condition)

    @classmethod
    def from_code(cls, code: int) -> "Outcome":
        return _BY_CODE[int(code)]


_CODES = {
    Outcome.finished: 0,
    Outcome.stop_condition: 1,
    Outcome.max_steps_reached: 2,
    Outcome.non_finite_state: 3,
    Outcome.step_size_underflow: 4,
    Outcome.singular_mass_matrix: 5,
    Outcome.singular_constraints: 6,
    Outcome.no_hamiltonian_structure: 7,
    Outcome.newton_not_converged: 8,
    Outcome.interrupted: 9,
}
_BY_CODE = {code: outcome for outcome, code in _CODES.items()}

# What to do after max_steps depends on the integrator: a fixed-step run needs duration/step steps,
# an adaptive one many more where its tolerances force tiny steps (stiffness, a near-singularity).
_MAX_STEPS_ADVICE = {
    "dopri5": "raise --max-steps (simulate.max_steps), or loosen --rtol/--atol; if the steps became tiny, "
    "the model may be stiff or nearly singular there",
}
_FIXED_STEP_ADVICE = "raise --max-steps (simulate.max_steps) or use a larger --step: the run needs duration/step steps"


def max_steps_advice(integrator_name: str) -> str:
    """The fix for a run that reached max_steps, for the integrator that ran it."""
    return _MAX_STEPS_ADVICE.get(integrator_name, _FIXED_STEP_ADVICE)
