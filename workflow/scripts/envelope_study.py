"""The envelope study: every configured system, the best designs and the registered types beyond the thesis (where
their tables are inputs) on ISO 8608 classes and the thesis's road at every configured speed, fixed (the designs of
the configured road's speed) against adaptive (re-tuned per condition within the working-space limit). An adapter:
the systems, the evaluations and the verdicts are qsusp.envelope's."""

from qsusp import Band, QuarterCar, Road
from qsusp import envelope as env
from qsusp import semiactive as sa
from qsusp.io import read_results_table, read_thesis_table, script_logger, write_csv, write_json
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p = snakemake.params
sources, best_tables, registry_tables = env.read_sources(
    dict(snakemake.input.items()), p.adjustable, read_thesis_table,
    lambda path: read_results_table(path, finite=["sws_cm"], design_rows=True))
result = env.envelope_study(p.envelope, QuarterCar(**p.vehicle, name="quarter car"), Road(**p.road), Band(**p.band),
                            sources, best_tables, registry_tables, p.profiles,
                            {k: p.semiactive[k] for k in ("lag", "time_constant", "substeps", "transient")},
                            p.slowactive, p.passive, p.adjustable["switch_stiffnesses"], log)
for name in ("envelope", "choices", "systems", "gains", "bands"):
    write_csv(result[name], snakemake.output[name])
write_json(result["summary"], snakemake.output.summary)
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
