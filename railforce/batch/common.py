"""What every part of a batch shares: the names of the files in a batch or search folder, the
criterion kinds, :class:`BatchError`, and small JSON and time helpers."""

from __future__ import annotations

import datetime as _dt
import json
from pathlib import Path
from typing import Any

from railforce.criteria import registry
from railforce.errors import RailforceError

MANIFEST = "batch.json"
TABLE = "results.csv"
CASES = "cases"
PLOTS = "plots"
SEARCH_MANIFEST = "search.json"
SEARCH_TABLE = "evaluations.csv"
#: the evaluations of a search that is still running (or was killed or failed): written as
#: they come, renamed to nothing, replaced by SEARCH_TABLE when the search ends (docs/batch.md)
SEARCH_PARTIAL_TABLE = "evaluations.partial.csv"
FORMAT_VERSION = 1


#: Criterion kinds of ``summary.json`` (``criteria[].name`` up to the first dot), in the
#: order of the table of criteria, as it was when railforce.batch was imported; the batch code
#: itself asks :func:`railforce.criteria.registry.names` when it needs them.
CRITERIA = registry.names()


class BatchError(RailforceError, RuntimeError):
    """A batch cannot run: its folder is in use or not a batch folder, the scheduler is
    unreachable, an optional dependency is missing."""


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def _json(data: Any) -> str:
    return json.dumps(data, indent=1, default=str) + "\n"


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None
