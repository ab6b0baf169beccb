"""Batches of cases: sweeps through the batched core, resumable, and critical-value searches.

:func:`run_batch` runs the cases of a :class:`~railforce.case.sweep.SweepPlan` into a batch
folder::

    DIR/batch.json            manifest (kind "batch"): the sweep, every case and its status,
                              the runs, the table and plot paths
    DIR/results.csv           one row per case: the swept values, the maxima, the verdicts
    DIR/cases/<id>/           one folder per case, as 'railforce simulate --out' writes it
                              (summary.json, case.resolved.json, histories.csv if asked)
                              plus batch-case.json; or error.json for a failed case
    DIR/plots/*.png, *.svg    the sweep plots (railforce.plots)

``<id>`` is the first 16 hex digits of the case's sha256, so a folder is found again by its
content: a batch that was killed restarts where it stopped, and an extended sweep reuses the
cases it already has. Every file is written atomically (a temporary sibling renamed into
place), so a kill leaves complete files or none.

Cases run in **chunks**: the cases of a chunk go through :func:`railforce.simulation.
simulate_batch` together, as one batched integration (each case with its own step control,
so its numbers do not depend on the chunk beyond round-off). Chunks hold cases of similar
simulated duration (a chunk is integrated and evaluated to its longest) and are sized to a
memory bound. They run in the calling process (:class:`InProcessExecutor`, the library's
default), in worker processes (:class:`LocalExecutor`; the command line's default
:class:`AutoExecutor` uses two for larger batches), or on a Dask cluster
(:class:`DaskExecutor`). The chunk of every case is recorded in ``batch-case.json``.

:func:`find_critical` answers the forensic questions "the lowest speed at which a criterion is
violated" and "the smallest defect amplitude that violates it": a scan, then k-section of the
first crossing (several points per iteration as one batch).

The package, by responsibility (every name below is importable from ``railforce.batch``):

- :mod:`~railforce.batch.common` — the file names of a batch or search folder, the criterion
  kinds (:data:`CRITERIA`), :class:`BatchError`;
- :mod:`~railforce.batch.planning` — chunk planning and the memory estimate
  (:func:`plan_chunks`, :func:`case_bytes`, :func:`parse_bytes`);
- :mod:`~railforce.batch.executors` — the work of one chunk (:func:`run_chunk`) and the
  executors (:func:`make_executor`);
- :mod:`~railforce.batch.store` — the ``cases/`` folder, its lock and seal, running the
  cases still to do into it;
- :mod:`~railforce.batch.states` — what a run says about a criterion
  (:func:`evaluation_state`);
- :mod:`~railforce.batch.table` — the compact summary and the columns of ``results.csv``;
- :mod:`~railforce.batch.runner` — :func:`run_batch` and ``batch.json``;
- :mod:`~railforce.batch.search` — :func:`find_critical` and :func:`bracket_first_crossing`.
"""

from railforce.batch.common import (
    CASES,
    CRITERIA,
    FORMAT_VERSION,
    MANIFEST,
    PLOTS,
    SEARCH_MANIFEST,
    SEARCH_PARTIAL_TABLE,
    SEARCH_TABLE,
    TABLE,
    BatchError,
)
from railforce.batch.executors import (
    AUTO_PROCESSES_FROM,
    AutoExecutor,
    CaseOutcome,
    ChunkOutcome,
    ChunkTask,
    DaskExecutor,
    InProcessExecutor,
    LocalExecutor,
    OnDone,
    OnFraction,
    make_executor,
    run_chunk,
)
from railforce.batch.planning import (
    DEFAULT_DURATION_RATIO,
    DEFAULT_MAX_CHUNK,
    DEFAULT_MEMORY,
    PEAK_FACTOR,
    case_bytes,
    parse_bytes,
    plan_chunks,
)
from railforce.batch.runner import BatchRun, read_manifest, run_batch
from railforce.batch.search import (
    EVALUATION_COLUMNS,
    Bracket,
    SearchResult,
    bracket_first_crossing,
    find_critical,
)
from railforce.batch.states import STATES, criterion_state, evaluation_state
from railforce.batch.table import (
    KIND_COLUMNS,
    VERDICT_COLUMNS,
    WHEELSET_FIELDS,
    compact_summary,
    summary_row,
    verdict_row,
)

__all__ = [
    "AUTO_PROCESSES_FROM", "CASES", "CRITERIA", "DEFAULT_DURATION_RATIO", "DEFAULT_MAX_CHUNK",
    "DEFAULT_MEMORY", "EVALUATION_COLUMNS", "FORMAT_VERSION", "KIND_COLUMNS", "MANIFEST",
    "PEAK_FACTOR", "PLOTS", "SEARCH_MANIFEST", "SEARCH_PARTIAL_TABLE", "SEARCH_TABLE", "STATES",
    "TABLE", "VERDICT_COLUMNS", "WHEELSET_FIELDS", "AutoExecutor", "BatchError", "BatchRun",
    "Bracket", "CaseOutcome", "ChunkOutcome", "ChunkTask", "DaskExecutor", "InProcessExecutor",
    "LocalExecutor", "OnDone", "OnFraction", "SearchResult", "bracket_first_crossing", "case_bytes",
    "compact_summary", "criterion_state", "evaluation_state", "find_critical", "make_executor",
    "parse_bytes", "plan_chunks", "read_manifest", "run_batch", "run_chunk", "summary_row",
    "verdict_row",
]
