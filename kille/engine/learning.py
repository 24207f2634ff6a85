"""Learning from demonstrated decisions, as OpenDial's ``WizardLearner`` module of the system.

When a tutor or wizard chooses the actions, the parameters read by the pending utility rules get
the posterior given that choice, under a softmax decision model of the given ``sharpness``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from kille.engine.planner import Decisions
from kille.engine.state import InformationState
from kille.engine.values import Value


class WizardLearner:
    """Updates utility parameters from demonstrated decisions.

    Args:
        sharpness: How strongly the demonstrator is assumed to prefer higher utilities.
        sample_count: Parameter samples drawn to weigh by the choice's likelihood.
    """

    def __init__(self, sharpness: float = 5.0, sample_count: int = 300) -> None:
        self.sharpness = sharpness
        self.sample_count = sample_count

    def learn(
        self,
        state: InformationState,
        decisions: Decisions,
        functions: Mapping[str, Callable[..., object]],
        chosen: Mapping[str, Value],
    ) -> None:
        """Set the posterior of every parameter the pending utility rules read."""
        names = sorted({p for rule in decisions.utilities.values() for p in rule.parameters})
        if not names:
            return
        options = decisions.joint_actions()
        samples = state.sample_parameters(names, self.sample_count)
        likelihoods = []
        for sample in samples:
            utilities = np.asarray(
                [decisions.expected_utility(state, functions, a, sample) for a in options]
            )
            picked = decisions.expected_utility(state, functions, chosen, sample)
            top = max(float(utilities.max()), picked)
            normaliser = np.exp(self.sharpness * (utilities - top)).sum()
            likelihoods.append(float(np.exp(self.sharpness * (picked - top)) / normaliser))
        weights = np.asarray(likelihoods)
        if weights.sum() > 0:
            for name in names:
                state.set_posterior(name, [d[name] for d in samples], weights)
