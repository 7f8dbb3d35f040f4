"""The remembered PBH test answers each (A, B, rtol) as the computation does, whatever was asked before."""

import numpy as np

import qsusp.optimal as opt


def test_pbh_memo_is_keyed_by_every_input():
    A = np.array([[0.0, 1.0], [2.0, -1.0]])  # eigenvalues 1 and -2: one unstable mode
    controllable, blind = np.array([[0.0], [1.0]]), np.array([[1.0], [-2.0]])  # blind: the left eigenvector of 1 is
    # orthogonal to it ((2, 1) . (1, -2) = 0), so the unstable mode cannot be moved
    for _ in range(2):  # the second round is answered from the memo
        assert opt.is_stabilizable(A, controllable)
        assert not opt.is_stabilizable(A, blind)
        assert opt._pbh_deficient_modes(A, blind, 1e-10) == opt._pbh_modes(A, blind, 1e-10)
    # the same bytes in another shape, and the transposed view of A, are other questions
    assert opt.is_detectable(A, controllable.T) == (not opt._pbh_modes(A.T, controllable, 1e-10))
    shifted = A - 3.0 * np.eye(2)  # every mode stable: nothing to move
    assert opt.is_stabilizable(shifted, blind)
    # a caller changing the returned list does not change the remembered answer
    opt._pbh_deficient_modes(A, blind, 1e-10).append(0j)
    assert len(opt._pbh_deficient_modes(A, blind, 1e-10)) == 1
