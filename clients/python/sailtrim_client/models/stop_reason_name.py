from enum import StrEnum


class StopReasonName(StrEnum):
    CONVERGED = "converged"
    DEADLINE_EXCEEDED = "deadline_exceeded"
    DIVERGED = "diverged"
    MAX_ITERATIONS = "max_iterations"
    SINGULAR_JACOBIAN = "singular_jacobian"
    STALLED = "stalled"

    def __str__(self) -> str:
        return str(self.value)
