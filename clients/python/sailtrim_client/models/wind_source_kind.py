from enum import StrEnum


class WindSourceKind(StrEnum):
    PROFILE = "profile"
    SOUNDING = "sounding"

    def __str__(self) -> str:
        return str(self.value)
