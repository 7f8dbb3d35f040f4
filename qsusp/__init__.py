"""qsusp: quarter-car suspension studies (passive, active, semi-active, slow-active).

A library reproducing *Fundamental studies of passive, active and semi-active
automotive suspension systems*; the Snakemake workflow at the repository root
calls it to regenerate every table and figure.
"""

from .errors import ConfigError, InfeasibleDesignError, QsuspError, UnstableSystemError
from .linear import Band, LinearModel, Metrics, evaluate, frequency_response, output_psd
from .models import three_mass, two_mass
from .road import Road
from .vehicle import QuarterCar, damping_coefficient, spring_stiffness

__version__ = "0.1.0"

__all__ = [
    "Band", "ConfigError", "InfeasibleDesignError", "LinearModel", "Metrics", "QsuspError", "QuarterCar",
    "Road", "UnstableSystemError", "damping_coefficient", "evaluate", "frequency_response", "output_psd",
    "spring_stiffness", "three_mass", "two_mass",
]
