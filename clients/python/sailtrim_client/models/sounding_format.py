from enum import StrEnum


class SoundingFormat(StrEnum):
    AUTO = "auto"
    IGRA2 = "igra2"
    WYOMING_CSV = "wyoming_csv"
    WYOMING_LIST = "wyoming_list"

    def __str__(self) -> str:
        return str(self.value)
