"""The semi-active law families and the thesis table designed in each.

A leaf module (it imports nothing of the package): a reader of the tables, such as the semi-active figures,
names a table's family without importing the simulator (numba) or the system registry, and the rerun trigger,
which follows every import of a rule's scripts, does not tie those rules to modules they never run.
:mod:`qsusp.semiactive` re-exports both names.
"""

__all__ = ["FAMILIES", "TABLE_FAMILIES"]

#: The semi-active law families: eq 6.2 (full state), 6.3 (limited state), 6.4 (limited state with a passive
#: damper).
FAMILIES = ("full_state", "limited_state", "limited_state_damper")

#: The law family of each of the thesis's tables 6.1-6.3.
TABLE_FAMILIES = {"table_6_1": "full_state", "table_6_2": "limited_state", "table_6_3": "limited_state_damper"}
