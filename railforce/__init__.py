"""railforce: open, auditable rail-vehicle dynamics for forensic derailment analysis.

``railforce.simulate(case)`` runs one case (a path to a case file, a resolved case or a dict)
and returns a :class:`railforce.results.Result`.
"""

__version__ = "0.9.0"


def simulate(case, **kwargs):
    """Simulate one case; see :func:`railforce.simulation.simulate`."""
    from railforce.simulation import simulate as _simulate

    return _simulate(case, **kwargs)


__all__ = ["__version__", "simulate"]
