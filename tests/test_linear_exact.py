"""The evaluator's fast parts give the bits of the dense complex formulation, and its per-grid caches are keyed right.

The searches' results depend on the evaluator's last bits (an SLSQP path moves with them), so the cheaper ways the
evaluator builds its systems and reuses its weights must change no bit of a response or a metric.
"""

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, frequency_response, two_mass
from qsusp.inerter import strut_model
from qsusp.linear import LinearModel, RoadFeedForward, output_weights, stack_models

CAR = QuarterCar(250.0, 50.0, 120000.0)
BAND = Band(0.25, 15.0, 0.25)
ROAD = Road(5e-6, 2.5, 20.0)


def dense_response(model, f):
    """The response as the dense complex formulation writes it: (j w I - A) x = B [1, j w], y = C x + D [1, j w]."""
    f = np.asarray(f, dtype=float)
    jw = 2j * np.pi * f
    n, shape = model.n_states, model.batch_shape
    road = np.stack([np.ones_like(jw), jw], axis=-1)
    rhs = np.broadcast_to(np.einsum("...ij,kj->...ki", model.B, road), shape + (f.size, n))
    resolvent = jw[:, None, None] * np.eye(n) - np.broadcast_to(model.A, shape + (n, n))[..., None, :, :]
    direct = np.einsum("...ij,kj->...ki", model.D, road)
    if model.feedforward is not None:
        u = np.asarray(model.feedforward.transfer(f))[..., None]
        rhs = rhs + np.asarray(model.feedforward.input)[..., None, :] * u
        direct = direct + np.asarray(model.feedforward.output)[..., None, :] * u
    x = np.linalg.solve(resolvent, rhs[..., None])[..., 0]
    return np.einsum("...ij,...kj->...ki", model.C, x) + direct


def random_model(rng, n, batch):
    """A dense random model with exact zeros of both signs where the quarter-car matrices have them."""
    A, B = rng.standard_normal(batch + (n, n)), rng.standard_normal(batch + (n, 2))
    C, D = rng.standard_normal(batch + (3, n)), rng.standard_normal(batch + (3, 2))
    A[..., 0, :], A[..., 0, 1], B[..., 0, :], B[..., 1, 0], B[..., 2, 1] = 0.0, -0.0, 0.0, -0.0, 0.0
    C[..., 0, 0], C[..., 1, 1], D[..., 0, :], D[..., 1, 1] = 0.0, -0.0, 0.0, -0.0
    return LinearModel(A, B, C, D)


def models():
    rng = np.random.default_rng(7)
    ks, cs = rng.uniform(1e4, 2e4, 6), rng.uniform(1e3, 3e3, 6)
    built = [two_mass(CAR, ks, cs), two_mass(CAR, ks[:3, None], cs[None, :4]), two_mass(CAR, 16000.0, 1200.0)]
    built += [strut_model(CAR, layout, ks, cs, b_kg=rng.uniform(1, 50, 6), k2=rng.uniform(1e4, 1e5, 6))
              for layout in ("parallel", "series", "damper_series_k2b", "spring_series_cb")]
    built += [random_model(rng, n, (4,)) for n in (3, 5)]
    built.append(stack_models(built[:2] + built[4:6]))
    gains = rng.standard_normal((6, 3))
    built.append(LinearModel(built[0].A, built[0].B, built[0].C, built[0].D, feedforward=RoadFeedForward(
        built[0].B[..., 1], np.zeros((6, 3)), lambda f: gains[:, :1] * np.exp(2j * np.pi * np.asarray(f) * 0.05))))
    return built


@pytest.mark.parametrize("f", [BAND.frequencies, np.linspace(0.1, 80.0, 97)], ids=["band", "wide"])
def test_response_is_the_dense_formulation_to_the_bit(f):
    for model in models():
        fast, dense = frequency_response(model, f), dense_response(model, f)
        assert fast.shape == dense.shape
        assert np.array_equal(fast.view(np.int64), dense.view(np.int64)), model.name  # signed zeros included


def test_metrics_do_not_depend_on_what_was_evaluated_before():
    model = two_mass(CAR, np.array([12000.0, 16000.0]), np.array([900.0, 1500.0]))
    first = evaluate(model, ROAD, BAND)
    other_road, other_band = Road(2e-6, 2.0, 30.0), Band(0.5, 20.0, 0.5)
    evaluate(model, other_road, BAND), evaluate(model, ROAD, other_band)
    again = evaluate(model, ROAD, BAND)
    for name in ("rcp", "dtl", "sws"):
        assert np.array_equal(getattr(first, name), getattr(again, name))
    # the cached spectra and weights are each grid's and road's own: a faster road and a wider band change every metric
    faster, wider = evaluate(model, other_road, BAND), evaluate(model, ROAD, other_band)
    for name in ("rcp", "dtl", "sws"):
        assert np.all(getattr(faster, name) != getattr(first, name))
        assert np.all(getattr(wider, name) != getattr(first, name))


def test_cached_metrics_equal_the_uncached_sums():
    model = strut_model(CAR, "series", np.array([12000.0, 16000.0]), np.array([900.0, 1500.0]), b_kg=np.array([5.0, 20.0]))
    f = BAND.frequencies
    psd = np.abs(frequency_response(model, f)) ** 2 * (ROAD.psd(f)[:, None] * output_weights(f))
    expected = np.sqrt(np.trapezoid(psd, f, axis=-2))
    m = evaluate(model, ROAD, BAND)
    assert np.array_equal(np.stack([m.rcp, m.dtl, m.sws], axis=-1), expected)


def test_a_road_batch_is_not_cached_as_one_road():
    model = two_mass(CAR, 16000.0, 1200.0)
    speeds = np.array([10.0, 20.0, 30.0])
    batch = evaluate(model, Road(5e-6, 2.5, speeds), BAND)
    for k, speed in enumerate(speeds):
        single = evaluate(model, Road(5e-6, 2.5, float(speed)), BAND)
        assert batch.rcp[k] == pytest.approx(single.rcp, rel=1e-14)
    assert len(set(np.round(batch.rcp, 12))) == 3


def test_the_road_inputs_are_the_dense_contraction_to_the_bit():
    from qsusp.linear import _road_input

    rng = np.random.default_rng(3)
    model = random_model(rng, 4, (3,))
    f = BAND.frequencies
    jw = 2j * np.pi * f
    road = np.stack([np.ones_like(jw), jw], axis=-1)
    same = lambda a, b: a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))
    for matrix in (model.B, model.D):
        assert same(_road_input(matrix, 2.0 * np.pi * f), np.einsum("...ij,kj->...ki", matrix, road))
