"""The workflow's own rule graph: Snakemake's rule graph and file graph of this workflow with this run's config.

Both come from one read-only Snakemake process (the API's `printrulegraph` and `printfilegraph` on one parse of the
Snakefile, the lock only warned about, nothing executed), so they run safely inside the running workflow and the
Snakefile is parsed once, not once per graph.
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd
import yaml

from qsusp.diagrams import parse_rulegraph
from qsusp.io import script_logger, write_csv

# the program of the Snakemake process: both graphs from one DAG of target `all`, a marker line between them
GRAPHS = """
import sys
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.enums import PrintDag
from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings
snakefile, workdir, configfile, marker = sys.argv[1:5]
with SnakemakeApi(OutputSettings(verbose=False)) as api:
    dag = api.workflow(resource_settings=ResourceSettings(), config_settings=ConfigSettings(configfiles=[Path(configfile)]),
                       snakefile=Path(snakefile), workdir=Path(workdir)).dag(
        DAGSettings(targets={"all"}, print_dag_as=str(PrintDag.DOT)))
    dag.printrulegraph()
    print(marker)
    dag.printfilegraph()
"""
MARKER = "// qsusp: the file graph follows"

log = script_logger(snakemake.log[0], "qsusp.road_rulegraph")
p = snakemake.params
snakefile = Path(snakemake.scriptdir).resolve().parents[1] / "Snakefile"  # the workflow running this script
with tempfile.TemporaryDirectory() as tmp:
    configfile = Path(tmp, "config.yaml")
    configfile.write_text(yaml.safe_dump(dict(snakemake.config), sort_keys=False))
    run = subprocess.run([sys.executable, "-c", GRAPHS, str(snakefile), str(Path.cwd()), str(configfile), MARKER],
                         capture_output=True, text=True, timeout=3600)
    if run.returncode != 0 or MARKER not in run.stdout:
        raise RuntimeError(f"snakemake's rule and file graphs failed:\n{run.stderr[-3000:]}")
    dots = dict(zip(("rulegraph", "filegraph"), run.stdout.split(MARKER + "\n", 1)))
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
