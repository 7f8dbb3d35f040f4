"""Typed errors raised by qsusp.

Every error carries the name of the system it concerns, so that a failing
pipeline step can say *which* design failed and *why*.
"""

__all__ = ["QsuspError", "UnstableSystemError", "SimulationDivergedError", "InfeasibleDesignError", "ConfigError"]


class QsuspError(Exception):
    """Base class of every qsusp error.

    Parameters
    ----------
    system : str
        Name of the system (design, table row, law) the error concerns.
    reason : str
        Human-readable reason.
    """

    def __init__(self, system, reason):
        self.system = system
        self.reason = reason
        super().__init__(f"{system}: {reason}")


class UnstableSystemError(QsuspError):
    """A closed-loop or passive system has an eigenvalue with non-negative real part."""


class SimulationDivergedError(UnstableSystemError):
    """A simulated (for example semi-active) system diverged: its states became non-finite or absurdly large."""


class InfeasibleDesignError(QsuspError):
    """A design target (for example an SWS value) cannot be met in the search range."""


class ConfigError(QsuspError):
    """A configuration value is missing or invalid; ``system`` names the config key."""
