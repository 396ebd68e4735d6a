from enum import StrEnum


class SimulationFormat(StrEnum):
    CSV = "csv"
    JSON = "json"
    SVG = "svg"

    def __str__(self) -> str:
        return str(self.value)
