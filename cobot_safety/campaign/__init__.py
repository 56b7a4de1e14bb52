"""Test campaigns: randomised use-case runs (spec, vectors, runner, store), their situation coverage against the model's reachable set, the comparison with the baselines, and the HTML report."""
