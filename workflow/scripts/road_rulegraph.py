"""The workflow's own rule graph: `snakemake --rulegraph` and `--filegraph` on this workflow with this run's config.

Both are read-only (`--nolock`, nothing executed), so they run safely inside the running workflow.
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd
import yaml

from qsusp.diagrams import parse_rulegraph
from qsusp.io import script_logger, write_csv

log = script_logger(snakemake.log[0], "qsusp.road_rulegraph")
p = snakemake.params
snakefile = Path(snakemake.scriptdir).resolve().parents[1] / "Snakefile"  # the workflow running this script
with tempfile.TemporaryDirectory() as tmp:
    configfile = Path(tmp, "config.yaml")
    configfile.write_text(yaml.safe_dump(dict(snakemake.config), sort_keys=False))
    dots = {}
    for kind in ("rulegraph", "filegraph"):
        # targets go before --configfile, which takes several values
        cmd = [sys.executable, "-m", "snakemake", f"--{kind}", "--nolock", "--snakefile", str(snakefile),
               "--directory", str(Path.cwd()), "all", "--configfile", str(configfile)]
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            raise RuntimeError(f"snakemake --{kind} failed:\n{run.stderr[-3000:]}")
        dots[kind] = run.stdout
graph = parse_rulegraph(dots["rulegraph"], dots["filegraph"]).subgraph(p.rules)
modules = p.modules
write_csv(pd.DataFrame({
    "rule": graph.rules, "chapter": [r.split("_", 1)[0] for r in graph.rules],
    "n_outputs": [len(graph.outputs[r]) for r in graph.rules],
    "outputs": [";".join(graph.outputs[r]) for r in graph.rules],
    "modules": [";".join(modules.get(r, [])) for r in graph.rules],
}), snakemake.output.rules)
write_csv(pd.DataFrame(graph.edges, columns=["upstream", "downstream", "files"]).assign(
    n_files=lambda f: f["files"].map(len), files=lambda f: f["files"].map(";".join)), snakemake.output.edges)
log.info("%d rules, %d edges", len(graph.rules), len(graph.edges))
