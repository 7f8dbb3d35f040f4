"""A linear best-designs row whose published law, evaluated here, uses less DTL than the row's target (beyond the
dominance tolerance) takes that DTL as its target, so that meeting the row means dominating the published law."""

import numpy as np
import pandas as pd

from qsusp.linear import Metrics
from qsusp.search import best_problems

BEST = {"sws_rtol": 0.005, "dtl_rtol": 0.005, "dominance_rtol": 0.005, "corrected_targets": [],
        "starts": {"spread": 1, "sigma": 0.2, "seed": 1}}


def _thesis():
    return pd.DataFrame({"group": ["c", "c", "c"], "no": [1, 2, 3], "k1": [1.0, 2.0, 3.0], "k2": [1.0, 1.0, 1.0],
                         "k3": [1.0, 1.0, 1.0], "k4": [1.0, 1.0, 1.0], "sws_cm": [2.5, 2.5, 2.5],
                         "dtl_n": [823.0, 860.0, 961.0]})


def test_a_published_law_using_less_dtl_sets_the_row_s_target():
    # c1 as Table 7.1's: evaluated 818.7 N against the printed 823 (0.52 % below); c2 0.2 % below; c3 above
    published = Metrics(rcp=np.ones(3), dtl=np.array([818.7, 858.1, 963.6]), sws=np.full(3, 0.025))
    problems, notes = best_problems(_thesis(), None, BEST, "table_7_1", published=published)
    assert [p.targets.dtl for p in problems] == [818.7, 860.0, 961.0]
    assert notes[0] == "dtl_n 818.7 instead of the printed 823 (the published law as evaluated here uses less)"
    assert notes[1:] == ["", ""]


def test_without_the_published_laws_the_printed_targets_stand():
    problems, notes = best_problems(_thesis(), None, BEST, "table_7_1")
    assert [p.targets.dtl for p in problems] == [823.0, 860.0, 961.0] and notes == ["", "", ""]


def test_an_errata_correction_is_the_target_compared():
    # a corrected target (5.1 (a)3: 862 for the printed 826) is the one the published law's DTL is compared with
    best = BEST | {"corrected_targets": [{"table": "table_7_1", "row": "c3", "dtl_n": 970.0}]}
    published = Metrics(rcp=np.ones(3), dtl=np.array([823.0, 860.0, 963.6]), sws=np.full(3, 0.025))
    problems, notes = best_problems(_thesis(), None, best, "table_7_1", published=published)
    assert problems[2].targets.dtl == 963.6 and "963.6 instead of the printed 961" in notes[2]
