from enum import StrEnum


class BindingConstraint(StrEnum):
    CL_MAX = "cl_max"
    CONTROL_RANGE = "control_range"
    ELEVATOR_LIMIT = "elevator_limit"
    NONE = "none"
    SECTION_CL_MAX = "section_cl_max"
    TAUT_TETHER = "taut_tether"

    def __str__(self) -> str:
        return str(self.value)
