from enum import StrEnum


class AeroModelKind(StrEnum):
    DERIVATIVES = "derivatives"
    VLM = "vlm"

    def __str__(self) -> str:
        return str(self.value)
