"""The worked examples of section 2.4: the full-state Riccati law, the initial limited-state estimate, and the
limited-state laws of the three measurement forms, printed against properly converged."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging

import numpy as np

from . import optimal as opt
from .linear import evaluate
from .models import two_mass

if TYPE_CHECKING:
    from collections.abc import Mapping
    from .linear import Band
    from .road import Road
    from .vehicle import QuarterCar

__all__ = ["section_2_4_examples"]

_log = logging.getLogger("qsusp.optimal")


def section_2_4_examples(vehicle: QuarterCar, road: Road, band: Band, thesis: Mapping, cfg: Mapping) -> dict:
    """The section 2.4 examples, beside the values the thesis prints.

    Parameters
    ----------
    vehicle : QuarterCar
    road, band
        The evaluation road and band of the laws' metrics.
    thesis : mapping
        The printed examples (``workflow/resources/thesis/ch2_examples.yaml``): ``full_state``, ``initial`` and
        ``limited_state`` (per measurement form its ``start``, ``printed`` and optionally ``improved`` law).
    cfg : mapping
        The config's ``active``: ``example_weights``, ``example_road`` (B and U of the noise), ``thesis_pi``,
        ``alpha``, ``gtol``.

    Returns
    -------
    dict
        The ``tables/ch2_examples.json`` record.
    """
    q1, q2 = cfg["example_weights"]
    B, U = cfg["example_road"]["roughness"], cfg["example_road"]["speed"]
    V = {"thesis_pi": opt.road_noise_intensity(B, U, pi=cfg["thesis_pi"]), "exact_pi": opt.road_noise_intensity(B, U)}

    system = opt.quarter_car_system(vehicle)
    full = opt.quarter_car_full_state(vehicle, q1, q2, V["thesis_pi"])
    _log.info("full-state law %s (thesis %s)", full.gains, thesis["full_state"]["gains"])

    def metrics(gains, road_relative):
        m = evaluate(two_mass(vehicle, gains=np.asarray(gains, float), road_relative=road_relative), road, band)
        return {"rcp": float(m.rcp), "dtl_n": float(m.dtl), "sws_cm": float(m.sws_cm)}

    initial = {}
    K_init = np.atleast_2d(thesis["initial"]["K"]).astype(float)
    for label, v in V.items():
        problem, _ = opt.quarter_car_limited_state_problem(vehicle, q1, q2, "relative_displacement", v)
        J, grad = problem.cost(K_init)
        initial[label] = (J, grad[0])
    eig = np.linalg.eigvals(problem.A - problem.B @ K_init @ problem.M)
    eig = eig[np.lexsort((-eig.imag, -eig.real))]

    examples = {}
    for form, entry in thesis["limited_state"].items():
        problem, coordinates = opt.quarter_car_limited_state_problem(vehicle, q1, q2, form, V["thesis_pi"],
                                                                     alpha=cfg["alpha"], speed=U)
        to_gains = lambda K: opt.printed_gains(-(np.atleast_2d(K) @ problem.M)[0], coordinates)
        printed = np.atleast_2d(entry["printed"]).astype(float)
        J_printed, grad_printed = problem.cost(printed)
        result = opt.optimise_limited_state(problem, np.atleast_2d(entry["start"]).astype(float), gtol=cfg["gtol"])
        q_fit, rel_fit, _ = opt.stationary_weights(vehicle, to_gains(printed), form, alpha=cfg["alpha"], speed=U)
        record = {
            "measurements": {"relative_displacement": "x1 - x2, x1', x2' (eq 2.30)",
                             "relative": "x1 - x2, x1' - x2'",
                             "separate": f"x1, x2, x1', x2' (Hac's road, alpha = {cfg['alpha']:g})"}[form],
            "start_law": entry["start"],
            "printed_law": entry["printed"],
            "printed_gains": to_gains(printed),
            "printed_J": J_printed,
            "printed_relative_grad": (grad_printed[0] * np.abs(printed[0]) / J_printed),
            "printed_best_fit_weights": q_fit,
            "printed_best_fit_relative_grad": rel_fit,
            "printed_metrics": metrics(to_gains(printed), False),
            "converged_law": result.gains[0],
            "converged_gains": to_gains(result.gains),
            "converged_J": result.J,
            "converged_grad_norm": result.grad_norm,
            "converged_relative_grad": result.relative_grad,
            "converged_iterations": result.iterations,
            "converged_evaluations": result.evaluations,
            "converged": result.converged,
            "converged_eigs": [[e.real, e.imag] for e in result.eigenvalues],
            "converged_metrics": metrics(to_gains(result.gains), False),
            "J_reduction_pct": 100.0 * (J_printed - result.J) / J_printed,
            "gain_change_pct": 100.0 * (result.gains[0] - printed[0]) / np.abs(printed[0]),
        }
        if "improved" in entry:
            record["improved_law"] = entry["improved"]
            record["improved_J"] = problem.cost(np.atleast_2d(entry["improved"]).astype(float))[0]
        examples[form] = record
        _log.info("%s: printed J %.6g, converged J %.6g (%s), relative gradient %.2g", form, J_printed, result.J,
                 result.gains[0], result.relative_grad)

    return {
        "weights": {"q1": q1, "q2": q2},
        "noise_intensity": V,
        "controllability_rank": opt.controllability_rank(system.A, system.B),
        "observability_rank": opt.observability_rank(system.A, system.C),
        "full_state_gains": full.gains,
        "full_state_gains_thesis": thesis["full_state"]["gains"],
        "full_state_J": full.J,
        "full_state_eigs": [[e.real, e.imag] for e in full.eigenvalues],
        "full_state_metrics": metrics(full.gains, True),
        "initial_K": thesis["initial"]["K"],
        "initial_J": initial["thesis_pi"][0],
        "initial_J_exact_pi": initial["exact_pi"][0],
        "initial_J_thesis": thesis["initial"]["J"],
        "initial_grad": initial["thesis_pi"][1],
        "initial_grad_exact_pi": initial["exact_pi"][1],
        "initial_grad_thesis": thesis["initial"]["grad"],
        "initial_eigs": [[e.real, e.imag] for e in eig],
        "initial_eigs_thesis": thesis["initial"]["eigenvalues"],
        "limited_state": examples,
    }
