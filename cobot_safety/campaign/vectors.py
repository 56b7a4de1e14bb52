"""Test vectors: the waits of a use case, uniform over those that sum to the campaign's total.

ConvolutionalFixedSum (Griffin and Davis, RTAS 2025) is the maintained
successor of Dirichlet-Rescale (Griffin et al., RTSS 2020, the paper's DRS):
it samples uniformly from the vectors with a fixed sum inside per-value
bounds.  Its generator is seeded from the campaign seed, and the vectors are
drawn in order, so test i gets the same vector whatever the number of tests.
Each test's own seed (the twin's noise, the operators' decisions) and, for a
use case with variants, its variant come from the campaign seed too, each
from a stream of its own, so adding variants changes no test's waits or seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cobot_safety.campaign.spec import Campaign


@dataclass(frozen=True)
class TestVector:
    index: int  # 1-based: the test's number
    seed: int  # the run's seed
    waits: tuple[float, ...]  # in the scenario's order, seconds rounded to the millisecond
    variant: int = 0  # which of the campaign's scenarios the test runs


def draw(campaign: Campaign, tests: int, seed: int) -> list[TestVector]:
    from convolutionalfixedsum import CFSAConfig, cfsa

    if tests < 1:
        raise ValueError(f"--tests: expected at least 1, found {tests}")
    streams = np.random.SeedSequence(seed)
    cfs_seed, run_seeds, variant_seed = streams.spawn(3)
    # the C generator treats seed 0 as "unseeded": keep it nonzero
    config = CFSAConfig(seed=int(cfs_seed.generate_state(1, np.uint64)[0]) | 1)
    seeds = run_seeds.generate_state(tests, np.uint32)
    variants = np.random.default_rng(variant_seed).choice(len(campaign.scenarios), size=tests, p=campaign.weights)
    n = len(campaign.wait_names)
    out = []
    for i in range(tests):
        raw = cfsa(n, campaign.total, list(campaign.lower), list(campaign.upper), config=config)
        out.append(TestVector(i + 1, int(seeds[i]), _rounded(raw, campaign.total), int(variants[i])))
    return out


def _rounded(values: np.ndarray, total: float) -> tuple[float, ...]:
    """To the millisecond, with the rounding error put on the largest wait so the sum stays the total."""
    ms = [round(float(v), 3) for v in values]
    largest = max(range(len(ms)), key=ms.__getitem__)
    ms[largest] = round(ms[largest] + total - sum(ms), 3)
    return tuple(max(0.0, v) for v in ms)
