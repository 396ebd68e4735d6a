from enum import StrEnum


class DynamicsReason(StrEnum):
    AERODYNAMICS = "aerodynamics"
    CABLE = "cable"
    EIGENVALUES_NOT_CONVERGED = "eigenvalues_not_converged"
    LEFT_MODEL_COORDINATES = "left_model_coordinates"
    NOT_AN_EQUILIBRIUM = "not_an_equilibrium"
    NO_AIRSPEED = "no_airspeed"
    OUTSIDE_ATMOSPHERE = "outside_atmosphere"
    SINGULAR_INERTIA = "singular_inertia"
    TRIM_NOT_CONVERGED = "trim_not_converged"

    def __str__(self) -> str:
        return str(self.value)
