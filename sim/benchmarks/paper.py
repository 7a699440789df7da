"""The paper's published numbers (Tables 2 and 3), copied from shared/reference as data."""
from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

PAPER_RESULTS = Path(__file__).resolve().parent / "data" / "paper_results.json"


@lru_cache(maxsize=1)
def paper_results() -> dict:
    return json.loads(PAPER_RESULTS.read_text())


def table2_rows() -> list[dict]:
    """The paper's Table 2: target, average, standard deviation, average minus target (mm)."""
    return [dict(zip(("target_mm", "mean_mm", "std_mm", "error_mm"), row))
            for row in paper_results()["table2_ik_foot_tracking"]["rows"]]
