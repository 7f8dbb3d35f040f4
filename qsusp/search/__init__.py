"""Every design search of qsusp, and the one outcome record of every design.

Two families of search live here, one module per concern:

- the best designs: the least-RCP law of a given structure at a working space and a tyre load, by constrained
  optimisation (:mod:`.problems` the bounds, targets and row problems; :mod:`.outcome` the one outcome record;
  :mod:`.best` the front end with the methods by name, :data:`METHODS`; :mod:`.slsqp` for the linear systems,
  every problem's SLSQP runs side by side in :mod:`.lockstep`, one evaluator call per round; :mod:`.surrogate`
  for the semi-active simulations);
- the thesis's own target searches: the passive fn or Cs at a working space and the least-DTL absorber
  (:mod:`.passive`), and the weight searches of chapters 5-7 (:mod:`.weights`, with the chapters' searches in
  :mod:`.active`, :mod:`.semiactive` and :mod:`.slowactive`).

A *structure* is a batch evaluator: parameters X (n, p) -> :class:`qsusp.linear.Metrics` of n designs (NaN where a
design is unstable or its simulation diverges). Every best-design search is the same constrained problem on such a
structure,

    minimise RCP(x)   subject to   SWS(x) = SWS target,   DTL(x) <= DTL target,
                                   lower <= x <= upper,

and returns one :class:`DesignOutcome` per row, from which the tables are written.

The names are re-exported here lazily: ``from qsusp.search import cs_for_sws`` loads :mod:`qsusp.search.passive`
alone, so a script (and its rerun trigger, the hash of the library code it runs) depends only on the modules it
uses.
"""

import importlib

#: Public name -> the submodule that defines it.
_DEFINED_IN = {
    "Bounds": "problems",
    "Targets": "problems",
    "DesignProblem": "problems",
    "linear_structure": "problems",
    "gain_bounds": "problems",
    "corrections_for": "problems",
    "table_problems": "problems",
    "ensemble_ci_pct": "problems",
    "DesignOutcome": "outcome",
    "OUTCOME_COLUMNS": "outcome",
    "weight_family_outcome": "outcome",
    "SLSQPSettings": "slsqp",
    "slsqp_designs": "slsqp",
    "SurrogateSettings": "surrogate",
    "surrogate_designs": "surrogate",
    "settings_from_config": "best",
    "METHODS": "best",
    "best_designs": "best",
    "SEARCHES": "best",
    "best_design_search": "best",
    "run_lockstep": "lockstep",
    "slsqp_search": "slsqp",
    "dtl_floors": "best",
    "dtl_floor_bound": "best",
    "dominates": "best",
    "dominance_reasons": "best",
    "solve_scalar": "passive",
    "fn_for_sws": "passive",
    "cs_for_sws": "passive",
    "AbsorberDesign": "passive",
    "optimal_absorber": "passive",
    "absorber_sweep": "passive",
    "absorber_start": "passive",
    "absorber_comparison": "passive",
    "WeightSearch": "weights",
    "weights_for_targets": "weights",
    "nearest_sweep_point": "weights",
    "sweep_distances": "weights",
    "COMPARED_COLUMNS": "tables",
    "design_table": "tables",
    "best_table": "best_tables",
    "best_problems": "best_tables",
    "published_metrics": "best_tables",
    "ActiveDesign": "active",
    "active_law_metrics": "active",
    "active_design_for_targets": "active",
    "active_row_design": "active",
    "active_design_table": "active",
    "active_design_at": "active",
    "SemiActiveDesign": "semiactive",
    "semiactive_design_start": "semiactive",
    "semiactive_design_starts": "semiactive",
    "semiactive_design_for_targets": "semiactive",
    "semiactive_design_table": "semiactive",
    "semiactive_best_table": "best_tables",
    "judge_against_published": "best_tables",
    "SlowActiveDesign": "slowactive",
    "slowactive_design_for_targets": "slowactive",
    "slowactive_design_table": "slowactive",
    "slowactive_search_settings": "slowactive",
}

__all__ = list(_DEFINED_IN)


def __getattr__(name):
    try:
        module = _DEFINED_IN[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
