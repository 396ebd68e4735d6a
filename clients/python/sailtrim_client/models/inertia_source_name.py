from enum import StrEnum


class InertiaSourceName(StrEnum):
    AVL_MASS_FILE = "avl_mass_file"
    GIVEN = "given"
    PLANFORM_ESTIMATE = "planform_estimate"

    def __str__(self) -> str:
        return str(self.value)
