import subprocess

import numpy as np
import pytest

from qsusp.provenance import collect, config_hash, git_commit, package_versions, read_benchmarks

BENCHMARK_HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def test_config_hash_ignores_key_order_and_sees_values():
    a = {"road": {"speed": 20.0, "roughness": 3.14e-6}, "outdir": "results"}
    b = {"outdir": "results", "road": {"roughness": 3.14e-6, "speed": 20.0}}
    assert config_hash(a) == config_hash(b)
    assert len(config_hash(a)) == 16
    assert config_hash(a) != config_hash({**a, "road": {"speed": 25.0, "roughness": 3.14e-6}})


def test_benchmarks_read_and_missing_rules_tolerated(tmp_path):
    (tmp_path / "passive_map.tsv").write_text(BENCHMARK_HEADER + "1.25\t0:00:01\t60.5\t1\t1\t1\t0\t0\t30\t0.9\n")
    (tmp_path / "broken.tsv").write_text("")
    timings = read_benchmarks(tmp_path, rules=["passive_map", "road_profiles", "broken"])
    assert list(timings["rule"]) == ["broken", "passive_map", "road_profiles"]
    row = timings.set_index("rule").loc["passive_map"]
    assert (row.seconds, row.max_rss_mb, row.cpu_seconds) == (1.25, 60.5, 0.9)
    assert np.isnan(timings.set_index("rule").loc["road_profiles", "seconds"])
    assert read_benchmarks(tmp_path / "absent").empty
    (tmp_path / "designs").mkdir()
    for n, (sec, rss) in enumerate([(1.0, 50.0), (3.0, 80.0)]):
        (tmp_path / f"designs/{n}.tsv").write_text(BENCHMARK_HEADER + f"{sec}\t0\t{rss}\t1\t1\t1\t0\t0\t30\t1\n")
    row = read_benchmarks(tmp_path).set_index("rule").loc["designs"]
    assert (row.jobs, row.seconds, row.max_rss_mb, row.cpu_seconds) == (2, 4.0, 80.0, 2.0)


def test_package_versions_and_unknown_package():
    versions = package_versions(["numpy", "no-such-distribution-qsusp"])
    assert versions["numpy"] == np.__version__
    assert versions["no-such-distribution-qsusp"] == "not installed"


def test_git_commit_of_a_repository_and_of_a_plain_folder(tmp_path):
    assert git_commit(tmp_path) == "unknown"
    repo = tmp_path / "repo"
    repo.mkdir()

    def git(*args):
        subprocess.run(["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", *args], check=True,
                       capture_output=True)

    git("init", "-q")
    (repo / "a.txt").write_text("1")
    git("add", "a.txt")
    git("commit", "-qm", "a")
    head = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    assert git_commit(repo) == head
    (repo / "a.txt").write_text("2")
    assert git_commit(repo) == head + "-dirty"


def test_collect_sums_recorded_times(tmp_path):
    (tmp_path / "a.tsv").write_text(BENCHMARK_HEADER + "2.0\t0:00:02\t10\t1\t1\t1\t0\t0\t30\t1.5\n")
    prov = collect(tmp_path, {"x": 1}, tmp_path, rules=["a", "b"], generated="now")
    assert prov.total_seconds == pytest.approx(2.0)
    assert prov.commit == "unknown" and prov.generated == "now" and "numpy" in prov.packages


def test_library_modules_follow_imports_transitively(tmp_path):
    from qsusp.provenance import code_hash, library_modules

    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("from .a import f\nBand = 1\n")
    (pkg / "a.py").write_text("from .b import g\n")
    (pkg / "b.py").write_text("from . import c\nimport numpy\n")
    (pkg / "c.py").write_text("x = 1\n")
    (pkg / "d.py").write_text("from .c import x\n")
    (pkg / "e.py").write_text("")
    script = tmp_path / "script.py"
    script.write_text("import pkg.e\nfrom pkg import a, Band\nimport numpy\n")
    cache = {}
    found = library_modules(script, pkg, cache)
    assert [p.name for p in found] == ["a.py", "b.py", "c.py", "e.py"]
    assert {key for key in cache if isinstance(key, str)} == {"pkg", "pkg.a", "pkg.b", "pkg.c", "pkg.e"}
    before = code_hash(found)
    (pkg / "d.py").write_text("y = 2\n")  # not used by the script
    assert code_hash(library_modules(script, pkg)) == before
    (pkg / "c.py").write_text("x = 2\n")
    assert code_hash(library_modules(script, pkg)) != before


def test_lock_status_names_the_packages_that_differ(tmp_path):
    from importlib import metadata

    from qsusp.provenance import lock_status

    numpy_version = metadata.version("numpy")
    lock = tmp_path / "lock.txt"
    lock.write_text(f"numpy=={numpy_version} \\\n    --hash=sha256:00\npandas==0.0.1 \\\n    --hash=sha256:11\n"
                    "not-a-real-package-qsusp==1.0\n    # via qsusp\n")
    sha, differing = lock_status(lock)
    assert len(sha) == 64
    assert differing == {"pandas": ("0.0.1", metadata.version("pandas")),
                         "not-a-real-package-qsusp": ("1.0", "not installed")}
    assert lock_status(tmp_path / "absent.txt") == ("missing", {})
