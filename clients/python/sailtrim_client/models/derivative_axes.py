from enum import StrEnum


class DerivativeAxes(StrEnum):
    BODY = "body"
    STABILITY = "stability"

    def __str__(self) -> str:
        return str(self.value)
