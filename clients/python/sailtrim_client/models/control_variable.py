from enum import StrEnum


class ControlVariable(StrEnum):
    ALPHA = "alpha"
    CL = "cl"
    ELEVATOR = "elevator"

    def __str__(self) -> str:
        return str(self.value)
