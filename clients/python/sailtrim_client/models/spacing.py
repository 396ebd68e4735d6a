from enum import StrEnum


class Spacing(StrEnum):
    COSINE = "cosine"
    NEGATIVE_SINE = "negative_sine"
    SINE = "sine"
    UNIFORM = "uniform"

    def __str__(self) -> str:
        return str(self.value)
