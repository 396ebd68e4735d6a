from enum import StrEnum


class BindingLimit(StrEnum):
    LIFT_CAP = "lift_cap"
    OPTIMUM_45_DEG = "optimum_45_deg"
    TAUT_TETHER = "taut_tether"

    def __str__(self) -> str:
        return str(self.value)
