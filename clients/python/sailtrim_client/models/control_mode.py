from enum import StrEnum


class ControlMode(StrEnum):
    ALPHA = "alpha"
    CL = "cl"
    ELEVATOR = "elevator"
    MAX_CROSS_WIND_DRIFT = "max_cross_wind_drift"

    def __str__(self) -> str:
        return str(self.value)
