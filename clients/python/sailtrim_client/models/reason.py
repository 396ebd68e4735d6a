from enum import StrEnum


class Reason(StrEnum):
    AERODYNAMICS = "aerodynamics"
    BALLOON_CANNOT_FLOAT = "balloon_cannot_float"
    CLOSED_FORM = "closed_form"
    DIVERGED = "diverged"
    EIGENVALUES_NOT_CONVERGED = "eigenvalues_not_converged"
    MAX_ITERATIONS = "max_iterations"
    NON_FINITE_ITERATE = "non_finite_iterate"
    NO_FEASIBLE_SETTING = "no_feasible_setting"
    NO_RELATIVE_WIND = "no_relative_wind"
    OUTSIDE_ATMOSPHERE = "outside_atmosphere"
    OUTSIDE_MODEL_RANGE = "outside_model_range"
    SAIL_ABOVE_BALLOON = "sail_above_balloon"
    SINGULAR_JACOBIAN = "singular_jacobian"
    SLACK_TETHER = "slack_tether"
    STALLED = "stalled"

    def __str__(self) -> str:
        return str(self.value)
