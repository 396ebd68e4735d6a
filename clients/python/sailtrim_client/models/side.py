from enum import StrEnum


class Side(StrEnum):
    LEFT_OF_THE_WIND = "left of the wind"
    NONE = "none"
    RIGHT_OF_THE_WIND = "right of the wind"

    def __str__(self) -> str:
        return str(self.value)
