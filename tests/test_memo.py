"""The one bounded memo: a result is computed once per key, at most ``kept`` are kept, the oldest go first."""

import pytest

from qsusp.memo import RecentResults


def test_a_key_is_computed_once_and_the_oldest_goes_first():
    calls = []
    memo = RecentResults(2)

    def square(x):
        return memo.get_or_compute(x, lambda: calls.append(x) or x * x)

    assert [square(2), square(2), square(3)] == [4, 4, 9]
    assert calls == [2, 3]
    assert square(4) == 16  # full: 2, the oldest, goes
    assert list(memo) == [3, 4]
    assert square(3) == 9 and calls == [2, 3, 4]
    assert square(2) == 4 and calls == [2, 3, 4, 2]  # computed again once dropped


def test_a_memo_keeps_at_least_one_result():
    with pytest.raises(ValueError, match="at least 1"):
        RecentResults(0)
