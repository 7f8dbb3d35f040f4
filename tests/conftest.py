import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
THESIS_TABLES = ROOT / "workflow" / "resources" / "thesis"


@pytest.fixture(scope="session")
def thesis_dir():
    return THESIS_TABLES
