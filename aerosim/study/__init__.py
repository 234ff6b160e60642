"""The DTFT1 study end to end (``aerosim study``): stages through a cache, and the report."""

from .pipeline import StudyConfig, StudyResult, run_study

__all__ = ["StudyConfig", "StudyResult", "run_study"]
