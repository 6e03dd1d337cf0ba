"""slamperf report: figures and an HTML page comparing slamperf result directories.

Reads what `slamperf run` writes (summary.json, frames.csv, power.csv, manifest.json,
<alias>.tum, groundtruth) and renders, with matplotlib, the figures of the SLAMBench2 paper:
frame time per phase, power and energy per frame, memory over the sequence, trajectory error,
and across runs violin plots, Pareto scatter plots and a comparison table.
"""

__version__ = "0.1.0"
